// Tests of the weighted generalized inverse (26)-(28).

#include "hamr/allocation/generalized_inverse.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <random>
#include <stdexcept>
#include <vector>

#include "linalg.hpp"
#include "reference_octorotor.hpp"

namespace hamr::allocation {
namespace {

using test::kGravity;
using test::kMass;
using test::kRotors;
using test::reference_B_str;

double cost(const Eigen::VectorXd& u, const Eigen::VectorXd& W_inv) {
  return 0.5 * u.cwiseProduct(W_inv.cwiseInverse()).dot(u);  // 1/2 u^T W u, W = W_inv^{-1}
}

TEST(GeneralizedInverse, Eq28EffectiveMatrixScalesEachColumnByXi) {
  const EffectivenessMatrix B = reference_B_str();
  Eigen::VectorXd xi(8);
  xi << 1.0, 0.0, 0.5, 1.0, 0.25, 1.0, 1.0, 0.75;
  EffectivenessMatrix B_CA;
  effective_matrix(B, xi, B_CA);
  ASSERT_EQ(B_CA.cols(), 8);
  for (int i = 0; i < 8; ++i) {
    for (int r = 0; r < 4; ++r) EXPECT_EQ(B_CA(r, i), xi[i] * B(r, i));
  }
  xi[3] = 1.5;
  EXPECT_THROW(effective_matrix(B, xi, B_CA), std::invalid_argument);
  xi[3] = -0.1;
  EXPECT_THROW(effective_matrix(B, xi, B_CA), std::invalid_argument);
  xi[3] = std::nan("");
  EXPECT_THROW(effective_matrix(B, xi, B_CA), std::invalid_argument);
  EXPECT_THROW(effective_matrix(B, Eigen::VectorXd::Ones(7), B_CA), std::invalid_argument);
}

// (27) satisfies the constraint of (26) for random positive weights and
// random virtual controls (also with partially effective rotors).
TEST(GeneralizedInverse, Eq27SatisfiesTheConstraintOf26) {
  std::mt19937 rng(2701);
  const EffectivenessMatrix B_str = reference_B_str();
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::VectorXd W_inv = test::uniform(rng, 8, 0.01, 10.0);
    const Eigen::VectorXd xi = test::uniform(rng, 8, 0.3, 1.0);
    EffectivenessMatrix B_CA;
    effective_matrix(B_str, xi, B_CA);
    const Eigen::Vector4d u_v = test::uniform(rng, 4, -20.0, 100.0);
    const GeneralizedInverseResult r = generalized_inverse(B_CA, W_inv, u_v);
    ASSERT_EQ(r.status, InverseStatus::Regular);
    EXPECT_GE(r.rcond, kDefaultRcondThreshold);
    EXPECT_LE((B_CA * r.u_T - u_v).cwiseAbs().maxCoeff(), 1e-9) << "trial " << trial;
  }
}

// A kept factorisation of M (GeneralizedInverseFactor) solves (27) for every
// u_v bit for bit as the one-shot kernel does, says which inputs it holds,
// and keeps the singular verdict (a failed rotor pair leaving a virtual
// control component without a rotor).
TEST(GeneralizedInverse, Eq27KeptFactorisationSolvesAsTheKernel) {
  std::mt19937 rng(2702);
  const EffectivenessMatrix B_str = reference_B_str();
  const Eigen::VectorXd W_inv = test::uniform(rng, 8, 0.01, 10.0);
  EffectivenessMatrix B_CA;
  effective_matrix(B_str, test::uniform(rng, 8, 0.3, 1.0), B_CA);
  GeneralizedInverseFactor f(8);
  f.factor(B_CA, W_inv);
  EXPECT_TRUE(f.factors(B_CA, W_inv, kDefaultRcondThreshold));
  Eigen::VectorXd other = W_inv;
  other[4] *= 1.0 + 1e-15;
  EXPECT_FALSE(f.factors(B_CA, other, kDefaultRcondThreshold));
  EXPECT_FALSE(f.factors(B_CA, W_inv, 1e-8));
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Vector4d u_v = test::uniform(rng, 4, -20.0, 100.0);
    Eigen::VectorXd kept(8), once(8);
    const InverseReport a = f.solve(u_v, kept);
    const InverseReport b = solve_generalized_inverse(B_CA, W_inv, u_v, once);
    EXPECT_EQ(a.status, b.status);
    EXPECT_EQ(a.rcond, b.rcond);
    EXPECT_EQ(kept, once) << "trial " << trial;  // the same arithmetic, not merely close
  }
  // Every rotor producing yaw removed: M has a zero diagonal entry.
  Eigen::VectorXd no_yaw = Eigen::VectorXd::Ones(8);
  for (int i = 0; i < 8; ++i) no_yaw[i] = B_str(3, i) != 0.0 ? 0.0 : 1.0;
  f.factor(B_str, no_yaw);
  Eigen::VectorXd u(8);
  EXPECT_EQ(f.solve(Eigen::Vector4d(80.0, 0.0, 0.0, 0.0), u).status, InverseStatus::Singular);
  EXPECT_EQ(u, Eigen::VectorXd::Zero(8));
  EXPECT_THROW(GeneralizedInverseFactor(8).solve(Eigen::Vector4d::Zero(), u), std::logic_error);
}

