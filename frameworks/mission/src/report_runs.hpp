#pragma once
/// @file report_runs.hpp
/// (private) The runs of a mission as the reports group them: by scenario,
/// in the order of the runs, and the number formatting the tables share.

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "hamr/core/escape.hpp"
#include "hamr/mission/run.hpp"

namespace hamr::mission::report_detail {

/// printf "%.*g" of v.
inline std::string fmt(double v, int precision = 6) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", precision, v);
  return buf;
}

/// Whether the mission file asks for the figures of scenario s (its key
/// `plots`; a scenario the file does not name: yes).
inline bool scenario_plotted(const MissionConfig& m, const std::string& s) {
  for (const ScenarioConfig& sc : m.scenarios) {
    if (sc.name == s) return sc.plots;
  }
  return true;
}

/// Runs of one scenario, in file order.
inline std::vector<const RunResult*> of_scenario(const std::vector<RunResult>& runs, const std::string& s) {
  std::vector<const RunResult*> out;
  for (const auto& r : runs) {
    if (r.scenario == s) out.push_back(&r);
  }
  return out;
}

/// The scenarios of the runs, in the order of their first run.
inline std::vector<std::string> scenario_names(const std::vector<RunResult>& runs) {
  std::vector<std::string> out;
  for (const auto& r : runs) {
    if (std::find(out.begin(), out.end(), r.scenario) == out.end()) out.push_back(r.scenario);
  }
  return out;
}

/// The rotor count of the first run with samples (0 when none has).
inline int rotor_count(const std::vector<RunResult>& runs) {
  for (const auto& r : runs) {
    if (!r.samples.empty()) return static_cast<int>(r.samples.front().u.size());
  }
  return 0;
}

}  // namespace hamr::mission::report_detail
