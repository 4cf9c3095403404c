#pragma once
/// @file report.hpp
/// The compiler's outputs for one compiled airframe:
///   NAME.json      the report (keys in README.md "The report"),
///   NAME.hpp       generated C++ (see generated_header.hpp),
///   NAME_rbd.dot   the reliability block diagram (and NAME_rbd.svg when
///                  Graphviz `dot` is installed).
/// NAME is the file-name part of the robot name (hamr/core/file_names.hpp);
/// the generated C++ uses the identifier() of it (generated_header.hpp).
/// Rotor numbers are 1-based, each set sorted ascending, lists lexicographic.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "hamr/compiler/compiled_airframe.hpp"
#include "hamr/core/atomic_output.hpp"

namespace hamr::codegen {

/// The JSON report.
nlohmann::json report_json(const CompiledAirframe& c);

/// A short human summary (a few lines).
std::string summary(const CompiledAirframe& c);

/// The DOT source of the RBD (an explanatory graph when there is no RBD).
std::string rbd_dot(const CompiledAirframe& c);

struct WrittenOutputs {
  std::vector<std::filesystem::path> files;  ///< ROOT/NAME.json, .hpp, _rbd.dot (, _rbd.svg)
  bool dot_missing = false;                  ///< an SVG was asked for, but dot is not on PATH
};

/// Stages every output in `out` (not committed). `svg`: also the SVG from
/// `dot -Tsvg` (DOT on its standard input) when dot is on PATH. Throws
/// InputError when `out` holds the report of another robot under the same
/// NAME (robot names "a b" and "a.b"), std::runtime_error naming dot's reason
/// when it fails.
WrittenOutputs write_outputs(const CompiledAirframe& c, AtomicOutput& out, bool svg = true);

/// write_outputs into `dir` (created if needed), committed: every file
/// appears, or none. Returns the paths written.
std::vector<std::filesystem::path> write_outputs(const CompiledAirframe& c,
                                                 const std::filesystem::path& dir, bool svg = true);

}  // namespace hamr::codegen
