// Tests of the residual fault detector (residual_detector.hpp) on synthetic
// sensor data: a hovering reference octorotor (Table 1, eq. (29)) whose rotors
// deliver xi_i u_i, measured by the sensor model (sensors.hpp: white noise,
// turn-on and Gauss-Markov biases). The detector sees the commands and the
// measurements only.

#include "hamr/estimation/residual_detector.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <boost/math/special_functions/erf.hpp>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "hamr/sim/sensors.hpp"
#include "linalg.hpp"
#include "malloc_counter.hpp"
#include "test_airframes.hpp"

namespace hamr::estimation {
namespace {

constexpr double kT = 0.05;  // inner control sample [s]

/// The hovering vehicle: body rates from the exact averaged dynamics (1), (5)
/// (the implicit mean rate solved by fixed-point iteration), specific force
/// F_B / m, through the sensor model.
struct SyntheticHover {
  explicit SyntheticHover(std::uint64_t seed, const sim::SensorParameters& p = {})
      : airframe(hamr::test::reference_octorotor()), model(airframe), sensors(p, kT, seed) {}

  /// One interval with the commands u and the true effectiveness xi; returns the sample at its end.
  sim::Measurement step(const Eigen::VectorXd& u, const Eigen::VectorXd& xi) {
    Eigen::VectorXd delivered = xi.cwiseProduct(u);
    const Eigen::Matrix<double, 6, 1> wrench = model.wrench() * delivered;
    const Eigen::Vector3d h = model.rotor_momentum(delivered);
    Eigen::Vector3d next = omega;
    for (int it = 0; it < 50; ++it) {
      const Eigen::Vector3d w = 0.5 * (omega + next);
      next = omega + kT * model.inertia_inverse() * (wrench.tail<3>() - w.cross(model.inertia() * w + h));
    }
    omega = next;
    sim::State x = sim::State::Zero();
    x(sim::idx::z) = 10.0;
    x.segment<3>(sim::idx::p) = omega;
    sim::Measurement y;
    sensors.measure(x, wrench.head<3>() / model.mass(), y);
    return y;
  }

