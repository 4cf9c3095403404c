#include "hamr/mission/reports.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "hamr/core/escape.hpp"
#include "hamr/core/file_names.hpp"
#include "hamr/core/gnuplot_figures.hpp"
#include "hamr/core/parallel.hpp"

namespace hamr::mission {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

std::string fmt(double v, int precision = 6) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", precision, v);
  return buf;
}

/// A name in a Markdown table cell: one printable line, '|' escaped.
std::string markdown_cell(const std::string& name) {
  std::string out;
  for (char c : printable(name)) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

/// "scenario 'S'" / "scenario 'S', case 'C'" for messages.
std::string owner_of(const std::string& scenario, const std::string* case_name = nullptr) {
  std::string out = "scenario '" + printable(scenario) + "'";
  if (case_name) out += ", case '" + printable(*case_name) + "'";
  return out;
}

/// Whether the mission file asks for the figures of scenario s (its key
/// `plots`; a scenario the file does not name: yes).
bool scenario_plotted(const MissionConfig& m, const std::string& s) {
  for (const ScenarioConfig& sc : m.scenarios) {
    if (sc.name == s) return sc.plots;
  }
  return true;
}

/// Runs of one scenario, in file order.
std::vector<const RunResult*> of_scenario(const std::vector<RunResult>& runs, const std::string& s) {
  std::vector<const RunResult*> out;
  for (const auto& r : runs) {
    if (r.scenario == s) out.push_back(&r);
  }
  return out;
}

std::vector<std::string> scenario_names(const std::vector<RunResult>& runs) {
  std::vector<std::string> out;
  for (const auto& r : runs) {
    if (std::find(out.begin(), out.end(), r.scenario) == out.end()) out.push_back(r.scenario);
  }
  return out;
}

int rotor_count(const std::vector<RunResult>& runs) {
  for (const auto& r : runs) {
    if (!r.samples.empty()) return static_cast<int>(r.samples.front().u.size());
  }
  return 0;
}

}  // namespace

std::vector<std::string> run_file_names(const std::vector<std::pair<std::string, std::string>>& runs,
                                        const std::string& file) {
  UniqueFileNames scenario_parts(file), run_names(file);
  std::vector<std::string> out;
  out.reserve(runs.size());
  std::string current;
  std::string scenario_part;
  std::size_t k = 0;  // index of the case in its scenario's list
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const auto& [scenario, case_name] = runs[i];
    const std::string element = "scenarios." + printable(scenario);
    if (i == 0 || scenario != current) {
      current = scenario;
      k = 0;
      scenario_part = file_name_part(scenario, file, element);
      // The figures are named after the scenario alone.
      scenario_parts.claim("plots/*_" + scenario_part + ".*", element, owner_of(scenario));
    }
    const std::string case_element = element + ".cases[" + std::to_string(k++) + "]";
    std::string name = "runs/" + scenario_part + "_" + file_name_part(case_name, file, case_element) + ".csv";
    run_names.claim(name, case_element, owner_of(scenario, &case_name));
    out.push_back(std::move(name));
  }
  return out;
}

std::vector<std::string> run_file_names(const MissionConfig& m) {
  std::vector<std::pair<std::string, std::string>> runs;
  for (const ScenarioConfig& s : m.scenarios) {
    for (const std::string& c : s.cases) runs.emplace_back(s.name, c);
  }
  return run_file_names(runs, m.file);
}

std::string run_stem(const RunResult& r) {
  const std::string element = "scenarios." + printable(r.scenario);
  return file_name_part(r.scenario, "", element) + "_" + file_name_part(r.case_name, "", element + ".cases");
}

std::string run_csv(const RunResult& r) {
  std::ostringstream o;
  const int n = r.samples.empty() ? 0 : static_cast<int>(r.samples.front().u.size());
  o << "t,x,y,z,phi,theta,psi,vx,vy,vz,p,q,r,x_ref,y_ref,z_ref,psi_ref";
  for (int i = 1; i <= n; ++i) o << ",u" << i;
  for (int i = 1; i <= n; ++i) o << ",R" << i;
  o << ",R_S,position_error,unallocated\n";
  char buf[64];
  auto put = [&](double v) {
    std::snprintf(buf, sizeof buf, ",%.9g", v);
    o << buf;
  };
  for (const Sample& s : r.samples) {
    std::snprintf(buf, sizeof buf, "%.4f", s.t);
    o << buf;
    for (int k = 0; k < 12; ++k) put(s.x(k));
    for (int k = 0; k < 3; ++k) put(s.position_ref(k));
    put(s.yaw_ref);
    for (int i = 0; i < n; ++i) put(s.u(i));
    for (int i = 0; i < n; ++i) put(s.R(i));
    put(s.R_S);
    put(s.position_error);
    put(s.unallocated);
    o << "\n";
  }
  return o.str();
}

