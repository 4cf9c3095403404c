// Tests of the reference trajectory and the paper's mission path (Section 7.1:
// 3000 m^2 cornfield at 10 m along a grid path back to the start; t_f = 684 s,
// Table 3; NOTES.md "The trajectory").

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

double wrap(double a) { return std::remainder(a, 2.0 * kPi); }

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

class Lawnmower : public ::testing::Test {
 protected:
  LawnmowerSpec spec;  // defaults: the paper's cornfield
  Trajectory T = lawnmower(spec);
  double V = lawnmower_cruise_speed(spec);
};

TEST_F(Lawnmower, TotalDurationIsMissionTime_Table3) {
  EXPECT_NEAR(T.duration(), 684.0, 1e-6);
  EXPECT_GT(V, 0.0);
  EXPECT_LE(V, spec.max_speed);
}

TEST_F(Lawnmower, StartsAndEndsAtTheStartOnTheGround) {
  const Reference r0 = T.at(0.0), rf = T.at(T.duration()), rlate = T.at(T.duration() + 50.0);
  EXPECT_EQ(r0.position, Eigen::Vector3d::Zero());
  EXPECT_LT(rf.position.norm(), 1e-12);
  EXPECT_LT(rlate.position.norm(), 1e-12);
  EXPECT_EQ(rf.velocity, Eigen::Vector3d::Zero());
  EXPECT_NEAR(wrap(rf.yaw - spec.start_yaw), 0.0, 1e-12);  // yaw back
  EXPECT_NE(rf.yaw, r0.yaw);                                 // ... unwrapped, not reset
}

// Samples of the mission at 1 ms.
std::vector<std::pair<double, Reference>> sample(const Trajectory& T, double dt) {
  std::vector<std::pair<double, Reference>> out;
  const int N = static_cast<int>(std::ceil(T.duration() / dt));
  out.reserve(static_cast<std::size_t>(N) + 1);
  for (int k = 0; k <= N; ++k) out.emplace_back(k * dt, T.at(k * dt));
  return out;
}

TEST_F(Lawnmower, ContinuousPositionVelocityAndYawWithinLimits) {
  const double dt = 1e-3, eps = 1e-9;
  const auto S = sample(T, dt);
  const double vmax = std::max(V, spec.climb_speed);
  double yaw_min = 0.0, yaw_max = 0.0;
  for (std::size_t k = 1; k < S.size(); ++k) {
    const Reference &a = S[k - 1].second, &b = S[k].second;
    ASSERT_LE((b.position - a.position).norm(), vmax * dt + eps) << "t = " << S[k].first;
    ASSERT_LE((b.velocity - a.velocity).norm(), spec.max_accel * dt + eps) << "t = " << S[k].first;
    ASSERT_LE(std::abs(b.yaw - a.yaw), spec.yaw_rate * dt + eps) << "t = " << S[k].first;
    ASSERT_LE(std::abs(b.yaw_rate - a.yaw_rate), spec.yaw_accel * dt + eps) << "t = " << S[k].first;
    ASSERT_LE(b.velocity.head<2>().norm(), V + eps);
    ASSERT_LE(std::abs(b.velocity.z()), spec.climb_speed + eps);
    ASSERT_LE(std::abs(b.yaw_rate), spec.yaw_rate + eps);
    yaw_min = std::min(yaw_min, b.yaw);
    yaw_max = std::max(yaw_max, b.yaw);
  }
  EXPECT_GE(yaw_max - yaw_min, kPi);  // the orientation changes along the path
}

TEST_F(Lawnmower, VelocityAndYawRateAreDerivatives) {
  const double e = 1e-5;
  for (double t = 0.0137; t < T.duration(); t += 0.731) {
    const Reference r = T.at(t), p = T.at(t + e), m = T.at(t - e);
    EXPECT_LT(((p.position - m.position) / (2 * e) - r.velocity).norm(), spec.max_accel * e + 1e-8) << t;
    EXPECT_NEAR((p.yaw - m.yaw) / (2 * e), r.yaw_rate, spec.yaw_accel * e + 1e-8) << t;
  }
}

TEST_F(Lawnmower, FliesAtAltitudeWithYawAlongTheDirectionOfTravel) {
  const auto S = sample(T, 1e-2);
  int horizontal = 0;
  for (const auto& [t, r] : S) {
    if (r.velocity.head<2>().norm() > 1e-9) {
      ++horizontal;
      ASSERT_NEAR(r.position.z(), spec.altitude, 1e-12) << "t = " << t;
      ASSERT_NEAR(r.velocity.z(), 0.0, 1e-15) << "t = " << t;
      ASSERT_NEAR(wrap(std::atan2(r.velocity.y(), r.velocity.x()) - r.yaw), 0.0, 1e-9) << "t = " << t;
      ASSERT_EQ(r.yaw_rate, 0.0) << "turns happen in place, t = " << t;
    }
  }
  EXPECT_GT(horizontal, static_cast<int>(S.size()) / 2);
}

