// Tests of the prioritised desaturation (prioritized_desaturation.hpp): the
// lexicographic bounded least squares roll/pitch torque > total thrust > yaw
// torque. Hand-solved saturated cases give literal thrusts; random small
// problems are checked stage by stage against a brute force over all 3^n
// active sets; the bounded least squares (bounded_least_squares.hpp) never
// gets closer to the roll/pitch demand.

#include "hamr/allocation/prioritized_desaturation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include "hamr/allocation/algorithm1.hpp"
#include "hamr/allocation/bounded_least_squares.hpp"
#include "hamr/allocation/control_allocator.hpp"
#include "linalg.hpp"
#include "malloc_counter.hpp"
#include "random_effectiveness.hpp"
#include "reference_octorotor.hpp"

namespace hamr::allocation {
namespace {

using test::random_B;

/// A "+" quadrotor, arm 0.5 m, yaw ratio 0.05 m: rotor 1 on +x (cw), 2 on +y
/// (ccw), 3 on -x (cw), 4 on -y (ccw); columns [1, y, -x, s kappa] (eq. (29)
/// form). Roll tau_x = 0.5 (u2 - u4), pitch tau_y = 0.5 (u3 - u1), yaw
/// tau_z = 0.05 (u1 + u3 - u2 - u4).
EffectivenessMatrix plus_quad() {
  EffectivenessMatrix B(4, 4);
  // clang-format off
  B << 1.0,  1.0, 1.0,  1.0,
       0.0,  0.5, 0.0, -0.5,
      -0.5,  0.0, 0.5,  0.0,
      0.05, -0.05, 0.05, -0.05;
  // clang-format on
  return B;
}

// Hand-solved, thrust given up: u_max = 10 N, demand T = 36 N, tau_x = 3 N m.
// tau_x = 3 needs u2 - u4 = 6, so u2 + u4 <= 14; yaw 0 would need u1 + u3 =
// u2 + u4, i.e. T <= 28: not attainable. Roll/pitch first (met exactly), then
// the largest thrust that keeps them: u1 = u3 = 10 (pitch 0), u2 = 10, u4 = 4,
// T = 34; the yaw left over is 0.05 (20 - 14) = 0.3 N m (demanded 0).
TEST(PrioritizedDesaturation, LiteralThrustsWhenThrustIsGivenUp) {
  const EffectivenessMatrix B = plus_quad();
  const Eigen::VectorXd lo = Eigen::VectorXd::Zero(4), hi = Eigen::VectorXd::Constant(4, 10.0);
  Eigen::VectorXd u(4);
  const PrioritizedReport rep = prioritized_bounded_least_squares(B, {36.0, 3.0, 0.0, 0.0}, lo, hi, u);
  EXPECT_TRUE(rep.converged);
  EXPECT_EQ(rep.stages, 3);
  const double tol = 1e-12;
  EXPECT_NEAR(u[0], 10.0, tol);
  EXPECT_NEAR(u[1], 10.0, tol);
  EXPECT_NEAR(u[2], 10.0, tol);
  EXPECT_NEAR(u[3], 4.0, tol);
  const Eigen::Vector4d v = B * u;
  EXPECT_NEAR(v[0], 34.0, tol);
  EXPECT_NEAR(v[1], 3.0, tol);
  EXPECT_NEAR(v[2], 0.0, tol);
  EXPECT_NEAR(v[3], 0.3, tol);
  // The bounded least squares spreads the error over all rows: it misses the roll demand.
  Eigen::VectorXd u_bls(4);
  bounded_least_squares(B, {36.0, 3.0, 0.0, 0.0}, lo, hi, u_bls);
  EXPECT_GT(std::abs((B * u_bls)[1] - 3.0), 1e-3);
}

// Hand-solved, yaw given up: demand T = 28 N, tau_x = 3 N m, tau_z = -1 N m.
// Roll and thrust are attainable together (u2 - u4 = 6, u1 + u3 = 28 - (u2 +
// u4)); the most negative yaw 0.05 (28 - 2 (u2 + u4)) under them needs
// u2 + u4 as large as possible: u2 = 10, u4 = 4, u1 = u3 = 7 (pitch 0), yaw 0.
TEST(PrioritizedDesaturation, LiteralThrustsWhenYawIsGivenUp) {
  const EffectivenessMatrix B = plus_quad();
  const Eigen::VectorXd lo = Eigen::VectorXd::Zero(4), hi = Eigen::VectorXd::Constant(4, 10.0);
  Eigen::VectorXd u(4);
  const PrioritizedReport rep = prioritized_bounded_least_squares(B, {28.0, 3.0, 0.0, -1.0}, lo, hi, u);
  EXPECT_TRUE(rep.converged);
  const double tol = 1e-12;
  EXPECT_NEAR(u[0], 7.0, tol);
  EXPECT_NEAR(u[1], 10.0, tol);
  EXPECT_NEAR(u[2], 7.0, tol);
  EXPECT_NEAR(u[3], 4.0, tol);
  const Eigen::Vector4d v = B * u;
  EXPECT_NEAR(v[0], 28.0, tol);
  EXPECT_NEAR(v[1], 3.0, tol);
  EXPECT_NEAR(v[3], 0.0, tol);
}

// Roll demand beyond the attainable range: the closest roll (u2 = 10, u4 = 0:
// tau_x = 5) is kept, then the thrust.
TEST(PrioritizedDesaturation, LiteralThrustsWhenRollIsUnattainable) {
  const EffectivenessMatrix B = plus_quad();
  const Eigen::VectorXd lo = Eigen::VectorXd::Zero(4), hi = Eigen::VectorXd::Constant(4, 10.0);
  Eigen::VectorXd u(4);
  // Thrust 20 with u2 + u4 = 10 leaves u1 + u3 = 10, pitch 0: u1 = u3 = 5; yaw 0.05 (10 - 10) = 0.
  prioritized_bounded_least_squares(B, {20.0, 8.0, 0.0, 0.0}, lo, hi, u);
  const double tol = 1e-12;
  EXPECT_NEAR(u[0], 5.0, tol);
  EXPECT_NEAR(u[1], 10.0, tol);
  EXPECT_NEAR(u[2], 5.0, tol);
  EXPECT_NEAR(u[3], 0.0, tol);
}

/// Brute force of one stage: the smallest |v_L - B_L u| over u in the box with
/// B_E u = v_E, over all 3^n assignments lower/upper/free (free rotors: the
/// minimum-norm solution of the equality-constrained least squares).
double brute_force_stage(const EffectivenessMatrix& B, const Eigen::Vector4d& v, const std::vector<int>& E,
                         const std::vector<int>& L, const Eigen::VectorXd& lo, const Eigen::VectorXd& hi) {
  const int n = static_cast<int>(B.cols());
  int combos = 1;
  for (int i = 0; i < n; ++i) combos *= 3;
  double best = std::numeric_limits<double>::infinity();
  const auto rows = [&](const std::vector<int>& R, const Eigen::MatrixXd& M) {
    Eigen::MatrixXd out(static_cast<Eigen::Index>(R.size()), M.cols());
    if (M.cols() == 0) return out;  // no free rotor: nothing to copy (and no block of a null pointer)
    for (std::size_t k = 0; k < R.size(); ++k) out.row(static_cast<Eigen::Index>(k)) = M.row(R[k]);
    return out;
  };
  for (int c = 0; c < combos; ++c) {
    Eigen::VectorXd u = Eigen::VectorXd::Zero(n);
    std::vector<int> free;
    int code = c;
    for (int i = 0; i < n; ++i, code /= 3) {
      if (code % 3 == 0) u[i] = lo[i];
      if (code % 3 == 1) u[i] = hi[i];
      if (code % 3 == 2) free.push_back(i);
    }
    const Eigen::VectorXd r = v - B * u;
    Eigen::MatrixXd Bf(4, static_cast<Eigen::Index>(free.size()));
    for (std::size_t k = 0; k < free.size(); ++k) Bf.col(static_cast<Eigen::Index>(k)) = B.col(free[k]);
    const Eigen::MatrixXd BE = rows(E, Bf), BL = rows(L, Bf);
    const Eigen::VectorXd rE = rows(E, r), rL = rows(L, r);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(free.size()));
    if (!free.empty()) {
      Eigen::MatrixXd N = Eigen::MatrixXd::Identity(x.size(), x.size());
      if (!E.empty()) {
        x = hamr::test::min_norm_least_squares(BE, rE);
        if ((BE * x - rE).norm() > 1e-9) continue;  // the equality cannot hold with these bounds
        N = hamr::test::null_space(BE);
      }
      if (N.cols() > 0) x += N * hamr::test::min_norm_least_squares(BL * N, rL - BL * x);
    } else if (E.size() > 0 && rE.norm() > 1e-9) {
      continue;
    }
    bool inside = true;
    for (std::size_t k = 0; k < free.size(); ++k) {
      const int i = free[k];
      u[i] = x[static_cast<Eigen::Index>(k)];
      inside = inside && u[i] >= lo[i] - 1e-12 && u[i] <= hi[i] + 1e-12;
    }
    if (!inside) continue;
    best = std::min(best, rows(L, v - B * u).norm());
  }
  return best;
}

// Random airframes with 4-6 rotors and mostly unattainable demands: every
// stage's residual equals the brute-force minimum given the rows of the earlier
// stages at the values reached (the lexicographic optimum, stage by stage),
// and no bounded least-squares solution is closer in roll/pitch.
TEST(PrioritizedDesaturation, EveryStageMatchesBruteForce) {
  std::mt19937_64 rng(2024);
  std::normal_distribution<double> normal(0.0, 1.0);
  int saturated = 0;
  for (int trial = 0; trial < 150; ++trial) {
    const int n = 4 + trial % 3;
    const EffectivenessMatrix B = random_B(rng, n);
    const Eigen::VectorXd lo = Eigen::VectorXd::Zero(n), hi = Eigen::VectorXd::Constant(n, 10.0);
    const Eigen::Vector4d u_v(10.0 * n * std::abs(normal(rng)) / 2.0, 2.0 * normal(rng), 2.0 * normal(rng),
                              0.3 * normal(rng));
    Eigen::VectorXd u(n);
    const PrioritizedReport rep = prioritized_bounded_least_squares(B, u_v, lo, hi, u);
    EXPECT_TRUE(rep.converged) << "trial " << trial;
    ASSERT_TRUE(u.minCoeff() >= 0.0 && u.maxCoeff() <= 10.0) << "trial " << trial;
    const Eigen::Vector4d reached = B * u;
    Eigen::Vector4d v_stage2 = u_v, v_stage3 = u_v;
    v_stage2.segment<2>(1) = reached.segment<2>(1);
    v_stage3.head<3>() = reached.head<3>();
    const double s1 = brute_force_stage(B, u_v, {}, {1, 2}, lo, hi);
    const double s2 = brute_force_stage(B, v_stage2, {1, 2}, {0}, lo, hi);
    const double s3 = brute_force_stage(B, v_stage3, {0, 1, 2}, {3}, lo, hi);
    EXPECT_NEAR((u_v - reached).segment<2>(1).norm(), s1, 1e-9) << "trial " << trial;
    EXPECT_NEAR(std::abs(u_v[0] - reached[0]), s2, 1e-9) << "trial " << trial;
    EXPECT_NEAR(std::abs(u_v[3] - reached[3]), s3, 1e-9) << "trial " << trial;
    Eigen::VectorXd u_bls(n);
    bounded_least_squares(B, u_v, lo, hi, u_bls);
    EXPECT_LE((u_v - reached).segment<2>(1).norm(), (u_v - B * u_bls).segment<2>(1).norm() + 1e-9) << "trial " << trial;
    saturated += (u_v - reached).norm() > 1e-6;
  }
  EXPECT_GE(saturated, 50);  // not vacuous: most demands were unattainable
}

// Attainable demands (u_v = B u0, u0 in the box) are met exactly, like bounded
// least squares: the reference octorotor (29) with random faults and random
// thrusts u0, many of them on the bounds.
TEST(PrioritizedDesaturation, AttainableDemandIsMetExactly) {
  using test::kUMax;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 300; ++trial) {
    EffectivenessMatrix B = test::reference_B_str();
    const int failed = trial % 9;  // 8: none
    if (failed < 8) B.col(failed).setZero();
    Eigen::VectorXd u0(8);
    for (int i = 0; i < 8; ++i) u0[i] = unit(rng) < 0.3 ? (unit(rng) < 0.5 ? 0.0 : kUMax) : kUMax * unit(rng);
    const Eigen::Vector4d u_v = B * u0;
    Eigen::VectorXd u(8);
    const PrioritizedReport rep =
        prioritized_bounded_least_squares(B, u_v, Eigen::VectorXd::Zero(8), Eigen::VectorXd::Constant(8, kUMax), u);
    EXPECT_TRUE(rep.converged) << "trial " << trial;
    EXPECT_LE((B * u - u_v).norm(), 1e-9 * u_v.norm()) << "trial " << trial;
    if (failed < 8) {
      EXPECT_EQ(u[failed], 0.0);
    }
  }
}