json table2_json(const std::vector<RunResult>& runs) {
  json out = json::object();
  for (const auto& r : runs) {
    json t_m = json::array();
    for (std::size_t i = 0; i < r.t_m.size(); ++i) {
      if (contains(r.faulty, static_cast<int>(i))) {
        t_m.push_back("faulty");
      } else if (r.t_m[i]) {
        t_m.push_back(*r.t_m[i]);
      } else {
        t_m.push_back(nullptr);
      }
    }
    json run = {{"R_s_tf", r.R_s_tf},
                {"t_m", t_m},
                {"lost_control_at", r.lost_control_at ? json(*r.lost_control_at) : json(nullptr)},
                {"rms_position_error", r.rms_position_error},
                {"max_position_error", r.max_position_error},
                {"rms_yaw_error", r.rms_yaw_error},
                {"max_yaw_error", r.max_yaw_error},
                {"final_time", r.final_time},
                {"allocation", {{"steps", r.steps},
                                {"weights_redefined", r.steps_redefined},
                                {"saturated", r.steps_saturated},
                                {"singular", r.steps_singular},
                                {"max_unallocated", r.max_unallocated}}}};
    if (r.lost_control_at) run["lost_control_reason"] = r.lost_control_reason;
    if (r.detection_time) {
      run["detection_time"] = *r.detection_time;
      run["recovered_at"] = r.recovered_at ? json(*r.recovered_at) : json(nullptr);
    }
    out[r.scenario][r.case_name] = run;
  }
  return out;
}

std::string table2_markdown(const std::vector<RunResult>& runs, const MissionModel& model) {
  std::ostringstream o;
  const int n = rotor_count(runs);
  const auto& cfg = model.config;
  o << "# Table 2: policy results (" << markdown_cell(model.airframe.airframe.name) << ", t_f = " << fmt(cfg.trajectory.duration)
    << " s, R_th = " << fmt(cfg.reliability.R_th) << ")\n\n"
    << "t_m is the first time R_i reaches R_th; '-' means after the end of the run; 'faulty' marks a rotor "
       "declared faulty by the FDD.\n";
  for (const std::string& s : scenario_names(runs)) {
    o << "\n## Scenario " << markdown_cell(s) << "\n\n| Case | R_s(t_f) |";
    for (int i = 1; i <= n; ++i) o << " t_m r" << i << " |";
    o << " lost control at | RMS pos. err. [m] | max pos. err. [m] | RMS yaw err. [rad] | max yaw err. [rad] |\n|---|---|";
    for (int i = 0; i < n + 5; ++i) o << "---|";
    o << "\n";
    for (const RunResult* r : of_scenario(runs, s)) {
      o << "| " << markdown_cell(r->case_name) << " | " << fmt(r->R_s_tf, 3) << " |";
      for (int i = 0; i < n; ++i) {
        if (contains(r->faulty, i)) {
          o << " faulty |";
        } else if (r->t_m[static_cast<std::size_t>(i)]) {
          o << " " << fmt(std::round(*r->t_m[static_cast<std::size_t>(i)]), 4) << " |";
        } else {
          o << " - |";
        }
      }
      o << " " << (r->lost_control_at ? fmt(*r->lost_control_at, 5) + " s (" + r->lost_control_reason + ")" : "-")
        << " | " << fmt(r->rms_position_error, 3) << " | " << fmt(r->max_position_error, 3) << " | "
        << fmt(r->rms_yaw_error, 3) << " | " << fmt(r->max_yaw_error, 3) << " |\n";
    }
  }
  return o.str();
}

namespace {

/// The datablock `var` (e.g. "$r1"): one line per sample of r with t in
/// [from, to], the `count` numbers column(sample, k). Numbers only: the data
/// of a figure is part of its script, read once for both terminals.
template <class Column>
std::string datablock(const std::string& var, const RunResult& r, int count, Column column,
                      double from = -std::numeric_limits<double>::infinity(),
                      double to = std::numeric_limits<double>::infinity()) {
  std::string out = var + " << EOD\n";
  out.reserve(r.samples.size() * static_cast<std::size_t>(count) * 10 + 16);
  for (const Sample& s : r.samples) {
    if (s.t < from || s.t > to) continue;
    for (int k = 0; k < count; ++k) {
      if (k > 0) out += ' ';
      put_plot_number(out, column(s, k));
    }
    out += '\n';
  }
  return out + "EOD\n";
}

std::string block_name(std::size_t k) { return "$r" + std::to_string(k + 1); }

}  // namespace

