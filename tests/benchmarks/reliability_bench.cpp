// Google Benchmark: the per-control-step reliability kernels (run every
// 0.05 s inner sample) and the structure compilation. The growth with the
// rotor count: a flat ring of n alternating rotors of total thrust-to-weight 5
// (its rated minimal path sets from the compiler), n = 8 ... 24: R_S and the
// Birnbaum importance (41) by the decision diagram, and the structure
// function built from the path sets (the BuDDy build, its export and the
// minimal cut sets of the dual).

#include <benchmark/benchmark.h>

#include <map>
#include <string>
#include <vector>

#include "hamr/reliability/component_reliability.hpp"
#include "hamr/reliability/rbd.hpp"
#include "hamr/reliability/structure_function.hpp"
#include "hamr/compiler/compiled_airframe.hpp"
#include "test_airframes.hpp"

namespace {

using hamr::from_numbers;
using hamr::RotorSet;
using namespace hamr::reliability;

std::vector<RotorSet> paths38() {
  return {from_numbers({1, 3, 5, 7}, 8), from_numbers({2, 4, 6, 8}, 8), from_numbers({2, 3, 6, 7}, 8),
          from_numbers({1, 4, 5, 8}, 8)};
}

/// 12 rotors: three meshes of the octorotor's mesh pattern in series
/// (chains {a,a+2},{a+1,a+3} per mesh): 8 path sets of 6 rotors.
std::vector<RotorSet> paths12() {
  std::vector<RotorSet> out;
  for (int m = 0; m < 8; ++m) {
    RotorSet p = 0;
    for (int b = 0; b < 3; ++b) {
      const int base = 4 * b + ((m >> b) & 1);
      p |= (RotorSet{1} << base) | (RotorSet{1} << (base + 2));
    }
    out.push_back(p);
  }
  return out;
}

const std::vector<double> kTable3 = {0.83, 0.95, 0.89, 0.97, 0.94, 1.0, 1.0, 0.72};

void BM_ReliabilityAndBirnbaum8(benchmark::State& state) {
  const auto phi = StructureFunction::from_path_sets(8, paths38());
  std::vector<double> R = kTable3, I_B(8);
  for (auto _ : state) {
    benchmark::DoNotOptimize(R.data());
    const double rs = phi.reliability(R);
    phi.birnbaum(R, I_B);
    benchmark::DoNotOptimize(rs);
    benchmark::DoNotOptimize(I_B.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_ReliabilityAndBirnbaum8);

void BM_RelaxedImportance8(benchmark::State& state) {
  const auto phi = StructureFunction::from_path_sets(8, paths38());
  const auto ms = meshes(phi);
  std::vector<double> R = kTable3, scratch(8), I_B(8);
  R[0] = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(R.data());
    relaxed_importance(phi, ms, R, RotorSet{1}, scratch, I_B);
    benchmark::DoNotOptimize(I_B.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_RelaxedImportance8);

void BM_ComponentReliabilityStep8(benchmark::State& state) {
  const Eigen::VectorXd R0 = Eigen::Map<const Eigen::VectorXd>(kTable3.data(), 8);
  ComponentReliability cr(ReliabilityParameters{}, R0, Eigen::VectorXd::Constant(8, 24.33));
  Eigen::VectorXd u = Eigen::VectorXd::Constant(8, 9.81);
  for (auto _ : state) {
    u[0] += 1e-9;
    cr.step(0.05, u);
    benchmark::DoNotOptimize(cr.R().data());
  }
}
BENCHMARK(BM_ComponentReliabilityStep8);

void BM_FromPathSets8(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(StructureFunction::from_path_sets(8, paths38()));
}
BENCHMARK(BM_FromPathSets8);

void BM_FromPathSets12(benchmark::State& state) {
  const auto paths = paths12();
  for (auto _ : state) benchmark::DoNotOptimize(StructureFunction::from_path_sets(12, paths));
}
BENCHMARK(BM_FromPathSets12);

void BM_Meshes12(benchmark::State& state) {
  const auto phi = StructureFunction::from_path_sets(12, paths12());
  for (auto _ : state) benchmark::DoNotOptimize(meshes(phi));
}
BENCHMARK(BM_Meshes12);

/// The rated minimal path sets of a flat ring of n alternating rotors, thrust-to-weight 5.
const std::vector<RotorSet>& ring_paths(int n) {
  static std::map<int, std::vector<RotorSet>> cache;
  auto it = cache.find(n);
  if (it == cache.end()) {
    std::string spins;
    for (int k = 0; k < n; ++k) spins += k % 2 == 0 ? 'P' : 'N';
    const double mass = n, g = 9.81;
    const hamr::Airframe a = hamr::test::planar_multirotor("ring", spins, mass, g, 0.05 * n, 0.016, 5.0 * mass * g / n);
    it = cache.emplace(n, hamr::compile_airframe(a).rated.min_path_sets).first;
  }
  return it->second;
}

void ring_counters(benchmark::State& state, const StructureFunction& phi) {
  state.counters["path_sets"] = static_cast<double>(phi.min_path_sets().size());
  state.counters["diagram_nodes"] = static_cast<double>(phi.diagram().decision_nodes());
}

void BM_DiagramReliabilityRing(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const auto phi = StructureFunction::from_path_sets(n, ring_paths(n));
  std::vector<double> R(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) R[static_cast<std::size_t>(i)] = kTable3[static_cast<std::size_t>(i % 8)];
  for (auto _ : state) {
    benchmark::DoNotOptimize(R.data());
    benchmark::DoNotOptimize(phi.diagram_reliability(R));
  }
  ring_counters(state, phi);
}
BENCHMARK(BM_DiagramReliabilityRing)->DenseRange(8, 24, 4)->Arg(18);

void BM_DiagramBirnbaumRing(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const auto phi = StructureFunction::from_path_sets(n, ring_paths(n));
  std::vector<double> R(static_cast<std::size_t>(n)), I_B(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) R[static_cast<std::size_t>(i)] = kTable3[static_cast<std::size_t>(i % 8)];
  for (auto _ : state) {
    benchmark::DoNotOptimize(R.data());
    phi.diagram_birnbaum(R, I_B);
    benchmark::DoNotOptimize(I_B.data());
    benchmark::ClobberMemory();
  }
  ring_counters(state, phi);
}
BENCHMARK(BM_DiagramBirnbaumRing)->DenseRange(8, 24, 4)->Arg(18);

void BM_FromPathSetsRing(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const std::vector<RotorSet>& paths = ring_paths(n);
  for (auto _ : state) benchmark::DoNotOptimize(StructureFunction::from_path_sets(n, paths));
  ring_counters(state, StructureFunction::from_path_sets(n, paths));
}
BENCHMARK(BM_FromPathSetsRing)->DenseRange(8, 24, 4)->Arg(18)->Unit(benchmark::kMillisecond);

}  // namespace
