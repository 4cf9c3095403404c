#pragma once
/// @file px4_parameters.hpp
/// The airframe as PX4 control-allocation parameters, in the parameter file
/// format QGroundControl loads (src/FactSystem/ParameterManager.cc,
/// readParametersFromStream): lines starting with '#' are comments, every
/// other line is "VEHICLE_ID<TAB>COMPONENT_ID<TAB>NAME<TAB>VALUE<TAB>TYPE"
/// with MAVLink parameter types 6 (INT32) and 9 (REAL32); QGroundControl
/// refuses a file whose vehicle id is not the connected vehicle's (written:
/// 1, PX4's default MAV_SYS_ID; component 1, the autopilot).
///
/// Parameters (PX4 src/modules/control_allocator/module.yaml):
///   CA_AIRFRAME 0 (Multirotor), CA_ROTOR_COUNT n, CA_FAILURE_MODE 1 (remove
///   the first failed motor from the effectiveness); MAV_TYPE 2/13/14 for
///   4/6/8 rotors (src/modules/mavlink/mavlink_params.c; 2 for other counts,
///   which PX4 has no value for), FD_ACT_EN 1 (motor failure detection,
///   failure_detector_params.c), PWM_MAIN_FUNC1..n = 101..100+n (output
///   function Motor k on MAIN output k: src/lib/mixer_module/
///   output_functions.yaml, src/drivers/px4io/module.yaml and pwm_out's
///   param_prefix PWM_MAIN); per motor k = 0 .. n-1 (PX4 motor k + 1, in the
///   plan's order, stock_frames.hpp: PX4's own numbering for a stock frame
///   with MotorOrder::Stock, else hamr rotor k + 1):
///   CA_ROTOR{i}_PX/PY/PZ  r = position - centre of mass in FRD [m]:
///                         (r_x, -r_y, -r_z) of hamr's r (x fwd, y left, z up)
///   CA_ROTOR{i}_AX/AY/AZ  the unit thrust axis in FRD, (a_x, -a_y, -a_z);
///                         (0, 0, -1) for a vertical rotor
///   CA_ROTOR{i}_CT        u_max [N]: PX4's effectiveness is CT per unit
///                         motor command (computeEffectivenessMatrix in
///                         ActuatorEffectivenessRotors.cpp: thrust = ct axis),
///                         so CT is the thrust at full command
///   CA_ROTOR{i}_KM        -s kappa [m]: PX4's moment is
///                         ct (r x axis) - ct km axis, hamr's torque per newton
///                         is r x a + s kappa a (s = +1 for RotorS 'cw'), so
///                         KM is positive for rotors spinning counter-clockwise
///                         seen from the tip of their axis, as module.yaml says.
/// With v_FRD = diag(1, -1, -1) v_hamr (a rotation), PX4's effectiveness from
/// these numbers is [diag(1,-1,-1) tau; diag(1,-1,-1) F] u_max per rotor:
/// hamr's wrench map in FRD. Values are float32 in shortest round-trip form.
/// Tilted rotors are represented exactly (AX/AY/AZ).

#include <string>

#include "hamr/autopilot/stock_frames.hpp"
#include "hamr/compiler/compiled_airframe.hpp"

namespace hamr::autopilot {

/// PX4's limit on CA_ROTOR_COUNT (ActuatorEffectivenessRotors::NUM_ROTORS_MAX).
inline constexpr int kPx4MaxRotors = 12;

/// The ranges of the rotor parameters in PX4's src/modules/control_allocator/
/// module.yaml, which the export refuses to exceed and the import
/// (px4_import.hpp) accepts: CA_ROTOR{i}_PX/PY/PZ and _AX/AY/AZ within
/// [-100, 100], _CT within [0, 100], _KM within [-1, 1].
inline constexpr double kPx4MaxPosition = 100.0;
inline constexpr double kPx4MaxAxisComponent = 100.0;
inline constexpr double kPx4MaxCt = 100.0;
inline constexpr double kPx4MaxKm = 1.0;

/// The MAVLink parameter types (MAV_PARAM_TYPE) of PX4's parameters in a
/// QGroundControl parameter file: INT32 and REAL32.
inline constexpr int kMavParamInt32 = 6;
inline constexpr int kMavParamReal32 = 9;

/// CA_ROTOR{i}_KM of a rotor: -s kappa (s = Rotor::reaction_sign(), +1 for
/// Spin::CW; kappa = Rotor::yaw_ratio).
double px4_km(const Rotor& r);

/// The inverse for a non-zero km: Spin::CCW for km > 0, Spin::CW for km < 0
/// (kappa = |km|).
Spin px4_spin(double km);

/// MAV_TYPE of an n-rotor multicopter: 2 (Quadrotor), 13 (Hexarotor), 14
/// (Octorotor); 2 for other counts.
int px4_mav_type(int rotors);

/// The output function value of PX4 motor k (1-based): 100 + k.
int px4_motor_function(int motor);

/// The parameter file text, the header with the motor table
/// (motor_table_comment). Throws hamr::InputError (the airframe file,
/// "--format px4", the problem) for what PX4 cannot represent: more than 12
/// rotors, CT above 100 N, |KM| above 1 m, a position component beyond
/// +-100 m (module.yaml's ranges); and plan_motors' refusal of mirrored spins.
std::string px4_parameters(const CompiledAirframe& c, const ExportOptions& options = {});

}  // namespace hamr::autopilot
