#include "hamr/mission/reports.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "hamr/core/gnuplot_figures.hpp"
#include "hamr/core/parallel.hpp"
#include "hamr/mission/run_ulog.hpp"

namespace hamr::mission {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

/// The content of a file gnuplot wrote into the staging directory of `out`.
std::string read_staged(AtomicOutput& out, const fs::path& dir, const std::string& name) {
  const fs::path file = out.staging_dir(dir) / name;
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in || !text) throw std::runtime_error(file.string() + ": cannot read the rendered figure");
  return text.str();
}

}  // namespace

ReportSummary write_reports(AtomicOutput& out, const std::vector<RunResult>& runs, const MissionModel& model,
                            const ReportOptions& options) {
  MissionPageFiles page;
  page.run_csv = run_file_names(runs, model.config.file);
  parallel_for(runs.size(), options.threads, [&](std::size_t i) { out.write(page.run_csv[i], run_csv(runs[i])); });
  for (const std::string& csv : page.run_csv) {
    const std::string ulog = ulog_file_name(csv);
    page.run_ulog.push_back(out.has(ulog) ? ulog : std::string());
  }
  // Names that are not UTF-8 are written with U+FFFD (JSON holds text only).
  out.write("table2.json", table2_json(runs).dump(2, ' ', false, json::error_handler_t::replace) + "\n");
  out.write("table2.md", table2_markdown(runs, model));
  FigureOptions figures;
  figures.render = options.render;
  figures.threads = options.threads;
  figures.timeout = options.gnuplot_timeout;
  const fs::path plots = "plots";
  const std::vector<std::pair<std::string, std::string>> scripts = plot_scripts(runs, model);
  const FigureSummary f = write_figures(out, plots, scripts, figures);
  for (const auto& [name, text] : scripts) {
    const std::string stem = fs::path(name).stem().string();
    const bool rendered = out.has(plots / (stem + ".svg"));
    page.figures[stem] = rendered ? std::optional<std::string>(read_staged(out, plots, stem + ".svg")) : std::nullopt;
  }
  out.write("index.html", mission_page(runs, model, page));
  return {f.figures, f.gnuplot_missing};
}

int write_reports(const fs::path& dir, const std::vector<RunResult>& runs, const MissionModel& model, bool render) {
  AtomicOutput out(dir);
  ReportOptions options;
  options.render = render;
  const ReportSummary s = write_reports(out, runs, model, options);
  out.commit();
  return s.figures;
}

}  // namespace hamr::mission
