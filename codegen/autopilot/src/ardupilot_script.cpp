#include "hamr/autopilot/ardupilot_script.hpp"

#include <string>

#include "export_text.hpp"
#include "hamr/autopilot/failure_handling.hpp"
#include "hamr/autopilot/motor_mix.hpp"

namespace hamr::autopilot {
namespace {

/// ArduPilot's testing order per motor of the plan: the stock frame's, else
/// clockwise from the front.
std::vector<int> testing_order(const Airframe& urdf, const MotorPlan& plan) {
  std::vector<int> t;
  if (plan.stock()) {
    for (const StockMotor& m : plan.match.frame->motors) t.push_back(m.testing_order);
    return t;
  }
  const std::vector<int> cw = clockwise_testing_order(urdf);
  for (int r : plan.rotor_of_motor) t.push_back(cw[static_cast<std::size_t>(r)]);
  return t;
}

}  // namespace

int ardupilot_motor_function(int motor) {
  if (motor <= 8) return 32 + motor;   // k_motor1 .. k_motor8 = 33 .. 40
  if (motor <= 12) return 73 + motor;  // k_motor9 .. k_motor12 = 82 .. 85
  return 147 + motor;                  // k_motor13 .. k_motor32 = 160 .. 179
}

bool ardupilot_needs_script(const CompiledAirframe& c, const ExportOptions& options) {
  return !plan_motors(c.airframe, Autopilot::ArduPilot, options).stock();
}

std::string ardupilot_script(const CompiledAirframe& uc, const ExportOptions& options) {
  detail::require_rotor_count(uc, Autopilot::ArduPilot, kArduPilotMaxMotors, "AP_MOTORS_MAX_NUM_MOTORS");
  const MotorPlan plan = plan_motors(uc.airframe, Autopilot::ArduPilot, options);
  const CompiledAirframe c = detail::in_plan_order(uc, plan);
  const Airframe& a = c.airframe;
  const int n = a.rotor_count();
  const MotorMix M = autopilot_mix(c, Autopilot::ArduPilot);
  const std::vector<int> order = testing_order(uc.airframe, plan);
  std::string s;
  auto line = [&s](const std::string& text) { detail::comment_line(s, "--", text); };
  line("ArduPilot scripted motor matrix for airframe '" + detail::comment_safe(a.name) + "', " + std::to_string(n) +
       " rotors, " + detail::source_text(c) + ",");
  line("written by `hamr export --format ardupilot`. Copy to APM/scripts/ on the SD card and load the .parm");
  line("file beside it (FRAME_CLASS 15, scripting matrix; SCR_ENABLE 1; SERVOn_FUNCTION), reboot. Motor m");
  line("(0-based) is output function Motor<m+1>; the table below says which URDF rotor it is, and the");
  line("testing order (MotorsMatrix's last argument) goes clockwise from the front, as ArduPilot's own frames.");
  line("Factors: hamr's decoupled mix (E M = I for the effectiveness E) in ArduPilot's axes,");
  line("[throttle, roll, pitch, yaw] = [T, tau_x, -tau_y, -tau_z] of hamr's x forward, y left, z up");
  line("(roll right, nose up, nose right positive, as AP_MotorsMatrix::add_motor), normalised as");
  line("AP_MotorsMatrix::normalise_rpy_factors does: roll, pitch, yaw to max |.| 0.5, throttle to max 1.");
  line("");
  s += motor_table_comment(uc.airframe, Autopilot::ArduPilot, plan, "--");
  line("");
  s += detail::lateral_force_comment(a, M, "ArduPilot", "--");
  s += failure_comment(detail::single_failures_by_rotor(c, Autopilot::ArduPilot, M), Autopilot::ArduPilot, "--");
  line("");
  for (int i = 0; i < n; ++i) {
    s += "MotorsMatrix:add_motor_raw(" + std::to_string(i) + ", " + detail::float32_text(M(i, 1)) + ", " +
         detail::float32_text(M(i, 2)) + ", " + detail::float32_text(M(i, 3)) + ", " +
         std::to_string(order[static_cast<std::size_t>(i)]) + ")\n";
  }
  for (int i = 0; i < n; ++i) {
    if (static_cast<float>(M(i, 0)) != 1.0f) {
      s += "MotorsMatrix:set_throttle_factor(" + std::to_string(i) + ", " + detail::float32_text(M(i, 0)) + ")\n";
    }
  }
  s += "assert(MotorsMatrix:init(" + std::to_string(n) + "), \"hamr: failed to init MotorsMatrix\")\n";
  return s;
}

std::string ardupilot_parameters(const CompiledAirframe& uc, const ExportOptions& options) {
  detail::require_rotor_count(uc, Autopilot::ArduPilot, kArduPilotMaxMotors, "AP_MOTORS_MAX_NUM_MOTORS");
  const MotorPlan plan = plan_motors(uc.airframe, Autopilot::ArduPilot, options);
  const int n = uc.rotor_count();
  if (!plan.stock()) autopilot_mix(detail::in_plan_order(uc, plan), Autopilot::ArduPilot);  // refusals of the mix
  std::string s;
  auto line = [&s](const std::string& text) { detail::comment_line(s, "#", text); };
  line("ArduPilot parameters for airframe '" + detail::comment_safe(uc.airframe.name) + "', " + std::to_string(n) +
       " rotors, " + detail::source_text(uc) + ",");
  line("written by `hamr export --format ardupilot`: one NAME VALUE per line, '#' comments, as ArduPilot's");
  line("own .parm files (Tools/autotest/default_params). Mission Planner: Config > Full Parameter List > Load");
  line("from file; MAVProxy: param load FILE. Reboot afterwards.");
  if (plan.stock()) {
    line(std::string("Stock frame: ") + plan.match.frame->builtin + ", ArduPilot's own mix: no script needed.");
  } else {
    line("Custom mix: FRAME_CLASS 15 (scripting matrix) with SCR_ENABLE 1 (Lua) and the script beside this file");
    line("in APM/scripts/.");
  }
  line("SERVOn_FUNCTION: output n drives Motor n (33..40 Motor1..8, 82..85 Motor9..12, 160.. Motor13..:");
  line("libraries/SRV_Channel/SRV_Channel.h).");
  line("Set by hand: MOT_PWM_TYPE / the ESC protocol, ESC calibration, MOT_THST_HOVER, tuning.");
  line("");
  s += motor_table_comment(uc.airframe, Autopilot::ArduPilot, plan, "#");
  line("");
  if (plan.stock()) {
    s += "FRAME_CLASS " + std::to_string(plan.match.frame->frame_class) + "\n";
    s += "FRAME_TYPE " + std::to_string(plan.match.frame->frame_type) + "\n";
  } else {
    s += "FRAME_CLASS 15\nSCR_ENABLE 1\n";
  }
  for (int k = 1; k <= n; ++k) {
    s += "SERVO" + std::to_string(k) + "_FUNCTION " + std::to_string(ardupilot_motor_function(k)) + "\n";
  }
  return s;
}

}  // namespace hamr::autopilot
