#pragma once
/// @file mission_page.hpp
/// index.html of `hamr mission`: an offline page (hamr/core/html_page.hpp:
/// no script, no network) with the mission's Table 2 per scenario, every
/// figure embedded, and relative links to every file of the output
/// directory it describes (table2.md, table2.json, runs/*.csv and *.ulg,
/// plots/*.svg, *.png, *.gp). Names from the mission file reach the page only
/// through html_text (hamr/core/escape.hpp).

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "hamr/mission/mission_model.hpp"
#include "hamr/mission/run.hpp"

namespace hamr::mission {

/// What the page shows of the output directory.
struct MissionPageFiles {
  std::vector<std::string> run_csv;   ///< run_file_names, in run order
  std::vector<std::string> run_ulog;  ///< the runs' ULogs that were written (may be empty)
  /// Every figure by stem ("trajectory_faulty"): the SVG gnuplot rendered, or
  /// nullopt when it was not rendered (the script plots/<stem>.gp only).
  std::map<std::string, std::optional<std::string>> figures;
};

/// The page.
std::string mission_page(const std::vector<RunResult>& runs, const MissionModel& model, const MissionPageFiles& files);

}  // namespace hamr::mission