// The reference octorotor with rotors 1 and 8 lost (an adjacent opposite-spin
// pair, ACAI > 0) and a demand of hover thrust plus 6 N m of pitch torque
// towards the lost side: not attainable; the roll/pitch torque demanded is met
// when it can be, and the thrust is what gives.
TEST(PrioritizedDesaturation, OctorotorDoubleFailureKeepsAttitudeFirst) {
  using test::kUMax;
  EffectivenessMatrix B = test::reference_B_str();
  B.col(0).setZero();
  B.col(7).setZero();
  const Eigen::Vector4d u_v(test::kMass * test::kGravity, 0.0, -6.0, 0.0);
  const Eigen::VectorXd lo = Eigen::VectorXd::Zero(8), hi = Eigen::VectorXd::Constant(8, kUMax);
  Eigen::VectorXd u(8), u_bls(8);
  prioritized_bounded_least_squares(B, u_v, lo, hi, u);
  bounded_least_squares(B, u_v, lo, hi, u_bls);
  const Eigen::Vector4d v = B * u, v_bls = B * u_bls;
  ASSERT_GT((u_v - v_bls).norm(), 1e-3);  // not attainable
  EXPECT_NEAR(v[1], 0.0, 1e-9);
  EXPECT_NEAR(v[2], -6.0, 1e-9);
  EXPECT_LT(v[0], u_v[0]);
  EXPECT_EQ(u[0], 0.0);
  EXPECT_EQ(u[7], 0.0);
}

