#include "hamr/autopilot/betaflight_cli.hpp"

#include <string>

#include "export_text.hpp"
#include "hamr/autopilot/failure_handling.hpp"
#include "hamr/autopilot/motor_mix.hpp"

namespace hamr::autopilot {
namespace {

constexpr int kBetaflightDecimals = 6;

}  // namespace

std::string betaflight_cli(const CompiledAirframe& c) {
  const Airframe& a = c.airframe;
  const int n = a.rotor_count();
  detail::require_rotor_count(c, Autopilot::Betaflight, kBetaflightMaxMotors, "MAX_SUPPORTED_MOTORS");
  const MotorMix M = autopilot_mix(c, Autopilot::Betaflight);
  std::string s;
  auto line = [&s](const std::string& text) { detail::comment_line(s, "#", text); };
  line("Betaflight custom mixer for airframe '" + detail::comment_safe(a.name) + "', " + std::to_string(n) +
       " rotors, " + detail::source_text(c) + ",");
  line("written by `hamr export --format betaflight`. Paste into the Betaflight CLI. mmix i is hamr");
  line("rotor i+1 on motor output i+1.");
  line("Factors: hamr's decoupled mix (E M = I for the effectiveness E) in Betaflight's mixer axes,");
  line("[throttle, roll, pitch, yaw] = [T, tau_x, tau_y, -tau_z] of hamr's x forward, y left, z up, with");
  line("yaw_motors_reversed = OFF (as mixer_init.c's tables); roll and pitch scaled together to max");
  line("|.| 1, yaw to max |.| 1, throttle to max 1.");
  line("");
  s += detail::lateral_force_comment(a, M, "Betaflight", "#");
  s += failure_comment(single_failures(c, Autopilot::Betaflight, M), Autopilot::Betaflight, "#");
  line("");
  s += "mixer CUSTOM\nmmix reset\n";
  for (int i = 0; i < n; ++i) {
    s += "mmix ";
    s += std::to_string(i);
    for (int k = 0; k < 4; ++k) {
      s += ' ';
      s += detail::fixed_text(M(i, k), kBetaflightDecimals);
    }
    s += '\n';
  }
  return s + "set yaw_motors_reversed = OFF\nsave\n";
}

}  // namespace hamr::autopilot
