// Tests of the optimal health-aware allocation: the exact solver of (QP)
// (bounded_quadratic_allocation.hpp) checked by its KKT conditions on literal
// matrices, against a brute-force enumeration of the active sets, and the
// direction of (OA) (optimal_allocation.hpp).

#include "hamr/allocation/optimal_allocation.hpp"

#include <Eigen/QR>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>
#include <limits>
#include <random>
#include <stdexcept>

#include "hamr/allocation/bounded_quadratic_allocation.hpp"
#include "hamr/allocation/policies.hpp"
#include "malloc_counter.hpp"
#include "random_effectiveness.hpp"
#include "reference_octorotor.hpp"

namespace hamr::allocation {
namespace {

using test::hover;
using test::kUMax;
using test::reference_B_str;

/// The KKT conditions of (QP) at u: B u = u_v, u in the box, and with the
/// multiplier mu of the equality (the least-squares one over the free
/// rotors) the reduced gradient g_i = h_i u_i + c_i - b_i^T mu vanishes on
/// free rotors, is >= 0 on lower and <= 0 on upper bounds.
::testing::AssertionResult satisfies_kkt(const EffectivenessMatrix& B, const Eigen::Vector4d& u_v,
                                         const Eigen::VectorXd& lo, const Eigen::VectorXd& hi, const Eigen::VectorXd& h,
                                         const Eigen::VectorXd& c, const Eigen::VectorXd& u, double tol) {
  const Eigen::Index n = B.cols();
  if ((B * u - u_v).norm() > tol * (1.0 + u_v.norm())) {
    return ::testing::AssertionFailure() << "B u - u_v = " << (B * u - u_v).transpose();
  }
  Eigen::VectorXd grad = h.cwiseProduct(u) + c;
  Eigen::Matrix4d M = Eigen::Matrix4d::Zero();
  Eigen::Vector4d rhs = Eigen::Vector4d::Zero();
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!(u[i] >= lo[i] && u[i] <= hi[i])) return ::testing::AssertionFailure() << "rotor " << i + 1 << " outside";
    if (u[i] > lo[i] && u[i] < hi[i]) {
      M += B.col(i) * B.col(i).transpose() / h[i];
      rhs += B.col(i) * grad[i] / h[i];
    }
  }
  const Eigen::Vector4d mu = M.completeOrthogonalDecomposition().solve(rhs);
  for (Eigen::Index i = 0; i < n; ++i) {
    if (B.col(i).isZero(0.0)) {
      if (u[i] != 0.0) return ::testing::AssertionFailure() << "failed rotor " << i + 1 << " not at 0";
      continue;
    }
    const double g = grad[i] - B.col(i).dot(mu);
    const bool at_lo = u[i] == lo[i], at_hi = u[i] == hi[i];
    if (!at_lo && !at_hi && std::abs(g) > tol) {
      return ::testing::AssertionFailure() << "free rotor " << i + 1 << " has reduced gradient " << g;
    }
    if (at_lo && g < -tol) return ::testing::AssertionFailure() << "rotor " << i + 1 << " at lower, g " << g;
    if (at_hi && g > tol) return ::testing::AssertionFailure() << "rotor " << i + 1 << " at upper, g " << g;
  }
  return ::testing::AssertionSuccess();
}

double cost(const Eigen::VectorXd& h, const Eigen::VectorXd& c, const Eigen::VectorXd& u) {
  return 0.5 * u.dot(h.cwiseProduct(u)) + c.dot(u);
}

