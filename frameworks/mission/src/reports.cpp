#include "hamr/mission/reports.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace hamr::mission {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

std::string fmt(double v, int precision = 6) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", precision, v);
  return buf;
}

void write_text(const fs::path& p, const std::string& text) {
  const fs::path tmp = fs::path(p) += ".tmp-hamr";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out) throw std::runtime_error(p.string() + ": cannot write file");
  }
  fs::rename(tmp, p);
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

std::string run_stem(const RunResult& r) {
  std::string c;
  for (char ch : r.case_name) c += (ch == '*') ? std::string("star") : std::string(1, ch);
  return r.scenario + "_" + c;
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

std::string table2_markdown(const std::vector<RunResult>& runs, const MissionContext& ctx) {
  std::ostringstream o;
  const int n = rotor_count(runs);
  const auto& cfg = *ctx.config;
  o << "# Table 2: policy results (" << ctx.airframe->airframe.name << ", t_f = " << fmt(cfg.trajectory.duration)
    << " s, R_th = " << fmt(cfg.reliability.R_th) << ")\n\n"
    << "t_m is the first time R_i reaches R_th; '-' means after the end of the run; 'faulty' marks a rotor "
       "declared faulty by the FDD.\n";
  for (const std::string& s : scenario_names(runs)) {
    o << "\n## Scenario " << s << "\n\n| Case | R_s(t_f) |";
    for (int i = 1; i <= n; ++i) o << " t_m r" << i << " |";
    o << " lost control at | RMS pos. err. [m] | max pos. err. [m] | RMS yaw err. [rad] | max yaw err. [rad] |\n|---|---|";
    for (int i = 0; i < n + 5; ++i) o << "---|";
    o << "\n";
    for (const RunResult* r : of_scenario(runs, s)) {
      o << "| " << r->case_name << " | " << fmt(r->R_s_tf, 3) << " |";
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

std::vector<std::pair<std::string, std::string>> plot_scripts(const std::vector<RunResult>& runs,
                                                              const MissionContext& ctx) {
  std::vector<std::pair<std::string, std::string>> out;
  const int n = rotor_count(runs);
  const double R_th = ctx.config->reliability.R_th;
  // Column numbers of the CSV (1-based for gnuplot).
  const int c_t = 1, c_x = 2, c_y = 3, c_z = 4, c_psi = 7, c_xr = 14, c_yr = 15, c_zr = 16;
  const int c_u = 18, c_R = 18 + n, c_RS = 18 + 2 * n, c_err = c_RS + 1;

  auto header = [](const std::string& stem, const std::string& title, const std::string& size) {
    return "# " + title + "\nset datafile separator ','\nset key outside right top\nset grid\n"
           "do for [fmt in 'png svg'] {\n"
           "  if (fmt eq 'png') { set terminal pngcairo size " + size + " font ',9' } else { set terminal svg size " +
           size + " font 'sans,9' }\n"
           "  set output '" + stem + ".'.fmt\n";
  };
  auto csv = [](const RunResult* r) { return "'../runs/" + run_stem(*r) + ".csv'"; };

  for (const std::string& s : scenario_names(runs)) {
    const auto rs = of_scenario(runs, s);
    if (rs.empty()) continue;
    // Fig. 5: trajectory (reference, flown path of every case, yaw arrows on the first).
    {
      std::string g = header("trajectory_" + s, "Fig. 5: reference trajectory and flown paths, scenario " + s, "900,700");
      g += "  set title 'Trajectory (" + s + "): reference and flown paths; arrows = heading'\n"
           "  set xlabel 'x [m]'; set ylabel 'y [m]'; set size ratio -1\n"
           "  plot " + csv(rs.front()) + " every ::1 using " + std::to_string(c_xr) + ":" + std::to_string(c_yr) +
           " with lines lw 2 lc rgb 'black' title 'reference', \\\n";
      for (const RunResult* r : rs) {
        g += "       " + csv(r) + " every ::1 using " + std::to_string(c_x) + ":" + std::to_string(c_y) +
             " with lines title '" + r->case_name + "', \\\n";
      }
      g += "       " + csv(rs.front()) + " every 40::1 using " + std::to_string(c_x) + ":" + std::to_string(c_y) +
           ":(3*cos($" + std::to_string(c_psi) + ")):(3*sin($" + std::to_string(c_psi) +
           ")) with vectors head filled size 0.8,20 lc rgb 'red' title 'heading'\n"
           "  set size noratio\n}\n";
      out.emplace_back("trajectory_" + s + ".gp", g);
    }
    // Altitude and 3-D view.
    {
      std::string g = header("altitude_" + s, "altitude vs time, scenario " + s, "900,400");
      g += "  set title 'Altitude (" + s + ")'; set xlabel 't [s]'; set ylabel 'z [m]'\n  plot " + csv(rs.front()) +
           " every ::1 using 1:" + std::to_string(c_zr) + " with lines lw 2 lc rgb 'black' title 'reference'";
      for (const RunResult* r : rs) {
        g += ", \\\n       " + csv(r) + " every ::1 using 1:" + std::to_string(c_z) + " with lines title '" +
             r->case_name + "'";
      }
      g += "\n}\n";
      out.emplace_back("altitude_" + s + ".gp", g);
    }
    // Figs. 6/7: system reliability.
    {
      std::string g = header("system_reliability_" + s, "Figs. 6-7: system reliability R_S, scenario " + s, "900,500");
      g += "  set title 'System reliability R_S (" + s + ")'; set xlabel 't [s]'; set ylabel 'R_S'\n  plot ";
      for (std::size_t k = 0; k < rs.size(); ++k) {
        g += (k ? ", \\\n       " : "") + csv(rs[k]) + " every ::1 using 1:" + std::to_string(c_RS) +
             " with lines lw 2 title '" + rs[k]->case_name + "'";
      }
      g += "\n}\n";
      out.emplace_back("system_reliability_" + s + ".gp", g);
    }
    // Figs. 8/9: component reliability, one panel per case.
    // Figs. 12/13: thrust per rotor, one panel per case.
    for (int kind = 0; kind < 2; ++kind) {
      const std::string stem = (kind == 0 ? "component_reliability_" : "thrusts_") + s;
      const int first = kind == 0 ? c_R : c_u;
      const int rows = static_cast<int>((rs.size() + 1) / 2);
      std::string g = header(stem, kind == 0 ? "Figs. 8-9: component reliability R_i per case, scenario " + s
                                             : "Figs. 12-13: thrust per rotor per case, scenario " + s,
                             "1200," + std::to_string(320 * rows));
      g += "  set multiplot layout " + std::to_string(rows) + ",2 title '" +
           (kind == 0 ? "Component reliability R_i (" : "Rotor thrust u_i [N] (") + s + ")'\n";
      for (const RunResult* r : rs) {
        g += "  set title '" + r->case_name + "'; set xlabel 't [s]'\n";
        if (kind == 0) g += "  set arrow 1 from graph 0, first " + fmt(R_th) + " to graph 1, first " + fmt(R_th) +
                            " nohead dt 2 lc rgb 'gray'\n";
        g += "  plot ";
        for (int i = 0; i < n; ++i) {
          g += (i ? ", " : "") + csv(r) + " every ::1 using 1:" + std::to_string(first + i) + " with lines title 'r" +
               std::to_string(i + 1) + "'";
        }
        g += "\n  unset arrow 1\n";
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
      std::string g = header("recovery_" + s, "Fig. 11: recovery after the fault, scenario " + s, "1000,700");
      g += "  set multiplot layout 2,1 title 'Recovery after the fault (" + s + "), FDD report at " + fmt(td) +
           " s'\n  set xrange [" + fmt(td - 6) + ":" + fmt(td + 24) + "]\n"
           "  set title 'position error'; set ylabel '|e| [m]'\n  plot ";
      for (std::size_t k = 0; k < rs.size(); ++k) {
        g += (k ? ", " : "") + csv(rs[k]) + " every ::1 using 1:" + std::to_string(c_err) + " with lines lw 2 title '" +
             rs[k]->case_name + "'";
      }
      g += "\n  set title 'altitude'; set ylabel 'z [m]'; set xlabel 't [s]'\n  plot ";
      for (std::size_t k = 0; k < rs.size(); ++k) {
        g += (k ? ", " : "") + csv(rs[k]) + " every ::1 using 1:" + std::to_string(c_z) + " with lines lw 2 title '" +
             rs[k]->case_name + "'";
      }
      g += "\n  unset multiplot\n  set xrange [*:*]\n}\n";
      out.emplace_back("recovery_" + s + ".gp", g);
    }
    // Tracking errors per run.
    {
      // A data block must be defined outside the do-loop of the header.
      std::string g = "$data << EOD\n";
      for (const RunResult* r : rs) {
        g += "\"" + r->case_name + "\"," + fmt(r->rms_position_error) + "," + fmt(r->max_position_error) + "\n";
      }
      g += "EOD\n" + header("tracking_errors_" + s, "tracking errors (RMS, max) per run, scenario " + s, "900,450");
      g += "  set title 'Position tracking error (" + s + ")'; set style data histograms; set style fill solid 0.6\n"
           "  set ylabel '[m]'; set yrange [0:*]\n"
           "  plot $data using 2:xtic(1) title 'RMS', '' using 3 title 'max'\n  set yrange [*:*]\n}\n";
      out.emplace_back("tracking_errors_" + s + ".gp", g);
    }
  }
  (void)c_t;
  return out;
}

int write_reports(const fs::path& dir, const std::vector<RunResult>& runs, const MissionContext& ctx, bool render) {
  fs::create_directories(dir / "runs");
  fs::create_directories(dir / "plots");
  for (const auto& r : runs) write_text(dir / "runs" / (run_stem(r) + ".csv"), run_csv(r));
  write_text(dir / "table2.json", table2_json(runs).dump(2) + "\n");
  write_text(dir / "table2.md", table2_markdown(runs, ctx));
  const auto scripts = plot_scripts(runs, ctx);
  for (const auto& [name, text] : scripts) write_text(dir / "plots" / name, text);
  if (!render || std::system("command -v gnuplot >/dev/null 2>&1") != 0) return 0;
  int rendered = 0;
  for (const auto& [name, text] : scripts) {
    const std::string cmd = "cd '" + (dir / "plots").string() + "' && gnuplot '" + name + "' 2>/dev/null";
    if (std::system(cmd.c_str()) == 0) ++rendered;
  }
  return rendered;
}

}  // namespace hamr::mission
