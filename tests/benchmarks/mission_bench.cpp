// The whole reference run of the paper's Section 7: 11 missions of 684 s
// (fault-free Nominal, A, A*, B, B*; faulty Nominal, A, A2, A*2, B, B*),
// simulation only (no file output). Target: < 2 s wall on one core.
#include <benchmark/benchmark.h>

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

void BM_ReferenceRun_11Missions(benchmark::State& state) {
  const Reference& r = reference();
  for (auto _ : state) {
    int runs = 0;
    for (const auto& s : r.config.scenarios) {
      for (const auto& c : s.cases) {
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

}  // namespace
