// Tests of the ESC-telemetry rotor-fault detector (rpm_detector.hpp) on
// synthetic telemetry: the reference octorotor (Table 1) at hover thrust,
// its true rotor speeds (the commanded speed times the fault's speed factor,
// sim/faults.hpp) measured by the ESC telemetry model (esc_telemetry.hpp:
// white noise and the DShot quantisation). The detector sees the commands
// and the telemetry only.

#include "hamr/estimation/rpm_detector.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "hamr/sim/esc_telemetry.hpp"
#include "hamr/sim/faults.hpp"
#include "hamr/sim/motor_dynamics.hpp"
#include "malloc_counter.hpp"
#include "test_airframes.hpp"

namespace hamr::estimation::rpm_test {
namespace {

constexpr double kT = 0.05;  // inner control sample [s]
constexpr double kFaultTime = 1.0;

const sim::EscTelemetryParameters kEsc;
RpmNoise noise() { return {kEsc.relative_noise, kEsc.pole_pairs}; }

/// Hover commands: the weight shared equally.
Eigen::VectorXd hover_commands(const Airframe& af) {
  return Eigen::VectorXd::Constant(af.rotor_count(), af.mass * af.gravity / af.rotor_count());
}

/// Flies `samples` samples of constant (or given) commands through the
/// faults, the telemetry and the detector (without motor dynamics).
struct Synthetic {
  Airframe af = hamr::test::reference_octorotor();
  std::vector<sim::RotorFault> faults;
  RpmDetectorParameters p;
  std::uint64_t seed = 1;

