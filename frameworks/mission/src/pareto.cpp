#include "hamr/mission/pareto.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <set>

#include "hamr/core/error.hpp"
#include "hamr/core/escape.hpp"
#include "hamr/core/file_names.hpp"
#include "hamr/core/gnuplot_figures.hpp"
#include "hamr/core/names.hpp"

namespace hamr::mission {

namespace {

/// A CSV field, quoted when it holds a comma, a quote or a line break.
std::string pareto_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char ch : s) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return q + "\"";
}

std::string number(double v) {
  if (!std::isfinite(v)) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string sweep_name(const std::string& c, int percent) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "_w%03d", percent);
  return c + buf;
}

/// P dominated by (or equal to) F on both objectives, strictly on one.
bool dominates(const ParetoPoint& f, const ParetoPoint& p) {
  return f.R_S >= p.R_S && f.t_m >= p.t_m && (f.R_S > p.R_S || f.t_m > p.t_m);
}

}  // namespace

int weakest_rotor(const MissionConfig& m) {
  const auto& R0 = m.initial_reliability;
  return static_cast<int>(std::min_element(R0.begin(), R0.end()) - R0.begin());
}

MissionConfig pareto_mission(const MissionConfig& m, int points) {
  if (points < kMinParetoPoints || points > kMaxParetoPoints) {
    throw InputError(m.file, "--points",
                     "must lie in [" + std::to_string(kMinParetoPoints) + ", " + std::to_string(kMaxParetoPoints) +
                         "], got " + std::to_string(points));
  }
  MissionConfig s = m;
  s.cases.clear();
  std::map<std::string, std::vector<std::string>> swept;  // optimal case -> its sweep
  std::set<std::string> names;
  for (const CaseConfig& c : m.cases) names.insert(c.name);
  for (const CaseConfig& c : m.cases) {
    if (c.policy != allocation::Policy::Optimal) {
      s.cases.push_back(c);
      continue;
    }
    for (int k = 0; k < points; ++k) {
      const int percent = static_cast<int>(std::lround(100.0 * k / (points - 1)));
      CaseConfig w = c;
      w.name = sweep_name(c.name, percent);
      w.weight = k / static_cast<double>(points - 1);
      if (names.count(w.name)) {
        throw InputError(m.file, "cases." + printable(c.name),
                         "the sweep's case name " + quote(w.name) + " is taken by another case");
      }
      check_name(w.name, m.file, "cases." + printable(c.name));
      swept[c.name].push_back(w.name);
      s.cases.push_back(w);
    }
  }
  bool listed = false;
  for (ScenarioConfig& sc : s.scenarios) {
    std::vector<std::string> cases;
    for (const std::string& c : sc.cases) {
      const auto it = swept.find(c);
      if (it == swept.end()) {
        cases.push_back(c);
      } else {
        cases.insert(cases.end(), it->second.begin(), it->second.end());
        listed = true;
      }
    }
    sc.cases = std::move(cases);
  }
  if (!listed)
    throw InputError(m.file, "cases", "no case with policy: optimal is listed in a scenario: nothing to sweep");
  // Only the scenarios with a sweep fly.
  std::erase_if(s.scenarios, [&](const ScenarioConfig& sc) {
    return std::none_of(sc.cases.begin(), sc.cases.end(), [&](const std::string& c) {
      return std::any_of(swept.begin(), swept.end(), [&](const auto& kv) {
        return std::find(kv.second.begin(), kv.second.end(), c) != kv.second.end();
      });
    });
  });
  for (ScenarioConfig& sc : s.scenarios) sc.plots = false;
  return s;
}

std::vector<ParetoPoint> pareto_points(const std::vector<RunResult>& runs, const MissionConfig& sweep) {
  std::map<std::string, const CaseConfig*> cases;
  for (const CaseConfig& c : sweep.cases) cases[c.name] = &c;
  const int weak = weakest_rotor(sweep);
  const double t_f = sweep.trajectory.duration;
  std::vector<ParetoPoint> points;
  for (const RunResult& r : runs) {
    ParetoPoint p;
    p.scenario = r.scenario;
    p.case_name = r.case_name;
    const auto it = cases.find(r.case_name);
    p.swept = it != cases.end() && it->second->policy == allocation::Policy::Optimal;
    p.weight = p.swept ? it->second->weight : std::numeric_limits<double>::quiet_NaN();
    p.R_S = r.R_s_tf;
    const auto& tm = r.t_m[static_cast<std::size_t>(weak)];
    p.censored = !tm.has_value();
    p.t_m = tm ? *tm : t_f;
    p.lost = r.lost_control_at.has_value();
    p.rms_position_error = r.rms_position_error;
    points.push_back(p);
  }
  for (ParetoPoint& p : points) {
    if (!p.swept || p.lost) continue;
    p.on_front = std::none_of(points.begin(), points.end(), [&](const ParetoPoint& f) {
      return f.swept && !f.lost && f.scenario == p.scenario && dominates(f, p);
    });
  }
  for (ParetoPoint& p : points) {
    double d = std::numeric_limits<double>::infinity();
    for (const ParetoPoint& f : points) {
      if (!f.on_front || f.scenario != p.scenario) continue;
      const double dR = p.R_S > 0.0 ? (p.R_S - f.R_S) / p.R_S : (f.R_S > 0.0 ? -1.0 : 0.0);
      const double dT = (p.t_m - f.t_m) / p.t_m;
      d = std::min(d, std::max(dR, dT));
    }
    p.distance = std::isfinite(d) ? d : std::numeric_limits<double>::quiet_NaN();
  }
  return points;
}

