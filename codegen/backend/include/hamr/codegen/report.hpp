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

#include <chrono>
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
  /// An SVG was asked for, but dot ran out of time (the text: dot's reason); no SVG was staged.
  std::string dot_timed_out;
};

/// How long `dot -Tsvg` may take before the SVG is given up (a warning, not an error).
inline constexpr std::chrono::milliseconds kDotTimeout{60000};

/// Stages every output in `out` (not committed). `svg`: also the SVG from
/// `dot -Tsvg` (DOT on its standard input) when dot is on PATH; when dot
/// takes longer than dot_timeout it is killed and the other outputs are
/// staged without the SVG (WrittenOutputs::dot_timed_out). Throws
/// InputError when `out` holds the report of another robot under the same
/// NAME (robot names "a b" and "a.b"), std::runtime_error naming dot's reason
/// when it fails otherwise.
WrittenOutputs write_outputs(const CompiledAirframe& c, AtomicOutput& out, bool svg = true,
                             std::chrono::milliseconds dot_timeout = kDotTimeout);

/// write_outputs into `dir` (created if needed), committed: every file
/// appears, or none. Returns the paths written.
std::vector<std::filesystem::path> write_outputs(const CompiledAirframe& c, const std::filesystem::path& dir,
                                                 bool svg = true);

}  // namespace hamr::codegen
