// Load-dependent component reliability, paper eqs. (34)-(37), in every
// reading of the load terms of (36) (component_reliability.hpp): against
// their closed forms for constant and ramp thrusts, the beta x10 switch below
// R_th (Section 7.1), a rotor reported faulty (Section 7.3), and the
// trapezoid scheme against a fine-step reference.

#include "hamr/reliability/component_reliability.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cfloat>
#include <cmath>
#include <functional>
#include <stdexcept>

#include "table1.hpp"

namespace hamr::reliability {
namespace {

constexpr double kUmax = hamr::test::table1::kUMax;  // the reference rotor (Table 1)

/// Table 3's beta, gamma, R_th and beta switch, a larger lambda0 (the rotors
/// reach R_th within the tests) and the default reading, time_average, with c = 2 / s.
ReliabilityParameters time_average_parameters() {
  ReliabilityParameters p;
  p.lambda0 = 1e-3;
  p.beta = 3.0;
  p.gamma = 323.0;
  p.R_th = 0.6;
  p.beta_factor = 10.0;
  p.udot_ref_per_umax = 2.0;
  return p;
}

/// The same with the time_constant reading.
ReliabilityParameters time_constant_parameters() {
  ReliabilityParameters p = time_average_parameters();
  p.reading = LoadReading::TimeConstant;
  p.tau_u = 200.0;
  p.tau_du = 1.0;
  p.udot_ref_per_umax = 20.0;
  return p;
}

/// The same constants with reading r (time_average, instantaneous,
/// instantaneous_load or instantaneous_rate: the readings with the one constant c).
ReliabilityParameters one_constant_parameters(LoadReading r) {
  ReliabilityParameters p = time_average_parameters();
  p.reading = r;
  return p;
}
constexpr std::array<LoadReading, 4> kOneConstantReadings{LoadReading::TimeAverage, LoadReading::Instantaneous,
                                                          LoadReading::InstantaneousLoad,
                                                          LoadReading::InstantaneousRate};

/// Closed form of (34)-(37), time_constant reading, constant thrust
/// (G_du = 0): lambda is linear in t, Lambda(t) = lambda0 (t + beta_eff a
/// t^2 / (2 tau_u)) with a = u/u_max, and beta_eff jumps to beta_factor beta
/// at t_m, where R = R_th.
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

/// Closed form of (34)-(37), time_average reading, constant thrust: G_u = a,
/// G_du = 0 for t > 0, so lambda = lambda0 (1 + beta_eff a) is constant on
/// each side of t_m = ln(R0 / R_th) / (lambda0 (1 + beta a)).
struct ConstantLoadAverage {
  ReliabilityParameters p;
  double a, R0;
  double lambda_before() const { return p.lambda0 * (1.0 + p.beta * a); }
  double lambda_after() const { return p.lambda0 * (1.0 + p.beta_factor * p.beta * a); }
  double t_m() const { return R0 <= p.R_th ? 0.0 : std::log(R0 / p.R_th) / lambda_before(); }
  double Lambda(double t) const {
    const double tm = t_m();
    if (t <= tm) return lambda_before() * t;
    return lambda_before() * tm + lambda_after() * (t - tm);
  }
  double lambda(double t) const { return t <= t_m() && R0 > p.R_th ? lambda_before() : lambda_after(); }
};

/// Three rotors at constant thrusts for 400 s at dt = 0.05 s, rotor 3 starting
/// below R_th (switched from t = 0): R, lambda and t_m against the closed form
/// CF of the reading at every 100th step, both switches inside the run at
/// different times. `extra(cr, k)` adds the reading's own checks after step k.
template <class CF>
void expect_constant_load_closed_form(const ReliabilityParameters& p, double earliest_t_m,
                                      const std::function<void(const ComponentReliability&, int)>& extra) {
  Eigen::VectorXd R0(3), u_max(3), u(3);
  R0 << 0.95, 0.83, 0.55;
  u_max << kUmax, kUmax, 30.0;
  u << 18.0, 12.0, 20.0;
  ComponentReliability cr(p, R0, u_max);
  EXPECT_EQ(cr.maintenance_time(2), 0.0);
  EXPECT_LT(cr.maintenance_time(0), 0.0);
  std::array<CF, 3> cf;
  for (int i = 0; i < 3; ++i) cf[static_cast<std::size_t>(i)] = {p, u[i] / u_max[i], R0[i]};
  ASSERT_GT(cf[0].t_m(), earliest_t_m);
  ASSERT_LT(cf[0].t_m(), 350.0);
  ASSERT_GT(cf[1].t_m(), earliest_t_m);
  ASSERT_LT(cf[1].t_m(), 350.0);
  ASSERT_GT(std::abs(cf[0].t_m() - cf[1].t_m()), 10.0);
  const double dt = 0.05;
  for (int k = 1; k <= 8000; ++k) {
    cr.step(dt, u);
    const double t = k * dt;
    ASSERT_NEAR(cr.time(), t, 1e-9);
    if (k % 100 != 0) continue;
    for (int i = 0; i < 3; ++i) {
      const auto& c = cf[static_cast<std::size_t>(i)];
      EXPECT_NEAR(std::log(R0[i] / cr.R()[i]), c.Lambda(t), 1e-11 * (1.0 + c.Lambda(t)))
          << "rotor " << i + 1 << " t " << t;
      EXPECT_NEAR(cr.lambda()[i], c.lambda(t), 1e-12 * c.lambda(t)) << "rotor " << i + 1 << " t " << t;
    }
    extra(cr, k);
  }
  EXPECT_NEAR(cr.maintenance_time(0), cf[0].t_m(), 1e-9);
  EXPECT_NEAR(cr.maintenance_time(1), cf[1].t_m(), 1e-9);
  EXPECT_EQ(cr.maintenance_time(2), 0.0);
}

// ---- time_average (the default reading) ------------------------------------

// (34)-(37), time_average, constant thrust: G_u = u/u_max, G_du = 0, lambda,
// R and t_m as the closed form, before and after the beta x10 switch at R_th
// (Section 7.1); lambda(0) = lambda0 before the first step.
// The instantaneous readings have the same closed form for a constant thrust
// (u_norm = a, du = 0): the readings differ only where the load changes.
TEST(ComponentReliability, TimeAverageConstantLoadClosedFormWithBetaSwitch) {
  for (const LoadReading r : kOneConstantReadings) {
    SCOPED_TRACE(to_string(r));
    const auto p = one_constant_parameters(r);
    const Eigen::Vector3d R0(0.95, 0.83, 0.55);  // as in expect_constant_load_closed_form
    const ComponentReliability fresh(p, R0, Eigen::Vector3d(kUmax, kUmax, 30.0));
    for (int i = 0; i < 3; ++i) {
      EXPECT_EQ(fresh.lambda()[i], p.lambda0) << "lambda(0) = lambda0";
      EXPECT_EQ(fresh.G_u()[i], 0.0);
    }
    const Eigen::Vector3d a(18.0 / kUmax, 12.0 / kUmax, 20.0 / 30.0);
    expect_constant_load_closed_form<ConstantLoadAverage>(p, 50.0, [&](const ComponentReliability& cr, int k) {
      const double t = k * 0.05;
      for (int i = 0; i < 3; ++i) {
        // I_u is a sum of k terms and t a sum of k steps: k rounding errors each.
        EXPECT_NEAR(cr.G_u()[i], a[i], 4.0 * k * DBL_EPSILON * a[i]) << "rotor " << i + 1;
        EXPECT_EQ(cr.G_du()[i], 0.0) << "rotor " << i + 1;
        // The split of Lambda along the terms of (37): no rate term, baseline lambda0 t.
        const FailureIntegralTerms terms = cr.failure_integral_terms(i);
        EXPECT_NEAR(terms.baseline, p.lambda0 * t, 1e-12);
        EXPECT_EQ(terms.rate, 0.0);
        EXPECT_NEAR(terms.total(), std::log(R0[i] / cr.R()[i]), 1e-11);
      }
    });
  }
}

// time_average, ramp: the first step holds u0 (du = 0 by definition), then
// u = u0 + k (t - dt). The running averages are known in closed form,
//   G_u(t)  = (u0 t + k (t - dt)^2 / 2) / (u_max t),
//   G_du(t) = |k| (t - dt) / (c u_max t)   (the |du| integral is |k| (t - dt)),
// and are exact at the samples, so lambda is. Lambda = int lambda has the
// closed form below (logarithms from the 1/t); the trapezoid of the scheme
// differs from it by at most sum_k dt^3 / 12 max|lambda''| over step k.
TEST(ComponentReliability, TimeAverageRampClosedForm) {
  auto p = time_average_parameters();
  p.lambda0 = 2e-4;
  const double c = p.udot_ref_per_umax;
  Eigen::VectorXd R0(2), u_max(2), u(2);
  R0 << 0.95, 0.97;
  u_max << kUmax, kUmax;
  const double u0[2] = {10.0, 14.0};
  const double slope[2] = {0.02, -0.02};  // N/s, up and down: |du| counts both ways
  const double dt = 0.05;
  ComponentReliability cr(p, R0, u_max);
  std::array<double, 2> bound{0.0, 0.0};  // running trapezoid error bound
  for (int k = 1; k <= 8000; ++k) {
    const double t = k * dt, tp = t - dt;
    for (int i = 0; i < 2; ++i) u[i] = u0[i] + slope[i] * tp;
    cr.step(dt, u);
    for (int i = 0; i < 2; ++i) {
      if (k < 2) continue;  // the first step is constant: exact
      // lambda'' on [t - dt, t] is largest in magnitude at its left end s = t - dt.
      const double s = t - dt, kk = slope[i];
      const double Gu_dd = kk * dt * dt / (kUmax * s * s * s);
      const double Gdu_dd = -2.0 * std::abs(kk) * dt / (c * kUmax * s * s * s);
      bound[static_cast<std::size_t>(i)] +=
          dt * dt * dt / 12.0 * p.lambda0 * (p.beta * std::abs(Gu_dd) + p.gamma * std::abs(Gdu_dd));
    }
    if (k % 250 != 0) continue;
    for (int i = 0; i < 2; ++i) {
      const double kk = slope[i], ak = std::abs(kk);
      const double G_u = (u0[i] * t + kk * tp * tp / 2.0) / (kUmax * t);
      const double G_du = ak * tp / (c * kUmax * t);
      // Sums of k terms: k rounding errors (the values are of order 1).
      EXPECT_NEAR(cr.G_u()[i], G_u, 4.0 * k * DBL_EPSILON) << "rotor " << i + 1 << " t " << t;
      EXPECT_NEAR(cr.G_du()[i], G_du, 4.0 * k * DBL_EPSILON * G_du) << "rotor " << i + 1 << " t " << t;
      const double lambda = p.lambda0 * (1.0 + p.beta * G_u + p.gamma * G_du);
      EXPECT_NEAR(cr.lambda()[i], lambda, 8.0 * k * DBL_EPSILON * lambda) << "rotor " << i + 1 << " t " << t;
      // int_0^t G_u and int_0^t G_du: constant u0 on [0, dt], then the ramp.
      const double L = std::log(t / dt);
      const double int_Gu =
          u0[i] * t / kUmax + kk / (2.0 * kUmax) * ((t * t - dt * dt) / 2.0 - 2.0 * dt * tp + dt * dt * L);
      const double int_Gdu = ak / (c * kUmax) * (tp - dt * L);
      const double Lambda = p.lambda0 * (t + p.beta * int_Gu + p.gamma * int_Gdu);
      ASSERT_GT(cr.R()[i], p.R_th);  // no switch in this test
      EXPECT_NEAR(std::log(R0[i] / cr.R()[i]), Lambda, bound[static_cast<std::size_t>(i)] + 1e-13)
          << "rotor " << i + 1 << " t " << t;
      const FailureIntegralTerms terms = cr.failure_integral_terms(i);
      EXPECT_NEAR(terms.rate, p.lambda0 * p.gamma * int_Gdu, bound[static_cast<std::size_t>(i)] + 1e-13);
    }
  }
  // The du term is material here (not a vacuous check): gamma G_du at t_f is
  // a sizeable part of g, and the bound is far below the value it bounds.
  EXPECT_GT(p.gamma * cr.G_du()[0], 0.1);
  EXPECT_LT(bound[0], 1e-5 * std::log(R0[0] / cr.R()[0]));
}

/// Lambda(t_end) and t_m of rotor 0 for u(t) sampled every dt (linear in between).
std::pair<double, double> flight_of(const ReliabilityParameters& p, double dt, double t_end,
                                    const std::function<double(double)>& u_of_t) {
  Eigen::VectorXd R0(1), u_max(1), u(1);
  R0 << 0.9;
  u_max << kUmax;
  ComponentReliability cr(p, R0, u_max);
  const int steps = static_cast<int>(std::lround(t_end / dt));
  for (int k = 1; k <= steps; ++k) {
    u[0] = u_of_t(k * dt);
    cr.step(dt, u);
  }
  return {std::log(R0[0] / cr.R()[0]), cr.maintenance_time(0)};
}

// The trapezoid scheme against a fine-step reference (dt / 128) for a varying
// thrust, both readings, through the beta switch: the error of Lambda(t_end)
// and t_m is second order (halving dt divides it by about 4) and at the
// controller's 0.05 s within 0.1 % and 0.1 s (two samples) of the reference. The thrust starts with
// u'(0) = 0: the scheme's first step holds u(dt) (du = 0 by definition), which
// misses |u(dt) - u(0)|, first order in dt unless u'(0) = 0.
TEST(ComponentReliability, TrapezoidSchemeConvergesToTheFineStepReference) {
  const auto u_of_t = [](double t) { return 10.0 + 3.0 * (1.0 - std::cos(0.7 * t)) + 1.5 * (1.0 - std::cos(2.3 * t)); };
  for (ReliabilityParameters p :
       {time_average_parameters(), time_constant_parameters(), one_constant_parameters(LoadReading::Instantaneous),
        one_constant_parameters(LoadReading::InstantaneousLoad),
        one_constant_parameters(LoadReading::InstantaneousRate)}) {
    SCOPED_TRACE(to_string(p.reading));
    p.lambda0 = 2e-4;
    const double t_end = 300.0, dt = 0.05;
    const auto [L_ref, tm_ref] = flight_of(p, dt / 128.0, t_end, u_of_t);
    const auto [L1, tm1] = flight_of(p, dt, t_end, u_of_t);
    const auto [L2, tm2] = flight_of(p, dt / 2.0, t_end, u_of_t);
    ASSERT_GT(tm_ref, 20.0);  // the switch happens inside the run
    ASSERT_LT(tm_ref, t_end - 20.0);
    const double e1 = std::abs(L1 - L_ref), e2 = std::abs(L2 - L_ref);
    EXPECT_LT(e1, 1e-3 * L_ref);
    RecordProperty(std::string(to_string(p.reading)) + "_relative_error_dt_0.05", std::to_string(e1 / L_ref));
    EXPECT_GT(e1 / e2, 3.0) << e1 << " vs " << e2;
    EXPECT_LT(e1 / e2, 5.0) << e1 << " vs " << e2;
    EXPECT_LT(std::abs(tm1 - tm_ref), 0.1);
    EXPECT_LT(std::abs(tm2 - tm_ref), std::abs(tm1 - tm_ref));
  }
}

// ---- time_constant (today's reading, selectable) --------------------------

// Eqs. (34)-(37), time_constant, constant thrust: R, lambda and t_m match the
// closed form, before and after the beta x10 switch at R_th (Section 7.1).
TEST(ComponentReliability, TimeConstantConstantLoadClosedFormWithBetaSwitch) {
  expect_constant_load_closed_form<ConstantLoad>(time_constant_parameters(), 100.0,
                                                 [](const ComponentReliability&, int) {});
}

// t_m falls strictly inside a step and is located there, not at a sample
// (both readings; their closed forms).
TEST(ComponentReliability, MaintenanceTimeInterpolatedInsideStep) {
  for (const ReliabilityParameters& p :
       {time_average_parameters(), time_constant_parameters(), one_constant_parameters(LoadReading::Instantaneous)}) {
    SCOPED_TRACE(to_string(p.reading));
    Eigen::VectorXd R0(1), u_max(1), u(1);
    R0 << 0.9;
    u_max << kUmax;
    u << 10.0;
    const bool average = p.reading != LoadReading::TimeConstant;  // the same closed form for a constant thrust
    const ConstantLoad c{p, u[0] / u_max[0], R0[0]};
    const ConstantLoadAverage ca{p, u[0] / u_max[0], R0[0]};
    const double t_m = average ? ca.t_m() : c.t_m();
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
    EXPECT_NEAR(cr.maintenance_time(0), t_m, 1e-9);
    const double frac = (t_m - t_before) / dt;
    EXPECT_GT(frac, 0.01);
    EXPECT_LT(frac, 0.99);
    EXPECT_NEAR(std::log(R0[0] / cr.R()[0]), average ? ca.Lambda(cr.time()) : c.Lambda(cr.time()), 1e-12);
  }
}

// time_constant, ramp: u_norm linear, |du_norm| constant. The first step
// holds u constant (du = 0 by definition), then u = u0 +- k (t - dt).
// lambda at the samples is exact; Lambda is the trapezoid of a quadratic
// lambda, whose error is exactly (t - dt) dt^2 lambda'' / 12.
TEST(ComponentReliability, TimeConstantRampClosedForm) {
  auto p = time_constant_parameters();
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
      const double Lambda =
          p.lambda0 * (t + p.beta / (kUmax * p.tau_u) * (u0[i] * t * t / 2.0 + slope[i] * tp * tp * tp / 6.0) +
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

// ---- Both readings -----------------------------------------------------------

// FDD: a faulty rotor has R = 0 from then on; its t_m stays as it was; the
// other rotors are unaffected.
TEST(ComponentReliability, SetFaulty) {
  for (const ReliabilityParameters& p : {time_average_parameters(), time_constant_parameters()}) {
    SCOPED_TRACE(to_string(p.reading));
    Eigen::VectorXd R0(3), u_max(3), u(3);
    R0 << 0.95, 0.95, 0.95;
    u_max << kUmax, kUmax, kUmax;
    u << 18.0, 18.0, 18.0;
    ComponentReliability a(p, R0, u_max), b(p, R0, u_max);
    for (int k = 0; k < 1000; ++k) {
      a.step(0.05, u);
      b.step(0.05, u);
    }
    ASSERT_LT(a.maintenance_time(1), 0.0);  // the fault comes before R_th
    a.set_faulty(1);
    EXPECT_TRUE(a.faulty(1));
    EXPECT_FALSE(a.faulty(0));
    EXPECT_EQ(a.R()[1], 0.0);
    const FailureIntegralTerms frozen = a.failure_integral_terms(1);
    for (int k = 0; k < 8000; ++k) {
      a.step(0.05, u);
      b.step(0.05, u);
      ASSERT_EQ(a.R()[1], 0.0);
    }
    EXPECT_EQ(a.failure_integral_terms(1).total(), frozen.total());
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
}

// ---- the instantaneous readings ---------------------------------------------

// A ramp u = u0 + k (t - dt) after a constant first step (du = 0 by
// definition), each term of (36) in its reading: instantaneous
//   G_u(t) = u(t) / u_max,   G_du(t) = |k| / (c u_max) after the first step,
// running average as in TimeAverageRampClosedForm. With both terms
// instantaneous lambda is linear in each step, so the trapezoid gives
//   Lambda = lambda0 (t + beta int_0^t u_norm + gamma |k| (t - dt) / (c u_max))
// up to rounding; with one running-average term the bound of that test holds.
// t_m is inside a step and the tenfold beta applies to the current load after it.
TEST(ComponentReliability, InstantaneousReadingsRampClosedForm) {
  for (const LoadReading r :
       {LoadReading::Instantaneous, LoadReading::InstantaneousLoad, LoadReading::InstantaneousRate}) {
    SCOPED_TRACE(to_string(r));
    auto p = one_constant_parameters(r);
    p.lambda0 = 2e-4;
    const bool inst_u = r != LoadReading::InstantaneousRate, inst_du = r != LoadReading::InstantaneousLoad;
    const double c = p.udot_ref_per_umax;
    Eigen::VectorXd R0(1), u_max(1), u(1);
    R0 << 0.97;
    u_max << kUmax;
    const double u0 = 10.0, kk = 0.02, dt = 0.05;  // N, N/s, s
    ComponentReliability cr(p, R0, u_max);
    double bound = 0.0;
    for (int k = 1; k <= 8000; ++k) {
      const double t = k * dt, tp = t - dt;
      u[0] = u0 + kk * tp;
      cr.step(dt, u);
      if (k >= 2) {  // the trapezoid error of the running-average terms (none for instantaneous ones)
        const double s = t - dt;
        const double Gu_dd = inst_u ? 0.0 : kk * dt * dt / (kUmax * s * s * s);
        const double Gdu_dd = inst_du ? 0.0 : -2.0 * kk * dt / (c * kUmax * s * s * s);
        bound += dt * dt * dt / 12.0 * p.lambda0 * (p.beta * std::abs(Gu_dd) + p.gamma * std::abs(Gdu_dd));
      }
      if (k % 250 != 0) continue;
      const double L = std::log(t / dt);
      const double G_u = inst_u ? u[0] / kUmax : (u0 * t + kk * tp * tp / 2.0) / (kUmax * t);
      const double G_du = inst_du ? kk / (c * kUmax) : kk * tp / (c * kUmax * t);
      const double int_Gu =
          inst_u ? (u0 * t + kk * tp * tp / 2.0) / kUmax
                 : u0 * t / kUmax + kk / (2.0 * kUmax) * ((t * t - dt * dt) / 2.0 - 2.0 * dt * tp + dt * dt * L);
      const double int_Gdu = inst_du ? kk * tp / (c * kUmax) : kk / (c * kUmax) * (tp - dt * L);
      EXPECT_NEAR(cr.G_u()[0], G_u, 4.0 * k * DBL_EPSILON) << "t " << t;
      // An instantaneous G_du is one difference |u_k - u_(k-1)| of two thrusts
      // rounded to eps u each: relative error 2 eps u / (k dt), not a sum.
      const double du_rounding = 2.0 * DBL_EPSILON * u[0] / (kk * dt);
      EXPECT_NEAR(cr.G_du()[0], G_du, (inst_du ? 2.0 * du_rounding : 4.0 * k * DBL_EPSILON) * G_du) << "t " << t;
      const double lambda = p.lambda0 * (1.0 + p.beta * G_u + p.gamma * G_du);
      EXPECT_NEAR(cr.lambda()[0], lambda, (8.0 * k * DBL_EPSILON + (inst_du ? 2.0 * du_rounding : 0.0)) * lambda)
          << "t " << t;
      ASSERT_GT(cr.R()[0], p.R_th);  // no switch in this part
      const double Lambda = p.lambda0 * (t + p.beta * int_Gu + p.gamma * int_Gdu);
      EXPECT_NEAR(std::log(R0[0] / cr.R()[0]), Lambda, bound + 1e-12) << "t " << t;
      EXPECT_NEAR(cr.failure_integral_terms(0).rate, p.lambda0 * p.gamma * int_Gdu, bound + 1e-12) << "t " << t;
    }
    // The rate term is material (gamma G_du is a sizeable part of g).
    EXPECT_GT(p.gamma * cr.G_du()[0], inst_du ? 0.1 : 0.05);
  }
}

// Both terms instantaneous, a thrust that steps up and holds: lambda follows the
// load of the moment (no memory of the earlier load, unlike the running
// average), and the rate term counts the step once, gamma |du_norm| / c of
// Lambda, whatever the sample it falls in; past R_th the tenfold beta
// multiplies the current load.
TEST(ComponentReliability, InstantaneousReadingFollowsTheCurrentLoad) {
  auto p = one_constant_parameters(LoadReading::Instantaneous);
  p.lambda0 = 1e-3;
  Eigen::VectorXd R0(1), u_max(1), u(1);
  R0 << 0.99;
  u_max << kUmax;
  const double dt = 0.05, u_lo = 8.0, u_hi = 16.0;
  ComponentReliability cr(p, R0, u_max);
  u << u_lo;
  for (int k = 0; k < 200; ++k) cr.step(dt, u);  // 10 s at u_lo
  const double L10 = std::log(R0[0] / cr.R()[0]);
  EXPECT_NEAR(L10, p.lambda0 * 10.0 * (1.0 + p.beta * u_lo / kUmax), 1e-14);
  u << u_hi;
  cr.step(dt, u);                                                                 // the step, linear inside the sample
  for (int k = 0; k < 199; ++k) cr.step(dt, u);                                   // 10 s in all at u_hi
  EXPECT_NEAR(cr.lambda()[0], p.lambda0 * (1.0 + p.beta * u_hi / kUmax), 1e-15);  // no memory of u_lo
  const double rate = p.lambda0 * p.gamma * (u_hi - u_lo) / (p.udot_ref_per_umax * kUmax);
  const double load = p.lambda0 * (10.0 * (1.0 + p.beta * u_hi / kUmax) - 0.5 * dt * p.beta * (u_hi - u_lo) / kUmax);
  EXPECT_NEAR(cr.failure_integral_terms(0).rate, rate, 1e-15);
  EXPECT_NEAR(std::log(R0[0] / cr.R()[0]), L10 + load + rate, 1e-13);
  // Hold u_hi until past R_th: lambda = lambda0 (1 + beta_factor beta u_hi / u_max).
  while (cr.maintenance_time(0) < 0.0) cr.step(dt, u);
  cr.step(dt, u);
  EXPECT_NEAR(cr.lambda()[0], p.lambda0 * (1.0 + p.beta_factor * p.beta * u_hi / kUmax), 1e-15);
}

TEST(ComponentReliability, ReadingNames) {
  EXPECT_STREQ(to_string(LoadReading::TimeAverage), "time_average");
  EXPECT_STREQ(to_string(LoadReading::TimeConstant), "time_constant");
  EXPECT_EQ(value_of(kLoadReadingNames, "time_constant"), LoadReading::TimeConstant);
  EXPECT_EQ(value_of(kLoadReadingNames, "time_average"), LoadReading::TimeAverage);
  EXPECT_EQ(value_of(kLoadReadingNames, "instantaneous"), LoadReading::Instantaneous);
  EXPECT_EQ(value_of(kLoadReadingNames, "instantaneous_load"), LoadReading::InstantaneousLoad);
  EXPECT_EQ(value_of(kLoadReadingNames, "instantaneous_rate"), LoadReading::InstantaneousRate);
  EXPECT_STREQ(to_string(LoadReading::InstantaneousRate), "instantaneous_rate");
  EXPECT_FALSE(value_of(kLoadReadingNames, "average"));
  EXPECT_EQ(ReliabilityParameters{}.reading, LoadReading::TimeAverage);  // the default
}

TEST(ComponentReliability, RejectsBadInput) {
  const auto p = time_constant_parameters();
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
  // The time constants are not used by the time average: not checked there.
  bad.reading = LoadReading::TimeAverage;
  EXPECT_NO_THROW(ComponentReliability(bad, R0, u_max));
  bad = p;
  bad.lambda0 = -1e-4;
  EXPECT_THROW(ComponentReliability(bad, R0, u_max), std::invalid_argument);
  bad = p;
  bad.R_th = 0.0;
  EXPECT_THROW(ComponentReliability(bad, R0, u_max), std::invalid_argument);
  bad = p;
  bad.udot_ref_per_umax = 0.0;
  EXPECT_THROW(ComponentReliability(bad, R0, u_max), std::invalid_argument);
  bad.reading = LoadReading::TimeAverage;
  EXPECT_THROW(ComponentReliability(bad, R0, u_max), std::invalid_argument);
  bad = p;
  bad.gamma = std::nan("");
  EXPECT_THROW(ComponentReliability(bad, R0, u_max), std::invalid_argument);
  bad = p;
  bad.reading = static_cast<LoadReading>(7);
  EXPECT_THROW(ComponentReliability(bad, R0, u_max), std::invalid_argument);

  ComponentReliability cr(p, R0, u_max);
  EXPECT_THROW(cr.step(0.0, Eigen::Vector2d(1.0, 1.0)), std::invalid_argument);
  EXPECT_THROW(cr.step(0.05, Eigen::Vector3d(1.0, 1.0, 1.0)), std::invalid_argument);
  EXPECT_THROW(cr.step(0.05, Eigen::Vector2d(1.0, std::nan(""))), std::invalid_argument);
  EXPECT_THROW(cr.set_faulty(2), std::invalid_argument);
  EXPECT_THROW(cr.set_faulty(-1), std::invalid_argument);
  EXPECT_THROW((void)cr.failure_integral_terms(2), std::invalid_argument);
}

}  // namespace
}  // namespace hamr::reliability
