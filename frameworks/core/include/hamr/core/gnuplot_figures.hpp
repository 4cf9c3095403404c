#pragma once
/// @file gnuplot_figures.hpp
/// Figures as gnuplot scripts that carry their data (datablocks of numbers)
/// and render themselves to PNG and SVG, and their rendering into an
/// AtomicOutput: the one way hamr draws (the mission reports, hamr assess).
///
/// A script is self-contained: numbers only in its datablocks, names as
/// gnuplot_string() constants shown `noenhanced` (hamr/core/escape.hpp), so no
/// name is a path, a command or markup. Each renders "<stem>.png" and
/// "<stem>.svg" into its working directory. gnuplot runs by argument vector
/// (hamr/core/process.hpp), several processes at once, each in the staged
/// directory of the figures, with a timeout.

#include <chrono>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "hamr/core/atomic_output.hpp"

namespace hamr {

/// A number of a datablock: 6 significant digits (the figures' resolution),
/// NaN for a non-finite value (gnuplot leaves it out).
void put_plot_number(std::string& out, double v);

/// The start of the script that renders stem.png and stem.svg: a comment
/// line, the data, then the loop over both terminals (left open: the caller
/// adds the plot commands and the closing "}").
std::string gnuplot_script_head(const std::string& comment, const std::string& data, const std::string& stem,
                                const std::string& size);

struct FigureOptions {
  bool render = true;                 ///< run gnuplot on the scripts
  int threads = 0;                    ///< gnuplot processes at once; 0 = hardware concurrency
  std::chrono::seconds timeout{120};  ///< per script; past it the render fails
};

struct FigureSummary {
  int figures = 0;               ///< figures rendered (each as PNG and SVG)
  bool gnuplot_missing = false;  ///< render was asked for, but gnuplot is not on PATH
};

/// Stages every script (name "<stem>.gp", text) as dir/name in `out` and,
/// when options.render and gnuplot is on PATH, renders them (largest first)
/// and adopts dir/<stem>.png and dir/<stem>.svg. Throws std::runtime_error
/// naming the script and gnuplot's reason when a render fails or times out.
FigureSummary write_figures(AtomicOutput& out, const std::filesystem::path& dir,
                            const std::vector<std::pair<std::string, std::string>>& scripts,
                            const FigureOptions& options = {});

}  // namespace hamr
