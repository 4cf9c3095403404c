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

TEST(SmoothProfile, ReachesDistanceWithBoundedRateAndAcceleration) {
  for (double D : {0.3, 10.0, 60.0}) {  // 0.3 m never reaches the cruise rate
    const SmoothProfile p = SmoothProfile::plan(D, 1.2, 0.5);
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
  EXPECT_THROW(SmoothProfile::plan(-1.0, 1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(SmoothProfile::plan(1.0, 0.0, 1.0), std::invalid_argument);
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
