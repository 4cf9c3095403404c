#include "hamr/mission/flights.hpp"

#include <chrono>
#include <cstdio>
#include <mutex>
#include <utility>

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

namespace {

/// Worth of one decision node in term-rotor products: both passes of the
/// Birnbaum importance over the diagram (BM_DiagramBirnbaumRing, flights.hpp).
constexpr double kNodeCost = 8.0;  // about 3 ns per node (13 us for the 4620 nodes of a 20-rotor ring)

/// The structure function's evaluation cost per inner step in term-rotor
/// products, and what it is made of.
std::pair<double, std::string> evaluation_cost(const CompiledAirframe& airframe) {
  if (!airframe.structure) return {0.0, "no structure function"};
  const reliability::StructureFunction& phi = *airframe.structure;
  if (phi.evaluates_polynomial()) {
    return {static_cast<double>(phi.terms().size()) * airframe.rotor_count(),
            std::to_string(phi.terms().size()) + " terms of the structure function"};
  }
  return {static_cast<double>(phi.diagram().decision_nodes()) * kNodeCost,
          std::to_string(phi.diagram().decision_nodes()) + " decision-diagram nodes of the structure function"};
}

}  // namespace

double relative_run_cost(const CompiledAirframe& airframe) {
  // Per inner step: a fixed cost (the plant's RK4 steps, the controller, the
  // allocator) worth kFixed term-rotor products, plus the evaluation.
  constexpr double kFixed = 1e5;
  constexpr double kReference = 9.0 * 8.0;  // the PPNNPPNN octorotor: 9 terms, 8 rotors
  return (kFixed + evaluation_cost(airframe).first) / (kFixed + kReference);
}

std::optional<std::string> slow_run_warning(const CompiledAirframe& airframe) {
  const double factor = relative_run_cost(airframe);
  if (factor < 10.0) return std::nullopt;
  char text[64];
  std::snprintf(text, sizeof text, "%.0f", factor);
  return "airframe " + printable(airframe.airframe.name) + " (" + std::to_string(airframe.rotor_count()) + " rotors, " +
         evaluation_cost(airframe).second + "): each run will take about " + text +
         " times as long as the reference octorotor's (estimated from the structure function's evaluation at every "
         "inner step)";
}

}  // namespace hamr::mission
