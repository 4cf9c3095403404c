#pragma once
/// @file autopilot_frames.hpp
/// The autopilots hamr exports to, and the conversion of the compiled
/// effectiveness into each autopilot's axes (docs/export.md, "Frames").
///
/// hamr's body frame is x forward, y left, z up (docs/conventions.md); B_str
/// is [T, tau_x, tau_y, tau_z] per newton of rotor thrust. A motor command u
/// in [0, 1] of full thrust gives u u_max newtons, so the effectiveness per
/// unit command is E = B_str diag(u_max) (rows: upward thrust [N], torques
/// [N m]). The autopilots' axes, read from their own sources:
///
///  - PX4 (src/modules/control_allocator/ActuatorEffectiveness/
///    ActuatorEffectivenessRotors.cpp) works in FRD, x forward, y right,
///    z down: v_FRD = diag(1, -1, -1) v_hamr for positions, axes, forces and
///    torques alike (a rotation by pi about x, so cross products carry over).
///  - ArduPilot's motor factors (libraries/AP_Motors/AP_MotorsMatrix.cpp,
///    add_motor: roll = cos(angle + 90 deg), pitch = cos(angle), yaw = +1 for
///    a motor spinning counter-clockwise seen from above) are the FRD torques
///    of the motor: [roll, pitch, yaw] = [tau_x, -tau_y, -tau_z] (roll right,
///    nose up, nose right positive).
///  - Betaflight's mixer factors (src/main/flight/mixer_init.c: mixerQuadX
///    gives the rear-right motor roll -1, pitch +1; mixerY4 gives its CW
///    motor yaw -1; src/main/flight/mixer.c negates the yaw PID sum unless
///    yaw_motors_reversed) are [roll, pitch, yaw] = [tau_x, tau_y, -tau_z]
///    with yaw_motors_reversed = OFF (roll right, nose down, nose right
///    positive; Betaflight inherited MultiWii's pitch sign).
///
/// Throttle (the first mixer column) is the upward thrust T in every case.

#include <Eigen/Core>
#include <string>

#include "hamr/airframe/airframe.hpp"

namespace hamr::autopilot {

enum class Autopilot { PX4, ArduPilot, Betaflight };

/// "px4", "ardupilot", "betaflight" (the --format names).
const char* to_string(Autopilot a);

/// "PX4", "ArduPilot", "Betaflight".
const char* display_name(Autopilot a);

/// The inverse of to_string; throws hamr::InputError("", "--format NAME",
/// "unknown format ...") for any other name.
Autopilot parse_autopilot(const std::string& name);

/// A point or direction in hamr's body frame (x forward, y left, z up) in
/// FRD (x forward, y right, z down).
Eigen::Vector3d to_frd(const Eigen::Vector3d& v);

/// A point or direction in FRD in hamr's body frame: the inverse of to_frd
/// (diag(1, -1, -1) is its own inverse, so the same map).
Eigen::Vector3d from_frd(const Eigen::Vector3d& v);

/// Per-motor mixer factors, one row per rotor (rotor number = row + 1),
/// columns throttle, roll, pitch, yaw in the autopilot's axes.
using MotorMix = Eigen::Matrix<double, Eigen::Dynamic, 4>;

/// The effectiveness per unit motor command, E = B_str diag(u_max), with its
/// rows in the mixer axes of ArduPilot or Betaflight (see above):
///   ArduPilot  [T,  tau_x, -tau_y, -tau_z],
///   Betaflight [T,  tau_x,  tau_y, -tau_z].
/// Throws std::invalid_argument for PX4 (it takes the geometry, not a mix).
Eigen::Matrix<double, 4, Eigen::Dynamic> mixer_axes_effectiveness(const Airframe& a, Autopilot autopilot);

/// The signs s with E_autopilot = diag(s) E_hamr (see mixer_axes_effectiveness).
Eigen::Vector4d mixer_axes_signs(Autopilot autopilot);

}  // namespace hamr::autopilot
