#pragma once
/// @file reports.hpp
/// The reports of a mission, written together: one CSV time series per run
/// (run_csv.hpp, named by run_files.hpp), table2.md and table2.json
/// (table2.hpp: the layout of the paper's Table 2, plus tracking errors),
/// gnuplot scripts rendered to PNG and SVG for the paper's Figs. 5-13
/// (mission_figures.hpp, rendered by hamr/core/gnuplot_figures.hpp) and
/// index.html, the offline page of them all (mission_page.hpp).
///
/// Every output is staged in an AtomicOutput and appears only when all of
/// them, figures and page included, were made.

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include "hamr/core/atomic_output.hpp"
#include "hamr/mission/mission_figures.hpp"
#include "hamr/mission/mission_page.hpp"
#include "hamr/mission/mission_model.hpp"
#include "hamr/mission/run.hpp"
#include "hamr/mission/run_csv.hpp"
#include "hamr/mission/run_files.hpp"
#include "hamr/mission/table2.hpp"

namespace hamr::mission {

struct ReportOptions {
  bool render = true;                         ///< run gnuplot on the scripts
  int threads = 0;                            ///< formatting and gnuplot processes at once; 0 = hardware concurrency
  std::chrono::seconds gnuplot_timeout{120};  ///< per script; past it the render fails
};

struct ReportSummary {
  int figures = 0;               ///< figures rendered (each as PNG and SVG)
  bool gnuplot_missing = false;  ///< render was asked for, but gnuplot is not on PATH
};

/// Stages runs/*.csv, table2.md, table2.json, plots/*.gp and, when `render`
/// and gnuplot is on PATH, plots/*.png and plots/*.svg, then index.html into
/// `out` (not committed); the page links the runs' ULogs already staged in
/// `out` (mission_command's --ulog). The scripts are rendered by several
/// gnuplot processes at once, each in the staged plots directory. Throws
/// std::runtime_error naming the script and gnuplot's reason when a render
/// fails (or times out).
ReportSummary write_reports(AtomicOutput& out, const std::vector<RunResult>& runs, const MissionModel& model,
                            const ReportOptions& options = {});

/// write_reports into the directory `dir`, committed. Returns the number of
/// figures rendered (0 without gnuplot).
int write_reports(const std::filesystem::path& dir, const std::vector<RunResult>& runs, const MissionModel& model,
                  bool render = true);

}  // namespace hamr::mission
