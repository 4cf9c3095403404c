#pragma once
/// @file run_ulog.hpp
/// A run as a PX4 ULog flight log (`hamr mission --ulog`): PX4's own topics
/// and layouts (hamr/flightlog/px4_topics.hpp) in PX4's frames and units, so
/// that PX4's tools (pyulog, Flight Review, PlotJuggler) show a hamr flight
/// like a PX4 one, and `hamr assess` reads it back (docs/assess.md).
///
/// Every time is the mission time t in microseconds (round(t 1e6)); the
/// header's start time is 0 (take-off). The flight is the run's trace
/// (RunTrace: every inner sample, t = (k + 1) dt), so the rates are the
/// controller's.
///
/// Topics (data in time order):
///   actuator_armed          armed at t = 0, disarmed at the end of the run;
///   vehicle_land_detected   in the air (landed false) at t = 0, landed at
///                           the end (hamr's flight is take-off to t_f: the
///                           whole run is the flight);
///   actuator_motors         every inner sample: control[i] = u_i / u_max,i
///                           (PX4's normalised thrust, the allocation's
///                           output before its thrust model), NaN for the
///                           channels past the airframe's rotors (12 in all);
///   vehicle_local_position  every inner sample: x y z and vx vy vz in NED
///                           (hamr's world x, y, z up -> x, -y, -z), heading
///                           -psi, z_deriv, dist_bottom (the height above
///                           z = 0); what hamr does not compute (accelerations,
///                           variances, limits) NaN, reset counters 0;
///   vehicle_attitude        every inner sample: q (Hamilton, w first) of the
///                           FRD body in NED: hamr's R = Rz(psi) Ry(theta)
///                           Rx(phi) of the FLU body in the z-up world is
///                           conjugated by diag(1, -1, -1), q -> (w, x, -y, -z);
///   failure_detector_status at t = 0 and at every change of the FDD's
///                           report: motor_failure_mask = the declared rotors
///                           (bit i: rotor i + 1, PX4's motor i + 1), fd_motor;
///   hamr_fault_status       hamr's own topic, at t = 0 and at every fault or
///                           FDD change: injected_mask, declared_mask,
///                           diagnosed_mask, effectiveness[12] (the true
///                           effectiveness xi_i of the injected faults; NaN past
///                           the rotors);
///   hamr_reliability        at every recorded sample (output_sample):
///                           reliability[12] (R_i, NaN past the rotors),
///                           system_reliability (R_S): hamr's own reading, to
///                           compare `hamr assess` with.
/// Logged messages ('L'): the run (info, t = 0), each injected fault
/// (warning), each change of the FDD's report (warning), a loss of control
/// (error) and the end of the run (info).
/// Info: sys_name "hamr", ver_sw and ver_sw_release (the project version),
/// sys_airframe (the airframe's name), hamr_mission, hamr_scenario, hamr_case.
/// Parameters: RunUlogOptions::parameters, in their order (the application
/// passes the airframe's CA_* parameters exactly as `hamr export --format px4`
/// writes them, and MPC_THR_HOVER: frameworks do not see codegen/).

#include <string>
#include <utility>
#include <vector>

#include "hamr/flightlog/ulog_format.hpp"
#include "hamr/mission/run.hpp"

namespace hamr::mission {

/// PX4's motor channels in actuator_motors (control[12]).
inline constexpr int kUlogMotors = 12;

struct RunUlogOptions {
  std::string version;  ///< ver_sw: the project version ("0.1.0")
  /// PX4 parameters of the airframe, written as the log's initial parameters.
  std::vector<std::pair<std::string, flightlog::ParamValue>> parameters;
};

/// Refuses, before flying, what --ulog cannot write: an airframe with more
/// than 12 rotors (PX4's actuator_motors holds 12), runs of more than
/// limits::kMaxTraceSamples inner samples. InputError naming the mission file.
void check_ulog(const MissionConfig& m, int rotor_count);

/// The ULog name of a run: its CSV name (run_file_names) with ".ulg" for ".csv".
std::string ulog_file_name(const std::string& csv_name);

/// The ULog file of run r (its trace must have been recorded:
/// std::invalid_argument otherwise), flown in the model.
std::string run_ulog(const RunResult& r, const MissionModel& model, const RunUlogOptions& options);

}  // namespace hamr::mission