TEST(PrioritizedDesaturation, Algorithm1UsesItWhenTheBoundsAreViolated) {
  using test::kUMax;
  ControlAllocator alloc(test::reference_B_str(), kUMax);
  AllocationWeights w{Eigen::VectorXd::Ones(8), Eigen::VectorXd::Ones(8), false};
  AllocationOptions o;
  o.redefine_on_bounds = false;
  o.desaturation = Desaturation::Prioritized;
  Eigen::VectorXd xi = Eigen::VectorXd::Ones(8);
  xi[0] = 0.0;
  xi[7] = 0.0;
  const AllocationResult r = alloc.allocate({test::kMass * test::kGravity, 0.0, -6.0, 0.0}, xi, w, o);
  EXPECT_EQ(r.stage, AllocationStage::Prioritized);
  EXPECT_EQ(r.status, AllocationStatus::Saturated);
  EXPECT_NEAR(r.unallocated[2], 0.0, 1e-9);
  EXPECT_GT(r.unallocated[0], 0.0);
  // Within the bounds the policy weights still decide (stage 1).
  const AllocationResult h = alloc.allocate(test::hover(), Eigen::VectorXd::Ones(8), w, o);
  EXPECT_EQ(h.stage, AllocationStage::PolicyWeights);
  // Desaturation::Clamp forces the clamp even with the redefinition.
  o.redefine_on_bounds = true;
  o.desaturation = Desaturation::Clamp;
  const AllocationResult c = alloc.allocate({test::kMass * test::kGravity, 0.0, -6.0, 0.0}, xi, w, o);
  EXPECT_EQ(c.stage, AllocationStage::Clamped);
}

