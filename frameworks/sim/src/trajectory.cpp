#include "hamr/sim/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>

namespace hamr::sim {
namespace {

constexpr double kPi = std::numbers::pi;

void require_finite(double v, const char* what) {
  if (!std::isfinite(v)) throw std::invalid_argument(std::string(what) + " must be finite");
}
void require_positive(double v, const char* what) {
  if (!(std::isfinite(v) && v > 0.0)) throw std::invalid_argument(std::string(what) + " must be positive and finite");
}
void require_non_negative(double v, const char* what) {
  if (!(std::isfinite(v) && v >= 0.0)) throw std::invalid_argument(std::string(what) + " must be finite and >= 0");
}

/// Ramp-up part of the profile: s, s_dot, s_ddot at 0 <= t <= T_a.
struct RampState {
  double s, v, a;
};
RampState ramp(double V, double Ta, double t) {
  const double w = kPi / Ta;
  return {0.5 * V * (t - std::sin(w * t) / w), 0.5 * V * (1.0 - std::cos(w * t)), 0.5 * V * w * std::sin(w * t)};
}

}  // namespace

// ---------------------------------------------------------------- SmoothProfile

SmoothProfile SmoothProfile::plan(double distance, double max_rate, double max_accel) {
  require_non_negative(distance, "SmoothProfile: distance");
  require_positive(max_rate, "SmoothProfile: maximum rate");
  require_positive(max_accel, "SmoothProfile: maximum acceleration");
  SmoothProfile p;
  p.distance = distance;
  if (distance == 0.0) return p;
  // Each ramp covers V T_a / 2 with T_a = pi V / (2 a): both ramps cover pi V^2 / (2 a).
  const double full_ramps = kPi * max_rate * max_rate / (2.0 * max_accel);
  if (distance >= full_ramps) {
    p.peak_rate = max_rate;
    p.ramp_time = kPi * max_rate / (2.0 * max_accel);
    p.duration = p.ramp_time + distance / max_rate;  // 2 T_a + (D - V T_a) / V
  } else {
    p.peak_rate = std::sqrt(2.0 * max_accel * distance / kPi);
    p.ramp_time = kPi * p.peak_rate / (2.0 * max_accel);
    p.duration = 2.0 * p.ramp_time;
  }
  return p;
}

double SmoothProfile::position(double t) const {
  if (duration <= 0.0 || t <= 0.0) return 0.0;
  if (t >= duration) return distance;
  if (t < ramp_time) return ramp(peak_rate, ramp_time, t).s;
  if (t > duration - ramp_time) return distance - ramp(peak_rate, ramp_time, duration - t).s;
  return 0.5 * peak_rate * ramp_time + peak_rate * (t - ramp_time);
}

double SmoothProfile::rate(double t) const {
  if (duration <= 0.0 || t <= 0.0 || t >= duration) return 0.0;
  if (t < ramp_time) return ramp(peak_rate, ramp_time, t).v;
  if (t > duration - ramp_time) return ramp(peak_rate, ramp_time, duration - t).v;
  return peak_rate;
}

double SmoothProfile::acceleration(double t) const {
  if (duration <= 0.0 || t <= 0.0 || t >= duration) return 0.0;
  if (t < ramp_time) return ramp(peak_rate, ramp_time, t).a;
  if (t > duration - ramp_time) return -ramp(peak_rate, ramp_time, duration - t).a;
  return 0.0;
}

// ---------------------------------------------------------------- helpers

const char* to_string(Segment::Kind k) {
  switch (k) {
    case Segment::Kind::Hold: return "hold";
    case Segment::Kind::Move: return "move";
    case Segment::Kind::Climb: return "climb";
    case Segment::Kind::Turn: return "turn";
  }
  return "?";
}

double shortest_yaw_target(double from, double heading) {
  require_finite(from, "shortest_yaw_target: from");
  require_finite(heading, "shortest_yaw_target: heading");
  double d = std::remainder(heading - from, 2.0 * kPi);  // in [-pi, pi]
  if (d <= -kPi) d += 2.0 * kPi;
  return from + d;
}

// ---------------------------------------------------------------- Trajectory

Trajectory::Trajectory(const Eigen::Vector3d& start, double start_yaw)
    : start_(start), end_(start), start_yaw_(start_yaw), end_yaw_(start_yaw) {
  if (!start.allFinite()) throw std::invalid_argument("Trajectory: start position must be finite");
  require_finite(start_yaw, "Trajectory: start yaw");
}

void Trajectory::push(Segment s) {
  s.start_time = duration_;
  duration_ += s.duration;
  start_times_.push_back(s.start_time);
  segments_.push_back(s);
}

void Trajectory::hold(double duration) {
  require_non_negative(duration, "Trajectory::hold: duration");
  if (duration == 0.0) return;
  Segment s;
  s.kind = Segment::Kind::Hold;
  s.duration = duration;
  s.from = s.to = end_;
  s.yaw_from = s.yaw_to = end_yaw_;
  push(s);
}

void Trajectory::move_to(const Eigen::Vector3d& target, double max_speed, double max_accel) {
  if (!target.allFinite()) throw std::invalid_argument("Trajectory::move_to: target must be finite");
  require_positive(max_speed, "Trajectory::move_to: maximum speed");
  require_positive(max_accel, "Trajectory::move_to: maximum acceleration");
  const Eigen::Vector3d d = target - end_;
  const double D = d.norm();
  if (D == 0.0) return;
  Segment s;
  s.kind = d.head<2>().norm() == 0.0 ? Segment::Kind::Climb : Segment::Kind::Move;
  s.from = end_;
  s.to = target;
  s.yaw_from = s.yaw_to = end_yaw_;
  s.profile = SmoothProfile::plan(D, max_speed, max_accel);
  s.duration = s.profile.duration;
  push(s);
  end_ = target;
}

void Trajectory::climb_to(double z, double max_speed, double max_accel) {
  require_finite(z, "Trajectory::climb_to: altitude");
  move_to(Eigen::Vector3d(end_.x(), end_.y(), z), max_speed, max_accel);
}

void Trajectory::turn_to(double yaw, double max_yaw_rate, double max_yaw_accel) {
  require_finite(yaw, "Trajectory::turn_to: yaw");
  require_positive(max_yaw_rate, "Trajectory::turn_to: maximum yaw rate");
  require_positive(max_yaw_accel, "Trajectory::turn_to: maximum yaw acceleration");
  const double D = std::abs(yaw - end_yaw_);
  if (D == 0.0) return;
  Segment s;
  s.kind = Segment::Kind::Turn;
  s.from = s.to = end_;
  s.yaw_from = end_yaw_;
  s.yaw_to = yaw;
  s.profile = SmoothProfile::plan(D, max_yaw_rate, max_yaw_accel);
  s.duration = s.profile.duration;
  push(s);
  end_yaw_ = yaw;
}

void Trajectory::turn_toward(double heading, double max_yaw_rate, double max_yaw_accel) {
  turn_to(shortest_yaw_target(end_yaw_, heading), max_yaw_rate, max_yaw_accel);
}

Reference Trajectory::at(double t) const {
  require_finite(t, "Trajectory::at: time");
  Reference r;
  if (segments_.empty() || t <= 0.0) {
    r.position = start_;
    r.yaw = start_yaw_;
    return r;
  }
  if (t >= duration_) {
    r.position = end_;
    r.yaw = end_yaw_;
    return r;
  }
  const auto it = std::upper_bound(start_times_.begin(), start_times_.end(), t);
  const Segment& s = segments_[static_cast<std::size_t>(it - start_times_.begin() - 1)];
  const double tau = t - s.start_time;
  r.position = s.from;
  r.yaw = s.yaw_from;
  switch (s.kind) {
    case Segment::Kind::Hold: break;
    case Segment::Kind::Move:
    case Segment::Kind::Climb: {
      const Eigen::Vector3d dir = (s.to - s.from) / s.profile.distance;
      r.position = s.from + s.profile.position(tau) * dir;
      r.velocity = s.profile.rate(tau) * dir;
      break;
    }
    case Segment::Kind::Turn: {
      const double sign = s.yaw_to > s.yaw_from ? 1.0 : -1.0;
      r.yaw = s.yaw_from + sign * s.profile.position(tau);
      r.yaw_rate = sign * s.profile.rate(tau);
      break;
    }
  }
  return r;
}

double Trajectory::max_speed() const {
  double v = 0.0;
  for (const Segment& s : segments_) {
    if (s.kind == Segment::Kind::Move || s.kind == Segment::Kind::Climb) v = std::max(v, s.profile.peak_rate);
  }
  return v;
}

double Trajectory::max_yaw_rate() const {
  double w = 0.0;
  for (const Segment& s : segments_) {
    if (s.kind == Segment::Kind::Turn) w = std::max(w, s.profile.peak_rate);
  }
  return w;
}

// ---------------------------------------------------------------- lawnmower

namespace {

void validate(const LawnmowerSpec& s) {
  require_positive(s.length, "LawnmowerSpec: length");
  require_non_negative(s.width, "LawnmowerSpec: width");
  require_positive(s.lane_spacing, "LawnmowerSpec: lane_spacing");
  require_positive(s.altitude, "LawnmowerSpec: altitude");
  if (!s.start.allFinite()) throw std::invalid_argument("LawnmowerSpec: start must be finite");
  require_finite(s.start_yaw, "LawnmowerSpec: start_yaw");
  require_positive(s.total_duration, "LawnmowerSpec: total_duration");
  require_positive(s.max_accel, "LawnmowerSpec: max_accel");
  require_positive(s.max_speed, "LawnmowerSpec: max_speed");
  require_positive(s.climb_speed, "LawnmowerSpec: climb_speed");
  require_positive(s.yaw_rate, "LawnmowerSpec: yaw_rate");
  require_positive(s.yaw_accel, "LawnmowerSpec: yaw_accel");
  require_non_negative(s.hold, "LawnmowerSpec: hold");
  if (s.width / s.lane_spacing > 1e5) throw std::invalid_argument("LawnmowerSpec: too many lanes");
}

Trajectory build_lawnmower(const LawnmowerSpec& s, double V) {
  const int lanes = s.width == 0.0 ? 1 : static_cast<int>(std::ceil(s.width / s.lane_spacing * (1.0 - 1e-12))) + 1;
  const double dy = lanes > 1 ? s.width / (lanes - 1) : 0.0;
  const double z = s.start.z() + s.altitude;
  const double x0 = s.start.x(), y0 = s.start.y();

  Trajectory T(s.start, s.start_yaw);
  const auto turn = [&](double heading) {
    const double before = T.end_yaw();
    T.turn_toward(heading, s.yaw_rate, s.yaw_accel);
    if (T.end_yaw() != before) T.hold(s.hold);
  };
  T.climb_to(z, s.climb_speed, s.max_accel);
  T.hold(s.hold);
  for (int k = 0; k < lanes; ++k) {
    const bool forward = k % 2 == 0;
    const double y = y0 + k * dy;
    turn(forward ? 0.0 : kPi);
    T.move_to(Eigen::Vector3d(forward ? x0 + s.length : x0, y, z), V, s.max_accel);
    if (k + 1 < lanes) {
      turn(kPi / 2.0);
      T.move_to(Eigen::Vector3d(T.end_position().x(), y + dy, z), V, s.max_accel);
    }
  }
  // Return to the point above the start.
  const Eigen::Vector3d home(x0, y0, z);
  const Eigen::Vector3d back = home - T.end_position();
  if (back.norm() > 0.0) {
    turn(std::atan2(back.y(), back.x()));
    T.move_to(home, V, s.max_accel);
  }
  const double before = T.end_yaw();
  T.turn_toward(s.start_yaw, s.yaw_rate, s.yaw_accel);
  if (T.end_yaw() != before) T.hold(s.hold);
  T.climb_to(s.start.z(), s.climb_speed, s.max_accel);
  return T;
}

}  // namespace

double lawnmower_cruise_speed(const LawnmowerSpec& spec) {
  validate(spec);
  const double fastest = build_lawnmower(spec, spec.max_speed).duration();
  if (fastest > spec.total_duration) {
    std::ostringstream os;
    os << "lawnmower: total duration " << spec.total_duration << " s is infeasible: the path takes at least "
       << fastest << " s at max_speed = " << spec.max_speed << " m/s";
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

Trajectory lawnmower(const LawnmowerSpec& spec) { return build_lawnmower(spec, lawnmower_cruise_speed(spec)); }

}  // namespace hamr::sim