// (27) is the minimiser of (26): the gradient W u_T is orthogonal to the null
// space of B_CA (first-order condition) and every null-space perturbation
// strictly increases 1/2 u^T W u.
TEST(GeneralizedInverse, Eq27IsTheMinimumOf26) {
  std::mt19937 rng(2602);
  const EffectivenessMatrix B = reference_B_str();
  const Eigen::MatrixXd N = hamr::test::null_space(Eigen::MatrixXd(B));
  ASSERT_EQ(N.cols(), 4);  // 8 rotors, rank 4
  ASSERT_LE((B * N).cwiseAbs().maxCoeff(), 1e-12);
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::VectorXd W_inv = test::uniform(rng, 8, 0.05, 5.0);
    const Eigen::Vector4d u_v = test::near_hover(rng, B);
    const GeneralizedInverseResult r = generalized_inverse(B, W_inv, u_v);
    ASSERT_EQ(r.status, InverseStatus::Regular);
    const Eigen::VectorXd grad = r.u_T.cwiseQuotient(W_inv);  // W u
    EXPECT_LE((N.transpose() * grad).cwiseAbs().maxCoeff(), 1e-9 * grad.norm());
    const double J0 = cost(r.u_T, W_inv);
    for (int k = 0; k < 20; ++k) {
      const Eigen::VectorXd z = test::uniform(rng, 4, -1.0, 1.0);
      for (double eps : {1e-3, 1e-1, 1.0}) {
        const Eigen::VectorXd u = r.u_T + eps * N * z;
        EXPECT_LE((B * u - u_v).norm(), 1e-9);  // still feasible for (26)
        EXPECT_GT(cost(u, W_inv), J0) << "trial " << trial << " eps " << eps;
      }
    }
  }
}

TEST(GeneralizedInverse, NominalHoverGivesMgOver8PerRotor) {
  const GeneralizedInverseResult r = generalized_inverse(reference_B_str(), Eigen::VectorXd::Ones(8), test::hover());
  ASSERT_EQ(r.status, InverseStatus::Regular);
  for (int i = 0; i < 8; ++i) EXPECT_NEAR(r.u_T[i], kMass * kGravity / 8.0, 1e-12);
}

// Rotors without effectiveness (xi_i = 0) or without weight get exactly 0.
TEST(GeneralizedInverse, Eq28FailedOrUnweightedRotorGetsZero) {
  const EffectivenessMatrix B_str = reference_B_str();
  Eigen::VectorXd xi = Eigen::VectorXd::Ones(8);
  xi[0] = 0.0;
  Eigen::VectorXd W = Eigen::VectorXd::Ones(8);
  W[3] = 0.0;
  EffectivenessMatrix B_CA;
  effective_matrix(B_str, xi, B_CA);
  const Eigen::Vector4d u_v(kMass * kGravity, 0.3, -0.2, 0.05);
  const GeneralizedInverseResult r = generalized_inverse(B_CA, W, u_v);
  ASSERT_EQ(r.status, InverseStatus::Regular);
  EXPECT_EQ(r.u_T[0], 0.0);
  EXPECT_EQ(r.u_T[3], 0.0);
  EXPECT_LE((B_CA * r.u_T - u_v).cwiseAbs().maxCoeff(), 1e-9);
}

