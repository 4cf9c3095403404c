#include "hamr/core/gnuplot_figures.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numeric>
#include <optional>
#include <stdexcept>

#include "hamr/core/escape.hpp"
#include "hamr/core/parallel.hpp"
#include "hamr/core/process.hpp"

namespace hamr {

namespace fs = std::filesystem;

void put_plot_number(std::string& out, double v) {
  if (!std::isfinite(v)) {
    out += "NaN";
    return;
  }
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 6);
  out.append(buf, end);
}

std::string gnuplot_script_head(const std::string& comment, const std::string& data, const std::string& stem,
                                const std::string& size) {
  return "# " + comment + "\n" + data +
         "set key outside right top noenhanced\nset grid\n"
         "do for [fmt in 'png svg'] {\n"
         "  if (fmt eq 'png') { set terminal pngcairo size " +
         size + " font ',9' } else { set terminal svg size " + size +
         " font 'sans,9' }\n"
         "  set output " +
         gnuplot_string(stem) + ".'.'.fmt\n";
}

FigureSummary write_figures(AtomicOutput& out, const fs::path& dir,
                            const std::vector<std::pair<std::string, std::string>>& scripts,
                            const FigureOptions& options) {
  for (const auto& [name, text] : scripts) out.write(dir / name, text);
  FigureSummary summary;
  if (!options.render || scripts.empty()) return summary;
  const std::optional<fs::path> gnuplot = find_program("gnuplot");
  if (!gnuplot) {
    summary.gnuplot_missing = true;
    return summary;
  }
  // Largest scripts (most data) first, so that the last ones to start are short.
  std::vector<std::size_t> order(scripts.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return scripts[a].second.size() > scripts[b].second.size(); });
  const fs::path staged = out.staging_dir(dir);
  std::vector<ProcessResult> results(scripts.size());
  parallel_for(order.size(), options.threads, [&](std::size_t k) {
    const std::size_t i = order[k];
    results[i] = run_process({.argv = {gnuplot->string(), scripts[i].first},
                              .cwd = staged,
                              .timeout = std::chrono::duration_cast<std::chrono::milliseconds>(options.timeout)});
  });
  for (std::size_t i = 0; i < scripts.size(); ++i) {
    const std::string& name = scripts[i].first;
    if (!results[i].ok()) {
      throw std::runtime_error(printable((out.root() / dir / name).string()) +
                               ": gnuplot failed: " + results[i].reason());
    }
    const std::string stem = name.substr(0, name.size() - 3);
    out.adopt(dir / (stem + ".png"));
    out.adopt(dir / (stem + ".svg"));
    ++summary.figures;
  }
  return summary;
}

}  // namespace hamr
