// Tests of the first-order rotor-speed dynamics (motor_dynamics.hpp): the
// closed form against RotorS's discrete filter, the exact mean thrust against
// a fine quadrature, the rate and speed limits, and the integration of the
// plant (7)-(19) with a thrust that varies within the interval.

#include "hamr/sim/motor_dynamics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "hamr/sim/integrator.hpp"
#include "malloc_counter.hpp"
#include "test_airframes.hpp"

namespace hamr::sim {
namespace {

using hamr::test::kKb;
using hamr::test::reference_octorotor;

Eigen::VectorXd thrust_of_speed(double omega) { return Eigen::VectorXd::Constant(8, kKb * omega * omega); }

/// Simpson's rule with 20000 panels of k_b Omega(s)^2 of rotor i over [0, T].
double quadrature_mean(const MotorBank& m, int i, double T) {
  const int N = 20000;
  const double h = T / N;
  double sum = 0.0;
  for (int k = 0; k <= N; ++k) {
    const double w = m.speed_at(i, k * h);
    const double f = kKb * w * w;
    sum += (k == 0 || k == N ? 1.0 : (k % 2 ? 4.0 : 2.0)) * f;
  }
  return sum * h / 3.0 / T;
}

// Without a rate limit the response is RotorS's filter Omega <- alpha Omega +
// (1 - alpha) Omega_ref, alpha = exp(-dt / tau), tau_up = 1/80 s rising and
// tau_down = 1/40 s falling (the defaults of gazebo_motor_model.h).
TEST(MotorBank, FirstOrderResponseMatchesRotorSFilter) {
  MotorBank m(reference_octorotor());
  m.initialize(thrust_of_speed(300.0));
  EXPECT_DOUBLE_EQ(m.speeds()(0), 300.0);
  const double dt = 0.05;
  m.command(thrust_of_speed(500.0));
  const double up = std::exp(-dt * 80.0);
  EXPECT_NEAR(m.speed_at(0, dt), up * 300.0 + (1.0 - up) * 500.0, 1e-9);
  EXPECT_NEAR(m.speed_at(0, 1.0 / 80.0), 500.0 - 200.0 * std::exp(-1.0), 1e-9);  // 63 % after one tau
  m.finish(dt);
  m.command(thrust_of_speed(200.0));
  const double w0 = m.speeds()(0), down = std::exp(-dt * 40.0);
  EXPECT_NEAR(m.speed_at(0, dt), down * w0 + (1.0 - down) * 200.0, 1e-9);
}

TEST(MotorBank, MeanThrustIsTheExactIntegral) {
  MotorBank m(reference_octorotor());
  m.initialize(thrust_of_speed(350.0));
  Eigen::VectorXd cmd = thrust_of_speed(350.0);
  cmd(1) = kKb * 600.0 * 600.0;  // up
  cmd(2) = kKb * 100.0 * 100.0;  // down
  m.command(cmd);
  Eigen::VectorXd xi = Eigen::VectorXd::Ones(8), mean(8);
  xi(2) = 0.5;  // a fault scales the delivered thrust
  m.mean_thrust(0.05, xi, mean);
  EXPECT_NEAR(mean(0), kKb * 350.0 * 350.0, 1e-12);
  EXPECT_NEAR(mean(1), quadrature_mean(m, 1, 0.05), 1e-9);
  EXPECT_NEAR(mean(2), 0.5 * quadrature_mean(m, 2, 0.05), 1e-9);
  // The mean lies between the start and the end thrust.
  EXPECT_GT(mean(1), kKb * 350.0 * 350.0);
  EXPECT_LT(mean(1), kKb * std::pow(m.speed_at(1, 0.05), 2));
}

// Rate limit a_max: a ramp at a_max until the error is a_max tau, then the
// exponential; speed and acceleration continuous at the switch.
TEST(MotorBank, RateLimitRampsThenDecays) {
  const double a_max = 5000.0;  // rad/s^2
  MotorBank m(reference_octorotor(), a_max);
  m.initialize(thrust_of_speed(100.0));
  m.command(thrust_of_speed(600.0));
  const double tau = 1.0 / 80.0, t1 = (500.0 - a_max * tau) / a_max;  // 0.0875 s
  EXPECT_NEAR(m.speed_at(0, 0.02), 100.0 + a_max * 0.02, 1e-9);
  EXPECT_NEAR(m.speed_at(0, t1), 600.0 - a_max * tau, 1e-9);
  const double eps = 1e-7;
  EXPECT_NEAR((m.speed_at(0, t1 + eps) - m.speed_at(0, t1 - eps)) / (2 * eps), a_max, 1e-2);
  EXPECT_NEAR(m.speed_at(0, t1 + 0.03), 600.0 - a_max * tau * std::exp(-0.03 / tau), 1e-9);
  Eigen::VectorXd mean(8);
  m.mean_thrust(0.15, Eigen::VectorXd::Ones(8), mean);
  EXPECT_NEAR(mean(0), quadrature_mean(m, 0, 0.15), 1e-9);
  m.mean_thrust(0.05, Eigen::VectorXd::Ones(8), mean);  // inside the ramp only
  EXPECT_NEAR(mean(0), quadrature_mean(m, 0, 0.05), 1e-9);
}

TEST(MotorBank, SpeedLimitAndFirstCommand) {
  MotorBank m(reference_octorotor());
  EXPECT_FALSE(m.initialized());
  m.command(Eigen::VectorXd::Constant(8, 1e3));  // far above u_max: Omega_max = 670 rad/s
  EXPECT_TRUE(m.initialized());
  EXPECT_NEAR(m.speeds()(3), 670.0, 1e-9);
  m.command(Eigen::VectorXd::Constant(8, -5.0));  // below 0: Omega_ref = 0
  EXPECT_EQ(m.references()(3), 0.0);
  EXPECT_THROW(m.command(Eigen::VectorXd::Constant(7, 1.0)), std::invalid_argument);
  EXPECT_THROW(m.command(Eigen::VectorXd::Constant(8, std::nan(""))), std::invalid_argument);
  EXPECT_THROW(MotorBank(reference_octorotor(), 0.0), std::invalid_argument);
  Airframe bad = reference_octorotor();
  bad.rotors[2].time_constant_down = -1.0;
  EXPECT_THROW(MotorBank{bad}, std::invalid_argument);
}

/// The motors of a bank as the plant's thrust profile.
struct BankProfile final : ThrustProfile {
  const MotorBank* bank = nullptr;
  Eigen::VectorXd xi = Eigen::VectorXd::Ones(8);
  void thrust_at(double s, Eigen::VectorXd& u) const override { bank->thrust_at(s, xi, u); }
};

// A held command is a constant profile: the integration is bit for bit the
// zero-order-hold advance() (the paper's plant).
TEST(MotorBank, ConstantProfileIsTheHeldThrust) {
  const Airframe a = reference_octorotor();
  const MultirotorModel model(a);
  MotorBank m(a);
  const Eigen::VectorXd u = thrust_of_speed(420.0);
  m.initialize(u);
  m.command(u);
  BankProfile profile;
  profile.bank = &m;
  State x1 = State::Zero(), x2 = State::Zero();
  x1(idx::p) = x2(idx::p) = 0.1;
  Eigen::VectorXd scratch(8), held(8);
  m.thrust_at(0.0, profile.xi, held);
  advance(model, x1, held, 0.05, 0.005, 3.0);
  advance(model, x2, profile, scratch, 0.05, 0.005, 3.0);
  EXPECT_EQ(x1, x2);
}

// Climb from hover with the lagging motors: the vertical velocity after the
// interval is the integral of the mean thrust, (mean T / m - g) dt (eq. (12)
// at zero attitude), to the accuracy of RK4.
TEST(MotorBank, VerticalVelocityIntegratesTheMeanThrust) {
  const Airframe a = reference_octorotor();
  const MultirotorModel model(a);
  MotorBank m(a);
  const double hover = a.mass * a.gravity / 8.0;
  m.initialize(Eigen::VectorXd::Constant(8, hover));
  m.command(Eigen::VectorXd::Constant(8, 1.5 * hover));
  BankProfile profile;
  profile.bank = &m;
  State x = State::Zero();
  Eigen::VectorXd scratch(8), mean(8);
  advance(model, x, profile, scratch, 0.05, 0.001, 0.0);
  m.mean_thrust(0.05, profile.xi, mean);
  EXPECT_NEAR(x(idx::vz), (mean.sum() / a.mass - a.gravity) * 0.05, 1e-9);
  EXPECT_LT(mean.sum(), 1.5 * hover * 8.0);  // the lag costs thrust
}

TEST(MotorBank, NoHeapAllocation) {
  if (!hamr::test::malloc_counting_supported()) GTEST_SKIP() << "allocation counting unavailable";
  const Airframe a = reference_octorotor();
  const MultirotorModel model(a);
  MotorBank m(a, 8000.0);
  const Eigen::VectorXd u0 = thrust_of_speed(300.0), u1 = thrust_of_speed(500.0);
  m.initialize(u0);
  BankProfile profile;
  profile.bank = &m;
  Eigen::VectorXd scratch(8), mean(8);
  State x = State::Zero();
  hamr::test::MallocCounter counter;
  m.command(u1);
  advance(model, x, profile, scratch, 0.05, 0.005, 0.0);
  m.mean_thrust(0.05, profile.xi, mean);
  m.finish(0.05);
  EXPECT_EQ(counter.count(), 0);
}

}  // namespace
}  // namespace hamr::sim