// All weights zero: M = 0. Status Singular, u_T = 0 (finite), no NaN.
TEST(GeneralizedInverse, AllWeightsZeroIsSingular) {
  const GeneralizedInverseResult r = generalized_inverse(reference_B_str(), Eigen::VectorXd::Zero(8), test::hover());
  EXPECT_EQ(r.status, InverseStatus::Singular);
  EXPECT_TRUE(r.u_T.allFinite());
  EXPECT_EQ(r.u_T, Eigen::VectorXd::Zero(8));
}

// Only the N mesh {3, 4, 7, 8} usable (W_inv = 0 on rotors 1, 2 and xi = 0
// on 5, 6): every usable column has tau_z = -k_d/k_b * T, so rank(M) = 3.
TEST(GeneralizedInverse, OnlyOneSpinDirectionLeftIsSingular) {
  const EffectivenessMatrix B_str = reference_B_str();
  Eigen::VectorXd xi = Eigen::VectorXd::Ones(8);
  xi[4] = xi[5] = 0.0;
  Eigen::VectorXd W = Eigen::VectorXd::Ones(8);
  W[0] = W[1] = 0.0;
  EffectivenessMatrix B_CA;
  effective_matrix(B_str, xi, B_CA);
  const GeneralizedInverseResult r = generalized_inverse(B_CA, W, test::hover());
  EXPECT_EQ(r.status, InverseStatus::Singular);
  EXPECT_LT(r.rcond, kDefaultRcondThreshold);
  EXPECT_TRUE(r.u_T.allFinite());
  EXPECT_EQ(r.u_T, Eigen::VectorXd::Zero(8));
}

// Ill-conditioned M: the P rotors with weight 1e-13, the N rotors with 1. The
// equilibrated rcond is of the order of that weight ratio, below the default
// threshold; it is accepted with a smaller threshold, and a moderate ratio
// (1e-4) is regular with the default threshold.
TEST(GeneralizedInverse, IllConditionedBelowThresholdIsSingular) {
  const EffectivenessMatrix B = reference_B_str();
  const std::array<int, 4> P{0, 1, 4, 5};
  for (double eps : {1e-13, 1e-4}) {
    Eigen::VectorXd W = Eigen::VectorXd::Ones(8);
    for (int i : P) W[i] = eps;
    const GeneralizedInverseResult r = generalized_inverse(B, W, test::hover());
    if (eps < 1e-10) {
      EXPECT_EQ(r.status, InverseStatus::Singular);
      EXPECT_LT(r.rcond, kDefaultRcondThreshold);
      EXPECT_GT(r.rcond, 0.0);
      EXPECT_EQ(r.u_T, Eigen::VectorXd::Zero(8));
      const GeneralizedInverseResult loose = generalized_inverse(B, W, test::hover(), 1e-16);
      EXPECT_EQ(loose.status, InverseStatus::Regular);
      EXPECT_TRUE(loose.u_T.allFinite());
    } else {
      ASSERT_EQ(r.status, InverseStatus::Regular);
      EXPECT_LE((B * r.u_T - test::hover()).cwiseAbs().maxCoeff(), 1e-9);
    }
  }
}

