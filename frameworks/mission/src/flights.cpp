#include "hamr/mission/flights.hpp"

#include <chrono>
#include <cstdio>
#include <mutex>

#include "hamr/core/escape.hpp"
#include "hamr/core/parallel.hpp"

namespace hamr::mission {

std::vector<std::pair<const ScenarioConfig*, const CaseConfig*>> mission_runs(const MissionConfig& m) {
  std::vector<std::pair<const ScenarioConfig*, const CaseConfig*>> out;
  for (const ScenarioConfig& s : m.scenarios) {
    for (const std::string& c : s.cases) out.emplace_back(&s, &m.case_named(c));
  }
  return out;
}

std::vector<RunResult> fly_mission(const MissionModel& model, int threads, const FlightDone& done,
                                   const FlyOptions& options) {
  const auto runs = mission_runs(model.config);
  std::vector<RunResult> results(runs.size());
  std::mutex report;
  parallel_for(runs.size(), threads, [&](std::size_t i) {
    const auto t0 = std::chrono::steady_clock::now();
    results[i] = fly(model, *runs[i].first, *runs[i].second, options);
    if (done) {
      const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::lock_guard lock(report);
      done(i, results[i], secs);
    }
  });
  return results;
}

double relative_run_cost(const CompiledAirframe& airframe) {
  // Per inner step: a fixed cost (the plant's RK4 steps, the controller, the
  // allocator) worth kFixed term-rotor products, plus terms x rotors.
  constexpr double kFixed = 1e5;
  constexpr double kReference = 9.0 * 8.0;  // the PPNNPPNN octorotor: 9 terms, 8 rotors
  const double terms = airframe.structure ? static_cast<double>(airframe.structure->terms().size()) : 0.0;
  return (kFixed + terms * airframe.rotor_count()) / (kFixed + kReference);
}

std::optional<std::string> slow_run_warning(const CompiledAirframe& airframe) {
  const double factor = relative_run_cost(airframe);
  if (factor < 10.0) return std::nullopt;
  char text[64];
  std::snprintf(text, sizeof text, "%.0f", factor);
  return "airframe " + printable(airframe.airframe.name) + " (" + std::to_string(airframe.rotor_count()) + " rotors, " +
         std::to_string(airframe.structure->terms().size()) + " terms of the structure function): each run will take " +
         "about " + text + " times as long as the reference octorotor's (estimated from terms x rotors, evaluated " +
         "at every inner step)";
}

}  // namespace hamr::mission
