#pragma once
// Airframes built in code for the sim tests (paper Table 1, NOTES.md).

#include <cmath>
#include <numbers>

#include "hamr/airframe/airframe.hpp"

namespace hamr::sim::test {

inline constexpr double kArm = 0.4;
inline constexpr double kKb = 54.2e-6;
inline constexpr double kKd = 813e-9;
inline constexpr double kJp = 104e-6;
inline constexpr double kOmegaMax = 670.0;

/// The reference PPNNPPNN octorotor: rotor i (1-based) at angle -(i-1) 45 deg,
/// P rotors 1, 2, 5, 6 = cw, N rotors 3, 4, 7, 8 = ccw, vertical axes.
inline Airframe reference_octorotor() {
  Airframe a;
  a.name = "octo_ppnnppnn";
  a.mass = 8.0;
  a.gravity = 9.81;
  a.inertia = Eigen::Vector3d(0.15, 0.15, 0.4).asDiagonal();
  for (int i = 0; i < 8; ++i) {
    Rotor r;
    r.number = i + 1;
    const double ang = -i * std::numbers::pi / 4.0;
    r.position = Eigen::Vector3d(kArm * std::cos(ang), kArm * std::sin(ang), 0.0);
    r.axis = Eigen::Vector3d::UnitZ();
    const bool P = (i % 4) < 2;
    r.spin = P ? Spin::CW : Spin::CCW;
    r.k_b = kKb;
    r.yaw_ratio = kKd / kKb;
    r.max_rot_velocity = kOmegaMax;
    r.u_max = kKb * kOmegaMax * kOmegaMax;
    r.J_p = kJp;
    a.rotors.push_back(r);
  }
  a.finalize();
  return a;
}

}  // namespace hamr::sim::test
