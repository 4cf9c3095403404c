// Tests of the ESC speed telemetry (esc_telemetry.hpp) and of the faults'
// speed factor (faults.hpp) it reads.

#include "hamr/sim/esc_telemetry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "hamr/sim/faults.hpp"

namespace hamr::sim {
namespace {

TEST(EscTelemetry, DShotQuantisationWithinItsBound) {
  const int pp = 7;
  const double omega_max = 1500.0;
  const double bound = relative_resolution(omega_max, pp);
  double worst = 0.0;
  for (double w = 50.0; w <= omega_max; w += 0.37) {
    const double q = dshot_speed(w, pp);
    ASSERT_GT(q, 0.0) << w;
    worst = std::max(worst, std::abs(q / w - 1.0));
  }
  EXPECT_LE(worst, bound);
  EXPECT_GT(worst, 0.5 * bound);  // the bound is not loose by more than 2
  // A period the 9-bit mantissa holds exactly decodes exactly: P = 500 us.
  const double w500 = 2.0 * std::numbers::pi * 1e6 / (pp * 500.0);
  EXPECT_NEAR(dshot_speed(w500, pp), w500, 1e-9 * w500);
  EXPECT_EQ(dshot_speed(0.0, pp), 0.0);
  EXPECT_EQ(dshot_speed(0.5, pp), 0.0);  // beyond the longest period: stopped
}

TEST(EscTelemetry, SeededNoiseOfTheStatedLevel) {
  EscTelemetryParameters p;
  p.quantise = false;
  EscTelemetry a(8, p, 3), b(8, p, 3), c(8, p, 4);
  const Eigen::VectorXd w = Eigen::VectorXd::Constant(8, 600.0);
  Eigen::VectorXd ya(8), yb(8), yc(8);
  double sum_sq = 0.0;
  bool differ = false;
  const int samples = 2000;
  for (int k = 0; k < samples; ++k) {
    a.measure(w, ya);
    b.measure(w, yb);
    c.measure(w, yc);
    ASSERT_EQ(ya, yb);
    differ = differ || ya != yc;
    sum_sq += ((ya.array() / 600.0) - 1.0).square().sum();
  }
  EXPECT_TRUE(differ);
  EXPECT_NEAR(std::sqrt(sum_sq / (8.0 * samples)), p.relative_noise, 0.05 * p.relative_noise);
  Eigen::VectorXd wrong(7);
  EXPECT_THROW(a.measure(w, wrong), std::invalid_argument);
  p.pole_pairs = 0;
  EXPECT_THROW(EscTelemetry(8, p, 1), std::invalid_argument);
  p.pole_pairs = 7;
  p.relative_noise = -0.1;
  EXPECT_THROW(EscTelemetry(8, p, 1), std::invalid_argument);
}

TEST(Faults, SpeedFactorByKind) {
  const FaultInjector inj(
      4, {{0, 1.0, 0.25, FaultKind::Motor}, {1, 1.0, 0.25, FaultKind::Propeller}, {2, 2.0, 0.0, FaultKind::Motor}});
  Eigen::VectorXd f, xi;
  inj.speed_factor(0.5, f);
  EXPECT_EQ(f, Eigen::VectorXd::Ones(4));
  inj.speed_factor(1.5, f);
  inj.true_effectiveness(1.5, xi);
  EXPECT_DOUBLE_EQ(f(0), 0.5);
  EXPECT_DOUBLE_EQ(f(1), 1.0);
  EXPECT_DOUBLE_EQ(xi(0), xi(1));  // the same thrust for both kinds
  inj.speed_factor(2.0, f);
  EXPECT_EQ(f(2), 0.0);
  EXPECT_EQ(f(3), 1.0);
  EXPECT_EQ(value_of(kFaultKindNames, "propeller"), FaultKind::Propeller);
  EXPECT_EQ(std::string(to_string(FaultKind::Motor)), "motor");
  EXPECT_FALSE(value_of(kFaultKindNames, "blade"));
}

}  // namespace
}  // namespace hamr::sim
