#pragma once
/// @file table1.hpp
/// The reference octorotor's parameters, Table 1 of the paper (and Table 3's
/// gravity-free constants), in one place for every test. The rated speed
/// 670 rad/s is hamr's choice (the paper gives no thrust limit; see
/// docs/readings.md "The rotor thrust limit").

namespace hamr::test::table1 {

inline constexpr double kMass = 8.0;                          ///< m [kg]
inline constexpr double kGravity = 9.81;                      ///< g [m/s^2]
inline constexpr double kJxx = 150e-3;                        ///< J_xx = J_yy [kg m^2]
inline constexpr double kJzz = 400e-3;                        ///< J_zz [kg m^2]
inline constexpr double kJp = 104e-6;                         ///< J_p, propeller + rotating parts [kg m^2]
inline constexpr double kArm = 0.4;                           ///< l [m]
inline constexpr double kKb = 54.2e-6;                        ///< thrust factor k_b [N s^2]
inline constexpr double kKd = 813e-9;                         ///< drag factor k_d [N m s^2]
inline constexpr double kYawRatio = kKd / kKb;                ///< k_d / k_b = 0.015 m (RotorS momentConstant)
inline constexpr double kOmegaMax = 670.0;                    ///< rated rotor speed [rad/s] (hamr's choice)
inline constexpr double kUMax = kKb * kOmegaMax * kOmegaMax;  ///< rated thrust 24.33 N
inline constexpr int kRotors = 8;

}  // namespace hamr::test::table1
