#pragma once
/// @file reports.hpp
/// The reports of a mission: one CSV time series per run, table2.md and
/// table2.json (the layout of the paper's Table 2, plus tracking errors), and
/// gnuplot scripts rendered to PNG and SVG for the paper's Figs. 5-13.
///
/// Names from the mission file reach files only through file_name_part
/// (hamr/core/file_names.hpp) and gnuplot only through gnuplot_string
/// (hamr/core/escape.hpp): the scripts carry their data as datablocks of
/// numbers and the names as single-quoted constants shown `noenhanced`, so no
/// name is a path, a command or markup. Every output is staged in an
/// AtomicOutput and appears only when all of them, figures included, were made.

#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "hamr/core/atomic_output.hpp"
#include "hamr/mission/run.hpp"

namespace hamr::mission {

/// The output file names of a mission's runs, in run order (scenario by
/// scenario, cases in file order): "runs/<scenario>_<case>.csv" from the
/// file-name parts of the names. Throws InputError(file, "scenarios...", ...)
/// naming both when two scenarios, or two runs, share a file name (equal up to
/// ASCII case), or when a name is empty or too long.
std::vector<std::string> run_file_names(const std::vector<std::pair<std::string, std::string>>& runs,
                                        const std::string& file);

/// run_file_names of every (scenario, case) of the mission file: the check
/// the `hamr mission` command makes before it flies.
std::vector<std::string> run_file_names(const MissionConfig& m);

/// File-name stem of a run: "<scenario>_<case>" of the file-name parts ('*'
/// spelled "star").
std::string run_stem(const RunResult& r);

/// CSV text of a run: t, the 12 states, references, thrusts u1..un, R1..Rn, R_S,
/// position error, unallocated virtual control.
std::string run_csv(const RunResult& r);

/// {"fault_free": {CASE: RUN, ...}, "faulty": {...}}, RUN = {"R_s_tf", "t_m"
/// (seconds, null when after t_f, or "faulty"), "lost_control_at",
/// "rms_position_error", ...}.
nlohmann::json table2_json(const std::vector<RunResult>& runs);

/// Markdown version of table2_json with tracking errors per run.
std::string table2_markdown(const std::vector<RunResult>& runs, const MissionModel& model);

/// gnuplot scripts for the figures, keyed by file name ("<figure>_<scenario>.gp");
/// each renders "<figure>_<scenario>.png" and ".svg" into its working directory.
std::vector<std::pair<std::string, std::string>> plot_scripts(const std::vector<RunResult>& runs,
                                                              const MissionModel& model);

struct ReportOptions {
  bool render = true;    ///< run gnuplot on the scripts
  int threads = 0;       ///< formatting and gnuplot processes at once; 0 = hardware concurrency
  std::chrono::seconds gnuplot_timeout{120};  ///< per script; past it the render fails
};

struct ReportSummary {
  int figures = 0;               ///< figures rendered (each as PNG and SVG)
  bool gnuplot_missing = false;  ///< render was asked for, but gnuplot is not on PATH
};

/// Stages runs/*.csv, table2.md, table2.json, plots/*.gp and, when `render`
/// and gnuplot is on PATH, plots/*.png and plots/*.svg into `out` (not
/// committed). The scripts are rendered by several gnuplot processes at once,
/// each in the staged plots directory. Throws std::runtime_error naming the
/// script and gnuplot's reason when a render fails (or times out).
ReportSummary write_reports(AtomicOutput& out, const std::vector<RunResult>& runs, const MissionModel& model,
                            const ReportOptions& options = {});

/// write_reports into the directory `dir`, committed. Returns the number of
/// figures rendered (0 without gnuplot).
int write_reports(const std::filesystem::path& dir, const std::vector<RunResult>& runs, const MissionModel& model,
                  bool render = true);

}  // namespace hamr::mission
