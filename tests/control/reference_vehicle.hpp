#pragma once
/// @file reference_vehicle.hpp
/// The reference octorotor's rigid body (paper Table 1), for the controller
/// tests.

#include <Eigen/Core>

namespace hamr::control::test {

inline constexpr double kMass = 8.0;  ///< m [kg]
inline constexpr double kG = 9.81;    ///< g [m/s^2]
inline const Eigen::Vector3d kInertia{0.15, 0.15, 0.4};  ///< diag(Ixx, Iyy, Izz) [kg m^2]

}  // namespace hamr::control::test
