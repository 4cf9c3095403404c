#pragma once
/// @file failure_handling.hpp
/// Which single rotor failures an autopilot's own failure handling could
/// survive, beside hamr's verdicts (the compiler's single-failure
/// assessments: the other rotors at rated thrust, ACAI > 0 and rank 4).
///
///  - PX4 (src/modules/control_allocator/ControlAllocator.cpp,
///    check_for_motor_failures, CA_FAILURE_MODE = 1): the first motor the
///    failure detector reports is removed from the effectiveness matrix and
///    the allocation continues on the others. It keeps a hover it can
///    control exactly when the remaining rotors are controllable, i.e.
///    hamr's verdict on them. (A second failure is not handled.)
///  - ArduPilot (libraries/AP_Motors/AP_MotorsMatrix.cpp,
///    check_for_failed_motor, output_armed_stabilizing): a motor loss is
///    detected only with 6 or more motors; then "thrust boost" lets the
///    lost motor's command saturate, but the mix M is not changed. With
///    rotor k lost, the wrench is E_-k M_-k v. A hover the controller can
///    hold needs a command v with E_-k M_-k v = hover and every remaining
///    motor command u_i = M_i v strictly inside (0, 1) (margin 1e-9, so that
///    exact boundary cases are not decided by rounding): that is, the 4 x 4
///    matrix E_-k M_-k invertible and its hover solution inside the range
///    (fixed_mix_hover). Yaw priority and rate limits are not modelled.
///  - Betaflight: no motor-failure handling (no detection, no change of the
///    mix; src/main/flight/mixer.c). The fixed-mix criterion is still
///    reported, as information only.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "hamr/autopilot/autopilot_frames.hpp"
#include "hamr/autopilot/motor_mix.hpp"
#include "hamr/compiler/compiled_airframe.hpp"

namespace hamr::autopilot {

struct SingleFailure {
  int rotor = 0;                     ///< 1-based rotor number
  controllability::Assessment hamr;  ///< the other rotors, rated thrust
  bool fixed_mix_hover = false;      ///< fixed-mix criterion (ArduPilot, Betaflight; false for PX4)
  bool autopilot_survives = false;   ///< the autopilot's own handling keeps a controllable hover
};

/// The fixed-mix criterion above for the loss of rotor index `lost` (0-based):
/// E (4 x n, autopilot axes, per unit command), M (n x 4, same axes), hover
/// the hover point in those axes ([m g, 0, 0, 0]).
bool fixed_mix_hover(const EffectivenessRows& E, const MotorMix& M, const Eigen::Vector4d& hover, int lost);

/// One entry per rotor for the autopilot. For ArduPilot and Betaflight `mix`
/// is the exported mix (autopilot_mix); it is ignored for PX4.
std::vector<SingleFailure> single_failures(const CompiledAirframe& c, Autopilot autopilot, const MotorMix& mix = {});

/// The header-comment lines (each starting with `prefix` and a space) that
/// explain the autopilot's handling and list, per rotor, hamr's verdict and
/// the autopilot's, with a summary of where they differ.
std::string failure_comment(const std::vector<SingleFailure>& failures, Autopilot autopilot, const std::string& prefix);

}  // namespace hamr::autopilot