/// Brute force: the smallest J over every assignment of each rotor to
/// {lower, upper, free}, the free rotors solving the equality-constrained
/// problem of the rest; only assignments inside the box count.
double brute_force_min(const EffectivenessMatrix& B, const Eigen::Vector4d& u_v, const Eigen::VectorXd& lo,
                       const Eigen::VectorXd& hi, const Eigen::VectorXd& h, const Eigen::VectorXd& c) {
  const int n = static_cast<int>(B.cols());
  int combos = 1;
  for (int i = 0; i < n; ++i) combos *= 3;
  double best = std::numeric_limits<double>::infinity();
  for (int code = 0; code < combos; ++code) {
    Eigen::VectorXd u = Eigen::VectorXd::Zero(n);
    Eigen::Vector4d r = u_v;
    Eigen::Matrix4d M = Eigen::Matrix4d::Zero();
    int k = code;
    std::vector<int> free;
    for (int i = 0; i < n; ++i, k /= 3) {
      if (k % 3 == 0) u[i] = lo[i];
      if (k % 3 == 1) u[i] = hi[i];
      if (k % 3 == 2) free.push_back(i);
    }
    r -= B * u;  // the free rotors are still 0
    for (int i : free) {
      M += B.col(i) * B.col(i).transpose() / h[i];
      r += B.col(i) * c[i] / h[i];
    }
    const Eigen::Vector4d mu = M.completeOrthogonalDecomposition().solve(r);
    for (int i : free) u[i] = (B.col(i).dot(mu) - c[i]) / h[i];
    bool ok = (B * u - u_v).norm() < 1e-9 * (1.0 + u_v.norm());
    for (int i = 0; i < n && ok; ++i) ok = u[i] >= lo[i] - 1e-12 && u[i] <= hi[i] + 1e-12;
    if (ok) best = std::min(best, cost(h, c, u));
  }
  return best;
}

// The literal PPNNPPNN matrix (29) at hover, h = 1/u_max^2: with c = 0 the
// solution is the minimum-norm (27) with W = I (the Nominal case): m g / 8
// on every rotor, no bound active.
TEST(BoundedQuadraticAllocation, HoverWithoutLinearTermIsTheMinimumNormInverse) {
  const EffectivenessMatrix B = reference_B_str();
  const Eigen::VectorXd lo = Eigen::VectorXd::Zero(8), hi = Eigen::VectorXd::Constant(8, kUMax);
  const Eigen::VectorXd h = Eigen::VectorXd::Constant(8, 1.0 / (kUMax * kUMax)), c = Eigen::VectorXd::Zero(8);
  Eigen::VectorXd u(8);
  const auto r = bounded_quadratic_allocation(B, hover(), lo, hi, h, c, u);
  EXPECT_EQ(r.status, QuadraticAllocationStatus::Interior);
  EXPECT_TRUE(r.converged);
  for (int i = 0; i < 8; ++i) EXPECT_NEAR(u[i], hover()[0] / 8.0, 1e-12);
  EXPECT_TRUE(satisfies_kkt(B, hover(), lo, hi, h, c, u, 1e-9));
}

// A linear term that pushes rotor 8 down hard: the solution puts rotor 8 on
// its lower bound (an active constraint with a non-negative multiplier) and
// keeps B u = u_v; the KKT conditions hold on the literal matrix.
TEST(BoundedQuadraticAllocation, ActiveLowerBoundMeetsKkt) {
  const EffectivenessMatrix B = reference_B_str();
  const Eigen::VectorXd lo = Eigen::VectorXd::Zero(8), hi = Eigen::VectorXd::Constant(8, kUMax);
  const Eigen::VectorXd h = Eigen::VectorXd::Constant(8, 1.0);
  Eigen::VectorXd c = Eigen::VectorXd::Zero(8);
  c[7] = 40.0;  // [N] per N: the unconstrained minimiser has u_8 < 0
  Eigen::VectorXd u(8);
  const auto r = bounded_quadratic_allocation(B, hover(), lo, hi, h, c, u);
  EXPECT_EQ(r.status, QuadraticAllocationStatus::ActiveSet);
  EXPECT_TRUE(r.converged);
  EXPECT_EQ(u[7], 0.0);
  EXPECT_TRUE(satisfies_kkt(B, hover(), lo, hi, h, c, u, 1e-9));
  EXPECT_NEAR(cost(h, c, u), brute_force_min(B, hover(), lo, hi, h, c), 1e-9);
}

