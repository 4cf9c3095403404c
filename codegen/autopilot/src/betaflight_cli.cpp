#include "hamr/autopilot/betaflight_cli.hpp"

#include <string>

#include "export_text.hpp"
#include "hamr/autopilot/failure_handling.hpp"
#include "hamr/autopilot/motor_mix.hpp"

namespace hamr::autopilot {
namespace {

constexpr int kBetaflightDecimals = 6;

std::string mmix_line(const MotorMix& M, int i) {
  std::string s = "mmix " + std::to_string(i);
  for (int k = 0; k < 4; ++k) s += ' ' + detail::fixed_text(M(i, k), kBetaflightDecimals);
  return s;
}

}  // namespace

bool betaflight_builtin_mixer(const MotorPlan& plan) {
  return plan.stock() && plan.match.frame->builtin_mix_equals_geometry;
}

std::string betaflight_cli(const CompiledAirframe& uc, const ExportOptions& options) {
  detail::require_rotor_count(uc, Autopilot::Betaflight, kBetaflightMaxMotors, "MAX_SUPPORTED_MOTORS");
  const MotorPlan plan = plan_motors(uc.airframe, Autopilot::Betaflight, options);
  const CompiledAirframe c = detail::in_plan_order(uc, plan);
  const Airframe& a = c.airframe;
  const int n = a.rotor_count();
  const MotorMix M = autopilot_mix(c, Autopilot::Betaflight);
  const bool builtin = betaflight_builtin_mixer(plan);
  const bool reversed = builtin && plan.match.mirrored;
  std::string s;
  auto line = [&s](const std::string& text) { detail::comment_line(s, "#", text); };
  line("Betaflight mixer for airframe '" + detail::comment_safe(a.name) + "', " + std::to_string(n) + " rotors, " +
       detail::source_text(c) + ",");
  line("written by `hamr export --format betaflight`. Paste into the Betaflight CLI. Motor output k is the");
  line("k-th motor of the table below (mmix k-1 for a custom mix).");
  line("Factors: hamr's decoupled mix (E M = I for the effectiveness E) in Betaflight's mixer axes,");
  line("[throttle, roll, pitch, yaw] = [T, tau_x, tau_y, -tau_z] of hamr's x forward, y left, z up, with");
  line("yaw_motors_reversed = OFF (as mixer_init.c's tables); roll and pitch scaled together to max");
  line("|.| 1, yaw to max |.| 1, throttle to max 1.");
  line("");
  s += motor_table_comment(uc.airframe, Autopilot::Betaflight, plan, "#");
  if (builtin) {
    line(std::string("Betaflight's built-in `mixer ") + plan.match.frame->mixer + "` is this mix" +
         (reversed ? " with yaw_motors_reversed = ON (props out: every spin reversed)" : "") +
         ", so no custom mix is needed.");
    line("Where a build lacks it (HEX6, Y6, OCTOX8, OCTOFLATP, OCTOFLATX need USE_UNCOMMON_MIXERS), paste instead:");
    line("  mixer CUSTOM / mmix reset / then, with yaw_motors_reversed = OFF:");
    for (int i = 0; i < n; ++i) line("  " + mmix_line(M, i));
  } else if (plan.stock()) {
    line(std::string("Betaflight's `mixer ") + plan.match.frame->mixer +
         "` has this motor order, but its table (MultiWii's) scales roll and pitch apart");
    line("(roll +-1, pitch 1.333 / -0.666), which no geometry gives: the custom mix below is the geometry's.");
    line("`mixer " + std::string(plan.match.frame->mixer) +
         "` flies it too, with a different ratio of roll to pitch gain.");
  }
  line("");
  s += detail::lateral_force_comment(a, M, "Betaflight", "#");
  s += failure_comment(detail::single_failures_by_rotor(c, Autopilot::Betaflight, M), Autopilot::Betaflight, "#");
  line("");
  if (builtin) {
    s += std::string("mixer ") + plan.match.frame->mixer + "\n";
    return s + "set yaw_motors_reversed = " + (reversed ? "ON" : "OFF") + "\nsave\n";
  }
  s += "mixer CUSTOM\nmmix reset\n";
  for (int i = 0; i < n; ++i) s += mmix_line(M, i) + '\n';
  return s + "set yaw_motors_reversed = OFF\nsave\n";
}

}  // namespace hamr::autopilot