std::string pareto_csv(const std::vector<ParetoPoint>& points) {
  std::string s =
      "scenario,case,swept,weight,R_S_tf,t_m_weakest,censored,lost_control,rms_position_error,on_front,"
      "distance_to_front\n";
  for (const ParetoPoint& p : points) {
    s += pareto_field(p.scenario) + "," + pareto_field(p.case_name) + "," + (p.swept ? "1" : "0") + "," +
         number(p.weight) + "," + number(p.R_S) + "," + number(p.t_m) + "," + (p.censored ? "1" : "0") + "," +
         (p.lost ? "1" : "0") + "," + number(p.rms_position_error) + "," + (p.on_front ? "1" : "0") + "," +
         number(p.distance) + "\n";
  }
  return s;
}

std::string pareto_markdown(const std::vector<ParetoPoint>& points, const MissionConfig& sweep) {
  std::string s = "# Pareto front of the optimal allocation\n\nR_S(t_f) against t_m of the weakest rotor (rotor " +
                  std::to_string(weakest_rotor(sweep) + 1) +
                  ", the lowest R_i^0); t_m after t_f reads t_f (censored, marked '>='). distance: d(P) = min over "
                  "front points F of max((R_S,P - R_S,F) / R_S,P, (t_m,P - t_m,F) / t_m,P); d <= 0: a front point "
                  "is at least as good on both.\n";
  std::vector<std::string> scenarios;
  for (const ParetoPoint& p : points) {
    if (std::find(scenarios.begin(), scenarios.end(), p.scenario) == scenarios.end()) scenarios.push_back(p.scenario);
  }
  for (const std::string& sc : scenarios) {
    s += "\n## Scenario " + printable(sc) +
         "\n\n| Case | w | R_S(t_f) | t_m weakest [s] | RMS pos. err. [m] | front | "
         "distance |\n|---|---|---|---|---|---|---|\n";
    for (const ParetoPoint& p : points) {
      if (p.scenario != sc) continue;
      s += "| " + printable(p.case_name) + " | " + (p.swept ? number(p.weight) : std::string("-")) + " | " +
           number(p.R_S) + " | " + (p.censored ? ">= " : "") + number(p.t_m) + (p.lost ? " (lost control)" : "") +
           " | " + number(p.rms_position_error) + " | " + (p.on_front ? "yes" : "") + " | " +
           (std::isfinite(p.distance) ? number(p.distance) : std::string("-")) + " |\n";
    }
  }
  return s;
}

std::vector<std::pair<std::string, std::string>> pareto_scripts(const std::vector<ParetoPoint>& points,
                                                                const MissionConfig& sweep) {
  std::vector<std::pair<std::string, std::string>> out;
  std::vector<std::string> scenarios;
  for (const ParetoPoint& p : points) {
    if (std::find(scenarios.begin(), scenarios.end(), p.scenario) == scenarios.end()) scenarios.push_back(p.scenario);
  }
  const int weak = weakest_rotor(sweep) + 1;
  for (const std::string& sc : scenarios) {
    const std::string stem = "pareto_" + file_name_part(sc, sweep.file, "scenarios." + printable(sc));
    // $front: t_m R_S of the front, by t_m; $swept: every swept point; $cases: the other cases.
    std::vector<const ParetoPoint*> front, swept, cases;
    for (const ParetoPoint& p : points) {
      if (p.scenario != sc || p.lost) continue;
      (p.on_front ? front : p.swept ? swept : cases).push_back(&p);
    }
    std::sort(front.begin(), front.end(), [](const ParetoPoint* a, const ParetoPoint* b) { return a->t_m < b->t_m; });
    const auto block = [](const std::string& name, const std::vector<const ParetoPoint*>& ps) {
      std::string d = name + " << EOD\n";
      for (const ParetoPoint* p : ps) {
        put_plot_number(d, p->t_m);
        d += ' ';
        put_plot_number(d, p->R_S);
        d += '\n';
      }
      if (ps.empty()) d += "NaN NaN\n";
      return d + "EOD\n";
    };
    std::string data = block("$front", front) + block("$swept", swept) + block("$cases", cases);
    for (std::size_t k = 0; k < cases.size(); ++k) {
      std::string at;
      put_plot_number(at, cases[k]->t_m);
      at += ',';
      put_plot_number(at, cases[k]->R_S);
      data += "set label " + std::to_string(k + 1) + " " + gnuplot_string(cases[k]->case_name) + " at " + at +
              " offset 0.8,0.4 noenhanced\n";
    }
    const std::string named = "scenario '" + printable(sc) + "'";
    std::string g = gnuplot_script_head("Pareto front of the optimal allocation, " + named, data, stem, "900,650");
    g += "  set title 'R_S(t_f) against t_m of rotor " + std::to_string(weak) + " ('." + gnuplot_string(sc) +
         ".')' noenhanced\n  set xlabel 't_m of rotor " + std::to_string(weak) +
         " [s] (t_f when later)' noenhanced; set ylabel 'R_S(t_f)' noenhanced; set key top right\n"
         "  plot $swept using 1:2 with points pt 6 lc rgb 'gray50' title 'optimal, dominated', \\\n"
         "       $front using 1:2 with linespoints pt 7 lw 2 lc rgb 'blue' title 'optimal: front over w', \\\n"
         "       $cases using 1:2 with points pt 5 ps 1.5 lc rgb 'red' title 'cases of the mission file'\n}\n";
    out.emplace_back(stem + ".gp", g);
  }
  return out;
}

}  // namespace hamr::mission