  Airframe airframe;
  sim::MultirotorModel model;
  sim::SensorModel sensors;
  Eigen::Vector3d omega = Eigen::Vector3d::Zero();
};

ResidualNoise noise_of(const SyntheticHover& v) {
  return {v.sensors.accelerometer_sigma(), v.sensors.gyroscope_sigma()};
}

Eigen::VectorXd hover_commands(const Airframe& a) { return Eigen::VectorXd::Constant(8, a.mass * a.gravity / 8.0); }

/// A minimal flight computer for the synthetic vehicle: hover thrust and a
/// rate damper tau = -J omega / 0.1 s, allocated by the minimum-norm inverse of
/// B_str diag(xi_hat) (eq. (27)-(28) with W = I) with the effectiveness the
/// detector reports, clamped to [0, u_max].
Eigen::VectorXd damped_hover_commands(const SyntheticHover& v, const Eigen::VectorXd& xi_hat) {
  const Airframe& a = v.airframe;
  Eigen::Vector4d u_v;
  u_v << a.mass * a.gravity, -(v.model.inertia() * v.omega) / 0.1;
  const Eigen::MatrixXd B = a.B_str * xi_hat.asDiagonal();
  Eigen::VectorXd u = hamr::test::min_norm_least_squares(B, u_v);
  for (int i = 0; i < 8; ++i) u(i) = xi_hat(i) == 0.0 ? 0.0 : std::clamp(u(i), 0.0, a.rotors[0].u_max);
  return u;
}

/// Hovers 3 s (warm-up 2 s), then the fault xi from t = 3 s for `after`
/// samples, the commands from damped_hover_commands(); returns the detector.
ResidualDetector fly_fault(std::uint64_t seed, const Eigen::VectorXd& xi_fault, int after,
                           const ResidualDetectorParameters& p = {}) {
  SyntheticHover v(seed);
  ResidualDetector d(v.airframe, p, noise_of(v), kT);
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(8);
  Eigen::VectorXd u = hover_commands(v.airframe);
  d.step(0.0, v.step(u, ones).gyroscope, Eigen::Vector3d::Zero(), u);  // stores omega only
  for (int k = 1; k <= 60 + after; ++k) {
    u = damped_hover_commands(v, d.diagnosis().effectiveness);
    const sim::Measurement y = v.step(u, k > 60 ? xi_fault : ones);
    d.step(k * kT, y.gyroscope, y.accelerometer, u);
  }
  return d;
}

// n Q(h) = lambda_FA T / 3600: 1e-3 false alarms per hour at 20 Hz over 8 rotors.
TEST(ResidualDetector, OnsetThresholdFromTheFalseAlarmRate) {
  const double h = onset_threshold(1e-3, kT, 8);
  const double tail = 0.5 * boost::math::erfc(h / std::sqrt(2.0));
  EXPECT_NEAR(8.0 * tail / (1e-3 * kT / 3600.0), 1.0, 1e-9);
  EXPECT_GT(h, 5.5);
  EXPECT_LT(h, 6.5);
  EXPECT_GT(onset_threshold(1e-6, kT, 8), h);  // rarer alarms, higher threshold
  EXPECT_THROW(onset_threshold(0.0, kT, 8), std::invalid_argument);
}

// Every rotor, blocked at t = 3 s: declared alone, xi = 0, two samples after
// the fault (the confirmation rule), final after the revision window.
TEST(ResidualDetector, IsolatesEachRotorTotalLoss) {
  for (int i = 0; i < 8; ++i) {
    SCOPED_TRACE("rotor " + std::to_string(i + 1));
    Eigen::VectorXd xi = Eigen::VectorXd::Ones(8);
    xi(i) = 0.0;
    const ResidualDetector d = fly_fault(100 + i, xi, 20);
    EXPECT_EQ(d.diagnosis().declared, RotorSet{1} << i);
    EXPECT_EQ(d.diagnosis().confirmed, RotorSet{1} << i);
    EXPECT_EQ(d.diagnosis().effectiveness(i), 0.0);
    ASSERT_TRUE(d.diagnosis().first_declaration.has_value());
    // Fault over [3.00, 3.05]: first residual at 3.05 (onset), confirmed at 3.10.
    EXPECT_NEAR(*d.diagnosis().first_declaration, 3.10, 1e-9);
    for (int j = 0; j < 8; ++j) {
      if (j != i) {
        EXPECT_EQ(d.diagnosis().effectiveness(j), 1.0);
      }
    }
  }
}

// Partial losses: the least-squares estimate of xi over the episode.
TEST(ResidualDetector, EstimatesPartialLoss) {
  for (const double e : {0.3, 0.5, 0.75}) {
    for (const int i : {0, 3, 6}) {
      SCOPED_TRACE("rotor " + std::to_string(i + 1) + " xi " + std::to_string(e));
      Eigen::VectorXd xi = Eigen::VectorXd::Ones(8);
      xi(i) = e;
      const ResidualDetector d = fly_fault(7 + i, xi, 20);
      EXPECT_EQ(d.diagnosis().confirmed, RotorSet{1} << i);
      EXPECT_NEAR(d.diagnosis().effectiveness(i), e, 0.02);
    }
  }
}

// Two rotors at once (an adjacent pair, a pair across, opposite spins): both
// found, both estimated.
TEST(ResidualDetector, IsolatesTwoRotorsAtOnce) {
  const std::pair<int, int> pairs[] = {{0, 7}, {1, 2}, {0, 2}, {3, 6}, {0, 3}, {1, 6}};
  for (const auto& [i, j] : pairs) {
    SCOPED_TRACE("rotors " + std::to_string(i + 1) + "," + std::to_string(j + 1));
    Eigen::VectorXd xi = Eigen::VectorXd::Ones(8);
    xi(i) = 0.0;
    xi(j) = 0.4;
    const ResidualDetector d = fly_fault(31 + i + 8 * j, xi, 20);
    EXPECT_EQ(d.diagnosis().confirmed, (RotorSet{1} << i) | (RotorSet{1} << j));
    EXPECT_EQ(d.diagnosis().effectiveness(i), 0.0);
    EXPECT_NEAR(d.diagnosis().effectiveness(j), 0.4, 0.03);
  }
}

// {1,5} and {2,6} of the PPNNPPNN octorotor remove the same wrench at equal
// thrusts (b_1 + b_5 = b_2 + b_6 = [2, 0, 0, 2 kappa], eq. (29)): at hover the
// two are indistinguishable. Once the allocation leaves the declared rotors
// at zero thrust and loads the others (damped_hover_commands()), the revision
// window tells them apart.
TEST(ResidualDetector, RevisionResolvesWrenchEquivalentPairs) {
  for (const RotorSet lost : {RotorSet{0b00010001}, RotorSet{0b00100010}, RotorSet{0b01000100}}) {
    SCOPED_TRACE("lost " + to_string(lost));
    SyntheticHover v(77);
    ResidualDetector d(v.airframe, {}, noise_of(v), kT);
    const Eigen::VectorXd ones = Eigen::VectorXd::Ones(8);
    Eigen::VectorXd xi = ones, u = hover_commands(v.airframe);
    for (int i = 0; i < 8; ++i) {
      if (contains(lost, i)) xi(i) = 0.0;
    }
    for (int k = 0; k <= 90; ++k) {
      const sim::Measurement y = v.step(u, k > 60 ? xi : ones);
      d.step(k * kT, y.gyroscope, y.accelerometer, u);
      u = damped_hover_commands(v, d.diagnosis().effectiveness);
    }
    EXPECT_EQ(d.diagnosis().confirmed, lost);
    EXPECT_EQ(d.diagnosis().declared, lost);
  }
}

// Noise only, 100 seeds x 300 s each with the default (ADIS16448-class)
// sensors and their biases: no declaration, and the onset statistic never
// reached the threshold (its bound n Q(h) allows 1e-3 per hour, i.e. an
// expected 0.008 onsets in these 8.3 h).
TEST(ResidualDetector, NoAlarmOnNoiseOnlyOverManySeeds) {
  int onsets = 0;
  for (std::uint64_t seed = 1; seed <= 100; ++seed) {
    SyntheticHover v(seed);
    ResidualDetector d(v.airframe, {}, noise_of(v), kT);
    const Eigen::VectorXd u = hover_commands(v.airframe), ones = Eigen::VectorXd::Ones(8);
    for (int k = 0; k <= 6000; ++k) {
      const sim::Measurement y = v.step(u, ones);
      d.step(k * kT, y.gyroscope, y.accelerometer, u);
      onsets += d.in_episode();
    }
    EXPECT_EQ(d.diagnosis().declared, 0u) << "seed " << seed;
    EXPECT_FALSE(d.diagnosis().first_declaration.has_value()) << "seed " << seed;
  }
  EXPECT_EQ(onsets, 0);
}

// The kernel: noise-free sums of a known loss give it back exactly; a single
// loss is not explained as a pair.
TEST(ResidualDetector, IsolateKernelRecoversTheLoss) {
  const Airframe a = hamr::test::reference_octorotor();
  const sim::MultirotorModel model(a);
  const Eigen::MatrixXd W = model.wrench();
  const Eigen::VectorXd u = Eigen::VectorXd::Constant(8, 9.81);
  Eigen::VectorXd theta = Eigen::VectorXd::Zero(8);
  theta(2) = 0.6;
  theta(5) = 0.25;
  const Eigen::MatrixXd A = W * u.asDiagonal();
  const Eigen::VectorXd r = -A * theta;
  const Eigen::MatrixXd G = A.transpose() * A;
  const Eigen::VectorXd c = A.transpose() * r;
  const auto pair = ResidualDetector::isolate(G, c, all_rotors(8), 1.0, 0.1);
  EXPECT_EQ(pair.rotors, (RotorSet{1} << 2) | (RotorSet{1} << 5));
  EXPECT_NEAR(pair.theta[0], 0.6, 1e-12);
  EXPECT_NEAR(pair.theta[1], 0.25, 1e-12);
  EXPECT_NEAR(pair.explained, r.squaredNorm(), 1e-9 * r.squaredNorm());
  theta(5) = 0.0;
  const Eigen::VectorXd r1 = -A * theta;
  const auto single = ResidualDetector::isolate(G, A.transpose() * r1, all_rotors(8), 1.0, 0.1);
  EXPECT_EQ(single.rotors, RotorSet{1} << 2);
  EXPECT_NEAR(single.theta[0], 0.6, 1e-12);
  // Losses below min_loss are not faults.
  theta(2) = 0.05;
  const auto tiny = ResidualDetector::isolate(G, A.transpose() * (-A * theta), all_rotors(8), 1.0, 0.1);
  EXPECT_EQ(tiny.rotors, 0u);
  // A rotor that is not a candidate is never chosen.
  theta(2) = 0.6;
  const auto without =
      ResidualDetector::isolate(G, A.transpose() * (-A * theta), all_rotors(8) & ~(RotorSet{1} << 2), 1.0, 0.1);
  EXPECT_NE(without.rotors & (RotorSet{1} << 2), RotorSet{1} << 2);
}

// With first-order motors the detector predicts the lagging thrust from the
// commands through its own copy of the motor model: commands that jump by
// 4 N every sample (rotor 1, +-2 N about hover) raise no alarm.
TEST(ResidualDetector, MotorModelPredictsTheLag) {
  SyntheticHover v(5);
  sim::MotorBank plant_motors(v.airframe);
  ResidualDetector with_model(v.airframe, {}, noise_of(v), kT, &plant_motors);
  ResidualDetector without_model(v.airframe, {}, noise_of(v), kT);
  const Eigen::VectorXd hover = hover_commands(v.airframe);
  Eigen::VectorXd u_prev = hover, mean(8), ones = Eigen::VectorXd::Ones(8);
  int alarms_without_model = 0;
  for (int k = 0; k <= 200; ++k) {
    Eigen::VectorXd u = hover;
    if (k > 60) u(0) += k % 2 ? 2.0 : -2.0;
    // The plant: this interval delivers the mean thrust of the lagging motors.
    plant_motors.command(u_prev);
    plant_motors.mean_thrust(kT, ones, mean);
    plant_motors.finish(kT);
    const sim::Measurement y = v.step(mean, ones);
    with_model.step(k * kT, y.gyroscope, y.accelerometer, u_prev);
    without_model.step(k * kT, y.gyroscope, y.accelerometer, u_prev);
    alarms_without_model += without_model.in_episode();
    EXPECT_FALSE(with_model.in_episode()) << "sample " << k;
    u_prev = u;
  }
  EXPECT_FALSE(with_model.diagnosis().first_declaration.has_value());
  EXPECT_GT(alarms_without_model, 0);  // not vacuous: ignoring the lag raises alarms
}

TEST(ResidualDetector, RejectsBadInput) {
  const Airframe a = hamr::test::reference_octorotor();
  ResidualDetectorParameters p;
  EXPECT_THROW(ResidualDetector(a, p, {0.0, 1e-3}, kT), std::invalid_argument);
  p.confirmation_samples = 0;
  EXPECT_THROW(ResidualDetector(a, p, {0.01, 1e-3}, kT), std::invalid_argument);
  p = {};
  p.min_loss = 1.0;
  EXPECT_THROW(ResidualDetector(a, p, {0.01, 1e-3}, kT), std::invalid_argument);
  ResidualDetector d(a, {}, {0.01, 1e-3}, kT);
  EXPECT_THROW(d.step(0.0, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::VectorXd::Zero(7)),
               std::invalid_argument);
}

TEST(ResidualDetector, StepDoesNoHeapAllocation) {
  if (!hamr::test::malloc_counting_supported()) GTEST_SKIP() << "allocation counting unavailable";
  SyntheticHover v(9);
  sim::MotorBank motors(v.airframe);
  ResidualDetector d(v.airframe, {}, noise_of(v), kT, &motors);
  const Eigen::VectorXd u = hover_commands(v.airframe), ones = Eigen::VectorXd::Ones(8);
  Eigen::VectorXd xi = ones;
  xi(4) = 0.0;
  std::vector<sim::Measurement> ys;
  for (int k = 0; k < 100; ++k) ys.push_back(v.step(u, k < 70 ? ones : xi));
  hamr::test::MallocCounter counter;
  for (int k = 0; k < 100; ++k) d.step(k * kT, ys[k].gyroscope, ys[k].accelerometer, u);  // includes an episode
  EXPECT_EQ(counter.count(), 0);
  EXPECT_EQ(d.diagnosis().declared, RotorSet{1} << 4);
}

}  // namespace
}  // namespace hamr::estimation
