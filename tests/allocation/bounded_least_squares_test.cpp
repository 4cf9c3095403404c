// Tests of the bounded least-squares fallback (bounded_least_squares.hpp):
//   minimise 1/2 |u_v - B u|^2 subject to u_min <= u <= u_max.
// The helper checks the defining (KKT) conditions of the convex problem, and
// small random problems are compared with a brute-force enumeration of all
// 3^n active sets.

#include "hamr/allocation/bounded_least_squares.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include "linalg.hpp"
#include "random_effectiveness.hpp"
#include "reference_octorotor.hpp"

namespace hamr::allocation {
namespace {

using test::random_B;

using test::kGravity;
using test::kMass;
using test::kUMax;
using test::reference_B_str;

/// The KKT conditions of (BLS) at u: inside the box; the gradient
/// g = B^T (B u - u_v) vanishes on rotors strictly inside, g_i >= 0 on lower
/// and g_i <= 0 on upper bounds (tolerance tol relative to |B| |u_v|-scale).
::testing::AssertionResult satisfies_kkt(const EffectivenessMatrix& B, const Eigen::Vector4d& u_v,
                                         const Eigen::VectorXd& lo, const Eigen::VectorXd& hi, const Eigen::VectorXd& u,
                                         double tol) {
  const Eigen::VectorXd g = B.transpose() * (B * u - u_v);
  for (Eigen::Index i = 0; i < u.size(); ++i) {
    if (!(u[i] >= lo[i] && u[i] <= hi[i])) return ::testing::AssertionFailure() << "rotor " << i + 1 << " outside";
    if (B.col(i).isZero(0.0)) continue;
    const bool at_lo = u[i] == lo[i], at_hi = u[i] == hi[i];
    if (!at_lo && !at_hi && std::abs(g[i]) > tol) {
      return ::testing::AssertionFailure() << "interior rotor " << i + 1 << " has gradient " << g[i];
    }
    if (at_lo && g[i] < -tol) return ::testing::AssertionFailure() << "rotor " << i + 1 << " at lower, g " << g[i];
    if (at_hi && g[i] > tol) return ::testing::AssertionFailure() << "rotor " << i + 1 << " at upper, g " << g[i];
  }
  return ::testing::AssertionSuccess();
}

/// Brute force: the smallest |u_v - B u| over every assignment of each rotor
/// to {lower, upper, free}, free rotors solving the least-squares problem of
/// the rest; only assignments inside the box count. For a convex problem one
/// of them is a minimiser.
double brute_force_min(const EffectivenessMatrix& B, const Eigen::Vector4d& u_v, const Eigen::VectorXd& lo,
                       const Eigen::VectorXd& hi) {
  const int n = static_cast<int>(B.cols());
  int combos = 1;
  for (int i = 0; i < n; ++i) combos *= 3;
  double best = std::numeric_limits<double>::infinity();
  for (int c = 0; c < combos; ++c) {
    Eigen::VectorXd u = Eigen::VectorXd::Zero(n);
    std::vector<int> free;
    int code = c;
    for (int i = 0; i < n; ++i, code /= 3) {
      if (code % 3 == 0) u[i] = lo[i];
      if (code % 3 == 1) u[i] = hi[i];
      if (code % 3 == 2) free.push_back(i);
    }
    Eigen::Vector4d r = u_v - B * u;
    if (!free.empty()) {
      Eigen::MatrixXd Bf(4, free.size());
      for (std::size_t k = 0; k < free.size(); ++k) Bf.col(static_cast<Eigen::Index>(k)) = B.col(free[k]);
      const Eigen::VectorXd uf = hamr::test::min_norm_least_squares(Bf, r);
      bool inside = true;
      for (std::size_t k = 0; k < free.size(); ++k) {
        const int i = free[k];
        u[i] = uf[static_cast<Eigen::Index>(k)];
        inside = inside && u[i] >= lo[i] - 1e-12 && u[i] <= hi[i] + 1e-12;
      }
      if (!inside) continue;
      r = u_v - B * u;
    }
    best = std::min(best, r.norm());
  }
  return best;
}

// Attainable virtual controls (u_v = B u0, u0 in the box): the minimum is 0,
// so B u = u_v to rounding, whatever the minimum-norm solution does.
TEST(BoundedLeastSquares, AttainableVirtualControlIsMetExactly) {
  std::mt19937_64 rng(7);
  int outside_min_norm = 0;
  for (int trial = 0; trial < 500; ++trial) {
    const int n = 4 + trial % 9;
    const EffectivenessMatrix B = random_B(rng, n);
    const Eigen::VectorXd lo = Eigen::VectorXd::Zero(n), hi = Eigen::VectorXd::Constant(n, 10.0);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    Eigen::VectorXd u0(n);
    for (int i = 0; i < n; ++i) u0[i] = unit(rng) < 0.3 ? (unit(rng) < 0.5 ? 0.0 : 10.0) : 10.0 * unit(rng);
    const Eigen::Vector4d u_v = B * u0;
    const Eigen::VectorXd pinv = hamr::test::min_norm_least_squares(Eigen::MatrixXd(B), u_v);
    outside_min_norm += pinv.minCoeff() < 0.0 || pinv.maxCoeff() > 10.0;
    Eigen::VectorXd u(n);
    const BoundedLeastSquaresReport rep = bounded_least_squares(B, u_v, lo, hi, u);
    EXPECT_TRUE(rep.converged) << "trial " << trial;
    EXPECT_LE((B * u - u_v).norm(), 1e-10 * u_v.norm()) << "trial " << trial << " n " << n;
    EXPECT_TRUE(satisfies_kkt(B, u_v, lo, hi, u, 1e-9)) << "trial " << trial;
  }
  // Not vacuous: the minimum-norm solution (27) with W = I left the box often.
  EXPECT_GE(outside_min_norm, 50);
}

// Any u_v (mostly unattainable): the result meets the KKT conditions and its
// residual equals the brute-force minimum over all 3^n active sets.
TEST(BoundedLeastSquares, MatchesBruteForceOnSmallProblems) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 4 + trial % 4;  // 4..7: 81..2187 active sets
    const EffectivenessMatrix B = random_B(rng, n);
    const Eigen::VectorXd lo = Eigen::VectorXd::Constant(n, trial % 3 == 0 ? -2.0 : 0.0);
    const Eigen::VectorXd hi = Eigen::VectorXd::Constant(n, 10.0);
    const Eigen::Vector4d u_v(20.0 * n * std::abs(normal(rng)) / 4.0, 3.0 * normal(rng), 3.0 * normal(rng),
                              0.3 * normal(rng));
    Eigen::VectorXd u(n);
    const BoundedLeastSquaresReport rep = bounded_least_squares(B, u_v, lo, hi, u);
    EXPECT_TRUE(rep.converged) << "trial " << trial;
    EXPECT_TRUE(satisfies_kkt(B, u_v, lo, hi, u, 1e-9)) << "trial " << trial;
    EXPECT_NEAR((u_v - B * u).norm(), brute_force_min(B, u_v, lo, hi), 1e-9) << "trial " << trial;
  }
}

