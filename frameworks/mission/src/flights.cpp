#include "hamr/mission/flights.hpp"

#include <chrono>
#include <mutex>

#include "hamr/core/parallel.hpp"

namespace hamr::mission {

std::vector<std::pair<const ScenarioConfig*, const CaseConfig*>> mission_runs(const MissionConfig& m) {
  std::vector<std::pair<const ScenarioConfig*, const CaseConfig*>> out;
  for (const ScenarioConfig& s : m.scenarios) {
    for (const std::string& c : s.cases) out.emplace_back(&s, &m.case_named(c));
  }
  return out;
}

std::vector<RunResult> fly_mission(const MissionContext& ctx, int threads, const FlightDone& done) {
  const auto runs = mission_runs(*ctx.config);
  std::vector<RunResult> results(runs.size());
  std::mutex report;
  parallel_for(runs.size(), threads, [&](std::size_t i) {
    const auto t0 = std::chrono::steady_clock::now();
    results[i] = fly(ctx, *runs[i].first, *runs[i].second);
    if (done) {
      const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::lock_guard lock(report);
      done(i, results[i], secs);
    }
  });
  return results;
}

}  // namespace hamr::mission
