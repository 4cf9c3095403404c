// The whole reference run of the paper's Section 7: 11 missions of 684 s
// (fault-free Nominal, A, A*, B, B*; faulty Nominal, A, A2, A*2, B, B*),
// simulation only (no file output). Target: < 2 s wall on one core.
// Beyond the paper (docs/fault_tolerance.md): one mission of B* with and
// without the sensors, Kalman filters and residual detector (target: within
// 1.5x), and the faulty mission of FT (prioritised desaturation).
#include <benchmark/benchmark.h>

#include <stdexcept>
#include <string>

#include "hamr/compiler/compiled_airframe.hpp"
#include "hamr/mission/mission_config.hpp"
#include "hamr/mission/run.hpp"

namespace {

struct Reference {
  hamr::mission::MissionConfig config =
      hamr::mission::load_mission(HAMR_SOURCE_DIR "/examples/octorotor_reference/mission.yaml");
  hamr::CompiledAirframe airframe = hamr::compile_airframe_file(config.airframe);
  hamr::mission::MissionContext ctx{&airframe, &config, hamr::mission::make_trajectory(config)};
};

const Reference& reference() {
  static const Reference r;
  return r;
}

const hamr::mission::ScenarioConfig& scenario(const Reference& r, const std::string& name) {
  for (const auto& s : r.config.scenarios) {
    if (s.name == name) return s;
  }
  throw std::runtime_error("no scenario " + name);
}

void BM_ReferenceRun_11Missions(benchmark::State& state) {
  const Reference& r = reference();
  for (auto _ : state) {
    int runs = 0;
    for (const char* name : {"fault_free", "faulty"}) {
      const auto& s = scenario(r, name);
      for (const auto& c : s.cases) {
        if (r.config.case_named(c).saturation != hamr::allocation::Desaturation::Paper) continue;  // the paper's cases only
        auto result = hamr::mission::fly(r.ctx, s, r.config.case_named(c));
        benchmark::DoNotOptimize(result.R_s_tf);
        ++runs;
      }
    }
    state.counters["missions"] = runs;
  }
}
BENCHMARK(BM_ReferenceRun_11Missions)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

void BM_OneMission_NominalFaultFree(benchmark::State& state) {
  const Reference& r = reference();
  const auto& s = r.config.scenarios.front();
  for (auto _ : state) {
    auto result = hamr::mission::fly(r.ctx, s, r.config.case_named("Nominal"));
    benchmark::DoNotOptimize(result.R_s_tf);
  }
}
BENCHMARK(BM_OneMission_NominalFaultFree)->Unit(benchmark::kMillisecond)->UseRealTime();

void one_mission(benchmark::State& state, const char* scenario_name, const char* case_name) {
  const Reference& r = reference();
  const auto& s = scenario(r, scenario_name);
  for (auto _ : state) {
    auto result = hamr::mission::fly(r.ctx, s, r.config.case_named(case_name));
    benchmark::DoNotOptimize(result.R_s_tf);
  }
}
void BM_OneMission_BStarFaultFree(benchmark::State& state) { one_mission(state, "fault_free", "B*"); }
BENCHMARK(BM_OneMission_BStarFaultFree)->Unit(benchmark::kMillisecond)->UseRealTime();
void BM_OneMission_BStarFaultFree_SensorsResidualDetector(benchmark::State& state) {
  one_mission(state, "fault_free_detector", "B*");
}
BENCHMARK(BM_OneMission_BStarFaultFree_SensorsResidualDetector)->Unit(benchmark::kMillisecond)->UseRealTime();
void BM_OneMission_FTFaulty(benchmark::State& state) { one_mission(state, "faulty", "FT"); }
BENCHMARK(BM_OneMission_FTFaulty)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
