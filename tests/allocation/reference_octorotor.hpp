#pragma once
/// The reference PPNNPPNN octorotor of the paper (Table 1, tests/support/table1.hpp),
/// its B_str written out literally for the allocation tests.

#include <Eigen/Core>
#include <cmath>
#include <numbers>
#include <random>

#include "hamr/allocation/generalized_inverse.hpp"
#include "table1.hpp"

namespace hamr::allocation::test {

using hamr::test::table1::kArm;
using hamr::test::table1::kGravity;
using hamr::test::table1::kMass;
using hamr::test::table1::kRotors;
using hamr::test::table1::kUMax;
using hamr::test::table1::kYawRatio;

/// Eq. (29), printed in the paper as two 4x4 halves (columns 1-4, 5-8):
/// column i = [1, y_i, -x_i, s_i k_d/k_b], rotor i at angle -(i-1) 45 deg,
/// s = +1 for the P rotors 1, 2, 5, 6 and -1 for the N rotors 3, 4, 7, 8.
inline EffectivenessMatrix reference_B_str() {
  const double l = kArm, k = kYawRatio;
  const double ls = l * std::sin(std::numbers::pi / 4.0), lc = l * std::cos(std::numbers::pi / 4.0);
  EffectivenessMatrix B(4, 8);
  // clang-format off
  B << 1.0,  1.0, 1.0,  1.0, 1.0, 1.0, 1.0,  1.0,
       0.0,  -ls,  -l,  -ls, 0.0,  ls,   l,   ls,
        -l,  -lc, 0.0,  +lc,   l,  lc, 0.0,  -lc,
        +k,   +k,  -k,   -k,  +k,  +k,  -k,   -k;
  // clang-format on
  return B;
}

/// Hover virtual control u_v = [m g, 0, 0, 0] (Table 3 feed-forward).
inline Eigen::Vector4d hover() { return {kMass * kGravity, 0.0, 0.0, 0.0}; }

/// Uniform random vector in [lo, hi]^n.
inline Eigen::VectorXd uniform(std::mt19937& rng, int n, double lo, double hi) {
  std::uniform_real_distribution<double> d(lo, hi);
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = d(rng);
  return v;
}

/// A feasible virtual control near hover: B_str (m g / 8 + delta), delta_i in
/// [-2, 2] N, so that u* = m g / 8 + delta lies well inside [0, u_max].
inline Eigen::Vector4d near_hover(std::mt19937& rng, const EffectivenessMatrix& B) {
  const Eigen::VectorXd u =
      Eigen::VectorXd::Constant(B.cols(), kMass * kGravity / 8.0) + uniform(rng, static_cast<int>(B.cols()), -2.0, 2.0);
  return B * u;
}

}  // namespace hamr::allocation::test