std::vector<std::pair<std::string, std::string>> plot_scripts(const std::vector<RunResult>& runs,
                                                              const MissionModel& model) {
  std::vector<std::pair<std::string, std::string>> out;
  const int n = rotor_count(runs);
  const double R_th = model.config.reliability.R_th;
  const std::string file = model.config.file;
  const auto q = [](const std::string& text) { return gnuplot_string(text); };
  const std::string t_label = "set xlabel 't [s]'";

  for (const std::string& s : scenario_names(runs)) {
    const auto rs = of_scenario(runs, s);
    if (rs.empty() || !scenario_plotted(model.config, s)) continue;
    const std::string part = file_name_part(s, file, "scenarios." + printable(s));
    const std::string named = "scenario '" + printable(s) + "'";  // comments: one line, ends in a quote
    const std::string title_s = "'('." + q(s) + ".')'";            // "(S)" as a gnuplot expression
    auto data = [&](int count, auto column, double from = -std::numeric_limits<double>::infinity(),
                    double to = std::numeric_limits<double>::infinity()) {
      std::string d;
      for (std::size_t k = 0; k < rs.size(); ++k) d += datablock(block_name(k), *rs[k], count, column, from, to);
      return d;
    };
    // Fig. 5: trajectory (reference, flown path of every case, yaw arrows on the first).
    {
      const std::string stem = "trajectory_" + part;
      // columns: x y psi x_ref y_ref
      std::string g = gnuplot_script_head("Fig. 5: reference trajectory and flown paths, " + named,
                                  data(5, [](const Sample& x, int c) {
                                    return c < 2 ? x.x(c) : c == 2 ? x.x(5) : x.position_ref(c - 3);
                                  }),
                                  stem, "900,700");
      g += "  set title 'Trajectory '." + title_s + ".': reference and flown paths; arrows = heading' noenhanced\n"
           "  set xlabel 'x [m]'; set ylabel 'y [m]'; set size ratio -1\n"
           "  plot $r1 using 4:5 with lines lw 2 lc rgb 'black' title 'reference', \\\n";
      for (std::size_t k = 0; k < rs.size(); ++k) {
        g += "       " + block_name(k) + " using 1:2 with lines title " + q(rs[k]->case_name) + ", \\\n";
      }
      g += "       $r1 every 40 using 1:2:(3*cos($3)):(3*sin($3)) with vectors head filled size 0.8,20 lc rgb 'red' "
           "title 'heading'\n  set size noratio\n}\n";
      out.emplace_back(stem + ".gp", g);
    }
    // Altitude.
    {
      const std::string stem = "altitude_" + part;
      // columns: t z z_ref
      std::string g = gnuplot_script_head("altitude vs time, " + named,
                                  data(3, [](const Sample& x, int c) {
                                    return c == 0 ? x.t : c == 1 ? x.x(2) : x.position_ref(2);
                                  }),
                                  stem, "900,400");
      g += "  set title 'Altitude '." + title_s + " noenhanced; " + t_label +
           "; set ylabel 'z [m]'\n  plot $r1 using 1:3 with lines lw 2 lc rgb 'black' title 'reference'";
      for (std::size_t k = 0; k < rs.size(); ++k) {
        g += ", \\\n       " + block_name(k) + " using 1:2 with lines title " + q(rs[k]->case_name);
      }
      g += "\n}\n";
      out.emplace_back(stem + ".gp", g);
    }
    // Figs. 6/7: system reliability.
    {
      const std::string stem = "system_reliability_" + part;
      std::string g = gnuplot_script_head("Figs. 6-7: system reliability R_S, " + named,
                                  data(2, [](const Sample& x, int c) { return c == 0 ? x.t : x.R_S; }), stem,
                                  "900,500");
      g += "  set title 'System reliability R_S '." + title_s + " noenhanced; " + t_label +
           "; set ylabel 'R_S'\n  plot ";
      for (std::size_t k = 0; k < rs.size(); ++k) {
        g += (k ? ", \\\n       " : "") + block_name(k) + " using 1:2 with lines lw 2 title " + q(rs[k]->case_name);
      }
      g += "\n}\n";
      out.emplace_back(stem + ".gp", g);
    }
    // Figs. 8/9: component reliability, one panel per case.
    // Figs. 12/13: thrust per rotor, one panel per case.
    for (int kind = 0; kind < 2; ++kind) {
      const std::string stem = (kind == 0 ? "component_reliability_" : "thrusts_") + part;
      const int rows = static_cast<int>((rs.size() + 1) / 2);
      // columns: t, then R_1..R_n or u_1..u_n
      const auto column = [kind](const Sample& x, int c) { return c == 0 ? x.t : kind == 0 ? x.R(c - 1) : x.u(c - 1); };
      std::string g = gnuplot_script_head(kind == 0 ? "Figs. 8-9: component reliability R_i per case, " + named
                                            : "Figs. 12-13: thrust per rotor per case, " + named,
                                  data(n + 1, column), stem, "1200," + std::to_string(320 * rows));
      g += "  set multiplot layout " + std::to_string(rows) + ",2 title " +
           (kind == 0 ? "'Component reliability R_i '." : "'Rotor thrust u_i [N] '.") + title_s + " noenhanced\n";
      for (std::size_t k = 0; k < rs.size(); ++k) {
        g += "  set title " + q(rs[k]->case_name) + " noenhanced; " + t_label + "\n";
        if (kind == 0) {
          g += "  set arrow 1 from graph 0, first " + fmt(R_th) + " to graph 1, first " + fmt(R_th) +
               " nohead dt 2 lc rgb 'gray'\n";
        }
        g += "  plot for [i=2:" + std::to_string(n + 1) + "] " + block_name(k) +
             " using 1:i with lines title sprintf('r%d', i - 1)\n  unset arrow 1\n";
      }
      g += "  unset multiplot\n}\n";
      out.emplace_back(stem + ".gp", g);
    }
    // Fig. 11: recovery after the fault, position error and altitude around the detection.
    const RunResult* faulty = nullptr;
    for (const RunResult* r : rs) {
      if (r->detection_time) faulty = r;
    }
    if (faulty) {
      const double td = *faulty->detection_time;
      const std::string stem = "recovery_" + part;
      // columns: t |e| z, the 30 s around the report only
      std::string g = gnuplot_script_head("Fig. 11: recovery after the fault, " + named,
                                  data(3,
                                       [](const Sample& x, int c) {
                                         return c == 0 ? x.t : c == 1 ? x.position_error : x.x(2);
                                       },
                                       td - 7.0, td + 25.0),
                                  stem, "1000,700");
      g += "  set multiplot layout 2,1 title 'Recovery after the fault '." + title_s + ".', FDD report at " + fmt(td) +
           " s' noenhanced\n  set xrange [" + fmt(td - 6) + ":" + fmt(td + 24) + "]\n"
           "  set title 'position error'; set ylabel '|e| [m]'\n  plot ";
      for (std::size_t k = 0; k < rs.size(); ++k) {
        g += (k ? ", " : "") + block_name(k) + " using 1:2 with lines lw 2 title " + q(rs[k]->case_name);
      }
      g += "\n  set title 'altitude'; set ylabel 'z [m]'; " + t_label + "\n  plot ";
      for (std::size_t k = 0; k < rs.size(); ++k) {
        g += (k ? ", " : "") + block_name(k) + " using 1:3 with lines lw 2 title " + q(rs[k]->case_name);
      }
      g += "\n  unset multiplot\n  set xrange [*:*]\n}\n";
      out.emplace_back(stem + ".gp", g);
    }
    // Tracking errors per run: bars at 0, 1, ... labelled with the case names.
    {
      const std::string stem = "tracking_errors_" + part;
      std::string d = "$errors << EOD\n", tics;
      for (std::size_t k = 0; k < rs.size(); ++k) {
        put_plot_number(d, rs[k]->rms_position_error);
        d += ' ';
        put_plot_number(d, rs[k]->max_position_error);
        d += '\n';
        tics += (k ? ", " : "") + q(rs[k]->case_name) + " " + std::to_string(k);
      }
      d += "EOD\nset xtics noenhanced (" + tics + ")\n";
      std::string g = gnuplot_script_head("tracking errors (RMS, max) per run, " + named, d, stem, "900,450");
      g += "  set title 'Position tracking error '." + title_s + " noenhanced; set style data histograms; "
           "set style fill solid 0.6\n  set ylabel '[m]'; set yrange [0:*]\n"
           "  plot $errors using 1 title 'RMS', '' using 2 title 'max'\n  set yrange [*:*]\n}\n";
      out.emplace_back(stem + ".gp", g);
    }
  }
  return out;
}

ReportSummary write_reports(AtomicOutput& out, const std::vector<RunResult>& runs, const MissionModel& model,
                            const ReportOptions& options) {
  std::vector<std::pair<std::string, std::string>> names;
  names.reserve(runs.size());
  for (const RunResult& r : runs) names.emplace_back(r.scenario, r.case_name);
  const std::vector<std::string> csv_names = run_file_names(names, model.config.file);
  parallel_for(runs.size(), options.threads, [&](std::size_t i) { out.write(csv_names[i], run_csv(runs[i])); });
  // Names that are not UTF-8 are written with U+FFFD (JSON holds text only).
  out.write("table2.json", table2_json(runs).dump(2, ' ', false, json::error_handler_t::replace) + "\n");
  out.write("table2.md", table2_markdown(runs, model));
  FigureOptions figures;
  figures.render = options.render;
  figures.threads = options.threads;
  figures.timeout = options.gnuplot_timeout;
  const FigureSummary f = write_figures(out, "plots", plot_scripts(runs, model), figures);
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