// Cut set C_1 = {1, 2} of (47): rotor 1 failed (xi_1 = 0) and rotor 2 not used
// (W_inv_2 = 0). M stays regular (rotors 3..8 span R^4), but the unique
// minimiser of (26) for hover needs a negative thrust: the bounds (33) cannot
// hold, which is why {1, 2} is a cut set of the bounded problem.
TEST(GeneralizedInverse, Eq47CutSet12IsRegularButNeedsNegativeThrust) {
  const EffectivenessMatrix B_str = reference_B_str();
  Eigen::VectorXd xi = Eigen::VectorXd::Ones(8);
  xi[0] = 0.0;
  Eigen::VectorXd W = Eigen::VectorXd::Ones(8);
  W[1] = 0.0;
  EffectivenessMatrix B_CA;
  effective_matrix(B_str, xi, B_CA);
  const GeneralizedInverseResult r = generalized_inverse(B_CA, W, test::hover());
  ASSERT_EQ(r.status, InverseStatus::Regular);
  EXPECT_LE((B_CA * r.u_T - test::hover()).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT(r.u_T.minCoeff(), 0.0);
}

TEST(GeneralizedInverse, RejectsBadInput) {
  const EffectivenessMatrix B = reference_B_str();
  Eigen::VectorXd W = Eigen::VectorXd::Ones(8);
  W[2] = -1.0;
  EXPECT_THROW(generalized_inverse(B, W, test::hover()), std::invalid_argument);
  W[2] = std::numeric_limits<double>::infinity();
  EXPECT_THROW(generalized_inverse(B, W, test::hover()), std::invalid_argument);
  W[2] = std::nan("");
  EXPECT_THROW(generalized_inverse(B, W, test::hover()), std::invalid_argument);
  EXPECT_THROW(generalized_inverse(B, Eigen::VectorXd::Ones(7), test::hover()), std::invalid_argument);
  EXPECT_THROW(generalized_inverse(B, Eigen::VectorXd::Ones(8), Eigen::Vector4d(std::nan(""), 0.0, 0.0, 0.0)),
               std::invalid_argument);
  EXPECT_THROW(generalized_inverse(B, Eigen::VectorXd::Ones(8), test::hover(), 0.0), std::invalid_argument);
  Eigen::VectorXd u(7);
  EXPECT_THROW(solve_generalized_inverse(B, Eigen::VectorXd::Ones(8), test::hover(), u), std::invalid_argument);
}

// Own-weight monotonicity of (27): with the other weights fixed, increasing
// W_inv_i never decreases |u_T,i| and never changes its sign. (Reduce (26) to
// the one variable t = u_T,i: the rest contributes a convex quadratic
// a (t - t0)^2 + c, so t* = t0 a w_i / (a w_i + 1), monotone in w_i.)
TEST(GeneralizedInverse, Eq27LargerOwnWeightNeverGivesASmallerShare) {
  std::mt19937 rng(4242);
  const EffectivenessMatrix B = reference_B_str();
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::VectorXd W = test::uniform(rng, 8, 0.1, 5.0);
    const Eigen::Vector4d u_v = test::uniform(rng, 4, -30.0, 100.0);
    const Eigen::VectorXd u0 = generalized_inverse(B, W, u_v).u_T;
    for (int i = 0; i < 8; ++i) {
      Eigen::VectorXd W2 = W;
      W2[i] *= 1.0 + 4.0 * std::uniform_real_distribution<double>(0.01, 1.0)(rng);
      const Eigen::VectorXd u1 = generalized_inverse(B, W2, u_v).u_T;
      EXPECT_GE(std::abs(u1[i]), std::abs(u0[i]) * (1.0 - 1e-12)) << "trial " << trial;
      if (std::abs(u0[i]) > 1e-9) {
        EXPECT_GT(u1[i] * u0[i], 0.0);
      }
    }
  }
}

/// The rotor permutations of the dihedral group D_8 of the octagon: rotor
/// index k (angle -k 45 deg) maps to (c + s k) mod 8, s = +1 (rotation by
/// -c 45 deg) or s = -1 (reflection).
std::vector<std::array<int, 8>> dihedral_permutations() {
  std::vector<std::array<int, 8>> out;
  for (int s : {1, -1}) {
    for (int c = 0; c < 8; ++c) {
      std::array<int, 8> p{};
      for (int k = 0; k < 8; ++k) p[k] = ((c + s * k) % 8 + 8) % 8;
      out.push_back(p);
    }
  }
  return out;
}

