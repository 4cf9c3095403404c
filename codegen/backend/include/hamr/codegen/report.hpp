#pragma once
/// @file report.hpp
/// The compiler's outputs for one compiled airframe:
///   NAME.json      the report (keys in README.md "The report"),
///   NAME.hpp       generated C++ (see generated_header.hpp),
///   NAME_rbd.dot   the reliability block diagram (and NAME_rbd.svg when
///                  Graphviz `dot` is installed).
/// Rotor numbers are 1-based, each set sorted ascending, lists lexicographic.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "hamr/compiler/compiled_airframe.hpp"

namespace hamr::codegen {

/// The JSON report.
nlohmann::json report_json(const CompiledAirframe& c);

/// A short human summary (a few lines).
std::string summary(const CompiledAirframe& c);

/// The DOT source of the RBD (an explanatory graph when there is no RBD).
std::string rbd_dot(const CompiledAirframe& c);

/// Writes all outputs into dir (created if needed). Every file is first
/// written next to its target and renamed into place only when all of them
/// were produced, so a failure leaves no half-written output. Returns the
/// paths written. `svg`: also run `dot -Tsvg` when it is on PATH.
std::vector<std::filesystem::path> write_outputs(const CompiledAirframe& c,
                                                 const std::filesystem::path& dir, bool svg = true);

/// Writes text files atomically as a group (temporary names, then rename).
/// Throws std::runtime_error naming the file on failure.
void write_files_atomically(const std::vector<std::pair<std::filesystem::path, std::string>>& files);

}  // namespace hamr::codegen
