// Google Benchmark: the per-control-step reliability kernels (run every
// 0.05 s inner sample) and the structure compilation.

#include <benchmark/benchmark.h>

#include <vector>

#include "hamr/reliability/component_reliability.hpp"
#include "hamr/reliability/rbd.hpp"
#include "hamr/reliability/structure_function.hpp"

namespace {

using hamr::RotorSet;
using hamr::from_numbers;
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

}  // namespace
