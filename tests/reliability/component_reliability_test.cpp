// Load-dependent component reliability, paper eqs. (34)-(37), against their
// closed forms for constant and ramp thrusts.

#include "hamr/reliability/component_reliability.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <stdexcept>

namespace hamr::reliability {
namespace {

constexpr double kUmax = 24.33;  // 54.2e-6 * 670^2 N (NOTES.md)

ReliabilityParameters test_parameters() {
  ReliabilityParameters p;
  p.lambda0 = 1e-3;
  p.beta = 3.0;
  p.gamma = 323.0;
  p.R_th = 0.6;
  p.beta_factor = 10.0;
  p.tau_u = 200.0;
  p.tau_du = 1.0;
  p.udot_ref_per_umax = 20.0;
  return p;
}

/// Closed form of (34)-(37) for a constant thrust (G_du = 0): lambda is linear
/// in t, Lambda(t) = lambda0 (t + beta_eff a t^2 / (2 tau_u)) with a = u/u_max,
/// and beta_eff jumps to beta_factor beta at t_m, where R = R_th.
struct ConstantLoad {
  ReliabilityParameters p;
  double a, R0;
  double Lambda_th() const { return std::log(R0 / p.R_th); }
  double t_m() const {
    if (R0 <= p.R_th) return 0.0;
    const double c = p.beta * a / (2.0 * p.tau_u);
    return (-1.0 + std::sqrt(1.0 + 4.0 * c * Lambda_th() / p.lambda0)) / (2.0 * c);
  }
  double Lambda(double t) const {
    const double tm = t_m();
    const double c = p.beta * a / (2.0 * p.tau_u), c10 = p.beta_factor * c;
    if (t <= tm) return p.lambda0 * (t + c * t * t);
    const double base = R0 <= p.R_th ? 0.0 : Lambda_th();
    return base + p.lambda0 * ((t - tm) + c10 * (t * t - tm * tm));
  }
  double lambda(double t) const {
    const double b = t <= t_m() && R0 > p.R_th ? p.beta : p.beta * p.beta_factor;
    return p.lambda0 * (1.0 + b * a * t / p.tau_u);
  }
};

// Eqs. (34)-(37), constant thrust: R, lambda and t_m match the closed form,
// before and after the beta x10 switch at R_th (Section 7.1).
TEST(ComponentReliability, ConstantLoadClosedFormWithBetaSwitch) {
  const auto p = test_parameters();
  Eigen::VectorXd R0(3), u_max(3), u(3);
  R0 << 0.95, 0.83, 0.55;  // rotor 3 starts below R_th: switched from t = 0
  u_max << kUmax, kUmax, 30.0;
  u << 18.0, 12.0, 20.0;
  ComponentReliability cr(p, R0, u_max);
  EXPECT_EQ(cr.maintenance_time(2), 0.0);
  EXPECT_LT(cr.maintenance_time(0), 0.0);
  const double dt = 0.05;
  const int steps = 8000;  // 400 s
  std::array<ConstantLoad, 3> cf;
  for (int i = 0; i < 3; ++i) cf[static_cast<std::size_t>(i)] = {p, u[i] / u_max[i], R0[i]};
  // Both switches happen inside the run, at different times.
  ASSERT_GT(cf[0].t_m(), 100.0);
  ASSERT_LT(cf[0].t_m(), 350.0);
  ASSERT_GT(cf[1].t_m(), 100.0);
  ASSERT_LT(cf[1].t_m(), 350.0);
  ASSERT_GT(std::abs(cf[0].t_m() - cf[1].t_m()), 10.0);
  for (int k = 1; k <= steps; ++k) {
    cr.step(dt, u);
    const double t = k * dt;
    ASSERT_NEAR(cr.time(), t, 1e-9);
    if (k % 100 == 0 || k == steps) {
      for (int i = 0; i < 3; ++i) {
        const auto& c = cf[static_cast<std::size_t>(i)];
        const double Lambda_num = std::log(R0[i] / cr.R()[i]);
        EXPECT_NEAR(Lambda_num, c.Lambda(t), 1e-11 * (1.0 + c.Lambda(t))) << "rotor " << i + 1 << " t " << t;
        EXPECT_NEAR(cr.lambda()[i], c.lambda(t), 1e-12 * c.lambda(t)) << "rotor " << i + 1 << " t " << t;
      }
    }
  }
  EXPECT_NEAR(cr.maintenance_time(0), cf[0].t_m(), 1e-9);
  EXPECT_NEAR(cr.maintenance_time(1), cf[1].t_m(), 1e-9);
  EXPECT_EQ(cr.maintenance_time(2), 0.0);
}

// t_m falls strictly inside a step and is located there, not at a sample.
TEST(ComponentReliability, MaintenanceTimeInterpolatedInsideStep) {
  auto p = test_parameters();
  Eigen::VectorXd R0(1), u_max(1), u(1);
  R0 << 0.9;
  u_max << kUmax;
  u << 10.0;
  const ConstantLoad c{p, u[0] / u_max[0], R0[0]};
  const double dt = 1.0;  // a coarse step: the crossing is far from a sample
  ComponentReliability cr(p, R0, u_max);
  double t_before = 0.0;
  while (cr.maintenance_time(0) < 0.0) {
    t_before = cr.time();
    EXPECT_GT(cr.R()[0], p.R_th);
    cr.step(dt, u);
  }
  EXPECT_LT(cr.R()[0], p.R_th);
  EXPECT_GT(cr.maintenance_time(0), t_before);
  EXPECT_LT(cr.maintenance_time(0), cr.time());
  EXPECT_NEAR(cr.maintenance_time(0), c.t_m(), 1e-9);
  const double frac = (c.t_m() - t_before) / dt;
  EXPECT_GT(frac, 0.01);
  EXPECT_LT(frac, 0.99);
  EXPECT_NEAR(std::log(R0[0] / cr.R()[0]), c.Lambda(cr.time()), 1e-12);
}

// Eq. (36) with a ramp: u_norm linear, |du_norm| constant. The first step
// holds u constant (du = 0 by definition), then u = u0 +- k (t - dt).
// lambda at the samples is exact; Lambda is the trapezoid of a quadratic
// lambda, whose error is exactly (t - dt) dt^2 lambda'' / 12.
TEST(ComponentReliability, RampInputClosedForm) {
  auto p = test_parameters();
  p.lambda0 = 2e-4;
  Eigen::VectorXd R0(2), u_max(2), u(2);
  R0 << 0.95, 0.97;
  u_max << kUmax, kUmax;
  const double u0[2] = {10.0, 14.0};
  const double slope[2] = {0.01, -0.01};  // N/s, up and down: |du| counts both ways
  const double dt = 0.05, udot_ref = p.udot_ref_per_umax * kUmax;
  ComponentReliability cr(p, R0, u_max);
  const int steps = 8000;
  for (int k = 1; k <= steps; ++k) {
    const double t = k * dt, tp = t - dt;
    for (int i = 0; i < 2; ++i) u[i] = u0[i] + slope[i] * tp;
    cr.step(dt, u);
    if (k % 250 != 0) continue;
    for (int i = 0; i < 2; ++i) {
      const double kk = std::abs(slope[i]);
      const double G_u = (u0[i] * t + slope[i] * tp * tp / 2.0) / (kUmax * p.tau_u);
      const double G_du = kk * tp / (udot_ref * p.tau_du);
      const double lambda = p.lambda0 * (1.0 + p.beta * G_u + p.gamma * G_du);
      EXPECT_NEAR(cr.lambda()[i], lambda, 1e-13 * lambda) << "rotor " << i + 1 << " t " << t;
      const double Lambda = p.lambda0 * (t + p.beta / (kUmax * p.tau_u) * (u0[i] * t * t / 2.0 + slope[i] * tp * tp * tp / 6.0) +
                                         p.gamma * kk * tp * tp / (2.0 * udot_ref * p.tau_du));
      const double lambda_dd = p.lambda0 * p.beta * slope[i] / (kUmax * p.tau_u);
      const double trapezoid_error = tp * dt * dt * lambda_dd / 12.0;
      ASSERT_GT(cr.R()[i], p.R_th);  // no switch in this test
      EXPECT_NEAR(std::log(R0[i] / cr.R()[i]), Lambda + trapezoid_error, 1e-12) << "rotor " << i + 1 << " t " << t;
    }
  }
  // The du term is material here (not a vacuous check).
  EXPECT_GT(p.gamma * (0.01 * (steps - 1) * dt / udot_ref), 1.0);
}

// FDD: a faulty rotor has R = 0 from then on; its t_m stays as it was; the
// other rotors are unaffected.
TEST(ComponentReliability, SetFaulty) {
  const auto p = test_parameters();
  Eigen::VectorXd R0(3), u_max(3), u(3);
  R0 << 0.95, 0.95, 0.95;
  u_max << kUmax, kUmax, kUmax;
  u << 18.0, 18.0, 18.0;
  ComponentReliability a(p, R0, u_max), b(p, R0, u_max);
  for (int k = 0; k < 1000; ++k) {
    a.step(0.05, u);
    b.step(0.05, u);
  }
  a.set_faulty(1);
  EXPECT_TRUE(a.faulty(1));
  EXPECT_FALSE(a.faulty(0));
  EXPECT_EQ(a.R()[1], 0.0);
  for (int k = 0; k < 8000; ++k) {
    a.step(0.05, u);
    b.step(0.05, u);
    ASSERT_EQ(a.R()[1], 0.0);
  }
  EXPECT_LT(a.maintenance_time(1), 0.0);  // R dropped to 0 by the fault, not by wear
  EXPECT_GT(b.maintenance_time(1), 0.0);
  EXPECT_EQ(a.R()[0], b.R()[0]);
  EXPECT_EQ(a.R()[2], b.R()[2]);
  EXPECT_EQ(a.maintenance_time(0), b.maintenance_time(0));
  // A rotor that already reached R_th keeps its t_m when it later fails.
  const double tm = b.maintenance_time(2);
  b.set_faulty(2);
  b.step(0.05, u);
  EXPECT_EQ(b.maintenance_time(2), tm);
  EXPECT_EQ(b.R()[2], 0.0);
}

TEST(ComponentReliability, RejectsBadInput) {
  const auto p = test_parameters();
  Eigen::VectorXd R0(2), u_max(2);
  R0 << 0.9, 0.8;
  u_max << kUmax, kUmax;
  EXPECT_THROW(ComponentReliability(p, Eigen::VectorXd(0), Eigen::VectorXd(0)), std::invalid_argument);
  EXPECT_THROW(ComponentReliability(p, R0, Eigen::VectorXd::Constant(3, kUmax)), std::invalid_argument);
  EXPECT_THROW(ComponentReliability(p, Eigen::Vector2d(0.9, 1.1), u_max), std::invalid_argument);
  EXPECT_THROW(ComponentReliability(p, Eigen::Vector2d(-0.1, 0.5), u_max), std::invalid_argument);
  EXPECT_THROW(ComponentReliability(p, R0, Eigen::Vector2d(kUmax, 0.0)), std::invalid_argument);
  auto bad = p;
  bad.tau_u = 0.0;
  EXPECT_THROW(ComponentReliability(bad, R0, u_max), std::invalid_argument);
  bad = p;
  bad.tau_du = -1.0;
  EXPECT_THROW(ComponentReliability(bad, R0, u_max), std::invalid_argument);
  bad = p;
  bad.lambda0 = -1e-4;
  EXPECT_THROW(ComponentReliability(bad, R0, u_max), std::invalid_argument);
  bad = p;
  bad.R_th = 0.0;
  EXPECT_THROW(ComponentReliability(bad, R0, u_max), std::invalid_argument);
  bad = p;
  bad.udot_ref_per_umax = 0.0;
  EXPECT_THROW(ComponentReliability(bad, R0, u_max), std::invalid_argument);
  bad = p;
  bad.gamma = std::nan("");
  EXPECT_THROW(ComponentReliability(bad, R0, u_max), std::invalid_argument);

  ComponentReliability cr(p, R0, u_max);
  EXPECT_THROW(cr.step(0.0, Eigen::Vector2d(1.0, 1.0)), std::invalid_argument);
  EXPECT_THROW(cr.step(0.05, Eigen::Vector3d(1.0, 1.0, 1.0)), std::invalid_argument);
  EXPECT_THROW(cr.step(0.05, Eigen::Vector2d(1.0, std::nan(""))), std::invalid_argument);
  EXPECT_THROW(cr.set_faulty(2), std::invalid_argument);
  EXPECT_THROW(cr.set_faulty(-1), std::invalid_argument);
}

}  // namespace
}  // namespace hamr::reliability