// Upper bounds active: a linear term pulling rotors 1 and 5 up beyond
// u_max; they sit on u_max with non-positive reduced gradients.
TEST(BoundedQuadraticAllocation, ActiveUpperBoundsMeetKkt) {
  const EffectivenessMatrix B = reference_B_str();
  const Eigen::VectorXd lo = Eigen::VectorXd::Zero(8), hi = Eigen::VectorXd::Constant(8, 12.0);
  const Eigen::VectorXd h = Eigen::VectorXd::Constant(8, 1.0);
  Eigen::VectorXd c = Eigen::VectorXd::Zero(8);
  c[0] = c[4] = -30.0;
  Eigen::VectorXd u(8);
  const auto r = bounded_quadratic_allocation(B, hover(), lo, hi, h, c, u);
  EXPECT_TRUE(r.converged);
  EXPECT_EQ(u[0], 12.0);
  EXPECT_EQ(u[4], 12.0);
  EXPECT_TRUE(satisfies_kkt(B, hover(), lo, hi, h, c, u, 1e-9));
}

// A failed rotor (zero column, xi = 0) is fixed at 0 whatever its cost says.
TEST(BoundedQuadraticAllocation, FailedRotorStaysAtZero) {
  EffectivenessMatrix B = reference_B_str();
  B.col(0).setZero();
  const Eigen::VectorXd lo = Eigen::VectorXd::Zero(8), hi = Eigen::VectorXd::Constant(8, kUMax);
  const Eigen::VectorXd h = Eigen::VectorXd::Constant(8, 1.0);
  Eigen::VectorXd c = Eigen::VectorXd::Zero(8);
  c[0] = -100.0;
  Eigen::VectorXd u(8);
  const auto r = bounded_quadratic_allocation(B, hover(), lo, hi, h, c, u);
  EXPECT_TRUE(r.converged);
  EXPECT_EQ(u[0], 0.0);
  EXPECT_TRUE(satisfies_kkt(B, hover(), lo, hi, h, c, u, 1e-9));
}

// A demand outside the attainable set (more than 8 u_max of thrust): no
// solution; the bounded least-squares thrusts (all at u_max) instead.
TEST(BoundedQuadraticAllocation, UnattainableDemandFallsBack) {
  const EffectivenessMatrix B = reference_B_str();
  const Eigen::VectorXd lo = Eigen::VectorXd::Zero(8), hi = Eigen::VectorXd::Constant(8, kUMax);
  const Eigen::VectorXd h = Eigen::VectorXd::Constant(8, 1.0), c = Eigen::VectorXd::Zero(8);
  Eigen::VectorXd u(8);
  const auto r = bounded_quadratic_allocation(B, Eigen::Vector4d(9.0 * kUMax, 0, 0, 0), lo, hi, h, c, u);
  EXPECT_EQ(r.status, QuadraticAllocationStatus::Unattainable);
  for (int i = 0; i < 8; ++i) EXPECT_EQ(u[i], kUMax);
}

// Random problems with 5-7 rotors and random diagonal Hessians and linear
// terms: the solver's cost equals the brute-force minimum over the 3^n
// active sets, and the KKT conditions hold.
TEST(BoundedQuadraticAllocation, MatchesBruteForceOnRandomProblems) {
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int checked = 0;
  for (int trial = 0; trial < 120; ++trial) {
    const int n = 5 + trial % 3;
    const EffectivenessMatrix B = test::random_B(rng, n);
    Eigen::VectorXd lo = Eigen::VectorXd::Zero(n), hi(n), h(n), c(n), u0(n);
    for (int i = 0; i < n; ++i) {
      hi[i] = 0.5 + unit(rng);
      h[i] = 0.1 + 2.0 * unit(rng);
      c[i] = 2.0 * unit(rng) - 1.0;
      u0[i] = hi[i] * unit(rng);
    }
    const Eigen::Vector4d u_v = B * u0;  // attainable by construction
    Eigen::VectorXd u(n);
    const auto r = bounded_quadratic_allocation(B, u_v, lo, hi, h, c, u);
    ASSERT_NE(r.status, QuadraticAllocationStatus::Unattainable) << "trial " << trial;
    EXPECT_TRUE(r.converged) << "trial " << trial;
    EXPECT_TRUE(satisfies_kkt(B, u_v, lo, hi, h, c, u, 1e-8)) << "trial " << trial;
    EXPECT_NEAR(cost(h, c, u), brute_force_min(B, u_v, lo, hi, h, c), 1e-8) << "trial " << trial;
    checked += r.status == QuadraticAllocationStatus::ActiveSet;
  }
  EXPECT_GT(checked, 20);  // the active-set path is exercised, not only the interior one
}

