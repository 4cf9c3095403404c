#pragma once
/// @file random_airframe.hpp
/// Seeded random airframes for the property tests (std::mt19937_64, so a
/// failing seed reproduces on every platform with the same libstdc++
/// distributions).
///
/// Each airframe: n rotors at random radii (0.12..0.5 m) and angles, a random
/// height offset for about a third of them (|z| <= 0.08 m), a tilted thrust
/// axis (up to 20 deg, random azimuth) for about a fifth of them, random
/// spins, yaw ratios kappa in [0.005, 0.05] m and per-rotor thrust limits
/// whose sum is tw * m g with tw drawn in [tw_min, tw_max].

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <string>

#include "hamr/airframe/airframe.hpp"

namespace hamr::test {

struct RandomAirframeOptions {
  double tw_min = 1.2;  ///< total rated thrust / (m g), lower end
  double tw_max = 3.0;  ///< upper end
};

inline Airframe random_property_airframe(int n, std::uint64_t seed, RandomAirframeOptions opt = {}) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * unit(rng); };
  Airframe a;
  a.name = "property_" + std::to_string(seed);
  a.mass = uniform(0.5, 10.0);
  a.gravity = 9.81;
  a.inertia = Eigen::Vector3d(uniform(0.01, 0.3), uniform(0.01, 0.3), uniform(0.02, 0.5)).asDiagonal();
  const double tw = uniform(opt.tw_min, opt.tw_max);
  Eigen::VectorXd share(n);
  for (int i = 0; i < n; ++i) share[i] = uniform(0.5, 1.5);
  share *= tw * a.mass * a.gravity / share.sum();  // sum of u_max = tw m g
  for (int i = 0; i < n; ++i) {
    Rotor r;
    r.number = i + 1;
    r.joint = "rotor_" + std::to_string(i + 1) + "_joint";
    r.link = "rotor_" + std::to_string(i + 1);
    const double angle = uniform(0.0, 2.0 * std::numbers::pi);
    const double radius = uniform(0.12, 0.5);
    const double z = unit(rng) < 1.0 / 3.0 ? uniform(-0.08, 0.08) : 0.0;
    r.position = Eigen::Vector3d(radius * std::cos(angle), radius * std::sin(angle), z);
    if (unit(rng) < 0.2) {
      const double tilt = uniform(0.0, 20.0) * std::numbers::pi / 180.0;
      const double azimuth = uniform(0.0, 2.0 * std::numbers::pi);
      r.axis = Eigen::Vector3d(std::sin(tilt) * std::cos(azimuth), std::sin(tilt) * std::sin(azimuth), std::cos(tilt))
                   .normalized();
    }
    r.spin = unit(rng) < 0.5 ? Spin::CW : Spin::CCW;
    r.k_b = uniform(5e-6, 6e-5);
    r.yaw_ratio = uniform(0.005, 0.05);
    r.u_max = share[i];
    r.max_rot_velocity = std::sqrt(r.u_max / r.k_b);
    r.J_p = uniform(2e-5, 2e-4);
    a.rotors.push_back(r);
  }
  a.finalize();
  return a;
}

/// Rotor count in [lo, hi] drawn from its own stream (so that the airframe
/// stream of a seed does not depend on the count range).
inline int random_rotor_count(std::uint64_t seed, int lo, int hi) {
  std::mt19937_64 rng(seed ^ 0x9e3779b97f4a7c15ULL);
  return std::uniform_int_distribution<int>(lo, hi)(rng);
}

}  // namespace hamr::test
