#pragma once
/// @file trajectory.hpp
/// Reference trajectories for the position/yaw controller (the paper's
/// mission path built from them is hamr/mission/lawnmower.hpp).
///
/// A Trajectory is a sequence of segments: hold, straight-line move,
/// vertical climb/descent, and yaw turn in place. Each motion follows a rate
/// profile (RateProfile) in its moving coordinate, rest to rest:
///
/// - Cosine (smooth): the reference position and yaw are C^1 with continuous,
///   bounded acceleration:
///     ramp (0 <= t <= T_a):  s_dot = V/2 (1 - cos(pi t / T_a)),
///     s_ddot = V pi / (2 T_a) sin(pi t / T_a),   T_a = pi V / (2 a_max),
///   then cruise at V and the mirrored ramp down. The peak acceleration is
///   a_max exactly. A distance D shorter than V T_a never reaches V: the peak
///   rate is then sqrt(2 a_max D / pi) and the duration sqrt(2 pi D / a_max).
/// - Linear (trapezoid): the rate ramps linearly from 0 to V in T_r, cruises,
///   and ramps down in T_r (acceleration V / T_r); duration D / V + T_r. With
///   T_r = 0 the rate steps: s = D t / T at the constant rate V = D / T
///   (a leg at constant speed whose velocity reference steps at its ends).
///   A distance D < V T_r peaks at sqrt(D V / T_r) (duration 2 sqrt(D T_r / V)).
/// - Step: the coordinate jumps by D at the segment's start (duration 0; a
///   yaw reference that steps at a corner).
///
/// Reference::at is right-continuous: at the instant two segments meet it
/// returns the later one (so a stepping velocity or yaw already has its new value).

#include <Eigen/Core>
#include <vector>

namespace hamr::sim {

/// Reference for the controller at one instant (inertial frame, z up).
struct Reference {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< [m]
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  ///< [m/s]
  double yaw = 0.0;                                    ///< psi [rad], unwrapped (continuous, not reduced to (-pi, pi])
  double yaw_rate = 0.0;                               ///< psi_dot [rad/s]
};

/// Rest-to-rest rate profile over a distance (m or rad), see file comment.
struct RateProfile {
  enum class Shape { Cosine, Linear, Step };
  Shape shape = Shape::Cosine;
  double distance = 0.0;   ///< D >= 0
  double peak_rate = 0.0;  ///< V actually reached (<= max rate; 0 for a Step)
  double ramp_time = 0.0;  ///< T_a (Cosine) or T_r (Linear) of each ramp
  double duration = 0.0;   ///< total time (0 for a Step)

  /// Cosine ramps limited to max_accel. Throws std::invalid_argument unless
  /// distance >= 0, max_rate > 0 and max_accel > 0 are finite.
  static RateProfile cosine(double distance, double max_rate, double max_accel);
  /// Linear ramps of ramp_time >= 0 to the cruise rate (0: the rate steps).
  /// Throws std::invalid_argument unless distance >= 0, rate > 0 and
  /// ramp_time >= 0 are finite.
  static RateProfile linear(double distance, double rate, double ramp_time);
  /// An instantaneous change by distance >= 0 (finite).
  static RateProfile step(double distance);
  /// s(t), s_dot(t), s_ddot(t) for t clamped to [0, duration]; right-continuous
  /// (a Linear profile with T_r = 0 has rate V on [0, duration)).
  double position(double t) const;
  double rate(double t) const;
  double acceleration(double t) const;
};

/// One trajectory segment (times absolute, from the trajectory's t = 0).
struct Segment {
  enum class Kind { Hold, Move, Climb, Turn };
  Kind kind = Kind::Hold;
  double start_time = 0.0;
  double duration = 0.0;
  Eigen::Vector3d from = Eigen::Vector3d::Zero(), to = Eigen::Vector3d::Zero();
  double yaw_from = 0.0, yaw_to = 0.0;
  RateProfile profile;  ///< along the line (Move/Climb) or the yaw angle (Turn)

  double end_time() const { return start_time + duration; }
};

const char* to_string(Segment::Kind k);

/// The yaw target reached from `from` by turning the short way to `heading`:
/// from + wrap(heading - from), wrap to (-pi, pi] (a reversal turns +pi).
double shortest_yaw_target(double from, double heading);

/// A piecewise reference built segment by segment. Segments of zero length
/// (no displacement, no rotation, zero hold) are not added.
class Trajectory {
 public:
  explicit Trajectory(const Eigen::Vector3d& start = Eigen::Vector3d::Zero(), double start_yaw = 0.0);

  /// Stay at the current point for `duration` >= 0 seconds.
  void hold(double duration);
  /// Straight line to `target` with the given rate limits, cosine profile
  /// (Kind::Move, or Kind::Climb when the displacement is vertical).
  void move_to(const Eigen::Vector3d& target, double max_speed, double max_accel);
  /// Straight line to `target` at the constant speed `speed`, linear profile
  /// with ramps of ramp_time >= 0 (0: the velocity reference steps to `speed`
  /// at the start and back to 0 at the end).
  void move_at(const Eigen::Vector3d& target, double speed, double ramp_time);
  /// Vertical move to altitude z at the current x, y (Kind::Climb).
  void climb_to(double z, double max_speed, double max_accel);
  /// Yaw turn in place to the absolute (unwrapped) yaw `yaw`, cosine profile.
  void turn_to(double yaw, double max_yaw_rate, double max_yaw_accel);
  /// Yaw change in place to `yaw` in transition_time >= 0 at a constant rate
  /// (0: the yaw reference steps; a Turn segment of duration 0).
  void turn_within(double yaw, double transition_time);
  /// Turn in place the short way to face `heading` (see shortest_yaw_target).
  void turn_toward(double heading, double max_yaw_rate, double max_yaw_accel);

  /// Reference at time t: before 0 the start, after duration() the last point
  /// (at rest). O(log segments), no allocation. Throws std::invalid_argument
  /// for non-finite t.
  Reference at(double t) const;
  double duration() const { return duration_; }
  const std::vector<Segment>& segments() const { return segments_; }
  const Eigen::Vector3d& start_position() const { return start_; }
  double start_yaw() const { return start_yaw_; }
  const Eigen::Vector3d& end_position() const { return end_; }
  double end_yaw() const { return end_yaw_; }
  /// Largest peak speed of the Move / Climb segments [m/s] and peak yaw rate
  /// of the turns [rad/s] (a yaw step counts 0: it has no finite rate).
  double max_speed() const;
  double max_yaw_rate() const;

 private:
  void push(Segment s);
  void push_motion(const Eigen::Vector3d& target, const RateProfile& profile);  // Move / Climb
  void push_turn(double yaw, const RateProfile& profile);

  Eigen::Vector3d start_, end_;
  double start_yaw_, end_yaw_;
  double duration_ = 0.0;
  std::vector<Segment> segments_;
  std::vector<double> start_times_;
};

}  // namespace hamr::sim
