// Tests of the paper's mission path (Section 7.1: 3000 m^2 cornfield at 10 m
// along a grid path back to the start; t_f = 684 s, Table 3;
// docs/prognostics.md "The path").

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "hamr/mission/lawnmower.hpp"

namespace hamr::mission {
namespace {

using sim::Reference;
using sim::Segment;
using sim::Trajectory;

constexpr double kFieldPi = std::numbers::pi;

double wrap_yaw(double a) { return std::remainder(a, 2.0 * kFieldPi); }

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
  EXPECT_NEAR(wrap_yaw(rf.yaw - spec.start_yaw), 0.0, 1e-12);  // yaw back
  EXPECT_NE(rf.yaw, r0.yaw);                                   // ... unwrapped, not reset
}

// Samples of the mission at 1 ms.
std::vector<std::pair<double, Reference>> sample_path(const Trajectory& T, double dt) {
  std::vector<std::pair<double, Reference>> out;
  const int N = static_cast<int>(std::ceil(T.duration() / dt));
  out.reserve(static_cast<std::size_t>(N) + 1);
  for (int k = 0; k <= N; ++k) out.emplace_back(k * dt, T.at(k * dt));
  return out;
}

TEST_F(Lawnmower, ContinuousPositionVelocityAndYawWithinLimits) {
  const double dt = 1e-3, eps = 1e-9;
  const auto S = sample_path(T, dt);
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
  EXPECT_GE(yaw_max - yaw_min, kFieldPi);  // the orientation changes along the path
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
  const auto S = sample_path(T, 1e-2);
  int horizontal = 0;
  for (const auto& [t, r] : S) {
    if (r.velocity.head<2>().norm() > 1e-9) {
      ++horizontal;
      ASSERT_NEAR(r.position.z(), spec.altitude, 1e-12) << "t = " << t;
      ASSERT_NEAR(r.velocity.z(), 0.0, 1e-15) << "t = " << t;
      ASSERT_NEAR(wrap_yaw(std::atan2(r.velocity.y(), r.velocity.x()) - r.yaw), 0.0, 1e-9) << "t = " << t;
      ASSERT_EQ(r.yaw_rate, 0.0) << "turns happen in place, t = " << t;
    }
  }
  EXPECT_GT(horizontal, static_cast<int>(S.size()) / 2);
}

// The field 60 m x 50 m = 3000 m^2: the flown grid spans it, and every point
// of it lies within half a lane spacing of the path at altitude.
TEST_F(Lawnmower, CoversTheField3000SquareMetres) {
  const auto S = sample_path(T, 5e-2);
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
      EXPECT_LE(std::abs(s.yaw_to - s.yaw_from), kFieldPi + 1e-12);  // the short way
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
  EXPECT_NEAR(wrap_yaw(T5.end_yaw()), 0.0, 1e-12);
  // A longer mission flies slower.
  s = spec;
  s.total_duration = 900.0;
  EXPECT_LT(lawnmower_cruise_speed(s), V);
}

// ---- Corners (Section 7.1: the reference generates the transitions) ---------

/// The reference spec with other corners.
LawnmowerSpec with_corners(LawnmowerCorners c, CornerYaw y = CornerYaw::Turn, double corner_time = 0.0) {
  LawnmowerSpec s;
  s.corners = c;
  s.corner_yaw = y;
  s.corner_time = corner_time;
  return s;
}

/// Times (at a 1 ms sample) where the horizontal velocity reference changes
/// by more than `jump` from one sample to the next.
std::vector<double> velocity_jumps(const Trajectory& T, double jump) {
  std::vector<double> out;
  const auto S = sample_path(T, 1e-3);
  for (std::size_t k = 1; k < S.size(); ++k) {
    if ((S[k].second.velocity - S[k - 1].second.velocity).head<2>().norm() > jump) out.push_back(S[k].first);
  }
  return out;
}

// Step corners: the legs are flown at the one constant speed V (solved for
// t_f = 684 s), the velocity reference steps to V and back to 0 at every
// leg's ends (12 legs: 6 lanes, 5 lane changes, the return), and the yaw
// turns in place at the corners, the nose along the path on every leg.
TEST(LawnmowerCorners, StepLegsAtConstantSpeedTurnInPlace) {
  const LawnmowerSpec s = with_corners(LawnmowerCorners::Step);
  const Trajectory T = lawnmower(s);
  const double V = lawnmower_cruise_speed(s);
  EXPECT_NEAR(T.duration(), 684.0, 1e-6);
  // No time is lost in ramps: the same path at a lower speed than the smooth one.
  EXPECT_LT(V, lawnmower_cruise_speed(LawnmowerSpec{}));
  int moving = 0;
  for (const auto& [t, r] : sample_path(T, 1e-2)) {
    const double speed = r.velocity.head<2>().norm();
    if (speed == 0.0) continue;
    ++moving;
    ASSERT_NEAR(speed, V, 1e-12) << "t = " << t;
    ASSERT_NEAR(wrap_yaw(std::atan2(r.velocity.y(), r.velocity.x()) - r.yaw), 0.0, 1e-9) << "t = " << t;
    ASSERT_EQ(r.yaw_rate, 0.0) << "turns happen in place, t = " << t;
  }
  EXPECT_GT(moving, 30000);
  const std::vector<double> jumps = velocity_jumps(T, 0.99 * V);
  EXPECT_EQ(jumps.size(), 24u);  // a step up and a step down per leg
}

// Ramp corners: the same legs, the velocity ramping in corner_time (no jump
// larger than V dt / corner_time between 1 ms samples). Each of the 12 legs
// takes corner_time longer than at the same speed with steps, so the solved
// speed is L / (L / V_step - 12 corner_time), L = 6 x 60 + 5 x 10 + 50 m.
TEST(LawnmowerCorners, RampChangesTheVelocityWithinTheCornerTime) {
  const double Tc = 0.005;
  const LawnmowerSpec s = with_corners(LawnmowerCorners::Ramp, CornerYaw::Turn, Tc);
  const Trajectory T = lawnmower(s);
  const double V = lawnmower_cruise_speed(s);
  EXPECT_NEAR(T.duration(), 684.0, 1e-6);
  const double V_step = lawnmower_cruise_speed(with_corners(LawnmowerCorners::Step)), L = 460.0;
  EXPECT_NEAR(V, L / (L / V_step - 12 * Tc), 1e-9 * V);
  EXPECT_TRUE(velocity_jumps(T, V * 1e-3 / Tc * (1.0 + 1e-9)).empty());
  EXPECT_FALSE(velocity_jumps(T, 0.1 * V).empty());  // ... but it does change within a few samples
}

// corner_yaw: step: the legs meet without stopping; at each corner the
// velocity reference turns from one leg's direction to the next at once and
// the yaw reference steps with it, so the nose follows the path everywhere.
TEST(LawnmowerCorners, YawStepsWithTheVelocity) {
  const LawnmowerSpec s = with_corners(LawnmowerCorners::Step, CornerYaw::Step);
  const Trajectory T = lawnmower(s);
  const double V = lawnmower_cruise_speed(s);
  EXPECT_NEAR(T.duration(), 684.0, 1e-6);
  double first = -1.0, last = -1.0;
  for (const auto& [t, r] : sample_path(T, 1e-2)) {
    const double speed = r.velocity.head<2>().norm();
    if (speed == 0.0) continue;
    if (first < 0.0) first = t;
    last = t;
    ASSERT_NEAR(speed, V, 1e-12) << "t = " << t;
    ASSERT_NEAR(wrap_yaw(std::atan2(r.velocity.y(), r.velocity.x()) - r.yaw), 0.0, 1e-9) << "t = " << t;
  }
  // Between the first leg's start and the return's end it never stops.
  for (const auto& [t, r] : sample_path(T, 1e-2)) {
    if (t > first && t < last) {
      ASSERT_GT(r.velocity.head<2>().norm(), 0.0) << "t = " << t;
    }
  }
  for (const Segment& seg : T.segments()) {
    if (seg.kind == Segment::Kind::Turn) {
      EXPECT_EQ(seg.duration, 0.0);  // the yaw steps
      EXPECT_NEAR(std::abs(seg.yaw_to - seg.yaw_from), kFieldPi / 2, 1e-12);
    }
  }
}

TEST(LawnmowerCorners, InvalidCornerSpecsThrow) {
  EXPECT_THROW(lawnmower(with_corners(LawnmowerCorners::Ramp)), std::invalid_argument);  // no corner_time
  EXPECT_THROW(lawnmower(with_corners(LawnmowerCorners::Step, CornerYaw::Turn, 0.005)), std::invalid_argument);
  EXPECT_THROW(lawnmower(with_corners(LawnmowerCorners::Smooth, CornerYaw::Step)), std::invalid_argument);
  EXPECT_THROW(lawnmower(with_corners(LawnmowerCorners::Ramp, CornerYaw::Turn, std::nan(""))), std::invalid_argument);
  EXPECT_STREQ(to_string(LawnmowerCorners::Ramp), "ramp");
  EXPECT_STREQ(to_string(CornerYaw::Step), "step");
}

}  // namespace
}  // namespace hamr::mission