// Reference octorotor (29), thrust 10 u_max: every rotor on its upper bound,
// unallocated exactly [T - 8 u_max, 0, 0, 0] (the columns sum to [8 0 0 0]).
TEST(BoundedLeastSquares, Eq29InfeasibleThrustSaturatesEveryRotor) {
  const EffectivenessMatrix B = reference_B_str();
  const Eigen::Vector4d u_v(10.0 * kUMax, 0.0, 0.0, 0.0);
  Eigen::VectorXd u(8);
  bounded_least_squares(B, u_v, Eigen::VectorXd::Zero(8), Eigen::VectorXd::Constant(8, kUMax), u);
  for (int i = 0; i < 8; ++i) EXPECT_EQ(u[i], kUMax);
}

// Rotors with a zero column (xi_i = 0, eq. (28)) stay at exactly 0, and the
// remaining seven rotors of (29) still carry hover.
TEST(BoundedLeastSquares, Eq28FailedRotorStaysAtZero) {
  EffectivenessMatrix B = reference_B_str();
  B.col(0).setZero();
  const Eigen::Vector4d u_v(kMass * kGravity, 0.0, 0.0, 0.0);
  Eigen::VectorXd u(8);
  const BoundedLeastSquaresReport rep =
      bounded_least_squares(B, u_v, Eigen::VectorXd::Constant(8, -1.0), Eigen::VectorXd::Constant(8, kUMax), u);
  EXPECT_TRUE(rep.converged);
  EXPECT_EQ(u[0], 0.0);
  EXPECT_LE((B * u - u_v).norm(), 1e-10 * u_v.norm());
}

TEST(BoundedLeastSquares, RejectsBadInput) {
  const EffectivenessMatrix B = reference_B_str();
  const Eigen::VectorXd lo = Eigen::VectorXd::Zero(8), hi = Eigen::VectorXd::Constant(8, kUMax);
  const Eigen::Vector4d u_v(kMass * kGravity, 0.0, 0.0, 0.0);
  Eigen::VectorXd u(8), short_u(7);
  EXPECT_THROW(bounded_least_squares(B, u_v, lo, hi, short_u), std::invalid_argument);
  Eigen::VectorXd bad_hi = hi;
  bad_hi[2] = -1.0;
  EXPECT_THROW(bounded_least_squares(B, u_v, lo, bad_hi, u), std::invalid_argument);
  bad_hi[2] = std::numeric_limits<double>::infinity();
  EXPECT_THROW(bounded_least_squares(B, u_v, lo, bad_hi, u), std::invalid_argument);
  EXPECT_THROW(bounded_least_squares(B, Eigen::Vector4d::Constant(std::nan("")), lo, hi, u), std::invalid_argument);
  EXPECT_THROW(bounded_least_squares(B, u_v, lo, hi, u, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace hamr::allocation
