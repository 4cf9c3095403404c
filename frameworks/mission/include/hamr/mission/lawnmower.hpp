#pragma once
/// @file lawnmower.hpp
/// The paper's mission path (Section 7.1; its Fig. 5 is not available, the path
/// is designed from the text, docs/prognostics.md "The path"): a 3000 m^2
/// cornfield overflown at 10 m along a grid (lawnmower) path, returning to the
/// starting point, yaw following the path, 684 s in total (Table 3). Built from
/// the generic segments of hamr::sim::Trajectory.

#include <Eigen/Core>

#include "hamr/sim/trajectory.hpp"

namespace hamr::mission {

/// The lawnmower mission (defaults: the paper's cornfield).
///
/// From `start` on the ground (the field's corner, x0 y0): climb to
/// `altitude`, hold; fly lanes along x (length `length`), alternating +x / -x,
/// spaced along +y by at most `lane_spacing` so that they cover the width
/// (lanes = ceil(width / lane_spacing) + 1, equally spaced, the first at y0,
/// the last at y0 + width); at every corner turn in place to the heading of the
/// next leg (short way, unwrapped yaw) and hold; after the last lane turn
/// toward the start and fly back to it at altitude, turn back to start_yaw
/// (short way), hold, descend to the ground. Every short hold lasts `hold`.
/// The horizontal legs share one cruise speed V, solved so that the total
/// duration equals total_duration.
struct LawnmowerSpec {
  double length = 60.0;        ///< field extent along x [m]
  double width = 50.0;         ///< field extent along y [m] (60 x 50 = 3000 m^2)
  double lane_spacing = 10.0;  ///< maximum distance between lanes [m]
  double altitude = 10.0;      ///< flight altitude above the start [m]
  Eigen::Vector3d start = Eigen::Vector3d::Zero();  ///< take-off / landing point = field corner
  double start_yaw = 0.0;      ///< initial (and final, mod 2 pi) yaw [rad]
  double total_duration = 684.0;  ///< mission time t_f [s] (Table 3)
  double max_accel = 0.5;      ///< horizontal and vertical acceleration limit [m/s^2]
  double max_speed = 5.0;      ///< upper bound on the solved cruise speed [m/s]
  double climb_speed = 1.0;    ///< climb / descent speed [m/s]
  double yaw_rate = 0.3;       ///< yaw rate limit [rad/s]
  double yaw_accel = 0.3;      ///< yaw acceleration limit [rad/s^2]
  double hold = 1.0;           ///< hold after the climb and after every turn [s]
};

/// Cruise speed V of the lawnmower legs such that the mission lasts exactly
/// spec.total_duration. Throws std::invalid_argument on invalid spec fields
/// (non-positive sizes or limits, negative hold, non-finite values) or when
/// the total is infeasible (shorter than the path takes at spec.max_speed).
double lawnmower_cruise_speed(const LawnmowerSpec& spec);

/// The lawnmower trajectory of `spec` (see LawnmowerSpec), flown at
/// lawnmower_cruise_speed(spec).
sim::Trajectory lawnmower(const LawnmowerSpec& spec);

}  // namespace hamr::mission
