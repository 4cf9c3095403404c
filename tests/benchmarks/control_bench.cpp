// hamr::control benchmarks: the per-step cascade LQR (outer + inner, the
// flight-loop hot path) and the one-off design (two ZOH discretisations and
// two SDA Riccati solves, paper Section 3.1 with Table 3 weights).

#include <benchmark/benchmark.h>

#include "hamr/control/cascade_controller.hpp"
#include "hamr/control/dare.hpp"
#include "hamr/control/discretize.hpp"
#include "table1.hpp"

namespace {

using hamr::control::AttitudeReference;
using hamr::control::CascadeController;
using hamr::control::PositionReference;

namespace t1 = hamr::test::table1;
const Eigen::Vector3d kInertia(t1::kJxx, t1::kJxx, t1::kJzz);

void BM_CascadeStep(benchmark::State& st) {
  const CascadeController c(t1::kMass, t1::kGravity, kInertia);
  CascadeController::State x = CascadeController::State::LinSpaced(12, -0.3, 0.4);
  const PositionReference pref{5.0, -3.0, 0.2, 0.1};
  AttitudeReference aref;
  aref.z = 10.0;
  aref.psi = 3.0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(x);
    const Eigen::Vector2d tilt = c.outer(x, pref);
    aref.phi = tilt[0];
    aref.theta = tilt[1];
    Eigen::Vector4d u = c.inner(x, aref);
    benchmark::DoNotOptimize(u);
  }
}
BENCHMARK(BM_CascadeStep);

void BM_InnerStep(benchmark::State& st) {
  const CascadeController c(t1::kMass, t1::kGravity, kInertia);
  CascadeController::State x = CascadeController::State::LinSpaced(12, -0.3, 0.4);
  AttitudeReference aref;
  aref.z = 10.0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(x);
    Eigen::Vector4d u = c.inner(x, aref);
    benchmark::DoNotOptimize(u);
  }
}
BENCHMARK(BM_InnerStep);

void BM_CascadeDesign(benchmark::State& st) {
  for (auto _ : st) {
    CascadeController c(t1::kMass, t1::kGravity, kInertia);
    benchmark::DoNotOptimize(c.K_in().data());
  }
}
BENCHMARK(BM_CascadeDesign)->Unit(benchmark::kMicrosecond);

void BM_SolveDareInnerLoop(benchmark::State& st) {
  const auto m = hamr::control::inner_loop_model(8.0, kInertia);
  const auto d = hamr::control::discretize_zoh(m.A, m.B, 0.05);
  const Eigen::MatrixXd Q = hamr::control::table3_Q_in();
  const Eigen::MatrixXd R = Eigen::MatrixXd::Identity(4, 4);
  for (auto _ : st) {
    Eigen::MatrixXd P = hamr::control::solve_dare(d.Ad, d.Bd, Q, R);
    benchmark::DoNotOptimize(P.data());
  }
}
BENCHMARK(BM_SolveDareInnerLoop)->Unit(benchmark::kMicrosecond);

}  // namespace
