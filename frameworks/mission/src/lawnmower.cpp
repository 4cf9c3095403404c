#include "hamr/mission/lawnmower.hpp"

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>

namespace hamr::mission {
namespace {

constexpr double kLawnmowerPi = std::numbers::pi;

bool spec_positive(double v) { return std::isfinite(v) && v > 0.0; }
bool spec_non_negative(double v) { return std::isfinite(v) && v >= 0.0; }

void validate(const LawnmowerSpec& s) {
  const auto require = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("LawnmowerSpec: ") + what);
  };
  require(spec_positive(s.length), "length must be positive and finite");
  require(spec_non_negative(s.width), "width must be finite and >= 0");
  require(spec_positive(s.lane_spacing), "lane_spacing must be positive and finite");
  require(spec_positive(s.altitude), "altitude must be positive and finite");
  require(s.start.allFinite(), "start must be finite");
  require(std::isfinite(s.start_yaw), "start_yaw must be finite");
  require(spec_positive(s.total_duration), "total_duration must be positive and finite");
  require(spec_positive(s.max_accel), "max_accel must be positive and finite");
  require(spec_positive(s.max_speed), "max_speed must be positive and finite");
  require(spec_positive(s.climb_speed), "climb_speed must be positive and finite");
  require(spec_positive(s.yaw_rate), "yaw_rate must be positive and finite");
  require(spec_positive(s.yaw_accel), "yaw_accel must be positive and finite");
  require(spec_non_negative(s.hold), "hold must be finite and >= 0");
  require(s.width / s.lane_spacing <= 1e5, "too many lanes");
  require(s.corners == LawnmowerCorners::Smooth || s.corners == LawnmowerCorners::Step ||
              s.corners == LawnmowerCorners::Ramp,
          "unknown corners");
  if (s.corners == LawnmowerCorners::Ramp) {
    require(spec_positive(s.corner_time), "corner_time must be positive and finite for ramp corners");
  } else {
    require(s.corner_time == 0.0, "corner_time is used by ramp corners only");
  }
  require(s.corner_yaw == CornerYaw::Turn || s.corner_yaw == CornerYaw::Step, "unknown corner_yaw");
  require(s.corner_yaw == CornerYaw::Turn || s.corners != LawnmowerCorners::Smooth,
          "a yaw step needs step or ramp corners (smooth corners turn in place)");
}

sim::Trajectory build_lawnmower(const LawnmowerSpec& s, double V) {
  const int lanes = s.width == 0.0 ? 1 : static_cast<int>(std::ceil(s.width / s.lane_spacing * (1.0 - 1e-12))) + 1;
  const double dy = lanes > 1 ? s.width / (lanes - 1) : 0.0;
  const double z = s.start.z() + s.altitude;
  const double x0 = s.start.x(), y0 = s.start.y();

  sim::Trajectory T(s.start, s.start_yaw);
  const bool smooth = s.corners == LawnmowerCorners::Smooth;
  const bool yaw_steps = s.corner_yaw == CornerYaw::Step;
  const double Tc = s.corners == LawnmowerCorners::Ramp ? s.corner_time : 0.0;
  // A corner: the yaw changes to `heading` the short way, in place.
  const auto turn = [&](double heading) {
    const double before = T.end_yaw();
    if (yaw_steps) {
      T.turn_within(sim::shortest_yaw_target(before, heading), Tc);
    } else {
      T.turn_toward(heading, s.yaw_rate, s.yaw_accel);
      if (T.end_yaw() != before) T.hold(s.hold);
    }
  };
  const auto leg = [&](const Eigen::Vector3d& to) {
    if (smooth) {
      T.move_to(to, V, s.max_accel);
    } else {
      T.move_at(to, V, Tc);
    }
  };
  T.climb_to(z, s.climb_speed, s.max_accel);
  T.hold(s.hold);
  for (int k = 0; k < lanes; ++k) {
    const bool forward = k % 2 == 0;
    const double y = y0 + k * dy;
    turn(forward ? 0.0 : kLawnmowerPi);
    leg(Eigen::Vector3d(forward ? x0 + s.length : x0, y, z));
    if (k + 1 < lanes) {
      turn(kLawnmowerPi / 2.0);
      leg(Eigen::Vector3d(T.end_position().x(), y + dy, z));
    }
  }
  // Return to the point above the start.
  const Eigen::Vector3d home(x0, y0, z);
  const Eigen::Vector3d back = home - T.end_position();
  if (back.norm() > 0.0) {
    turn(std::atan2(back.y(), back.x()));
    leg(home);
  }
  turn(s.start_yaw);
  if (yaw_steps) T.hold(s.hold);  // settle before the descent (a turn has held already)
  T.climb_to(s.start.z(), s.climb_speed, s.max_accel);
  return T;
}

}  // namespace

double lawnmower_cruise_speed(const LawnmowerSpec& spec) {
  validate(spec);
  const double fastest = build_lawnmower(spec, spec.max_speed).duration();
  if (fastest > spec.total_duration) {
    std::ostringstream os;
    os << "lawnmower: total duration " << spec.total_duration << " s is infeasible: the path takes at least " << fastest
       << " s at max_speed = " << spec.max_speed << " m/s";
    throw std::invalid_argument(os.str());
  }
  // The duration is continuous and non-increasing in V (strictly decreasing
  // while any leg reaches its cruise speed) and unbounded as V -> 0: bisect.
  double lo = spec.max_speed * 1e-9, hi = spec.max_speed;
  if (build_lawnmower(spec, lo).duration() < spec.total_duration) {
    throw std::invalid_argument("lawnmower: total duration is too long for the path");
  }
  for (int it = 0; it < 200 && hi - lo > 1e-15 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    (build_lawnmower(spec, mid).duration() > spec.total_duration ? lo : hi) = mid;
  }
  return hi;
}

sim::Trajectory lawnmower(const LawnmowerSpec& spec) { return build_lawnmower(spec, lawnmower_cruise_speed(spec)); }

}  // namespace hamr::mission
