#pragma once
/// @file airframe_arguments.hpp
/// The airframe arguments `hamr compile` and `hamr export` share: the URDF,
/// the gravity of the hover point, the verdict margin and the airframe name,
/// and the one compilation they ask for.

#include <optional>
#include <string>

#include "hamr/airframe/urdf_loader.hpp"
#include "hamr/codegen/generated_header.hpp"
#include "hamr/compiler/compiled_airframe.hpp"
#include "hamr/core/error.hpp"
#include "hamr/core/escape.hpp"
#include "hamr/core/file_names.hpp"

namespace hamr::cli {

struct AirframeArguments {
  std::string urdf;
  double gravity = 9.81;         ///< [m/s^2] (-g, --gravity)
  std::optional<double> margin;  ///< verdict margin epsilon [N] (--margin); empty: the default band
  /// The airframe name (--name) in place of the URDF's robot name: it names the
  /// output files and the generated header's namespace (hamr_add_airframe's
  /// NAME). Empty: the robot name.
  std::optional<std::string> name;
};

/// A --name must come through the project's name rules unchanged, so that
/// the caller (CMake's hamr_add_airframe) knows the file NAME.hpp and the
/// namespace hamr::airframes::NAME in advance: file_name_part (the one name ->
/// file-name mapping, hamr/core/file_names.hpp) and codegen::identifier (the
/// namespace) must both give NAME back. Throws InputError("", "--name NAME",
/// ...) otherwise.
inline void check_airframe_name(const std::string& name) {
  const std::string element = "--name " + printable(name);
  const std::string part = file_name_part(name, "", element);
  if (part != name) throw InputError("", element, "not a file name: hamr's name rule makes it '" + part + "'");
  const std::string id = codegen::identifier(name);
  if (id != name) throw InputError("", element, "not a C++ namespace name: hamr's name rule makes it '" + id + "'");
}

/// compile_airframe_file() of a.urdf with a's gravity and margin, named
/// a.name when given (checked by check_airframe_name before the file is read).
inline CompiledAirframe compile_airframe(const AirframeArguments& a) {
  LoadOptions load;
  load.gravity = a.gravity;
  CompileOptions compile;
  compile.margin = a.margin;
  if (!a.name) return compile_airframe_file(a.urdf, load, compile);
  check_airframe_name(*a.name);
  Airframe airframe = load_airframe(a.urdf, load);
  airframe.name = *a.name;
  return hamr::compile_airframe(std::move(airframe), compile);
}

}  // namespace hamr::cli
