#include "hamr/mission/mission_page.hpp"

#include <cstdio>

#include "hamr/core/escape.hpp"
#include "hamr/core/file_names.hpp"
#include "hamr/core/html_page.hpp"
#include "hamr/mission/table2.hpp"
#include "report_runs.hpp"

namespace hamr::mission {
namespace {

using report_detail::fmt;

/// The figures of a scenario in the order of plot_scripts: file-name prefix
/// and caption.
struct FigureKind {
  const char* prefix;
  const char* caption;
};
constexpr FigureKind kFigures[] = {
    {"trajectory", "Fig. 5: reference trajectory and flown paths"},
    {"altitude", "Altitude vs time"},
    {"system_reliability", "Figs. 6-7: system reliability R_S"},
    {"component_reliability", "Figs. 8-9: component reliability R_i per case"},
    {"thrusts", "Figs. 12-13: thrust per rotor per case"},
    {"recovery", "Fig. 11: recovery after the fault"},
    {"tracking_errors", "Tracking errors (RMS, max) per run"},
};

std::string figure(const std::string& stem, const std::string& caption, const std::optional<std::string>& svg) {
  const std::string dir = "plots/";
  std::string out = "<figure>\n";
  if (svg) out += html::svg_image(*svg, caption) + "\n";
  out += "<figcaption>" + html_text(caption) + " (";
  if (svg) {
    out += html::link(dir + stem + ".svg", "SVG") + ", " + html::link(dir + stem + ".png", "PNG") + ", ";
  } else {
    out += "not rendered: ";
  }
  out += html::link(dir + stem + ".gp", "gnuplot script") + ")</figcaption>\n</figure>\n";
  return out;
}

}  // namespace

std::string mission_page(const std::vector<RunResult>& runs, const MissionModel& model, const MissionPageFiles& files) {
  const MissionConfig& m = model.config;
  std::string body = "<p>Mission file " + html_text(m.file) + ", airframe " + html_text(model.airframe.airframe.name) +
                     " (" + std::to_string(model.airframe.rotor_count()) + " rotors), " + std::to_string(runs.size()) +
                     " runs. " + html_text(table2_title(model)) + ".</p>\n";
  body += "<p>Files: " + html::link("table2.md", "table2.md") + ", " + html::link("table2.json", "table2.json") +
          "; time series per run below.</p>\n"
          "<p>t_m is the first time R_i reaches R_th; '-' means after the end of the run; 'faulty' marks a rotor "
          "declared faulty by the FDD.</p>\n";
  for (const Table2Scenario& t : table2_tables(runs)) {
    body += "<h2>Scenario " + html_text(t.scenario) + "</h2>\n";
    std::vector<std::vector<std::string>> rows;
    std::vector<std::size_t> index;  // of the scenario's runs, in the order of the rows
    for (std::size_t i = 0; i < runs.size(); ++i) {
      if (runs[i].scenario == t.scenario) index.push_back(i);
    }
    for (std::size_t j = 0; j < t.rows.size(); ++j) {
      const auto& row = t.rows[j];
      const std::size_t k = index.at(j);
      std::vector<std::string> cells;
      for (const std::string& c : row) cells.push_back(html_text(c));
      std::string data = html::link(files.run_csv.at(k), "CSV");
      if (k < files.run_ulog.size() && !files.run_ulog[k].empty()) {
        data += ' ';
        data += html::link(files.run_ulog[k], "ULog");
      }
      cells.push_back(data);
      rows.push_back(std::move(cells));
    }
    std::vector<std::string> header = t.header;
    header.emplace_back("time series");
    body += html::table(header, rows);
    if (!report_detail::scenario_plotted(m, t.scenario)) continue;
    const std::string part = file_name_part(t.scenario, m.file, "scenarios." + printable(t.scenario));
    for (const FigureKind& f : kFigures) {
      const std::string stem = std::string(f.prefix) + "_" + part;
      const auto it = files.figures.find(stem);
      if (it != files.figures.end())
        body += figure(stem, std::string(f.caption) + ", scenario " + t.scenario, it->second);
    }
  }
  return html::document("hamr mission: " + m.file, body);
}

}  // namespace hamr::mission