  RpmDetector run(int samples) const {
    const sim::FaultInjector injector(af.rotor_count(), faults);
    sim::EscTelemetry esc(af.rotor_count(), kEsc, seed);
    RpmDetector det(af, p, noise(), kT);
    const Eigen::VectorXd u = hover_commands(af);
    Eigen::VectorXd factor, speed(af.rotor_count()), measured(af.rotor_count());
    for (int k = 0; k < samples; ++k) {
      // The telemetry at t_k of the speeds over [t_{k-1}, t_k] (fault state at t_{k-1}).
      injector.speed_factor((k - 1) * kT, factor);
      for (int i = 0; i < af.rotor_count(); ++i) speed(i) = factor(i) * std::sqrt(u(i) / af.rotors[i].k_b);
      esc.measure(speed, measured);
      det.step(k * kT, measured, u);
    }
    return det;
  }
};

/// The bound of the file comment on |xi_hat - xi| after N samples (k = 4).
double estimate_bound(double xi, int samples, int pole_pairs, double omega_max) {
  const double e = sim::relative_resolution(omega_max, pole_pairs) + 4.0 * kEsc.relative_noise / std::sqrt(samples);
  return xi * (2.0 * e + e * e);
}

TEST(RpmDetector, ThresholdFromTheFalseAlarmRate) {
  RpmDetectorParameters p;
  const double h = rpm_threshold(p, kT, 8);
  const double Q = 0.5 * std::erfc(h / std::sqrt(2.0));
  EXPECT_NEAR(8.0 * std::pow(Q, p.confirmation_samples), p.false_alarm_rate * kT / 3600.0,
              1e-6 * p.false_alarm_rate * kT / 3600.0);
  p.confirmation_samples = 4;
  EXPECT_LT(rpm_threshold(p, kT, 8), h);  // more confirmation, a lower per-sample threshold
  const Airframe af = hamr::test::reference_octorotor();
  const RpmDetector det(af, {}, noise(), kT);
  EXPECT_LT(det.ratio_threshold(), 1.0 - h * kEsc.relative_noise);  // the quantisation lowers it further
  EXPECT_GT(det.ratio_threshold(), 0.9);
}

TEST(RpmDetector, IsolatesEachBlockedMotor) {
  for (int rotor = 0; rotor < 8; ++rotor) {
    SCOPED_TRACE("rotor " + std::to_string(rotor + 1));
    Synthetic s;
    s.faults = {{rotor, kFaultTime, 0.0, sim::FaultKind::Motor}};
    const RpmDetector det = s.run(60);
    const Diagnosis& d = det.diagnosis();
    EXPECT_EQ(d.declared, RotorSet{1} << rotor);
    EXPECT_EQ(d.confirmed, RotorSet{1} << rotor);
    ASSERT_TRUE(d.first_declaration);
    // The first slow sample is t_f + T; declared M samples later.
    EXPECT_NEAR(*d.first_declaration, kFaultTime + s.p.confirmation_samples * kT, 1e-9);
    EXPECT_EQ(d.effectiveness(rotor), 0.0);
  }
}

TEST(RpmDetector, PartialMotorLossEstimateWithinTheNoiseBound) {
  const Airframe af = hamr::test::reference_octorotor();
  for (const double xi : {0.3, 0.5, 0.8}) {
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      SCOPED_TRACE("xi " + std::to_string(xi) + " seed " + std::to_string(seed));
      Synthetic s;
      s.seed = seed;
      s.faults = {{5, kFaultTime, xi, sim::FaultKind::Motor}};
      const RpmDetector det = s.run(60);
      const Diagnosis& d = det.diagnosis();
      ASSERT_EQ(d.confirmed, RotorSet{1} << 5);
      // Confirmed after revision_time: the mean over M + revision_time / T samples.
      const int samples = s.p.confirmation_samples + static_cast<int>(std::lround(s.p.revision_time / kT));
      EXPECT_NEAR(d.effectiveness(5), xi, estimate_bound(xi, samples, kEsc.pole_pairs, af.rotors[5].max_rot_velocity));
      for (int i = 0; i < 8; ++i) {
        if (i != 5) {
          EXPECT_EQ(d.effectiveness(i), 1.0);
        }
      }
    }
  }
}

TEST(RpmDetector, TwoRotorsAtOnce) {
  Synthetic s;
  s.faults = {{1, kFaultTime, 0.0, sim::FaultKind::Motor}, {6, kFaultTime + 0.2, 0.4, sim::FaultKind::Motor}};
  const RpmDetector det = s.run(60);
  const Diagnosis& d = det.diagnosis();
  EXPECT_EQ(d.confirmed, (RotorSet{1} << 1) | (RotorSet{1} << 6));
  EXPECT_EQ(d.effectiveness(1), 0.0);
  EXPECT_NEAR(d.effectiveness(6), 0.4, 0.05);
}

TEST(RpmDetector, NoAlarmOnNoiseOverManySeeds) {
  // 200 flights of 60 s: 240 000 rotor-samples; at 1e-3 false alarms per
  // hour the expected count over 3.3 flight hours is ~0.003.
  const Airframe af = hamr::test::reference_octorotor();
  int alarms = 0;
  double lowest = 1.0;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    Synthetic s;
    s.seed = seed;
    const RpmDetector det = s.run(static_cast<int>(60.0 / kT));
    if (det.diagnosis().first_declaration) ++alarms;
    lowest = std::min(lowest, det.ratios().minCoeff());
  }
  EXPECT_EQ(alarms, 0);
  EXPECT_LT(lowest, 1.0);  // the noise reached the detector
}

TEST(RpmDetector, PropellerLossIsNotDetected) {
  for (const double xi : {0.0, 0.5}) {
    Synthetic s;
    s.faults = {{2, kFaultTime, xi, sim::FaultKind::Propeller}, {4, kFaultTime, xi, sim::FaultKind::Propeller}};
    const RpmDetector det = s.run(100);
    EXPECT_FALSE(det.diagnosis().first_declaration) << "xi " << xi;
    EXPECT_EQ(det.diagnosis().declared, 0u);
    // The same faults of kind motor are found.
    s.faults = {{2, kFaultTime, xi, sim::FaultKind::Motor}, {4, kFaultTime, xi, sim::FaultKind::Motor}};
    EXPECT_EQ(s.run(100).diagnosis().confirmed, (RotorSet{1} << 2) | (RotorSet{1} << 4)) << "xi " << xi;
  }
}