// The field 60 m x 50 m = 3000 m^2: the flown grid spans it, and every point
// of it lies within half a lane spacing of the path at altitude.
TEST_F(Lawnmower, CoversTheField3000SquareMetres) {
  const auto S = sample(T, 5e-2);
  std::vector<Eigen::Vector2d> at_altitude;
  Eigen::Vector2d lo(1e9, 1e9), hi(-1e9, -1e9);
  for (const auto& [t, r] : S) {
    if (std::abs(r.position.z() - spec.altitude) < 1e-12) {
      at_altitude.push_back(r.position.head<2>());
      lo = lo.cwiseMin(r.position.head<2>());
      hi = hi.cwiseMax(r.position.head<2>());
    }
  }
  EXPECT_NEAR(lo.x(), 0.0, 1e-12);
  EXPECT_NEAR(lo.y(), 0.0, 1e-12);
  EXPECT_NEAR(hi.x(), 60.0, 1e-9);
  EXPECT_NEAR(hi.y(), 50.0, 1e-9);
  EXPECT_NEAR((hi - lo).prod(), 3000.0, 1e-6);
  double worst = 0.0;
  for (double x = 0.0; x <= 60.0; x += 1.0) {
    for (double y = 0.0; y <= 50.0; y += 1.0) {
      double d = 1e9;
      for (const Eigen::Vector2d& p : at_altitude) d = std::min(d, (p - Eigen::Vector2d(x, y)).norm());
      worst = std::max(worst, d);
    }
  }
  EXPECT_LE(worst, spec.lane_spacing / 2 + 0.05);
}

TEST_F(Lawnmower, LegsAlternateAlongXAndTurnsAreInPlace) {
  int legs = 0, lane_changes = 0;
  double last_leg_dir = 0.0;
  for (const Segment& s : T.segments()) {
    if (s.kind == Segment::Kind::Move) {
      const Eigen::Vector3d d = s.to - s.from;
      if (std::abs(d.y()) < 1e-12 && std::abs(d.z()) < 1e-12) {
        EXPECT_NEAR(std::abs(d.x()), spec.length, 1e-12);
        if (legs > 0) {
          EXPECT_LT(d.x() * last_leg_dir, 0.0) << "legs alternate";
        }
        last_leg_dir = d.x();
        ++legs;
      } else if (std::abs(d.x()) < 1e-12 && d.y() > 0.0) {
        EXPECT_NEAR(d.y(), spec.lane_spacing, 1e-12);
        ++lane_changes;
      }
    }
    if (s.kind == Segment::Kind::Turn) {
      EXPECT_EQ(s.from, s.to);
      EXPECT_LE(std::abs(s.yaw_to - s.yaw_from), kPi + 1e-12);  // the short way
    }
  }
  EXPECT_EQ(legs, 6);  // lanes at y = 0, 10, ..., 50
  EXPECT_EQ(lane_changes, 5);
}

TEST_F(Lawnmower, InfeasibleOrInvalidSpecsThrow) {
  LawnmowerSpec s = spec;
  s.total_duration = 100.0;  // cannot fly 460 m plus climbs and turns in 100 s at <= 5 m/s
  EXPECT_THROW(lawnmower(s), std::invalid_argument);
  s = spec;
  s.lane_spacing = 0.0;
  EXPECT_THROW(lawnmower(s), std::invalid_argument);
  s = spec;
  s.yaw_rate = -0.3;
  EXPECT_THROW(lawnmower(s), std::invalid_argument);
  s = spec;
  s.hold = std::nan("");
  EXPECT_THROW(lawnmower(s), std::invalid_argument);
}

TEST_F(Lawnmower, OddLaneCountReturnsDiagonallyAndOtherTotals) {
  LawnmowerSpec s = spec;
  s.width = 40.0;  // 5 lanes: ends at the far corner
  s.total_duration = 500.0;
  const Trajectory T5 = lawnmower(s);
  EXPECT_NEAR(T5.duration(), 500.0, 1e-6);
  EXPECT_LT(T5.at(T5.duration()).position.norm(), 1e-12);
  EXPECT_NEAR(wrap(T5.end_yaw()), 0.0, 1e-12);
  // A longer mission flies slower.
  s = spec;
  s.total_duration = 900.0;
  EXPECT_LT(lawnmower_cruise_speed(s), V);
}

}  // namespace
}  // namespace hamr::sim