// Symmetric positions. A permutation sigma of the rotors is a symmetry of
// B_str when B_str P_sigma = S B_str for an invertible S with S e_1 = e_1,
// i.e. b_sigma(k) = S b_k: the thrust-only u_v1 = [T 0 0 0] of (44) is
// invariant. For an involutive symmetry (sigma^2 = id) mapping rotor i to
// j != i, with weights invariant on the other rotors (W_inv_sigma(k) =
// W_inv_k for k not in {i, j}) and W_inv_i > W_inv_j > 0, the minimiser of
// (26) for u_v1 has u_T,i and u_T,j of the same sign and |u_T,i| >=
// |u_T,j| (the reduced cost in (u_i, u_j) is x^2/w_i + y^2/w_j + Q(x, y)
// with a convex Q symmetric in (x, y); its stationarity gives
// x (1/w_i + a - b) = y (1/w_j + a - b), a >= |b|). Hence u_T,i >= u_T,j
// whenever u_T,j >= 0, which holds for every sample here.
TEST(GeneralizedInverse, Eq27LargerWeightAtSymmetricPositionGetsLargerShare) {
  const EffectivenessMatrix B = reference_B_str();
  const Eigen::MatrixXd B_pinv = hamr::test::pseudo_inverse(Eigen::MatrixXd(B));
  std::vector<std::array<int, 8>> involutions;
  for (const auto& p : dihedral_permutations()) {
    EffectivenessMatrix BP(4, 8);
    for (int k = 0; k < 8; ++k) BP.col(k) = B.col(p[k]);  // column k of B P_sigma = b_sigma(k)
    const Eigen::Matrix4d S = BP * B_pinv;
    if ((S * B - BP).cwiseAbs().maxCoeff() > 1e-12) continue;
    if ((S.col(0) - Eigen::Vector4d::UnitX()).cwiseAbs().maxCoeff() > 1e-12) continue;
    bool involutive = true, identity = true;
    for (int k = 0; k < 8; ++k) {
      involutive = involutive && p[p[k]] == k;
      identity = identity && p[k] == k;
    }
    if (involutive && !identity) involutions.push_back(p);
  }
  // PPNNPPNN: the half turn and the 4 mirror lines between neighbouring
  // rotors (between 1|2, 2|3, 3|4, 4|5 and their opposites) are involutive
  // symmetries of (29); the mirror lines through rotors are not (they would
  // map N rotors 3 and 7 onto each other while swapping P with N elsewhere).
  ASSERT_EQ(involutions.size(), 5u);

  std::mt19937 rng(2929);
  const Eigen::Vector4d u_v1(kMass * kGravity, 0.0, 0.0, 0.0);
  int checked = 0;
  for (const auto& p : involutions) {
    for (int i = 0; i < 8; ++i) {
      const int j = p[i];
      if (j == i) continue;
      for (int trial = 0; trial < 20; ++trial) {
        Eigen::VectorXd W = test::uniform(rng, 8, 0.2, 5.0);
        for (int k = 0; k < 8; ++k) W[p[k]] = std::min(W[k], W[p[k]]);  // symmetrise
        for (int k = 0; k < 8; ++k) ASSERT_EQ(W[k], W[p[k]]);
        const double lo = std::uniform_real_distribution<double>(0.1, 2.0)(rng);
        W[j] = lo;
        W[i] = lo * std::uniform_real_distribution<double>(1.01, 5.0)(rng);
        const GeneralizedInverseResult r = generalized_inverse(B, W, u_v1);
        ASSERT_EQ(r.status, InverseStatus::Regular);
        const double ui = r.u_T[i], uj = r.u_T[j];
        EXPECT_GE(std::abs(ui), std::abs(uj) * (1.0 - 1e-12));
        EXPECT_GE(ui * uj, 0.0);
        ASSERT_GE(uj, 0.0);
        EXPECT_GE(ui, uj) << "rotors " << i + 1 << ", " << j + 1;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 0);
}

}  // namespace
}  // namespace hamr::allocation
