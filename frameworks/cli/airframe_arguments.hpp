#pragma once
/// @file airframe_arguments.hpp
/// The airframe arguments `hamr compile` and `hamr export` share: the URDF,
/// the gravity of the hover point and the verdict margin, and the one
/// compilation they ask for.

#include <optional>
#include <string>

#include "hamr/compiler/compiled_airframe.hpp"

namespace hamr::cli {

struct AirframeArguments {
  std::string urdf;
  double gravity = 9.81;         ///< [m/s^2] (-g, --gravity)
  std::optional<double> margin;  ///< verdict margin epsilon [N] (--margin); empty: the default band
};

/// compile_airframe_file() of a.urdf with a's gravity and margin.
inline CompiledAirframe compile_airframe(const AirframeArguments& a) {
  LoadOptions load;
  load.gravity = a.gravity;
  CompileOptions compile;
  compile.margin = a.margin;
  return compile_airframe_file(a.urdf, load, compile);
}

}  // namespace hamr::cli
