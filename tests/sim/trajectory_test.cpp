// Tests of the generic reference trajectory: profiles and segments.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "hamr/sim/trajectory.hpp"

namespace hamr::sim {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(RateProfile, CosineReachesDistanceWithBoundedRateAndAcceleration) {
  for (double D : {0.3, 10.0, 60.0}) {  // 0.3 m never reaches the cruise rate
    const RateProfile p = RateProfile::cosine(D, 1.2, 0.5);
    EXPECT_NEAR(p.position(p.duration), D, 1e-12);
    EXPECT_EQ(p.position(p.duration + 5.0), D);
    EXPECT_EQ(p.rate(0.0), 0.0);
    EXPECT_EQ(p.rate(p.duration), 0.0);
    const int N = 20000;
    const double dt = p.duration / N;
    double integral = 0.0, max_a = 0.0, max_v = 0.0;
    for (int k = 0; k < N; ++k) {
      const double t = (k + 0.5) * dt;
      integral += p.rate(t) * dt;  // midpoint rule of s_dot
      max_v = std::max(max_v, p.rate(t));
      max_a = std::max(max_a, std::abs(p.acceleration(t)));
      // The rate is the derivative of the position, the acceleration that of the rate.
      const double e = 1e-6;
      EXPECT_NEAR((p.position(t + e) - p.position(t - e)) / (2 * e), p.rate(t), 1e-6);
      EXPECT_NEAR((p.rate(t + e) - p.rate(t - e)) / (2 * e), p.acceleration(t), 1e-5);
    }
    EXPECT_NEAR(integral, D, 1e-6 * D);
    EXPECT_LE(max_v, 1.2 + 1e-12);
    EXPECT_LE(max_a, 0.5 + 1e-12);
    EXPECT_GT(max_a, 0.5 * 0.999);  // the acceleration limit is used
    if (D > kPi * 1.2 * 1.2 / (2 * 0.5)) {
      EXPECT_DOUBLE_EQ(p.peak_rate, 1.2);
    } else {
      EXPECT_LT(p.peak_rate, 1.2);
    }
  }
  EXPECT_THROW(RateProfile::cosine(-1.0, 1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(RateProfile::cosine(1.0, 0.0, 1.0), std::invalid_argument);
}

// The trapezoid: ramps of T_r at acceleration V / T_r, the cruise rate V in
// between; s is the integral of s_dot, s_dot that of s_ddot; the short
// distance that never reaches V keeps the acceleration.
TEST(RateProfile, LinearRampsReachDistanceAtConstantRate) {
  const double V = 0.9, Tr = 0.004;
  for (double D : {1e-4, 10.0, 60.0}) {  // 0.1 mm < V T_r = 3.6 mm: a triangle
    SCOPED_TRACE(D);
    const RateProfile p = RateProfile::linear(D, V, Tr);
    EXPECT_EQ(p.shape, RateProfile::Shape::Linear);
    EXPECT_NEAR(p.position(p.duration), D, 1e-12);
    const int N = 200000;
    const double dt = p.duration / N;
    double integral = 0.0, max_a = 0.0;
    for (int k = 0; k < N; ++k) {
      const double t = (k + 0.5) * dt;
      integral += p.rate(t) * dt;
      max_a = std::max(max_a, std::abs(p.acceleration(t)));
      ASSERT_LE(p.rate(t), V + 1e-12);
    }
    EXPECT_NEAR(integral, D, 1e-6 * D);
    EXPECT_NEAR(max_a, V / Tr, 1e-9 * V / Tr);
    if (D > V * Tr) {
      EXPECT_EQ(p.peak_rate, V);
      EXPECT_NEAR(p.duration, D / V + Tr, 1e-12);
      EXPECT_EQ(p.rate(p.duration / 2), V);
      EXPECT_NEAR(p.position(p.duration / 2), D / 2, 1e-12);
    } else {
      EXPECT_LT(p.peak_rate, V);
      EXPECT_NEAR(p.peak_rate, std::sqrt(D * V / Tr), 1e-15);
    }
  }
  EXPECT_THROW(RateProfile::linear(1.0, 0.0, 0.01), std::invalid_argument);
  EXPECT_THROW(RateProfile::linear(1.0, 1.0, -0.01), std::invalid_argument);
  EXPECT_THROW(RateProfile::step(std::nan("")), std::invalid_argument);
}

// T_r = 0: constant rate on [0, T) (right-continuous), position linear; the
// rate steps from 0 and back at the ends. A Step profile jumps at t = 0.
TEST(RateProfile, ZeroRampStepsTheRateAndStepJumpsTheCoordinate) {
  const RateProfile p = RateProfile::linear(12.0, 0.8, 0.0);
  EXPECT_EQ(p.duration, 15.0);
  EXPECT_EQ(p.rate(0.0), 0.8);
  EXPECT_EQ(p.rate(14.999), 0.8);
  EXPECT_EQ(p.rate(15.0), 0.0);
  EXPECT_EQ(p.rate(-1e-9), 0.0);
  EXPECT_EQ(p.acceleration(7.0), 0.0);
  for (double t : {0.0, 3.0, 7.5, 15.0}) EXPECT_NEAR(p.position(t), 0.8 * t, 1e-12);
  const RateProfile j = RateProfile::step(1.5);
  EXPECT_EQ(j.duration, 0.0);
  EXPECT_EQ(j.position(-1e-9), 0.0);
  EXPECT_EQ(j.position(0.0), 1.5);
  EXPECT_EQ(j.rate(0.0), 0.0);
}

// Constant-speed legs meeting at a corner: the velocity and the yaw reference
// change at the corner, the reference is right-continuous there (the new
// leg's values), and the position is continuous.
TEST(Trajectory, CornerStepsVelocityAndYaw) {
  Trajectory T(Eigen::Vector3d(0, 0, 10), 0.0);
  T.move_at(Eigen::Vector3d(10, 0, 10), 2.0, 0.0);
  T.turn_within(kPi / 2, 0.0);
  T.move_at(Eigen::Vector3d(10, 6, 10), 2.0, 0.0);
  ASSERT_EQ(T.segments().size(), 3u);
  EXPECT_EQ(T.segments()[1].kind, Segment::Kind::Turn);
  EXPECT_EQ(T.segments()[1].duration, 0.0);
  EXPECT_DOUBLE_EQ(T.duration(), 8.0);
  const Reference start = T.at(0.0), before = T.at(5.0 - 1e-9), corner = T.at(5.0), after = T.at(5.0 + 1e-9);
  EXPECT_EQ(start.velocity, Eigen::Vector3d(2, 0, 0));  // right-continuous at t = 0 too
  EXPECT_EQ(before.velocity, Eigen::Vector3d(2, 0, 0));
  EXPECT_EQ(before.yaw, 0.0);
  EXPECT_EQ(corner.velocity, Eigen::Vector3d(0, 2, 0));
  EXPECT_EQ(corner.yaw, kPi / 2);
  EXPECT_EQ(after.yaw, kPi / 2);
  EXPECT_LT((before.position - Eigen::Vector3d(10, 0, 10)).norm(), 1e-8);
  EXPECT_LT((corner.position - Eigen::Vector3d(10, 0, 10)).norm(), 1e-12);
  EXPECT_EQ(T.at(8.0).velocity, Eigen::Vector3d::Zero());  // at rest after the end
  EXPECT_EQ(T.max_yaw_rate(), 0.0);                        // a step has no finite rate
  EXPECT_EQ(T.max_speed(), 2.0);
  EXPECT_THROW(T.turn_within(1.0, -1.0), std::invalid_argument);
  EXPECT_THROW(T.move_at(Eigen::Vector3d(0, 0, 0), 0.0, 0.0), std::invalid_argument);
}

// A ramped corner: the yaw goes linearly to the new heading within the
// transition time, the velocity ramps down and up within T_r each.
TEST(Trajectory, CornerRampsWithinTheTransitionTime) {
  const double Tr = 0.005;
  Trajectory T(Eigen::Vector3d(0, 0, 10), 0.0);
  T.move_at(Eigen::Vector3d(10, 0, 10), 2.0, Tr);
  const double t_corner = T.duration();
  T.turn_within(kPi / 2, Tr);
  T.move_at(Eigen::Vector3d(10, 6, 10), 2.0, Tr);
  EXPECT_NEAR(t_corner, 5.0 + Tr, 1e-12);
  EXPECT_NEAR(T.duration(), 8.0 + 3 * Tr, 1e-12);
  const Reference mid_turn = T.at(t_corner + Tr / 2);
  EXPECT_NEAR(mid_turn.yaw, kPi / 4, 1e-12);
  EXPECT_NEAR(mid_turn.yaw_rate, (kPi / 2) / Tr, 1e-9);
  EXPECT_EQ(mid_turn.velocity, Eigen::Vector3d::Zero());
  EXPECT_NEAR(T.at(t_corner - Tr / 2).velocity.x(), 1.0, 1e-9);  // halfway down the ramp
  EXPECT_NEAR(T.at(t_corner + Tr + Tr / 2).velocity.y(), 1.0, 1e-9);
  EXPECT_NEAR(T.at(t_corner + 2 * Tr).velocity.y(), 2.0, 1e-12);
}

TEST(Trajectory, ShortestYawTarget) {
  EXPECT_NEAR(shortest_yaw_target(kPi, -kPi / 2), 3 * kPi / 2, 1e-15);
  EXPECT_NEAR(shortest_yaw_target(3 * kPi / 2, 0.0), 2 * kPi, 1e-15);
  EXPECT_NEAR(shortest_yaw_target(0.1, -0.1), -0.1, 1e-15);
  EXPECT_NEAR(shortest_yaw_target(0.0, kPi), kPi, 1e-15);  // reversal: +pi
  EXPECT_NEAR(shortest_yaw_target(4 * kPi + 0.2, 0.0), 4 * kPi, 1e-14);
}

TEST(Trajectory, SegmentsAreContiguousAndHoldEnds) {
  Trajectory T(Eigen::Vector3d(1, 2, 0), 0.5);
  T.hold(2.0);
  T.climb_to(5.0, 1.0, 0.5);
  T.turn_to(-1.0, 0.3, 0.3);
  T.move_to(Eigen::Vector3d(10, 2, 5), 2.0, 0.5);
  T.move_to(Eigen::Vector3d(10, 2, 5), 2.0, 0.5);  // zero length: not added
  T.hold(0.0);                                     // not added
  ASSERT_EQ(T.segments().size(), 4u);
  EXPECT_EQ(T.segments()[1].kind, Segment::Kind::Climb);
  EXPECT_EQ(T.segments()[2].kind, Segment::Kind::Turn);
  EXPECT_EQ(T.segments()[3].kind, Segment::Kind::Move);
  double t = 0.0;
  for (const Segment& s : T.segments()) {
    EXPECT_DOUBLE_EQ(s.start_time, t);
    t += s.duration;
  }
  EXPECT_DOUBLE_EQ(T.duration(), t);
  const Reference before = T.at(-3.0), after = T.at(T.duration() + 100.0);
  EXPECT_EQ(before.position, Eigen::Vector3d(1, 2, 0));
  EXPECT_EQ(before.yaw, 0.5);
  EXPECT_EQ(after.position, Eigen::Vector3d(10, 2, 5));
  EXPECT_EQ(after.yaw, -1.0);
  EXPECT_EQ(after.velocity, Eigen::Vector3d::Zero());
  EXPECT_EQ(after.yaw_rate, 0.0);
  EXPECT_THROW(T.at(std::nan("")), std::invalid_argument);
  EXPECT_THROW(T.hold(-1.0), std::invalid_argument);
  EXPECT_THROW(T.move_to(Eigen::Vector3d(0, 0, 0), 0.0, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace hamr::sim
