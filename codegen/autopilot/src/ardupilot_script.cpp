#include "hamr/autopilot/ardupilot_script.hpp"

#include <string>

#include "export_text.hpp"
#include "hamr/autopilot/failure_handling.hpp"
#include "hamr/autopilot/motor_mix.hpp"

namespace hamr::autopilot {

std::string ardupilot_script(const CompiledAirframe& c) {
  const Airframe& a = c.airframe;
  const int n = a.rotor_count();
  detail::require_rotor_count(c, Autopilot::ArduPilot, kArduPilotMaxMotors, "AP_MOTORS_MAX_NUM_MOTORS");
  const MotorMix M = autopilot_mix(c, Autopilot::ArduPilot);
  std::string s;
  auto line = [&s](const std::string& text) { detail::comment_line(s, "--", text); };
  line("ArduPilot scripted motor matrix for airframe '" + detail::comment_safe(a.name) + "', " + std::to_string(n) +
       " rotors, " + detail::source_text(c) + ",");
  line("written by `hamr export --format ardupilot`. Copy to APM/scripts/ on the SD card, set");
  line("SCR_ENABLE 1 and FRAME_CLASS 15 (scripting matrix), reboot. Motor m (0-based) is hamr rotor m+1");
  line("on the output function Motor<m+1>; the testing order is the hamr rotor number.");
  line("Factors: hamr's decoupled mix (E M = I for the effectiveness E) in ArduPilot's axes,");
  line("[throttle, roll, pitch, yaw] = [T, tau_x, -tau_y, -tau_z] of hamr's x forward, y left, z up");
  line("(roll right, nose up, nose right positive, as AP_MotorsMatrix::add_motor), normalised as");
  line("AP_MotorsMatrix::normalise_rpy_factors does: roll, pitch, yaw to max |.| 0.5, throttle to max 1.");
  line("");
  s += detail::lateral_force_comment(a, M, "ArduPilot", "--");
  s += failure_comment(single_failures(c, Autopilot::ArduPilot, M), Autopilot::ArduPilot, "--");
  line("");
  for (int i = 0; i < n; ++i) {
    s += "MotorsMatrix:add_motor_raw(" + std::to_string(i) + ", " + detail::float32_text(M(i, 1)) + ", " +
         detail::float32_text(M(i, 2)) + ", " + detail::float32_text(M(i, 3)) + ", " + std::to_string(i + 1) + ")\n";
  }
  for (int i = 0; i < n; ++i) {
    if (static_cast<float>(M(i, 0)) != 1.0f) {
      s += "MotorsMatrix:set_throttle_factor(" + std::to_string(i) + ", " + detail::float32_text(M(i, 0)) + ")\n";
    }
  }
  s += "assert(MotorsMatrix:init(" + std::to_string(n) + "), \"hamr: failed to init MotorsMatrix\")\n";
  return s;
}

}  // namespace hamr::autopilot
