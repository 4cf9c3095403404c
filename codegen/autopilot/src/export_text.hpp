#pragma once
/// @file export_text.hpp
/// Text pieces shared by the autopilot writers (internal to hamr::autopilot).

#include <string>

#include "hamr/autopilot/autopilot_frames.hpp"
#include "hamr/autopilot/failure_handling.hpp"
#include "hamr/autopilot/motor_mix.hpp"
#include "hamr/autopilot/stock_frames.hpp"
#include "hamr/compiler/compiled_airframe.hpp"

namespace hamr::autopilot::detail {

/// The shortest decimal that reads back as the same float32 (what the
/// autopilots store), "0" for zero (never "-0").
std::string float32_text(double v);

/// v with `decimals` digits after the point ("%.*f"), "0.000000"-style zero
/// for |v| below half the last digit (never "-0.000000").
std::string fixed_text(double v, int decimals);

/// Text from a file (names, paths) made safe for a one-line comment of any
/// of the formats: characters outside printable ASCII become '?', and '#'
/// (Betaflight's CLI cuts a line there) becomes '_'.
std::string comment_safe(const std::string& text);

/// "from FILE" (the file name only, comment-safe) or "built in memory".
std::string source_text(const CompiledAirframe& c);

/// Appends "PREFIX TEXT\n" to out ("PREFIX\n" for an empty text).
void comment_line(std::string& out, const std::string& prefix, const std::string& text);

/// Throws hamr::InputError(airframe file, "--format NAME", "N rotors: AUTOPILOT
/// takes at most MAX (WHERE)") when the airframe has more than `max` rotors.
void require_rotor_count(const CompiledAirframe& c, Autopilot autopilot, int max, const std::string& where);

/// For an airframe with tilted rotors, comment lines (each starting with
/// `prefix`) saying what a mix-only autopilot drops: the largest horizontal
/// thrust component per newton, and the horizontal force [N] a unit command
/// of each mix column produces (horizontal_force). "" when every rotor is
/// vertical.
std::string lateral_force_comment(const Airframe& a, const MotorMix& M, const std::string& autopilot,
                                  const std::string& prefix);

/// c with its rotors in the plan's motor order (rotor k = motor k): only the
/// airframe and the single-failure verdicts are reordered, which is all the
/// writers use.
CompiledAirframe in_plan_order(const CompiledAirframe& c, const MotorPlan& plan);

/// The single-failure rows of the autopilot for the airframe in motor order,
/// each labelled with its URDF rotor number.
std::vector<SingleFailure> single_failures_by_rotor(const CompiledAirframe& in_order, Autopilot autopilot,
                                                    const MotorMix& mix = {});

/// Factors below this (relative to 1) are the exact zeros of a symmetric
/// geometry, off by rounding only; the writers print them as 0.
inline constexpr double kZeroFactor = 1e-9;

}  // namespace hamr::autopilot::detail
