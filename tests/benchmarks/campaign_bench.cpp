// The reference fault campaign (examples/octorotor_reference/campaign.yaml):
// 8 single + 28 double rotor failures at 120 s x 6 cases = 216 runs of up to
// 684 s, flown by hamr::campaign::execute on 1 and 2 threads (no file
// output). Counters: runs/s and runs/s per thread; the speed-up is the ratio
// of the two runs/s figures. The whole command, also under mpirun, is timed by
// tests/benchmarks/campaign_scaling.sh.
#include <benchmark/benchmark.h>

#include <numeric>
#include <vector>

#include "hamr/campaign/campaign.hpp"
#include "hamr/campaign/executor.hpp"

namespace {

const hamr::campaign::Campaign& reference() {
  static const hamr::campaign::Campaign c =
      hamr::campaign::load_campaign(HAMR_SOURCE_DIR "/examples/octorotor_reference/campaign.yaml");
  return c;
}

void BM_ReferenceCampaign_216Runs(benchmark::State& state) {
  const auto& c = reference();
  std::vector<std::size_t> all(c.plan.size());
  std::iota(all.begin(), all.end(), std::size_t{0});
  hamr::campaign::ExecuteOptions o;
  o.threads = static_cast<int>(state.range(0));
  double simulated = 0.0;
  for (auto _ : state) {
    simulated = 0.0;
    hamr::campaign::execute(c, all, o, [&](hamr::campaign::RunRecord&& r) { simulated += r.final_time; });
  }
  const double runs = static_cast<double>(all.size()) * static_cast<double>(state.iterations());
  state.counters["runs/s"] = benchmark::Counter(runs, benchmark::Counter::kIsRate);
  state.counters["runs/s/thread"] =
      benchmark::Counter(runs / static_cast<double>(o.threads), benchmark::Counter::kIsRate);
  state.counters["simulated_s"] = simulated;
}
BENCHMARK(BM_ReferenceCampaign_216Runs)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

}  // namespace