TEST(PrioritizedDesaturation, NoHeapAllocation) {
  if (!hamr::test::malloc_counting_supported()) GTEST_SKIP() << "allocation counting unavailable";
  using test::kUMax;
  EffectivenessMatrix B = test::reference_B_str();
  B.col(0).setZero();
  B.col(7).setZero();
  const Eigen::VectorXd lo = Eigen::VectorXd::Zero(8), hi = Eigen::VectorXd::Constant(8, kUMax);
  Eigen::VectorXd u(8);
  const Eigen::Vector4d u_v(test::kMass * test::kGravity, 1.0, -6.0, 0.5);
  hamr::test::MallocCounter counter;
  prioritized_bounded_least_squares(B, u_v, lo, hi, u);
  EXPECT_EQ(counter.count(), 0);
}

TEST(PrioritizedDesaturation, RejectsBadInput) {
  const EffectivenessMatrix B = plus_quad();
  const Eigen::VectorXd lo = Eigen::VectorXd::Zero(4), hi = Eigen::VectorXd::Constant(4, 10.0);
  Eigen::VectorXd u(4), short_u(3);
  const Eigen::Vector4d u_v(20.0, 0.0, 0.0, 0.0);
  EXPECT_THROW(prioritized_bounded_least_squares(B, u_v, lo, hi, short_u), std::invalid_argument);
  EXPECT_THROW(prioritized_bounded_least_squares(B, Eigen::Vector4d::Constant(std::nan("")), lo, hi, u),
               std::invalid_argument);
  EXPECT_THROW(prioritized_bounded_least_squares(B, u_v, lo, hi, u, {0, 0, 0, 4}), std::invalid_argument);
  EXPECT_THROW(prioritized_bounded_least_squares(B, u_v, hi, lo, u), std::invalid_argument);
}

}  // namespace
}  // namespace hamr::allocation
