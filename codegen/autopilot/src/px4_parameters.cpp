#include "hamr/autopilot/px4_parameters.hpp"

#include <cmath>
#include <string>

#include "export_text.hpp"
#include "hamr/autopilot/autopilot_frames.hpp"
#include "hamr/autopilot/failure_handling.hpp"
#include "hamr/core/error.hpp"
#include "hamr/autopilot/stock_frames.hpp"

namespace hamr::autopilot {
namespace {

std::string param_line(const std::string& name, const std::string& value, int type) {
  return "1\t1\t" + name + "\t" + value + "\t" + std::to_string(type) + "\n";
}

}  // namespace

double px4_km(const Rotor& r) { return -r.reaction_sign() * r.yaw_ratio; }

Spin px4_spin(double km) { return km > 0.0 ? Spin::CCW : Spin::CW; }

int px4_mav_type(int rotors) {
  switch (rotors) {
    case 4: return 2;   // Quadrotor
    case 6: return 13;  // Hexarotor
    case 8: return 14;  // Octorotor
    default: return 2;  // no MAV_TYPE value of PX4's for this count: a multicopter all the same
  }
}

int px4_motor_function(int motor) { return 100 + motor; }

std::string px4_parameters(const CompiledAirframe& uc, const ExportOptions& options) {
  const MotorPlan plan = plan_motors(uc.airframe, Autopilot::PX4, options);
  const CompiledAirframe c = detail::in_plan_order(uc, plan);
  const Airframe& a = c.airframe;
  const int n = a.rotor_count();
  auto refuse = [&](const std::string& problem) { throw InputError(a.source_file, "--format px4", problem); };
  detail::require_rotor_count(c, Autopilot::PX4, kPx4MaxRotors,
                              "CA_ROTOR_COUNT, ActuatorEffectivenessRotors::NUM_ROTORS_MAX");
  std::string rows;
  for (int i = 0; i < n; ++i) {
    const Rotor& r = a.rotors[static_cast<std::size_t>(i)];
    const std::string p = "CA_ROTOR" + std::to_string(i) + "_";
    const std::string which = "rotor " + std::to_string(r.number) + ": ";
    const Eigen::Vector3d pos = to_frd(r.position - a.com);
    const Eigen::Vector3d axis = to_frd(r.axis);
    const double km = px4_km(r);
    if (pos.cwiseAbs().maxCoeff() > kPx4MaxPosition)
      refuse(which + "position beyond PX4's +-100 m (CA_ROTOR*_PX/PY/PZ)");
    if (r.u_max > kPx4MaxCt) {
      refuse(which + "u_max " + detail::float32_text(r.u_max) + " N is above PX4's CA_ROTOR*_CT maximum of 100");
    }
    if (std::fabs(km) > kPx4MaxKm) refuse(which + "momentConstant above PX4's CA_ROTOR*_KM range [-1, 1]");
    const char* names[3] = {"X", "Y", "Z"};
    for (int k = 0; k < 3; ++k) rows += param_line(p + "P" + names[k], detail::float32_text(pos(k)), kMavParamReal32);
    for (int k = 0; k < 3; ++k) rows += param_line(p + "A" + names[k], detail::float32_text(axis(k)), kMavParamReal32);
    rows += param_line(p + "CT", detail::float32_text(r.u_max), kMavParamReal32);
    rows += param_line(p + "KM", detail::float32_text(km), kMavParamReal32);
  }

  std::string s;
  auto line = [&s](const std::string& text) { detail::comment_line(s, "#", text); };
  s += "# Onboard parameters for Vehicle 1\n";
  line("");
  line("PX4 control allocation (multirotor) for airframe '" + detail::comment_safe(a.name) + "', " + std::to_string(n) +
       " rotors, " + detail::source_text(c) + ",");
  line("written by `hamr export --format px4`. QGroundControl: Vehicle Setup > Parameters > Tools >");
  line("Load from file (vehicle id 1), then reboot.");
  line("Frame: PX4's FRD body frame (x forward, y right, z down), about the centre of mass; hamr's");
  line("x forward, y left, z up maps as (x, y, z) -> (x, -y, -z). CA_ROTOR<k> is PX4 motor k+1, the");
  line("output function Motor k+1 (PWM_MAIN_FUNC<k+1> = " + std::to_string(px4_motor_function(1)) +
       "+k: MAIN output k+1); the table below says which URDF rotor it is.");
  line("CT = rated thrust u_max [N]; KM = -s kappa [m], positive for rotors spinning counter-clockwise seen");
  line("from the tip of their thrust axis (RotorS 'ccw').");
  line("");
  s += motor_table_comment(uc.airframe, Autopilot::PX4, plan, "#");
  line("");
  line("Also written: MAV_TYPE " + std::to_string(px4_mav_type(n)) +
       " (MAVLink vehicle type), FD_ACT_EN 1 (motor failure detection from ESC");
  line("current, needs ESCs that report it), PWM_MAIN_FUNC1.." + std::to_string(n) +
       " (motors on the MAIN outputs; a board whose motors");
  line("are on other outputs needs that group's *_FUNC<n> instead, e.g. PWM_AUX_FUNC or UAVCAN_EC_FUNC).");
  line("Set by hand first: a multicopter airframe (SYS_AUTOSTART" +
       std::string(plan.match.frame && !plan.match.mirrored ? ", e.g. the one named above" : ", e.g. 4001") +
       "), reboot, then load this file;");
  line("ESC protocol and calibration, MPC_THR_HOVER, tuning.");
  line("");
  s += failure_comment(detail::single_failures_by_rotor(c, Autopilot::PX4), Autopilot::PX4, "#");
  line("");
  s += "# Vehicle-Id Component-Id Name Value Type\n";
  s += param_line("CA_AIRFRAME", "0", kMavParamInt32);
  s += param_line("CA_FAILURE_MODE", "1", kMavParamInt32);
  s += param_line("CA_ROTOR_COUNT", std::to_string(n), kMavParamInt32);
  s += param_line("MAV_TYPE", std::to_string(px4_mav_type(n)), kMavParamInt32);
  s += param_line("FD_ACT_EN", "1", kMavParamInt32);
  for (int k = 1; k <= n; ++k) {
    s += param_line("PWM_MAIN_FUNC" + std::to_string(k), std::to_string(px4_motor_function(k)), kMavParamInt32);
  }
  return s + rows;
}

}  // namespace hamr::autopilot
