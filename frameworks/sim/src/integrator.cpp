#include "hamr/sim/integrator.hpp"

#include <array>
#include <boost/numeric/odeint/algebra/vector_space_algebra.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta4.hpp>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "hamr/core/error.hpp"

namespace hamr::sim {
namespace {

namespace odeint = boost::numeric::odeint;
using ArrayState = std::array<double, 12>;

void validate(const MultirotorModel& model, const Eigen::VectorXd& u, double dt, double h_max, double t0) {
  if (!(std::isfinite(dt) && dt > 0.0)) throw std::invalid_argument("advance: dt must be positive and finite");
  if (!(std::isfinite(h_max) && h_max > 0.0)) {
    throw std::invalid_argument("advance: h_max must be positive and finite");
  }
  if (!std::isfinite(t0)) throw std::invalid_argument("advance: t0 must be finite");
  if (u.size() != model.rotor_count()) {
    throw std::invalid_argument("advance: thrust vector has " + std::to_string(u.size()) + " entries, expected " +
                                std::to_string(model.rotor_count()));
  }
  for (Eigen::Index i = 0; i < u.size(); ++i) {
    if (!(std::isfinite(u(i)) && u(i) >= 0.0)) {
      throw std::invalid_argument("advance: delivered thrust of rotor " + std::to_string(i + 1) +
                                  " must be finite and >= 0");
    }
  }
}

[[noreturn]] void diverged(double t, const char* what) {
  std::ostringstream os;
  os.precision(10);
  os << "simulation diverged at t=" << t << " s: " << what;
  throw NumericalError(os.str());
}

template <class S>
bool finite(const S& x) {
  for (double v : x) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

}  // namespace

int step_count(double dt, double h_max) {
  if (!(std::isfinite(dt) && dt > 0.0 && std::isfinite(h_max) && h_max > 0.0)) {
    throw std::invalid_argument("step_count: dt and h_max must be positive and finite");
  }
  const double ratio = dt / h_max;
  const double n = std::ceil(ratio * (1.0 - 1e-9));
  if (!(n < 1e9)) throw std::invalid_argument("step_count: dt / h_max is too large");
  return n < 1.0 ? 1 : static_cast<int>(n);
}

namespace detail {

void advance_array_state(const MultirotorModel& model, State& x, const Eigen::VectorXd& u, double dt, double h_max,
                         double t0) {
  validate(model, u, dt, h_max, t0);
  if (!x.allFinite()) diverged(t0, "state is not finite");
  const int N = step_count(dt, h_max);
  const double h = dt / N;
  ArrayState s;
  Eigen::Map<State>(s.data()) = x;
  auto rhs = [&model, &u](const ArrayState& xs, ArrayState& dxs, double /*t*/) {
    State dx;
    model.derivative(Eigen::Map<const State>(xs.data()), u, dx);
    Eigen::Map<State>(dxs.data()) = dx;
  };
  odeint::runge_kutta4<ArrayState> stepper;
  for (int k = 0; k < N; ++k) {
    stepper.do_step(rhs, s, t0 + k * h, h);
    if (!finite(s)) diverged(t0 + (k + 1) * h, "state became non-finite (reduce the step or check the input)");
    x = Eigen::Map<const State>(s.data());
  }
}

void advance_eigen_state(const MultirotorModel& model, State& x, const Eigen::VectorXd& u, double dt, double h_max,
                         double t0) {
  validate(model, u, dt, h_max, t0);
  if (!x.allFinite()) diverged(t0, "state is not finite");
  const int N = step_count(dt, h_max);
  const double h = dt / N;
  State s = x;
  auto rhs = [&model, &u](const State& xs, State& dxs, double /*t*/) { model.derivative(xs, u, dxs); };
  odeint::runge_kutta4<State, double, State, double, odeint::vector_space_algebra> stepper;
  for (int k = 0; k < N; ++k) {
    stepper.do_step(rhs, s, t0 + k * h, h);
    if (!s.allFinite()) diverged(t0 + (k + 1) * h, "state became non-finite (reduce the step or check the input)");
    x = s;
  }
}

}  // namespace detail

void advance(const MultirotorModel& model, State& x, const ThrustProfile& profile, Eigen::VectorXd& scratch, double dt,
             double h_max, double t0) {
  if (scratch.size() != model.rotor_count()) scratch.resize(model.rotor_count());
  profile.thrust_at(0.0, scratch);
  validate(model, scratch, dt, h_max, t0);
  if (!x.allFinite()) diverged(t0, "state is not finite");
  const int N = step_count(dt, h_max);
  const double h = dt / N;
  State s = x;
  // Odeint passes the absolute time of each stage; the profile wants the time into the interval.
  auto rhs = [&model, &profile, &scratch, t0](const State& xs, State& dxs, double t) {
    profile.thrust_at(t - t0, scratch);
    model.derivative(xs, scratch, dxs);
  };
  odeint::runge_kutta4<State, double, State, double, odeint::vector_space_algebra> stepper;
  for (int k = 0; k < N; ++k) {
    stepper.do_step(rhs, s, t0 + k * h, h);
    if (!s.allFinite()) diverged(t0 + (k + 1) * h, "state became non-finite (reduce the step or check the input)");
    x = s;
  }
}

void advance(const MultirotorModel& model, State& x, const Eigen::VectorXd& u_delivered, double dt, double h_max,
             double t0) {
  detail::advance_eigen_state(model, x, u_delivered, dt, h_max, t0);
}

}  // namespace hamr::sim