// First-order motors with a rate limit (500 rad/s^2, so that a step spans
// several samples): commanded steps of every rotor (hover to 1.6 x and to
// 0.5 x hover thrust and back) are followed by the detector's own copy of the
// motor model, so no alarm; the speed of the raw command would raise one.
TEST(RpmDetector, NoAlarmDuringACommandedStepWithFirstOrderMotors) {
  const Airframe af = hamr::test::reference_octorotor();
  const int n = af.rotor_count();
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    sim::MotorBank plant(af, 500.0);
    sim::EscTelemetry esc(n, kEsc, seed);
    RpmDetector det(af, {}, noise(), kT, &plant);
    RpmDetector without(af, {}, noise(), kT);  // the command's speed, no motor model
    const Eigen::VectorXd hover = hover_commands(af);
    Eigen::VectorXd u = hover, measured(n);
    for (int k = 0; k < 100; ++k) {
      if (k > 0) {  // the plant over [t_{k-1}, t_k] with u_{k-1}
        plant.command(u);
        plant.finish(kT);
        esc.measure(plant.speeds(), measured);
      } else {
        measured.setZero();
      }
      det.step(k * kT, measured, u);
      without.step(k * kT, measured, u);
      u = (k >= 20 && k < 40) ? Eigen::VectorXd(1.6 * hover)
                              : (k >= 60 && k < 80 ? Eigen::VectorXd(0.5 * hover) : hover);
    }
    EXPECT_FALSE(det.diagnosis().first_declaration) << "seed " << seed;
    EXPECT_TRUE(without.diagnosis().first_declaration) << "seed " << seed;  // the step is fast enough to matter
  }
}

TEST(RpmDetector, RotorCommandedToZeroIsNotTested) {
  const Airframe af = hamr::test::reference_octorotor();
  RpmDetector det(af, {}, noise(), kT);
  Eigen::VectorXd u = hover_commands(af);
  u(3) = 0.0;
  Eigen::VectorXd measured(8);
  for (int i = 0; i < 8; ++i) measured(i) = std::sqrt(u(i) / af.rotors[i].k_b);
  for (int k = 0; k < 20; ++k) det.step(k * kT, measured, u);
  EXPECT_EQ(det.diagnosis().declared, 0u);
  EXPECT_EQ(det.ratios()(3), 1.0);
}

TEST(RpmDetector, RejectsBadInput) {
  const Airframe af = hamr::test::reference_octorotor();
  const auto bad = [&](auto edit) {
    RpmDetectorParameters p;
    edit(p);
    EXPECT_THROW(validate(p, kT), std::invalid_argument);
    EXPECT_THROW(RpmDetector(af, p, noise(), kT), std::invalid_argument);
  };
  bad([](RpmDetectorParameters& p) { p.false_alarm_rate = 0.0; });
  bad([](RpmDetectorParameters& p) { p.false_alarm_rate = 1e9; });
  bad([](RpmDetectorParameters& p) { p.confirmation_samples = 0; });
  bad([](RpmDetectorParameters& p) { p.revision_time = -1.0; });
  bad([](RpmDetectorParameters& p) { p.min_speed = 1.0; });
  EXPECT_THROW(RpmDetector(af, {}, {0.0, 7}, kT), std::invalid_argument);
  EXPECT_THROW(RpmDetector(af, {}, {0.6, 7}, kT), std::invalid_argument);
  EXPECT_THROW(RpmDetector(af, {}, noise(), 0.0), std::invalid_argument);
  RpmDetector det(af, {}, noise(), kT);
  EXPECT_THROW(det.step(0.0, Eigen::VectorXd::Ones(7), Eigen::VectorXd::Ones(8)), std::invalid_argument);
}

TEST(RpmDetector, StepDoesNotAllocate) {
  if (!hamr::test::malloc_counting_supported()) GTEST_SKIP() << "allocation counting unavailable";
  const Airframe af = hamr::test::reference_octorotor();
  sim::MotorBank motors(af);
  RpmDetector det(af, {}, noise(), kT, &motors);
  const Eigen::VectorXd u = hover_commands(af);
  Eigen::VectorXd measured(8);
  for (int i = 0; i < 8; ++i) measured(i) = std::sqrt(u(i) / af.rotors[i].k_b);
  measured(2) = 0.0;  // a stopped motor: the declaration path too
  det.step(0.0, measured, u);
  const hamr::test::MallocCounter counter;
  for (int k = 1; k < 40; ++k) det.step(k * kT, measured, u);
  EXPECT_EQ(counter.count(), 0);
  EXPECT_EQ(det.diagnosis().confirmed, RotorSet{1} << 2);
}

}  // namespace
}  // namespace hamr::estimation::rpm_test
