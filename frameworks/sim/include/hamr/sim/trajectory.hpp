#pragma once
/// @file trajectory.hpp
/// Reference trajectories for the position/yaw controller (the paper's
/// mission path built from them is hamr/mission/lawnmower.hpp).
///
/// A Trajectory is a sequence of segments, each rest-to-rest in the moving
/// coordinate: hold, straight-line move, vertical climb/descent, and yaw turn
/// in place. Every motion uses the cosine-ramp profile SmoothProfile, so the
/// reference position and yaw are C^1 with continuous, bounded acceleration:
///
///   ramp (0 <= t <= T_a):  s_dot = V/2 (1 - cos(pi t / T_a)),
///   s_ddot = V pi / (2 T_a) sin(pi t / T_a),   T_a = pi V / (2 a_max),
///
/// then cruise at V and the mirrored ramp down. The peak acceleration is a_max
/// exactly. A distance D shorter than V T_a never reaches V: the peak rate is
/// then sqrt(2 a_max D / pi) and the duration sqrt(2 pi D / a_max).

#include <Eigen/Core>
#include <vector>

namespace hamr::sim {

/// Reference for the controller at one instant (inertial frame, z up).
struct Reference {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< [m]
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  ///< [m/s]
  double yaw = 0.0;       ///< psi [rad], unwrapped (continuous, not reduced to (-pi, pi])
  double yaw_rate = 0.0;  ///< psi_dot [rad/s]
};

/// Rest-to-rest cosine-ramp profile over a distance (m or rad), see file comment.
struct SmoothProfile {
  double distance = 0.0;   ///< D >= 0
  double peak_rate = 0.0;  ///< V actually reached (<= max rate)
  double ramp_time = 0.0;  ///< T_a of each ramp
  double duration = 0.0;   ///< total time

  /// Throws std::invalid_argument unless distance >= 0, max_rate > 0 and
  /// max_accel > 0 are finite.
  static SmoothProfile plan(double distance, double max_rate, double max_accel);
  /// s(t), s_dot(t), s_ddot(t) for t clamped to [0, duration].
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
  SmoothProfile profile;  ///< along the line (Move/Climb) or the yaw angle (Turn)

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
  /// Straight line to `target` with the given rate limits (Kind::Move, or
  /// Kind::Climb when the displacement is vertical).
  void move_to(const Eigen::Vector3d& target, double max_speed, double max_accel);
  /// Vertical move to altitude z at the current x, y (Kind::Climb).
  void climb_to(double z, double max_speed, double max_accel);
  /// Yaw turn in place to the absolute (unwrapped) yaw `yaw`.
  void turn_to(double yaw, double max_yaw_rate, double max_yaw_accel);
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
  /// Largest peak speed of the Move / Climb segments [m/s] and peak yaw rate of the turns [rad/s].
  double max_speed() const;
  double max_yaw_rate() const;

 private:
  void push(Segment s);

  Eigen::Vector3d start_, end_;
  double start_yaw_, end_yaw_;
  double duration_ = 0.0;
  std::vector<Segment> segments_;
  std::vector<double> start_times_;
};

}  // namespace hamr::sim
