// Full controllability analysis of an airframe under its verdict band (Du et
// al. 2015 ACAI, minimal path and cut sets with their boundary flags for both
// thrust limits, the controllable quadrotor subsets, and the n single-failure
// verdicts), and single verdicts of each kind. Targets: reference octorotor
// < 50 ms, 12-rotor coaxial hexarotor < 2 s.
#include <benchmark/benchmark.h>

#include "test_airframes.hpp"
#include "hamr/controllability/enumeration.hpp"

namespace {

using namespace hamr;
using namespace hamr::controllability;

void full_analysis(benchmark::State& state, const Airframe& airframe) {
  const int n = airframe.rotor_count();
  for (auto _ : state) {
    const StructureSets rated = enumerate_structure(airframe, ThrustLimit::Rated);
    const StructureSets unbounded = enumerate_structure(airframe, ThrustLimit::Unbounded);
    const std::vector<RotorSet> quads = controllable_quadrotors(airframe);
    const Assessment healthy = assess(airframe, all_rotors(n), ThrustLimit::Rated);
    int survivable = 0;
    for (int i = 0; i < n; ++i) {
      survivable += assess(airframe, all_rotors(n) & ~(RotorSet{1} << i), ThrustLimit::Rated).controllable ? 1 : 0;
    }
    benchmark::DoNotOptimize(rated);
    benchmark::DoNotOptimize(unbounded);
    benchmark::DoNotOptimize(quads);
    benchmark::DoNotOptimize(healthy);
    benchmark::DoNotOptimize(survivable);
    state.counters["min_path_rated"] = static_cast<double>(rated.min_path_sets.size());
    state.counters["min_cut_rated"] = static_cast<double>(rated.min_cut_sets.size());
    state.counters["min_cut_unbounded"] = static_cast<double>(unbounded.min_cut_sets.size());
  }
}

void BM_FullAnalysis_ReferenceOctorotor(benchmark::State& state) {
  const Airframe octo = test::reference_octorotor();
  full_analysis(state, octo);
}
BENCHMARK(BM_FullAnalysis_ReferenceOctorotor)->Unit(benchmark::kMillisecond);

void BM_FullAnalysis_CoaxialHexarotor12(benchmark::State& state) {
  const Airframe hexa12 = test::coaxial_hexarotor12(2.0);
  full_analysis(state, hexa12);
}
BENCHMARK(BM_FullAnalysis_CoaxialHexarotor12)->Unit(benchmark::kMillisecond);

// A hover point on the boundary (Du et al. 2015: PNPNPN after a failure): under the airframe's
// band floating point decides (|ACAI| <= epsilon); under the zero band CGAL rationals decide.
void BM_Assess_DuHexarotorSingleFailure_Boundary(benchmark::State& state) {
  const Airframe hexa = test::du_hexarotor("PNPNPN");
  const VerdictBand band = default_band(hexa);
  for (auto _ : state) benchmark::DoNotOptimize(assess(hexa, all_rotors(6) & ~1u, ThrustLimit::Rated, band));
}
BENCHMARK(BM_Assess_DuHexarotorSingleFailure_Boundary)->Unit(benchmark::kMicrosecond);

void BM_Assess_DuHexarotorSingleFailure_ExactBand(benchmark::State& state) {
  const Airframe hexa = test::du_hexarotor("PNPNPN");
  for (auto _ : state) {
    benchmark::DoNotOptimize(assess(hexa, all_rotors(6) & ~1u, ThrustLimit::Rated, VerdictBand::exact()));
  }
}
BENCHMARK(BM_Assess_DuHexarotorSingleFailure_ExactBand)->Unit(benchmark::kMicrosecond);

// A rank-deficient set (the same-spin rotors {1, 2, 5, 6} of the reference): ACAI = -dist(G,
// Omega) by bounded least squares.
void BM_Assess_ReferenceOctorotorRankThree(benchmark::State& state) {
  const Airframe octo = test::reference_octorotor();
  const VerdictBand band = default_band(octo);
  for (auto _ : state) benchmark::DoNotOptimize(assess(octo, 0x33u, ThrustLimit::Rated, band));
}
BENCHMARK(BM_Assess_ReferenceOctorotorRankThree)->Unit(benchmark::kMicrosecond);

void BM_Assess_ReferenceOctorotorHealthy_Float(benchmark::State& state) {
  const Airframe octo = test::reference_octorotor();
  for (auto _ : state) benchmark::DoNotOptimize(assess(octo, all_rotors(8), ThrustLimit::Rated));
}
BENCHMARK(BM_Assess_ReferenceOctorotorHealthy_Float)->Unit(benchmark::kMicrosecond);

}  // namespace
