#pragma once
/// @file test_airframes.hpp
/// Airframes built in code for the controllability tests and benchmarks.
///
/// Rotor positions use exactly symmetric coordinates: the cosine and sine of
/// multiples of 15 degrees are snapped to 0, +-1/2, +-sqrt(1/2), +-sqrt(3)/2,
/// +-1 (std::cos(pi/2) is 6e-17, not 0), so that symmetric rotor pairs cancel
/// exactly and a hover point on the boundary of the attainable set is exactly
/// on it (as it is for the real, symmetric airframe).

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "hamr/airframe/airframe.hpp"
#include "table1.hpp"

namespace hamr::test {

/// Snaps a cosine/sine of a multiple of 15 degrees to its symmetric value.
inline double snap_trig(double v) {
  const double a = std::abs(v);
  const double candidates[] = {0.0, 0.5, std::sqrt(0.5), std::sqrt(3.0) / 2.0, 1.0};
  for (double c : candidates) {
    if (std::abs(a - c) < 1e-12) return v < 0 ? -c : c;
  }
  return v;
}

/// Unit vector in the body x-y plane at `deg` degrees from +x (counter-clockwise seen from above).
inline std::pair<double, double> planar_direction(double deg) {
  const double rad = deg * std::numbers::pi / 180.0;
  return {snap_trig(std::cos(rad)), snap_trig(std::sin(rad))};
}

/// One vertical rotor at `arm` metres in direction `deg`, height z.
inline Rotor vertical_rotor(int number, double arm, double deg, double z, Spin spin, double k_b, double yaw_ratio,
                            double u_max) {
  Rotor r;
  r.number = number;
  r.joint = "rotor_" + std::to_string(number) + "_joint";
  r.link = "rotor_" + std::to_string(number);
  const auto [c, s] = planar_direction(deg);
  r.position = Eigen::Vector3d(arm * c, arm * s, z);
  r.axis = Eigen::Vector3d::UnitZ();
  r.spin = spin;
  r.k_b = k_b;
  r.yaw_ratio = yaw_ratio;
  r.u_max = u_max;
  r.max_rot_velocity = std::sqrt(u_max / k_b);
  return r;
}

/// P = clockwise (RotorS `cw`, +kappa yaw per newton), N = counter-clockwise.
inline Spin spin_of(char c) {
  if (c == 'P') return Spin::CW;
  if (c == 'N') return Spin::CCW;
  throw std::invalid_argument(std::string("spin letter must be P or N, got ") + c);
}

inline Airframe finalize_airframe(Airframe a) {
  a.finalize();
  return a;
}

/// Table 1 constants of the reference octorotor (tests/support/table1.hpp).
using hamr::test::table1::kArm;
using hamr::test::table1::kJp;
using hamr::test::table1::kKb;
using hamr::test::table1::kKd;
using hamr::test::table1::kOmegaMax;

/// Reference octorotor of Salazar et al. 2020, Table 1 / eq. (29): PPNNPPNN,
/// m = 8 kg, g = 9.81, arm 0.4 m, k_b = 54.2e-6, k_d = 813e-9, rotor i at
/// -(i-1)*45 deg (numbered clockwise seen from above, rotor 1 on +x), rated
/// thrust k_b * 670^2 = 24.33 N unless u_max is given.
inline Airframe reference_octorotor(double u_max = kKb * kOmegaMax * kOmegaMax) {
  Airframe a;
  a.name = "octo_ppnnppnn";
  a.mass = hamr::test::table1::kMass;
  a.gravity = hamr::test::table1::kGravity;
  a.inertia =
      Eigen::Vector3d(hamr::test::table1::kJxx, hamr::test::table1::kJxx, hamr::test::table1::kJzz).asDiagonal();
  const std::string spins = "PPNNPPNN";
  for (int i = 0; i < 8; ++i) {
    Rotor r =
        vertical_rotor(i + 1, kArm, -45.0 * i, 0.0, spin_of(spins[static_cast<std::size_t>(i)]), kKb, kKd / kKb, u_max);
    r.J_p = kJp;
    a.rotors.push_back(r);
  }
  return finalize_airframe(std::move(a));
}

/// Planar multirotor with n rotors equally spaced (rotor i at offset - (i-1)*360/n
/// deg), spins given as a string of P/N.
inline Airframe planar_multirotor(const std::string& name, const std::string& spins, double mass, double gravity,
                                  double arm, double yaw_ratio, double u_max, double offset_deg = 0.0) {
  Airframe a;
  a.name = name;
  a.mass = mass;
  a.gravity = gravity;
  a.inertia = Eigen::Vector3d(0.02, 0.02, 0.04).asDiagonal();
  const int n = static_cast<int>(spins.size());
  for (int i = 0; i < n; ++i) {
    a.rotors.push_back(vertical_rotor(i + 1, arm, offset_deg - 360.0 / n * i, 0.0,
                                      spin_of(spins[static_cast<std::size_t>(i)]), 1e-5, yaw_ratio, u_max));
  }
  return finalize_airframe(std::move(a));
}

/// Du, Quan, Yang and Cai 2015 hexarotor: m = 1.535 kg, g = 9.8, arm 0.275 m,
/// K = 6.125 N per rotor, k_mu = 0.1 m; spin pattern e.g. "PNPNPN" or "PPNNPN".
inline Airframe du_hexarotor(const std::string& spins = "PNPNPN", double u_max = 6.125) {
  return planar_multirotor("du_hexa_" + spins, spins, 1.535, 9.8, 0.275, 0.1, u_max);
}

/// X quadrotor (rotors at 45, -45, -135, -225 deg), PNPN, thrust-to-weight ratio `tw`.
inline Airframe quadrotor_x(double tw = 2.0) {
  const double mass = 1.5, g = 9.81;
  return planar_multirotor("quad_x", "PNPN", mass, g, 0.25, 0.016, tw * mass * g / 4.0, 45.0);
}

/// Coaxial multirotor: `arms` arms equally spaced, each with an upper rotor
/// (rotor 2a-1, at z = +0.05) and a lower one (rotor 2a, z = -0.05) of opposite
/// spins; the upper spins alternate P, N around the frame. Total
/// thrust-to-weight ratio `tw`.
inline Airframe coaxial_multirotor(const std::string& name, int arms, double tw, double arm_length = 0.35,
                                   double offset_deg = 0.0) {
  Airframe a;
  a.name = name;
  a.mass = 2.0 * arms * 0.5;
  a.gravity = 9.81;
  a.inertia = Eigen::Vector3d(0.05, 0.05, 0.09).asDiagonal();
  const int n = 2 * arms;
  const double u_max = tw * a.mass * a.gravity / n;
  for (int k = 0; k < arms; ++k) {
    const double deg = offset_deg - 360.0 / arms * k;
    const Spin upper = (k % 2 == 0) ? Spin::CW : Spin::CCW;
    const Spin lower = (k % 2 == 0) ? Spin::CCW : Spin::CW;
    a.rotors.push_back(vertical_rotor(2 * k + 1, arm_length, deg, 0.05, upper, 8e-6, 0.016, u_max));
    a.rotors.push_back(vertical_rotor(2 * k + 2, arm_length, deg, -0.05, lower, 8e-6, 0.016, u_max));
  }
  return finalize_airframe(std::move(a));
}

/// Coaxial X8: 4 arms at 45 + 90 k deg.
inline Airframe coaxial_x8(double tw) { return coaxial_multirotor("coax_x8", 4, tw, 0.35, 45.0); }

/// 12-rotor coaxial hexarotor (6 arms), thrust-to-weight `tw`.
inline Airframe coaxial_hexarotor12(double tw = 2.0) { return coaxial_multirotor("coax_hexa12", 6, tw, 0.4); }

/// A random n-rotor airframe: vertical rotors at random positions in a disc,
/// random spins and thrust limits (seeded, reproducible).
inline Airframe random_airframe(int n, unsigned seed, double tw = 2.0) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Airframe a;
  a.name = "random_" + std::to_string(seed);
  a.mass = 1.0 + unit(rng);
  a.gravity = 9.81;
  a.inertia = Eigen::Vector3d(0.03, 0.03, 0.05).asDiagonal();
  const double mean_u = tw * a.mass * a.gravity / n;
  for (int i = 0; i < n; ++i) {
    Rotor r;
    r.number = i + 1;
    const double rad = 2.0 * std::numbers::pi * unit(rng);
    const double rho = 0.15 + 0.25 * unit(rng);
    r.position = Eigen::Vector3d(rho * std::cos(rad), rho * std::sin(rad), 0.0);
    r.axis = Eigen::Vector3d::UnitZ();
    r.spin = unit(rng) < 0.5 ? Spin::CW : Spin::CCW;
    r.k_b = 1e-5;
    r.yaw_ratio = 0.01 + 0.03 * unit(rng);
    r.u_max = mean_u * (0.5 + unit(rng));
    r.max_rot_velocity = std::sqrt(r.u_max / r.k_b);
    a.rotors.push_back(r);
  }
  return finalize_airframe(std::move(a));
}

}  // namespace hamr::test
