#include "hamr/sim/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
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

// ---------------------------------------------------------------- RateProfile

RateProfile RateProfile::cosine(double distance, double max_rate, double max_accel) {
  require_non_negative(distance, "RateProfile: distance");
  require_positive(max_rate, "RateProfile: maximum rate");
  require_positive(max_accel, "RateProfile: maximum acceleration");
  RateProfile p;
  p.shape = Shape::Cosine;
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

RateProfile RateProfile::linear(double distance, double rate, double ramp_time) {
  require_non_negative(distance, "RateProfile: distance");
  require_positive(rate, "RateProfile: rate");
  require_non_negative(ramp_time, "RateProfile: ramp time");
  RateProfile p;
  p.shape = Shape::Linear;
  p.distance = distance;
  if (distance == 0.0) return p;
  // Both ramps together cover V T_r.
  if (distance >= rate * ramp_time) {
    p.peak_rate = rate;
    p.ramp_time = ramp_time;
    p.duration = distance / rate + ramp_time;  // 2 T_r + (D - V T_r) / V
  } else {
    p.peak_rate = std::sqrt(distance * rate / ramp_time);  // acceleration V / T_r kept
    p.ramp_time = ramp_time * p.peak_rate / rate;
    p.duration = 2.0 * p.ramp_time;
  }
  return p;
}

RateProfile RateProfile::step(double distance) {
  require_non_negative(distance, "RateProfile: distance");
  RateProfile p;
  p.shape = Shape::Step;
  p.distance = distance;
  return p;
}

double RateProfile::position(double t) const {
  if (shape == Shape::Step) return t >= 0.0 ? distance : 0.0;
  if (duration <= 0.0 || t <= 0.0) return 0.0;
  if (t >= duration) return distance;
  if (shape == Shape::Linear) {
    const double a = ramp_time > 0.0 ? peak_rate / ramp_time : 0.0;
    if (t < ramp_time) return 0.5 * a * t * t;
    if (t > duration - ramp_time) return distance - 0.5 * a * (duration - t) * (duration - t);
    return peak_rate * (t - 0.5 * ramp_time);
  }
  if (t < ramp_time) return ramp(peak_rate, ramp_time, t).s;
  if (t > duration - ramp_time) return distance - ramp(peak_rate, ramp_time, duration - t).s;
  return 0.5 * peak_rate * ramp_time + peak_rate * (t - ramp_time);
}

double RateProfile::rate(double t) const {
  if (shape == Shape::Step || duration <= 0.0 || t < 0.0 || t >= duration) return 0.0;
  if (shape == Shape::Linear) {
    if (t < ramp_time) return peak_rate * t / ramp_time;
    if (t > duration - ramp_time) return peak_rate * (duration - t) / ramp_time;
    return peak_rate;
  }
  if (t < ramp_time) return ramp(peak_rate, ramp_time, t).v;
  if (t > duration - ramp_time) return ramp(peak_rate, ramp_time, duration - t).v;
  return peak_rate;
}

double RateProfile::acceleration(double t) const {
  if (shape == Shape::Step || duration <= 0.0 || t < 0.0 || t >= duration) return 0.0;
  if (shape == Shape::Linear) {
    if (t < ramp_time) return peak_rate / ramp_time;
    if (t > duration - ramp_time) return -peak_rate / ramp_time;
    return 0.0;
  }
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
  const double D = (target - end_).norm();
  if (D > 0.0) push_motion(target, RateProfile::cosine(D, max_speed, max_accel));
}

void Trajectory::move_at(const Eigen::Vector3d& target, double speed, double ramp_time) {
  if (!target.allFinite()) throw std::invalid_argument("Trajectory::move_at: target must be finite");
  require_positive(speed, "Trajectory::move_at: speed");
  require_non_negative(ramp_time, "Trajectory::move_at: ramp time");
  const double D = (target - end_).norm();
  if (D > 0.0) push_motion(target, RateProfile::linear(D, speed, ramp_time));
}

void Trajectory::push_motion(const Eigen::Vector3d& target, const RateProfile& profile) {
  Segment s;
  s.kind = (target - end_).head<2>().norm() == 0.0 ? Segment::Kind::Climb : Segment::Kind::Move;
  s.from = end_;
  s.to = target;
  s.yaw_from = s.yaw_to = end_yaw_;
  s.profile = profile;
  s.duration = profile.duration;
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
  push_turn(yaw, RateProfile::cosine(D, max_yaw_rate, max_yaw_accel));
}

void Trajectory::turn_within(double yaw, double transition_time) {
  require_finite(yaw, "Trajectory::turn_within: yaw");
  require_non_negative(transition_time, "Trajectory::turn_within: transition time");
  const double D = std::abs(yaw - end_yaw_);
  if (D == 0.0) return;
  push_turn(yaw, transition_time > 0.0 ? RateProfile::linear(D, D / transition_time, 0.0) : RateProfile::step(D));
}

void Trajectory::push_turn(double yaw, const RateProfile& profile) {
  Segment s;
  s.kind = Segment::Kind::Turn;
  s.from = s.to = end_;
  s.yaw_from = end_yaw_;
  s.yaw_to = yaw;
  s.profile = profile;
  s.duration = profile.duration;
  push(s);
  end_yaw_ = yaw;
}

void Trajectory::turn_toward(double heading, double max_yaw_rate, double max_yaw_accel) {
  turn_to(shortest_yaw_target(end_yaw_, heading), max_yaw_rate, max_yaw_accel);
}

Reference Trajectory::at(double t) const {
  require_finite(t, "Trajectory::at: time");
  Reference r;
  if (segments_.empty() || t < 0.0) {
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

}  // namespace hamr::sim
