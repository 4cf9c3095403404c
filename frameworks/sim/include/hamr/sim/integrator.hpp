#pragma once
/// @file integrator.hpp
/// Fixed-step integration of the plant (7)-(19) over one control interval
/// with zero-order-hold thrusts (paper Table 3 / docs/readings.md, Sampling: the controller runs
/// at 0.05 s, the continuous plant needs a finer step).
///
///   x(t0 + dt) = Phi_RK4^N (x(t0)),  N = ceil(dt / h_max),  h = dt / N,
///
/// Boost.Odeint `runge_kutta4` (classical 4th-order Runge-Kutta, local error
/// O(h^5), global O(h^4)) with u held constant over [t0, t0 + dt].
/// The state type inside Odeint is the fixed-size Eigen State with
/// vector_space_algebra (no copies between Odeint and the model). bench_sim
/// measures it against std::array<double, 12> + range_algebra: the two are
/// equal within the noise of the shared test machine (~1.4-1.9 us per 0.05 s
/// interval at h = 0.01, 8 rotors).

#include <Eigen/Core>

#include "hamr/sim/multirotor_model.hpp"

namespace hamr::sim {

/// Number of equal RK4 steps advance() takes: ceil(dt / h_max), with a
/// relative tolerance of 1e-9 so that e.g. 0.05 / 0.01 gives 5, not 6.
int step_count(double dt, double h_max);

/// Advances x over [t0, t0 + dt] with u_delivered held constant, in
/// step_count(dt, h_max) equal RK4 steps.
///
/// Preconditions (std::invalid_argument otherwise): dt > 0 and h_max > 0
/// finite; u_delivered has model.rotor_count() finite entries >= 0 (the output
/// of MultirotorModel::delivered_thrust()).
/// Throws hamr::NumericalError("simulation diverged at t=... s: ...") when the
/// state is or becomes non-finite; t is t0 plus the time integrated so far, so
/// pass the absolute time as t0 to get it in the message (x then holds the
/// last finite state). No heap allocation.
void advance(const MultirotorModel& model, State& x, const Eigen::VectorXd& u_delivered, double dt, double h_max,
             double t0 = 0.0);

/// A thrust that varies within the control interval (rotor dynamics): u(s)
/// for s in [0, dt] from the interval's start.
class ThrustProfile {
 public:
  virtual ~ThrustProfile() = default;
  /// Writes the delivered thrusts at s (finite, >= 0) into u (sized n).
  virtual void thrust_at(double s, Eigen::VectorXd& u) const = 0;
};

/// As advance() above with the thrust u(s) of `profile` evaluated at every
/// Runge-Kutta stage time instead of held; `scratch` holds u (resized to n
/// once). Same preconditions and errors; the thrusts are checked at s = 0.
/// No heap allocation once scratch has n entries.
void advance(const MultirotorModel& model, State& x, const ThrustProfile& profile, Eigen::VectorXd& scratch, double dt,
             double h_max, double t0 = 0.0);

namespace detail {
/// The two Odeint state representations, exposed for the benchmark that
/// picks advance()'s one. Same contract as advance().
void advance_array_state(const MultirotorModel& model, State& x, const Eigen::VectorXd& u, double dt, double h_max,
                         double t0);
void advance_eigen_state(const MultirotorModel& model, State& x, const Eigen::VectorXd& u, double dt, double h_max,
                         double t0);
}  // namespace detail

}  // namespace hamr::sim
