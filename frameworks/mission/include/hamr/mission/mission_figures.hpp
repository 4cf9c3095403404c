#pragma once
/// @file mission_figures.hpp
/// The figures of a mission (the paper's Figs. 5-13, per scenario) as
/// gnuplot scripts that carry their data, rendered by write_figures
/// (hamr/core/gnuplot_figures.hpp). Names reach gnuplot only through
/// gnuplot_string (hamr/core/escape.hpp): the scripts carry their data as
/// datablocks of numbers and the names as single-quoted constants shown
/// `noenhanced`, so no name is a path, a command or markup.

#include <string>
#include <utility>
#include <vector>

#include "hamr/mission/mission_model.hpp"
#include "hamr/mission/run.hpp"

namespace hamr::mission {

/// gnuplot scripts for the figures, keyed by file name ("<figure>_<scenario>.gp");
/// each renders "<figure>_<scenario>.png" and ".svg" into its working directory.
/// In order: per plotted scenario (mission file key `plots`), trajectory
/// (Fig. 5), altitude, system reliability (Figs. 6-7), component reliability
/// (Figs. 8-9), thrusts (Figs. 12-13), recovery (Fig. 11, scenarios with an
/// FDD report) and tracking errors.
std::vector<std::pair<std::string, std::string>> plot_scripts(const std::vector<RunResult>& runs,
                                                              const MissionModel& model);

}  // namespace hamr::mission
