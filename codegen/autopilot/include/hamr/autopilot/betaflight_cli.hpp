#pragma once
/// @file betaflight_cli.hpp
/// The airframe as Betaflight CLI commands (src/main/cli/cli.c: cliMotorMix;
/// '#' starts a comment that the CLI cuts off):
///     mixer CUSTOM
///     mmix reset
///     mmix <i> <throttle> <roll> <pitch> <yaw>     i = 0 .. n-1
///     set yaw_motors_reversed = OFF
///     save
/// or, for a stock frame in stock order whose built-in table equals the
/// geometry's mix (all but Y6, whose MultiWii table scales roll and pitch
/// apart): `mixer NAME`, `set yaw_motors_reversed = OFF` (ON for an
/// airframe with every spin mirrored, exported with allow_mirrored), `save`.
/// mmix index i = the plan's motor i + 1 (stock_frames.hpp) on Betaflight's
/// motor output i + 1. The
/// factors are autopilot_mix(c, Betaflight): the decoupled mix in
/// Betaflight's mixer axes [throttle, roll, pitch, yaw] = [T, tau_x, tau_y,
/// -tau_z] of hamr's x forward, y left, z up, which are the axes of
/// Betaflight's own tables (src/main/flight/mixer_init.c: mixerQuadX rear
/// right {1, -1, 1, -1}; mixerY4 gives its CW motor yaw -1) for
/// yaw_motors_reversed = OFF (mixer.c negates the yaw PID sum then, hence
/// the `set`), scaled like them: roll and pitch by a common factor to max
/// |.| = 1, yaw to max |.| = 1, throttle to max 1. Written with 6 decimals
/// (Betaflight parses them with fastA2F and stores float32).
///
/// Refused (hamr::InputError): more than MAX_SUPPORTED_MOTORS = 8 rotors
/// (src/main/target/common_pre.h default), an airframe without a decoupled
/// mix or with a throttle factor that is not positive (autopilot_mix). Lateral
/// forces of tilted rotors are dropped and listed in the header
/// (lateral_force_comment).

#include <string>

#include "hamr/autopilot/stock_frames.hpp"
#include "hamr/compiler/compiled_airframe.hpp"

namespace hamr::autopilot {

/// Betaflight's default MAX_SUPPORTED_MOTORS.
inline constexpr int kBetaflightMaxMotors = 8;

/// Whether the export of this plan is Betaflight's built-in `mixer NAME`.
bool betaflight_builtin_mixer(const MotorPlan& plan);

/// The CLI text (refusals as above and plan_motors').
std::string betaflight_cli(const CompiledAirframe& c, const ExportOptions& options = {});

}  // namespace hamr::autopilot