TEST(BoundedQuadraticAllocation, RejectsBadHessian) {
  const EffectivenessMatrix B = reference_B_str();
  const Eigen::VectorXd lo = Eigen::VectorXd::Zero(8), hi = Eigen::VectorXd::Constant(8, kUMax);
  Eigen::VectorXd h = Eigen::VectorXd::Ones(8), c = Eigen::VectorXd::Zero(8), u(8);
  h[3] = 0.0;
  EXPECT_THROW(bounded_quadratic_allocation(B, hover(), lo, hi, h, c, u), std::invalid_argument);
  h[3] = 1.0;
  c[2] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(bounded_quadratic_allocation(B, hover(), lo, hi, h, c, u), std::invalid_argument);
}

// ---------------------------------------------------------------- (OA)

Eigen::VectorXd reference_R0() {
  Eigen::VectorXd R(8);
  R << 0.83, 0.95, 0.89, 0.97, 0.94, 1.0, 1.0, 0.72;  // Table 3
  return R;
}

// The protected rotor is the one with the smallest ln(R_i / R_th) among the
// usable rotors (rotor 8 of Table 3), none once a usable rotor is at R_th;
// a failed rotor (xi = 0, R = 0) neither counts as due nor is protected.
TEST(OptimalAllocation, ProtectedRotor) {
  Eigen::VectorXd R = reference_R0(), xi = Eigen::VectorXd::Ones(8);
  EXPECT_EQ(protected_rotor(R, xi, 0.6), 7);
  xi[7] = 0.0;
  EXPECT_EQ(protected_rotor(R, xi, 0.6), 0);  // rotor 1 (0.83) next
  R[0] = 0.0;
  xi[0] = 0.0;
  EXPECT_EQ(protected_rotor(R, xi, 0.6), 2);  // rotor 3 (0.89)
  R[4] = 0.6;
  EXPECT_EQ(protected_rotor(R, xi, 0.6), -1);  // rotor 5 reached R_th: first maintenance due
}

// p = (1 - w) p_S / max p_S + w e_k, p_S,i = I_B,i R_i (41), (34).
TEST(OptimalAllocation, DirectionIsTheWeightedGradient) {
  Eigen::VectorXd I_B(8), R = reference_R0(), xi = Eigen::VectorXd::Ones(8), p(8);
  I_B << 0.05, 0.17, 0.03, 0.11, 0.0, 0.06, 0.28, 0.0;
  OptimalAllocationParameters params;
  params.weight = 0.25;
  predicted_loss_direction(I_B, R, xi, params, p);
  const double largest = 0.28 * 1.0;  // rotor 7
  for (int i = 0; i < 7; ++i) EXPECT_NEAR(p[i], 0.75 * I_B[i] * R[i] / largest, 1e-15) << i;
  EXPECT_NEAR(p[7], 0.25, 1e-15);  // rotor 8: I_B = 0, protected
  // Once a rotor is at R_th nothing is protected; a failed rotor has p = 0.
  R[1] = 0.5;
  xi[3] = 0.0;
  predicted_loss_direction(I_B, R, xi, params, p);
  EXPECT_NEAR(p[1], 0.75 * 0.17 * 0.5 / 0.28, 1e-15);
  EXPECT_EQ(p[3], 0.0);
  EXPECT_EQ(p[7], 0.0);
}

