// Tests of the fixed-step RK4 integration of the plant (7)-(19) with
// zero-order-hold thrusts (Table 3: 0.05 s control interval).

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "hamr/core/error.hpp"
#include "hamr/sim/integrator.hpp"
#include "malloc_counter.hpp"
#include "test_airframes.hpp"

namespace hamr::sim {
namespace {

using hamr::test::reference_octorotor;

TEST(Integrator, StepCount) {
  EXPECT_EQ(step_count(0.05, 0.01), 5);
  EXPECT_EQ(step_count(0.05, 0.005), 10);
  EXPECT_EQ(step_count(0.05, 0.05), 1);
  EXPECT_EQ(step_count(0.05, 0.03), 2);
  EXPECT_EQ(step_count(0.05, 1.0), 1);
  EXPECT_EQ(step_count(0.1, 0.003), 34);
  EXPECT_THROW(step_count(0.0, 0.01), std::invalid_argument);
  EXPECT_THROW(step_count(0.05, -0.01), std::invalid_argument);
}

// Eq. (12) with phi = theta = 0 and constant T: z(t) = (T/m - g) t^2 / 2.
// RK4 integrates this quadratic exactly, over any number of ZOH intervals.
TEST(Integrator, ConstantThrustVerticalMotionClosedForm_Eq12) {
  const Airframe a = reference_octorotor();
  const MultirotorModel model(a);
  const double T = 1.3 * a.mass * a.gravity;
  const Eigen::VectorXd u = Eigen::VectorXd::Constant(8, T / 8.0);
  State x = State::Zero();
  const double dt = 0.05;
  for (int k = 1; k <= 40; ++k) {
    advance(model, x, u, dt, 0.01, (k - 1) * dt);
    const double t = k * dt;
    EXPECT_NEAR(x(idx::z), 0.5 * (T / a.mass - a.gravity) * t * t, 1e-12 * (1 + t * t));
    EXPECT_NEAR(x(idx::vz), (T / a.mass - a.gravity) * t, 1e-12 * (1 + t));
  }
  EXPECT_LT(x.head<2>().norm(), 1e-12);
  EXPECT_LT(x.segment<3>(idx::phi).norm(), 1e-12);
  EXPECT_LT(x.segment<3>(idx::p).norm(), 1e-12);
}

TEST(Integrator, FreeFall) {
  const MultirotorModel model(reference_octorotor());
  State x = State::Zero();
  x(idx::z) = 100.0;
  x(idx::vx) = 2.0;
  advance(model, x, Eigen::VectorXd::Zero(8), 2.0, 0.01);
  EXPECT_NEAR(x(idx::z), 100.0 - 0.5 * 9.81 * 4.0, 1e-11);
  EXPECT_NEAR(x(idx::vz), -9.81 * 2.0, 1e-12);
  EXPECT_NEAR(x(idx::x), 4.0, 1e-12);
}

State tumbling_state() {
  State x = State::Zero();
  x(idx::phi) = 0.2;
  x(idx::theta) = -0.15;
  x(idx::psi) = 0.4;
  x(idx::vx) = 1.0;
  x(idx::p) = 1.5;
  x(idx::q) = -1.0;
  x(idx::r) = 2.0;
  return x;
}

Eigen::VectorXd unbalanced_thrust() {
  Eigen::VectorXd u(8);
  u << 12.0, 9.0, 11.0, 8.0, 10.5, 9.5, 13.0, 7.5;
  return u;
}

// Classical RK4 has global error O(h^4): halving h divides it by ~16.
TEST(Integrator, RungeKutta4ConvergesWithFourthOrder) {
  const MultirotorModel model(reference_octorotor());
  const Eigen::VectorXd u = unbalanced_thrust();
  const double T = 1.0;
  State ref = tumbling_state();
  advance(model, ref, u, T, 1e-4);
  double err[3];
  const double h[3] = {0.04, 0.02, 0.01};
  for (int k = 0; k < 3; ++k) {
    State x = tumbling_state();
    advance(model, x, u, T, h[k]);
    err[k] = (x - ref).cwiseAbs().maxCoeff();
  }
  ASSERT_GT(err[2], 1e-10) << "errors too small to measure the order";
  for (int k = 0; k < 2; ++k) {
    const double ratio = err[k] / err[k + 1];
    const double order = std::log2(ratio);
    EXPECT_GT(order, 3.8) << "h = " << h[k] << " ratio " << ratio;
    EXPECT_LT(order, 4.2) << "h = " << h[k] << " ratio " << ratio;
  }
}

// Sign of the gyroscopic term (5), (16)-(17): with zero external torque the
// total angular momentum of body + rotors, R_B^I (J omega + h_r), is constant
// in the inertial frame. A wrong sign (or a missing) omega x h_r breaks this
// at once (here |h_r| ~ |J omega|; the same check fails without the term).
// Also checks (1) and (6) against each other.
TEST(Integrator, TorqueFreeAngularMomentumIsConserved_Eqs5And16To18) {
  Airframe a = reference_octorotor();
  for (Rotor& r : a.rotors) {
    r.spin = Spin::CCW;  // all rotors spin the same way: net rotor momentum
    r.yaw_ratio = 0.0;   // and no reaction torque: tau_B = 0 for equal thrusts
  }
  a.finalize();
  const MultirotorModel model(a);
  const Eigen::VectorXd u = Eigen::VectorXd::Constant(8, a.mass * a.gravity / 8.0);
  {
    State d;
    model.derivative(State::Zero(), u, d);
    ASSERT_LT(d.cwiseAbs().maxCoeff(), 1e-12);  // tau_B = 0
  }
  State x = State::Zero();
  x(idx::phi) = 0.1;
  x(idx::theta) = 0.2;
  x(idx::psi) = 0.3;
  x(idx::p) = 0.5;
  x(idx::q) = -0.3;
  x(idx::r) = 0.8;
  const Eigen::Vector3d h = model.rotor_momentum(u);
  auto inertial_momentum = [&](const State& s) {
    const Eigen::Vector3d w = s.segment<3>(idx::p);
    return Eigen::Vector3d(rotation_body_to_inertial(s(idx::phi), s(idx::theta), s(idx::psi)) *
                           (model.inertia() * w + h));
  };
  const Eigen::Vector3d L0 = inertial_momentum(x);
  ASSERT_GT(h.norm(), 0.5 * (model.inertia() * x.segment<3>(idx::p)).norm());
  const State x_initial = x;
  double max_tilt = 0.0;
  for (int k = 0; k < 40; ++k) {
    advance(model, x, u, 0.05, 0.001, k * 0.05);
    EXPECT_LT((inertial_momentum(x) - L0).norm(), 1e-9 * L0.norm()) << "t = " << (k + 1) * 0.05;
    max_tilt = std::max(max_tilt, std::abs(x(idx::theta)));
  }
  EXPECT_LT(max_tilt, 1.2);  // stayed away from the Euler singularity
  // Sensitivity: the same body without the gyroscopic term does not conserve it.
  Airframe a0 = a;
  for (Rotor& r : a0.rotors) r.J_p = 0.0;
  const MultirotorModel model0(a0);
  State x0 = x_initial;
  advance(model0, x0, u, 2.0, 0.001);
  EXPECT_GT((inertial_momentum(x0) - L0).norm(), 1e-2 * L0.norm());
}

TEST(Integrator, DivergenceThrowsNumericalErrorWithTime) {
  const MultirotorModel model(reference_octorotor());
  State x = State::Zero();
  x(idx::p) = 1e160;  // omega x J omega overflows
  x(idx::r) = 1e160;
  const Eigen::VectorXd u = Eigen::VectorXd::Constant(8, 10.0);
  try {
    advance(model, x, u, 0.05, 0.01, 120.0);
    FAIL() << "no exception";
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("simulation diverged at t=120.01"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(x.allFinite());  // the last finite state is kept
  State bad = State::Zero();
  bad(idx::vz) = std::nan("");
  EXPECT_THROW(advance(model, bad, u, 0.05, 0.01), NumericalError);
}

TEST(Integrator, ValidatesArguments) {
  const MultirotorModel model(reference_octorotor());
  State x = State::Zero();
  const Eigen::VectorXd u = Eigen::VectorXd::Constant(8, 10.0);
  EXPECT_THROW(advance(model, x, u, 0.0, 0.01), std::invalid_argument);
  EXPECT_THROW(advance(model, x, u, 0.05, 0.0), std::invalid_argument);
  EXPECT_THROW(advance(model, x, u, std::nan(""), 0.01), std::invalid_argument);
  EXPECT_THROW(advance(model, x, Eigen::VectorXd::Constant(4, 10.0), 0.05, 0.01), std::invalid_argument);
  Eigen::VectorXd neg = u;
  neg(5) = -1.0;
  EXPECT_THROW(advance(model, x, neg, 0.05, 0.01), std::invalid_argument);
}

TEST(Integrator, ArrayAndEigenOdeintStatesAgree) {
  const MultirotorModel model(reference_octorotor());
  const Eigen::VectorXd u = unbalanced_thrust();
  State a = tumbling_state(), b = tumbling_state();
  detail::advance_array_state(model, a, u, 0.05, 0.005, 0.0);
  detail::advance_eigen_state(model, b, u, 0.05, 0.005, 0.0);
  EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-13);
  EXPECT_GT((a - tumbling_state()).norm(), 1e-3);  // it moved
}

TEST(Integrator, AdvanceDoesNotAllocate) {
  if (!hamr::test::malloc_counting_supported()) GTEST_SKIP() << "allocation counting needs glibc and no sanitizer";
  const MultirotorModel model(reference_octorotor());
  const Eigen::VectorXd u = unbalanced_thrust();
  State x = tumbling_state();
  long allocations = 0;
  {
    hamr::test::MallocCounter counter;
    advance(model, x, u, 0.05, 0.005);
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 0);
}

}  // namespace
}  // namespace hamr::sim
