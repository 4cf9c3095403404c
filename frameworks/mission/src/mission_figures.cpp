#include "hamr/mission/mission_figures.hpp"

#include <cmath>
#include <limits>

#include "hamr/core/escape.hpp"
#include "hamr/core/file_names.hpp"
#include "hamr/core/gnuplot_figures.hpp"
#include "report_runs.hpp"

namespace hamr::mission {
namespace {

using report_detail::fmt;
using report_detail::of_scenario;
using report_detail::rotor_count;
using report_detail::scenario_names;
using report_detail::scenario_plotted;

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
    const std::string title_s = "'('." + q(s) + ".')'";           // "(S)" as a gnuplot expression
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
      std::string g = gnuplot_script_head(
          "Fig. 5: reference trajectory and flown paths, " + named,
          data(5, [](const Sample& x, int c) { return c < 2    ? x.x(c)
                                                      : c == 2 ? x.x(5)
                                                               : x.position_ref(c - 3); }),
          stem, "900,700");
      g += "  set title 'Trajectory '." + title_s +
           ".': reference and flown paths; arrows = heading' noenhanced\n"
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
      std::string g = gnuplot_script_head(
          "altitude vs time, " + named,
          data(3, [](const Sample& x, int c) { return c == 0   ? x.t
                                                      : c == 1 ? x.x(2)
                                                               : x.position_ref(2); }), stem,
          "900,400");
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
      std::string g =
          gnuplot_script_head("Figs. 6-7: system reliability R_S, " + named,
                              data(2, [](const Sample& x, int c) { return c == 0 ? x.t : x.R_S; }), stem, "900,500");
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
      std::string g = gnuplot_script_head(
          "Fig. 11: recovery after the fault, " + named,
          data(
              3, [](const Sample& x, int c) { return c == 0   ? x.t
                                                     : c == 1 ? x.position_error
                                                              : x.x(2); }, td - 7.0,
              td + 25.0),
          stem, "1000,700");
      g += "  set multiplot layout 2,1 title 'Recovery after the fault '." + title_s + ".', FDD report at " + fmt(td) +
           " s' noenhanced\n  set xrange [" + fmt(td - 6) + ":" + fmt(td + 24) +
           "]\n"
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
      g += "  set title 'Position tracking error '." + title_s +
           " noenhanced; set style data histograms; "
           "set style fill solid 0.6\n  set ylabel '[m]'; set yrange [0:*]\n"
           "  plot $errors using 1 title 'RMS', '' using 2 title 'max'\n  set yrange [*:*]\n}\n";
      out.emplace_back(stem + ".gp", g);
    }
  }
  return out;
}

}  // namespace hamr::mission