// Two rotors equally close to R_th are protected alike.
TEST(OptimalAllocation, TiedRotorsAreProtectedAlike) {
  Eigen::VectorXd I_B = Eigen::VectorXd::Constant(8, 0.1), R = Eigen::VectorXd::Constant(8, 0.9), p(8);
  R[2] = R[6] = 0.7;  // rotors 3 and 7, opposite
  OptimalAllocationParameters params;
  params.weight = 0.5;
  predicted_loss_direction(I_B, R, Eigen::VectorXd::Ones(8), params, p);
  EXPECT_EQ(p[2], p[6]);
  EXPECT_NEAR(p[2], 0.5 * 0.7 / 0.9 + 0.5, 1e-15);
  EXPECT_NEAR(p[0], 0.5, 1e-15);
}

// kappa = 0 and rho = 0 is the Nominal case inside the bounds: m g / 8 at hover.
TEST(OptimalAllocation, ZeroAuthorityAndConcentrationIsNominal) {
  OptimalAllocator a(reference_B_str(), Eigen::VectorXd::Constant(8, kUMax));
  OptimalAllocationParameters params;
  params.weight = 1.0;
  params.authority = 0.0;
  params.concentration = 0.0;
  AllocationResult out;
  const Eigen::VectorXd I_B = Eigen::VectorXd::Constant(8, 0.1);
  a.allocate(hover(), Eigen::VectorXd::Ones(8), I_B, reference_R0(), params, Desaturation::Paper, out);
  EXPECT_EQ(out.status, AllocationStatus::Exact);
  for (int i = 0; i < 8; ++i) EXPECT_NEAR(out.u_T[i], hover()[0] / 8.0, 1e-12);
}

// The protection term unloads the protected rotor (rotor 8) against the
// Nominal thrust, with B u = u_v kept.
TEST(OptimalAllocation, ProtectionUnloadsTheWeakestRotor) {
  OptimalAllocator a(reference_B_str(), Eigen::VectorXd::Constant(8, kUMax));
  OptimalAllocationParameters params;
  params.weight = 1.0;
  params.authority = 0.2;
  params.concentration = 2.0;
  AllocationResult out;
  const Eigen::VectorXd I_B = Eigen::VectorXd::Constant(8, 0.1);
  a.allocate(hover(), Eigen::VectorXd::Ones(8), I_B, reference_R0(), params, Desaturation::Paper, out);
  EXPECT_EQ(out.status, AllocationStatus::Exact);
  EXPECT_LT(out.u_T[7], hover()[0] / 8.0 - 0.5);
  EXPECT_LT((reference_B_str() * out.u_T - hover()).norm(), 1e-9);
}

TEST(OptimalAllocation, NoHeapAllocationPerStep) {
  if (!hamr::test::malloc_counting_supported()) GTEST_SKIP() << "allocation counting unavailable";
  OptimalAllocator a(reference_B_str(), Eigen::VectorXd::Constant(8, kUMax));
  OptimalAllocationParameters params;
  AllocationResult out;
  out.u_T = Eigen::VectorXd::Zero(8);
  const Eigen::VectorXd I_B = Eigen::VectorXd::Constant(8, 0.1), R = reference_R0(), xi = Eigen::VectorXd::Ones(8);
  Eigen::Vector4d u_v = hover();
  u_v[3] = 0.5;  // a yaw demand
  hamr::test::MallocCounter count;
  for (int k = 0; k < 10; ++k) a.allocate(u_v, xi, I_B, R, params, Desaturation::Paper, out);
  EXPECT_EQ(count.count(), 0);
}

// The loop evaluates (41) only for the policies that read it; Optimal does.
TEST(OptimalAllocation, ReadsTheImportance) {
  EXPECT_TRUE(uses_importance(Policy::Optimal));
  EXPECT_FALSE(is_starred(Policy::Optimal));
}

TEST(OptimalAllocation, RejectsParametersOutOfRange) {
  OptimalAllocationParameters p;
  p.weight = 1.5;
  EXPECT_THROW(check(p), std::invalid_argument);
  p.weight = 0.5;
  p.authority = -1.0;
  EXPECT_THROW(check(p), std::invalid_argument);
  p.authority = 0.0;
  p.concentration = std::numeric_limits<double>::infinity();
  EXPECT_THROW(check(p), std::invalid_argument);
}

}  // namespace
}  // namespace hamr::allocation
