// bench_sim: one control interval (0.05 s, Table 3) of the plant (7)-(19)
// for the 8-rotor reference airframe, RK4 at h = 0.01 and 0.005, with both
// Odeint state representations (advance() uses the faster one).

#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>

#include "hamr/sim/integrator.hpp"
#include "hamr/sim/multirotor_model.hpp"
#include "hamr/sim/trajectory.hpp"

namespace {

using namespace hamr;
using namespace hamr::sim;

Airframe octorotor() {
  Airframe a;
  a.name = "octo_ppnnppnn";
  a.mass = 8.0;
  a.inertia = Eigen::Vector3d(0.15, 0.15, 0.4).asDiagonal();
  for (int i = 0; i < 8; ++i) {
    Rotor r;
    r.number = i + 1;
    const double ang = -i * std::numbers::pi / 4.0;
    r.position = Eigen::Vector3d(0.4 * std::cos(ang), 0.4 * std::sin(ang), 0.0);
    r.spin = (i % 4) < 2 ? Spin::CW : Spin::CCW;
    r.k_b = 54.2e-6;
    r.yaw_ratio = 0.015;
    r.u_max = 54.2e-6 * 670.0 * 670.0;
    r.J_p = 104e-6;
    a.rotors.push_back(r);
  }
  a.finalize();
  return a;
}

State initial_state() {
  State x = State::Zero();
  x << 1.0, 2.0, 10.0, 0.05, -0.03, 0.7, 0.8, -0.2, 0.1, 0.1, -0.2, 0.05;
  return x;
}

Eigen::VectorXd thrust() {
  Eigen::VectorXd u(8);
  u << 10.2, 9.5, 10.0, 9.9, 9.7, 10.1, 9.6, 9.8;
  return u;
}

template <void (*Advance)(const MultirotorModel&, State&, const Eigen::VectorXd&, double, double, double)>
void BM_ControlInterval(benchmark::State& st) {
  const MultirotorModel model(octorotor());
  const Eigen::VectorXd u = thrust();
  const double h = st.range(0) == 0 ? 0.01 : 0.005;
  State x = initial_state();
  for (auto _ : st) {
    x = initial_state();
    Advance(model, x, u, 0.05, h, 0.0);
    benchmark::DoNotOptimize(x.data());
    benchmark::ClobberMemory();
  }
  st.SetLabel(st.range(0) == 0 ? "h=0.01 (5 steps)" : "h=0.005 (10 steps)");
}

void advance_public(const MultirotorModel& m, State& x, const Eigen::VectorXd& u, double dt, double h, double t0) {
  advance(m, x, u, dt, h, t0);
}

BENCHMARK(BM_ControlInterval<advance_public>)->Name("advance/0.05s")->Arg(0)->Arg(1);
BENCHMARK(BM_ControlInterval<detail::advance_array_state>)->Name("odeint_array_state/0.05s")->Arg(0)->Arg(1);
BENCHMARK(BM_ControlInterval<detail::advance_eigen_state>)->Name("odeint_eigen_state/0.05s")->Arg(0)->Arg(1);

void BM_Derivative(benchmark::State& st) {
  const MultirotorModel model(octorotor());
  const Eigen::VectorXd u = thrust();
  const State x = initial_state();
  State d;
  for (auto _ : st) {
    model.derivative(x, u, d);
    benchmark::DoNotOptimize(d.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_Derivative);

/// A grid of 60 m legs 10 m apart with turns and holds at the corners, about
/// the reference mission's segment count.
Trajectory grid_path() {
  Trajectory T;
  T.climb_to(10.0, 1.0, 0.5);
  for (int k = 0; k < 6; ++k) {
    T.turn_toward(k % 2 == 0 ? 0.0 : std::numbers::pi, 0.3, 0.3);
    T.hold(1.0);
    T.move_to(Eigen::Vector3d(k % 2 == 0 ? 60.0 : 0.0, 10.0 * k, 10.0), 0.9, 0.5);
    T.turn_toward(std::numbers::pi / 2.0, 0.3, 0.3);
    T.hold(1.0);
    T.move_to(Eigen::Vector3d(k % 2 == 0 ? 60.0 : 0.0, 10.0 * (k + 1), 10.0), 0.9, 0.5);
  }
  return T;
}

void BM_TrajectoryAt(benchmark::State& st) {
  const Trajectory T = grid_path();
  double t = 0.0;
  for (auto _ : st) {
    Reference r = T.at(t);
    benchmark::DoNotOptimize(r);
    t += 0.05;
    if (t > T.duration()) t = 0.0;
  }
}
BENCHMARK(BM_TrajectoryAt);

}  // namespace
