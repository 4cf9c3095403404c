// Benchmarks of hamr::allocation on the reference octorotor (29).
// Target: one Algorithm 1 step (policy B*, near hover) < 2 us; one optimal
// allocation step (optimal_allocation.hpp) < 5 us, also with bounds active.

#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <cmath>
#include <numbers>
#include <vector>

#include "hamr/allocation/control_allocator.hpp"
#include "hamr/allocation/optimal_allocation.hpp"
#include "table1.hpp"

namespace {

using namespace hamr::allocation;

using hamr::test::table1::kUMax;
constexpr double kMg = hamr::test::table1::kMass * hamr::test::table1::kGravity;

EffectivenessMatrix reference_B_str() {
  const double l = hamr::test::table1::kArm, k = hamr::test::table1::kYawRatio;
  EffectivenessMatrix B(4, 8);
  for (int i = 0; i < 8; ++i) {
    const double a = -i * std::numbers::pi / 4.0;
    const double x = l * std::cos(a), y = l * std::sin(a);
    const double s = (i % 4 < 2) ? 1.0 : -1.0;  // PPNNPPNN
    B.col(i) << 1.0, y, -x, s * k;
  }
  return B;
}

Eigen::VectorXd table3_R0() {
  Eigen::VectorXd R(8);
  R << 0.83, 0.95, 0.89, 0.97, 0.94, 1.0, 1.0, 0.72;
  return R;
}

/// A slowly varying near-hover virtual control (the inner loop's output),
/// tabulated so that the loop measures the allocation only.
const std::vector<Eigen::Vector4d>& near_hover_table() {
  static const std::vector<Eigen::Vector4d> table = [] {
    std::vector<Eigen::Vector4d> v(1024);
    for (int k = 0; k < 1024; ++k) {
      const double t = 0.05 * k;
      v[k] = Eigen::Vector4d(kMg + 2.0 * std::sin(t), 0.3 * std::sin(1.3 * t), -0.3 * std::cos(0.7 * t),
                             0.02 * std::sin(2.1 * t));
    }
    return v;
  }();
  return table;
}
const Eigen::Vector4d& near_hover(int k) { return near_hover_table()[k & 1023]; }

// One allocation step of Case B*: B_CA (28), the partition (44), two (31)
// with the weights (43)/(46), (32), the bounds (33).
void BM_Algorithm1_BStar(benchmark::State& state) {
  ControlAllocator alloc(reference_B_str(), kUMax);
  const AllocationWeights w = policy_weights(Policy::BStar, Eigen::VectorXd::Zero(8), table3_R0());
  const AllocationOptions o = default_options(Policy::BStar);
  const Eigen::VectorXd xi = Eigen::VectorXd::Ones(8);
  AllocationResult r = alloc.make_result();
  int k = 0;
  for (auto _ : state) {
    alloc.allocate(near_hover(k++), xi, w, o, r);
    benchmark::DoNotOptimize(r.u_T.data());
    benchmark::ClobberMemory();
  }
  if (r.status != AllocationStatus::Exact) state.SkipWithError("expected an exact allocation");
}
BENCHMARK(BM_Algorithm1_BStar);

// The same step including the policy weights (43)/(46) from R.
void BM_Algorithm1_BStar_WithWeights(benchmark::State& state) {
  ControlAllocator alloc(reference_B_str(), kUMax);
  AllocationWeights w = policy_weights(Policy::BStar, Eigen::VectorXd::Zero(8), table3_R0());
  const Eigen::VectorXd I_B = Eigen::VectorXd::Zero(8);
  const Eigen::VectorXd R = table3_R0();
  const AllocationOptions o = default_options(Policy::BStar);
  const Eigen::VectorXd xi = Eigen::VectorXd::Ones(8);
  AllocationResult r = alloc.make_result();
  int k = 0;
  for (auto _ : state) {
    policy_weights(Policy::BStar, I_B, R, w);
    alloc.allocate(near_hover(k++), xi, w, o, r);
    benchmark::DoNotOptimize(r.u_T.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_Algorithm1_BStar_WithWeights);

// A single weighted generalized inverse (27) (kernel, 8 rotors).
void BM_GeneralizedInverse(benchmark::State& state) {
  const EffectivenessMatrix B = reference_B_str();
  Eigen::VectorXd W(8);
  W << 5.2, 34.75, 12.0, 50.1, 40.3, 64.9, 64.9, 1.1;
  Eigen::VectorXd u(8);
  int k = 0;
  for (auto _ : state) {
    const InverseReport rep = solve_generalized_inverse(B, W, near_hover(k++), u);
    benchmark::DoNotOptimize(rep);
    benchmark::DoNotOptimize(u.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_GeneralizedInverse);

// Fallback path: infeasible u_v, redefinition fails, bounded least squares (worst case).
void BM_Algorithm1_BoundedLeastSquaresFallback(benchmark::State& state) {
  ControlAllocator alloc(reference_B_str(), kUMax);
  const AllocationWeights w = policy_weights(Policy::BStar, Eigen::VectorXd::Zero(8), table3_R0());
  const AllocationOptions o = default_options(Policy::BStar);
  const Eigen::VectorXd xi = Eigen::VectorXd::Ones(8);
  AllocationResult r = alloc.make_result();
  const Eigen::Vector4d u_v(kMg, 3.0, 17.0, 0.5);
  for (auto _ : state) {
    alloc.allocate(u_v, xi, w, o, r);
    benchmark::DoNotOptimize(r.u_T.data());
    benchmark::ClobberMemory();
  }
  state.counters["bls_solves"] = r.bls_solves;
}
BENCHMARK(BM_Algorithm1_BoundedLeastSquaresFallback);

// One step of the optimal allocation (OA): (28), the direction p from I_B
// and R (Table 3's R_0), the exact QP; near hover no bound is active.
void BM_OptimalAllocation(benchmark::State& state) {
  OptimalAllocator alloc(reference_B_str(), Eigen::VectorXd::Constant(8, kUMax));
  OptimalAllocationParameters p;
  p.weight = 0.7;
  p.authority = 0.2;
  p.concentration = 2.0;
  Eigen::VectorXd I_B(8);
  I_B << 0.05, 0.17, 0.03, 0.11, 0.0, 0.06, 0.28, 0.0;
  const Eigen::VectorXd R = table3_R0(), xi = Eigen::VectorXd::Ones(8);
  AllocationResult r;
  r.u_T = Eigen::VectorXd::Zero(8);
  int k = 0;
  for (auto _ : state) {
    alloc.allocate(near_hover(k++), xi, I_B, R, p, Desaturation::Paper, r);
    benchmark::DoNotOptimize(r.u_T.data());
    benchmark::ClobberMemory();
  }
  if (r.status != AllocationStatus::Exact) state.SkipWithError("expected an exact allocation");
}
BENCHMARK(BM_OptimalAllocation);

// The same with rotor 1 failed and the thrust near the limits of the rest
// (the bounds active: feasible start by bounded least squares, then the
// active-set iterations of bounded_quadratic_allocation.hpp).
void BM_OptimalAllocation_ActiveSet(benchmark::State& state) {
  OptimalAllocator alloc(reference_B_str(), Eigen::VectorXd::Constant(8, kUMax));
  OptimalAllocationParameters p;
  p.weight = 1.0;
  p.authority = 2.0;
  p.concentration = 2.0;
  Eigen::VectorXd I_B(8);
  I_B << 0.0, 0.17, 0.03, 0.11, 0.0, 0.06, 0.28, 0.0;
  Eigen::VectorXd R = table3_R0(), xi = Eigen::VectorXd::Ones(8);
  R[0] = 0.0;
  xi[0] = 0.0;
  AllocationResult r;
  r.u_T = Eigen::VectorXd::Zero(8);
  int k = 0, iterations = 0, steps = 0;
  for (auto _ : state) {
    const QuadraticAllocationReport q = alloc.allocate(near_hover(k++), xi, I_B, R, p, Desaturation::Paper, r);
    iterations += q.iterations;
    ++steps;
    benchmark::DoNotOptimize(r.u_T.data());
    benchmark::ClobberMemory();
  }
  if (r.status != AllocationStatus::Exact) state.SkipWithError("expected an exact allocation");
  state.counters["active_set_iterations"] = steps ? static_cast<double>(iterations) / steps : 0.0;
}
BENCHMARK(BM_OptimalAllocation_ActiveSet);

}  // namespace
