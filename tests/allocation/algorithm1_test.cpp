// Tests of Algorithm 1 (30)-(33) with the partition (44) and its fallbacks.

#include "hamr/allocation/algorithm1.hpp"

#include <gtest/gtest.h>

#include <Eigen/QR>
#include <array>
#include <random>
#include <stdexcept>
#include <vector>

#include "hamr/allocation/policies.hpp"
#include "linalg.hpp"
#include "reference_octorotor.hpp"

namespace hamr::allocation {
namespace {

using test::kGravity;
using test::kMass;
using test::kUMax;
using test::reference_B_str;

const Eigen::VectorXd kUMin = Eigen::VectorXd::Zero(8);
const Eigen::VectorXd kUMaxV = Eigen::VectorXd::Constant(8, kUMax);

AllocationResult run(const EffectivenessMatrix& B_CA, std::span<const VirtualControlPart> parts, bool redefine) {
  Algorithm1Workspace ws(static_cast<int>(B_CA.cols()));
  AllocationResult out;
  AllocationOptions o;
  o.redefine_on_bounds = redefine;
  algorithm1(B_CA, parts, kUMin, kUMaxV, o, ws, out);
  return out;
}

AllocationResult run_single(const EffectivenessMatrix& B_CA, const Eigen::Vector4d& u_v, const Eigen::VectorXd& W,
                            bool redefine) {
  const std::array<VirtualControlPart, 1> parts{{{u_v, W}}};
  return run(B_CA, parts, redefine);
}

void expect_in_bounds(const AllocationResult& r) {
  ASSERT_TRUE(r.u_T.allFinite());
  EXPECT_GE(r.u_T.minCoeff(), 0.0);
  EXPECT_LE(r.u_T.maxCoeff(), kUMax);
}

/// Residual of u in the range of W B^T (the second defining property of (31)).
double range_residual(const EffectivenessMatrix& B, const Eigen::VectorXd& W, const Eigen::VectorXd& u) {
  const Eigen::MatrixXd A = W.asDiagonal() * B.transpose();  // n x 4
  const Eigen::Vector4d lambda = A.colPivHouseholderQr().solve(u);
  return (A * lambda - u).norm();
}

Eigen::VectorXd table3_R0() {
  Eigen::VectorXd R(8);
  R << 0.83, 0.95, 0.89, 0.97, 0.94, 1.0, 1.0, 0.72;  // Table 3 initial reliabilities
  return R;
}

TEST(Algorithm1, Eq44PartitionSplitsThrustFromTorques) {
  const Eigen::Vector4d u_v(78.5, 0.3, -0.7, 0.02);
  const auto p = partition_thrust_torque(u_v);
  EXPECT_EQ(p[0], Eigen::Vector4d(78.5, 0.0, 0.0, 0.0));
  EXPECT_EQ(p[1], Eigen::Vector4d(0.0, 0.3, -0.7, 0.02));
  EXPECT_EQ(p[0] + p[1], u_v);  // (30)
}

// (31)-(32): with the B* weights (43)/(46) of Table 3's R^0 and the partition
// (44), each u_T,i is defined by B_CA u_T,i = u_v,i and u_T,i in range(W_i_inv
// B_CA^T); u_T is their sum (32) and meets (33), so the status is Exact.
TEST(Algorithm1, Eq31And32EachPartSolvesItsOwnProblemAndTheySum) {
  std::mt19937 rng(3132);
  const EffectivenessMatrix B = reference_B_str();
  const AllocationWeights w = policy_weights(Policy::BStar, Eigen::VectorXd::Zero(8), table3_R0());
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Vector4d u_v = test::near_hover(rng, B);
    const auto uv = partition_thrust_torque(u_v);
    const std::array<VirtualControlPart, 2> parts{{{uv[0], w.W1_inv}, {uv[1], w.W2_inv}}};
    const AllocationResult r = run(B, parts, true);
    ASSERT_EQ(r.status, AllocationStatus::Exact);
    EXPECT_EQ(r.stage, AllocationStage::PolicyWeights);
    EXPECT_FALSE(r.policy_singular);
    Eigen::VectorXd sum = Eigen::VectorXd::Zero(8);
    for (int p = 0; p < 2; ++p) {
      const Eigen::VectorXd& W = p == 0 ? w.W1_inv : w.W2_inv;
      const GeneralizedInverseResult part = generalized_inverse(B, W, uv[p]);
      ASSERT_EQ(part.status, InverseStatus::Regular);
      EXPECT_LE((B * part.u_T - uv[p]).cwiseAbs().maxCoeff(), 1e-9);
      EXPECT_LE(range_residual(B, W, part.u_T), 1e-9 * (1.0 + part.u_T.norm()));
      sum += part.u_T;
    }
    EXPECT_LE((r.u_T - sum).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LE((B * r.u_T - u_v).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LE(r.unallocated.cwiseAbs().maxCoeff(), 1e-9);
    expect_in_bounds(r);
  }
}

// (33) violated by the policy weights -> Algorithm 1 redefines W_i_inv = I
// (RedefinedWeights, the minimum-norm solution); without redefinition the
// generalized inverse is clamped (Saturated) and the unallocated part is
// reported.
TEST(Algorithm1, Eq33ViolationRedefinesTheWeightsToIdentity) {
  const EffectivenessMatrix B = reference_B_str();
  Eigen::VectorXd W1 = Eigen::VectorXd::Ones(8);
  W1[0] = W1[4] = 100.0;  // rotors 1 and 5 preferred for thrust
  const Eigen::VectorXd W2 = Eigen::VectorXd::Ones(8);
  const Eigen::Vector4d u_v(1.5 * kMass * kGravity, 0.2, -0.1, 0.01);
  const auto uv = partition_thrust_torque(u_v);
  // Precondition: the policy weights violate (33).
  const Eigen::VectorXd policy = generalized_inverse(B, W1, uv[0]).u_T + generalized_inverse(B, W2, uv[1]).u_T;
  ASSERT_GT(policy.maxCoeff(), kUMax);

  const std::array<VirtualControlPart, 2> parts{{{uv[0], W1}, {uv[1], W2}}};
  const AllocationResult r = run(B, parts, true);
  ASSERT_EQ(r.status, AllocationStatus::RedefinedWeights);
  EXPECT_EQ(r.stage, AllocationStage::IdentityWeights);
  EXPECT_LE((B * r.u_T - u_v).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LE(range_residual(B, Eigen::VectorXd::Ones(8), r.u_T), 1e-9 * r.u_T.norm());
  EXPECT_LE(r.unallocated.cwiseAbs().maxCoeff(), 1e-9);
  expect_in_bounds(r);

  const AllocationResult c = run(B, parts, false);
  ASSERT_EQ(c.status, AllocationStatus::Saturated);
  EXPECT_EQ(c.stage, AllocationStage::Clamped);
  for (int i = 0; i < 8; ++i) EXPECT_NEAR(c.u_T[i], std::clamp(policy[i], 0.0, kUMax), 1e-12);
  EXPECT_GT(c.unallocated.norm(), 1e-3);
  EXPECT_LE((c.unallocated - (u_v - B * c.u_T)).cwiseAbs().maxCoeff(), 1e-12);
  expect_in_bounds(c);
}

// Infeasible thrust T = 10 u_max: stage 4 saturates every rotor; since the
// columns of (29) sum to [8, 0, 0, 0], the unallocated part is exactly
// [T - 8 u_max, 0, 0, 0].
TEST(Algorithm1, BoundedLeastSquaresReportsTheUnallocatedThrust) {
  const EffectivenessMatrix B = reference_B_str();
  const Eigen::Vector4d u_v(10.0 * kUMax, 0.0, 0.0, 0.0);
  for (bool redefine : {true, false}) {
    const AllocationResult r = run_single(B, u_v, Eigen::VectorXd::Ones(8), redefine);
    EXPECT_EQ(r.status, AllocationStatus::Saturated);
    expect_in_bounds(r);
    for (int i = 0; i < 8; ++i) EXPECT_NEAR(r.u_T[i], kUMax, 1e-12);
    EXPECT_NEAR(r.unallocated[0], 2.0 * kUMax, 1e-9);
    EXPECT_NEAR(r.unallocated.tail<3>().norm(), 0.0, 1e-12);
  }
}

// A pitch torque tau_y = 17 N m at hover thrust: the W = I solution
// m g / 8 - 0.625 tau_y is negative on rotor 1 (sum x_i^2 = 4 l^2 = 0.64), so
// Algorithm 1's redefinition fails (33) and stage 4 (bounded least squares)
// fixes rotor 1 at 0 and meets u_v with the others (a solution with a rotor
// on its limit exists), unlike the plain clamp of the unstarred path.
TEST(Algorithm1, BoundedLeastSquaresMeetsUvAroundASaturatedRotor) {
  const EffectivenessMatrix B = reference_B_str();
  const Eigen::Vector4d u_v(kMass * kGravity, 0.0, 17.0, 0.0);
  const Eigen::VectorXd u_pinv = generalized_inverse(B, Eigen::VectorXd::Ones(8), u_v).u_T;
  ASSERT_NEAR(u_pinv[0], kMass * kGravity / 8.0 - 0.625 * 17.0, 1e-9);
  ASSERT_LT(u_pinv[0], 0.0);
  ASSERT_LE(u_pinv.maxCoeff(), kUMax);

  const AllocationResult r = run_single(B, u_v, Eigen::VectorXd::Ones(8), true);
  EXPECT_EQ(r.status, AllocationStatus::Saturated);
  EXPECT_EQ(r.stage, AllocationStage::BoundedLeastSquares);
  EXPECT_TRUE(r.bls_converged);
  EXPECT_GE(r.bls_solves, 2);
  EXPECT_EQ(r.u_T[0], 0.0);
  EXPECT_LE(r.unallocated.cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LE((B * r.u_T - u_v).cwiseAbs().maxCoeff(), 1e-9);
  expect_in_bounds(r);
  // The free rotors carry the minimum-norm solution of the reduced problem.
  EffectivenessMatrix B_free = B.rightCols(7);
  const Eigen::VectorXd u_free = hamr::test::min_norm_least_squares(Eigen::MatrixXd(B_free), u_v);
  EXPECT_LE((r.u_T.tail(7) - u_free).cwiseAbs().maxCoeff(), 1e-9);

  const AllocationResult c = run_single(B, u_v, Eigen::VectorXd::Ones(8), false);
  EXPECT_EQ(c.stage, AllocationStage::Clamped);
  EXPECT_GT(c.unallocated.norm(), 0.1);
  expect_in_bounds(c);
}

// Rotor 1 failed (xi_1 = 0, R_1 = 0 for the prognostics): u_T,1 = 0 and the
// remaining rotors still meet u_v near hover, with B* weights.
TEST(Algorithm1, Eq28FailedRotorGetsZeroAndTheRestMeetsUv) {
  std::mt19937 rng(128);
  const EffectivenessMatrix B_str = reference_B_str();
  Eigen::VectorXd xi = Eigen::VectorXd::Ones(8);
  xi[0] = 0.0;
  EffectivenessMatrix B_CA;
  effective_matrix(B_str, xi, B_CA);
  Eigen::VectorXd R = table3_R0();
  R[0] = 0.0;
  const AllocationWeights w = policy_weights(Policy::BStar, Eigen::VectorXd::Zero(8), R);
  for (int trial = 0; trial < 50; ++trial) {
    // hover plus small torques (+-0.5 N m roll/pitch, +-0.05 N m yaw)
    const Eigen::Vector4d u_v =
        test::hover() + Eigen::Vector4d(test::uniform(rng, 1, -5.0, 5.0)[0], test::uniform(rng, 1, -0.5, 0.5)[0],
                                        test::uniform(rng, 1, -0.5, 0.5)[0], test::uniform(rng, 1, -0.05, 0.05)[0]);
    const auto uv = partition_thrust_torque(u_v);
    const std::array<VirtualControlPart, 2> parts{{{uv[0], w.W1_inv}, {uv[1], w.W2_inv}}};
    const AllocationResult r = run(B_CA, parts, true);
    ASSERT_TRUE(r.status == AllocationStatus::Exact || r.status == AllocationStatus::RedefinedWeights)
        << to_string(r.status);
    EXPECT_EQ(r.u_T[0], 0.0);
    EXPECT_LE((B_CA * r.u_T - u_v).cwiseAbs().maxCoeff(), 1e-9);
    expect_in_bounds(r);
  }
}

// Cut set C_1 = {1, 2} of (47): rotor 1 failed and W_inv_2 = 0 (Case A's
// restricted use). The single-matrix generalized inverse needs a negative
// thrust: clamped, it leaves a large unallocated part (the loss of control of
// Case A); Algorithm 1's redefinition W = I brings rotor 2 back and is exact.
TEST(Algorithm1, Eq47CutSet12ClampedLosesControlRedefinitionRecovers) {
  const EffectivenessMatrix B_str = reference_B_str();
  Eigen::VectorXd xi = Eigen::VectorXd::Ones(8);
  xi[0] = 0.0;
  EffectivenessMatrix B_CA;
  effective_matrix(B_str, xi, B_CA);
  Eigen::VectorXd W = Eigen::VectorXd::Ones(8);
  W[1] = 0.0;
  const AllocationResult a = run_single(B_CA, test::hover(), W, false);
  EXPECT_EQ(a.status, AllocationStatus::Saturated);
  EXPECT_EQ(a.stage, AllocationStage::Clamped);
  EXPECT_GT(a.unallocated.norm(), 0.1);
  EXPECT_EQ(a.u_T[0], 0.0);
  EXPECT_EQ(a.u_T[1], 0.0);
  expect_in_bounds(a);

  const AllocationResult s = run_single(B_CA, test::hover(), W, true);
  EXPECT_EQ(s.status, AllocationStatus::RedefinedWeights);
  EXPECT_EQ(s.u_T[0], 0.0);
  EXPECT_GT(s.u_T[1], 0.0);
  EXPECT_LE(s.unallocated.cwiseAbs().maxCoeff(), 1e-9);
  expect_in_bounds(s);
}

// All weights zero: M = 0 for every (31). Without redefinition -> Singular via
// bounded least squares (the nominal m g / 8 at hover, the minimum-norm
// solution, inside the bounds); with it -> the identity stage.
TEST(Algorithm1, AllWeightsZeroFallsBack) {
  const EffectivenessMatrix B = reference_B_str();
  const AllocationResult a = run_single(B, test::hover(), Eigen::VectorXd::Zero(8), false);
  EXPECT_EQ(a.status, AllocationStatus::Singular);
  EXPECT_EQ(a.stage, AllocationStage::BoundedLeastSquares);
  EXPECT_TRUE(a.policy_singular);
  expect_in_bounds(a);
  for (int i = 0; i < 8; ++i) EXPECT_NEAR(a.u_T[i], kMass * kGravity / 8.0, 1e-9);
  EXPECT_LE(a.unallocated.cwiseAbs().maxCoeff(), 1e-9);

  const AllocationResult s = run_single(B, test::hover(), Eigen::VectorXd::Zero(8), true);
  EXPECT_EQ(s.status, AllocationStatus::RedefinedWeights);
  EXPECT_TRUE(s.policy_singular);
  expect_in_bounds(s);
}

// Only the N rotors {3, 4, 7, 8} effective (xi = 0 on the P mesh 1, 2, 5, 6):
// rank(B_CA) = 3, every exact stage is singular. The output is stage 4's
// least-squares thrust, i.e. the minimum-norm least-squares solution of
// B_CA u = u_v (compared with a complete orthogonal decomposition), which is
// inside the bounds at hover; the unallocated part is mostly yaw.
TEST(Algorithm1, RankDeficientBcaGivesTheLeastSquaresThrust) {
  const EffectivenessMatrix B_str = reference_B_str();
  Eigen::VectorXd xi = Eigen::VectorXd::Ones(8);
  xi[0] = xi[1] = xi[4] = xi[5] = 0.0;
  EffectivenessMatrix B_CA;
  effective_matrix(B_str, xi, B_CA);
  const Eigen::VectorXd u_ls = hamr::test::min_norm_least_squares(Eigen::MatrixXd(B_CA), test::hover());
  ASSERT_GE(u_ls.minCoeff(), 0.0);
  ASSERT_LE(u_ls.maxCoeff(), kUMax);
  for (bool redefine : {true, false}) {
    const AllocationResult r = run_single(B_CA, test::hover(), Eigen::VectorXd::Ones(8), redefine);
    EXPECT_EQ(r.status, AllocationStatus::Singular);
    EXPECT_EQ(r.stage, AllocationStage::BoundedLeastSquares);
    expect_in_bounds(r);
    for (int i : {0, 1, 4, 5}) EXPECT_EQ(r.u_T[i], 0.0);
    EXPECT_LE((r.u_T - u_ls).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LE((r.unallocated - (test::hover() - B_CA * r.u_T)).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_GT(std::abs(r.unallocated[3]), 1.0);  // ~ k_d/k_b m g of yaw cannot be produced
  }
}

// Thrusts in the closed tolerance band of (33) count as inside and are clamped
// onto the bound: the exact hover split is accepted with u_max = m g / 8.
TEST(Algorithm1, Eq33ClosedBoundsWithTolerance) {
  const EffectivenessMatrix B = reference_B_str();
  const Eigen::VectorXd u_max = Eigen::VectorXd::Constant(8, kMass * kGravity / 8.0);
  Algorithm1Workspace ws(8);
  AllocationResult out;
  const Eigen::VectorXd W = Eigen::VectorXd::Ones(8);
  const std::array<VirtualControlPart, 1> parts{{{test::hover(), W}}};
  algorithm1(B, parts, kUMin, u_max, AllocationOptions{}, ws, out);
  EXPECT_EQ(out.status, AllocationStatus::Exact);
  EXPECT_LE(out.u_T.maxCoeff(), kMass * kGravity / 8.0);
  EXPECT_TRUE(within_bounds(out.u_T, kUMin, u_max, 0.0));
  Eigen::VectorXd u = Eigen::VectorXd::Zero(8);
  u[2] = -1e-10;
  EXPECT_TRUE(within_bounds(u, kUMin, u_max, 1e-9));
  EXPECT_FALSE(within_bounds(u, kUMin, u_max, 1e-11));
}

TEST(Algorithm1, RejectsBadInput) {
  const EffectivenessMatrix B = reference_B_str();
  Algorithm1Workspace ws(8);
  AllocationResult out;
  Eigen::VectorXd W = Eigen::VectorXd::Ones(8);
  const std::array<VirtualControlPart, 1> parts{{{test::hover(), W}}};
  EXPECT_THROW(algorithm1(B, std::span<const VirtualControlPart>(), kUMin, kUMaxV, AllocationOptions{}, ws, out),
               std::invalid_argument);
  Algorithm1Workspace ws7(7);
  EXPECT_THROW(algorithm1(B, parts, kUMin, kUMaxV, AllocationOptions{}, ws7, out), std::invalid_argument);
  const Eigen::VectorXd bad_min = Eigen::VectorXd::Constant(8, 1.0);
  EXPECT_THROW(algorithm1(B, parts, bad_min, kUMaxV, AllocationOptions{}, ws, out), std::invalid_argument);
  Eigen::VectorXd Wn = W;
  Wn[5] = -1.0;
  const std::array<VirtualControlPart, 1> bad{{{test::hover(), Wn}}};
  EXPECT_THROW(algorithm1(B, bad, kUMin, kUMaxV, AllocationOptions{}, ws, out), std::invalid_argument);
  const std::array<VirtualControlPart, 1> nan_uv{{{Eigen::Vector4d(std::nan(""), 0.0, 0.0, 0.0), W}}};
  EXPECT_THROW(algorithm1(B, nan_uv, kUMin, kUMaxV, AllocationOptions{}, ws, out), std::invalid_argument);
  EXPECT_THROW(Algorithm1Workspace(0), std::invalid_argument);
}

}  // namespace
}  // namespace hamr::allocation
