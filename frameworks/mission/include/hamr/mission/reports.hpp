#pragma once
/// @file reports.hpp
/// The reports of a mission: one CSV time series per run, table2.md and
/// table2.json (the layout of the paper's Table 2, plus tracking errors), and
/// gnuplot scripts rendered to PNG and SVG for the paper's Figs. 5-13.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "hamr/mission/run.hpp"

namespace hamr::mission {

/// File-name stem of a run: "<scenario>_<case>" with '*' spelled "star".
std::string run_stem(const RunResult& r);

/// CSV text of a run: t, the 12 states, references, thrusts u1..un, R1..Rn, R_S,
/// position error, unallocated virtual control.
std::string run_csv(const RunResult& r);

/// {"fault_free": {CASE: RUN, ...}, "faulty": {...}}, RUN = {"R_s_tf", "t_m"
/// (seconds, null when after t_f, or "faulty"), "lost_control_at",
/// "rms_position_error", ...}.
nlohmann::json table2_json(const std::vector<RunResult>& runs);

/// Markdown version of table2_json with tracking errors per run.
std::string table2_markdown(const std::vector<RunResult>& runs, const MissionContext& ctx);

/// gnuplot scripts for the figures; keyed by file name.
std::vector<std::pair<std::string, std::string>> plot_scripts(const std::vector<RunResult>& runs,
                                                              const MissionContext& ctx);

/// Writes runs/*.csv, table2.md, table2.json, plots/*.gp and, when gnuplot is
/// installed and `render` is set, plots/*.png and plots/*.svg. Returns the
/// number of figures rendered (0 without gnuplot).
int write_reports(const std::filesystem::path& dir, const std::vector<RunResult>& runs, const MissionContext& ctx,
                  bool render = true);

}  // namespace hamr::mission
