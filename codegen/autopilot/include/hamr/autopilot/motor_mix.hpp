#pragma once
/// @file motor_mix.hpp
/// Fixed motor mixes for the autopilots that take one (ArduPilot, Betaflight).
///
/// Both autopilots command motor i with
///     u_i = throttle T_i + roll R_i + pitch P_i + yaw Y_i          (u = M v)
/// (ArduPilot libraries/AP_Motors/AP_MotorsMatrix.cpp
/// output_armed_stabilizing; Betaflight src/main/flight/mixer.c, with the yaw
/// PID sum negated unless yaw_motors_reversed), in the axes of
/// autopilot_frames.hpp. hamr exports the decoupled mix
///     M = E^+ = E^T (E E^T)^-1,
/// the minimum-norm right inverse of the effectiveness per unit command E
/// (mixer_axes_effectiveness), so that E M = I: each command moves its own
/// axis only. For the symmetric airframes (E E^T diagonal) its columns are
/// the rows of E, i.e. the motors' lever-arm directions that ArduPilot's own
/// add_motor() and Betaflight's mixer tables use. Each column is then scaled
/// the way the autopilot scales its factors (E M stays diagonal, positive):
///  - ArduPilot (AP_MotorsMatrix::normalise_rpy_factors): roll, pitch and yaw
///    each to max |.| = 0.5, throttle to max 1 (negative throttle clamped to
///    0 there; hamr refuses such a mix instead);
///  - Betaflight (its tables, e.g. mixerHex6X 0.5 / 0.866 / 1): roll and
///    pitch by one common scale to max |.| = 1, yaw to max |.| = 1, throttle
///    to max 1; Betaflight ends a custom mix at the first motor with
///    throttle 0 (mixer_init.c mixerConfigureOutput), so every throttle
///    factor must be positive.
/// Factors smaller than 1e-9 are exact zeros of a symmetric geometry that
/// rounding left at 1e-17 or so: they are set to 0.

#include <Eigen/Core>

#include "hamr/autopilot/autopilot_frames.hpp"
#include "hamr/compiler/compiled_airframe.hpp"

namespace hamr::autopilot {

using EffectivenessRows = Eigen::Matrix<double, 4, Eigen::Dynamic>;

/// M = E^T (E E^T)^-1 (n x 4). Throws std::invalid_argument when E has rank
/// < 4 (singular value below 1e-10 of the largest): no mix can then command
/// the four axes independently.
MotorMix decoupled_mix(const EffectivenessRows& E);

/// AP_MotorsMatrix::normalise_rpy_factors on a mix: roll, pitch, yaw columns
/// to max |.| = 0.5 (a zero column stays zero), throttle to max 1 with
/// negative values clamped to 0.
MotorMix ardupilot_normalised(MotorMix M);

/// Betaflight's scaling: roll and pitch by their common max |.| to 1, yaw
/// to max |.| = 1, throttle to max 1 (zero columns stay zero).
MotorMix betaflight_normalised(MotorMix M);

/// The exported mix of the airframe for ArduPilot or Betaflight: decoupled,
/// normalised, rounding zeros cleared. Throws hamr::InputError naming the
/// airframe file and "--format NAME" when E has rank < 4 or a throttle
/// factor would not be positive (a rotor whose thrust the decoupled mix
/// must reduce to climb); std::invalid_argument for PX4.
MotorMix autopilot_mix(const CompiledAirframe& c, Autopilot autopilot);

/// The horizontal force [N] (rows F_x, F_y, hamr body frame) produced by a
/// unit command of each mix column (throttle, roll, pitch, yaw): what an
/// autopilot without lateral-force model ignores on a tilted-rotor
/// airframe. Zero for vertical rotors.
Eigen::Matrix<double, 2, 4> horizontal_force(const Airframe& a, const MotorMix& M);

}  // namespace hamr::autopilot
