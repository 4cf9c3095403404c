#pragma once
/// @file reference_vehicle.hpp
/// The reference octorotor's rigid body (paper Table 1), for the controller
/// tests.

#include <Eigen/Core>

#include "table1.hpp"

namespace hamr::control::test {

using hamr::test::table1::kMass;
inline constexpr double kG = hamr::test::table1::kGravity;
inline const Eigen::Vector3d kInertia{hamr::test::table1::kJxx, hamr::test::table1::kJxx,
                                      hamr::test::table1::kJzz};  ///< diag(Ixx, Iyy, Izz) [kg m^2]

}  // namespace hamr::control::test
