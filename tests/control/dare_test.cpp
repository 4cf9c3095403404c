// Tests of solve_dare (hamr/control/dare.hpp): known solutions, the defining
// equation (residual, as in Drake's discrete_algebraic_riccati_equation_test),
// and each precondition failure. The loop models are the paper's (20) and (23)
// (Salazar et al. 2020, Section 3.1) with Table 1 / Table 3 values.

#include "hamr/control/dare.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

#include "hamr/control/cascade_controller.hpp"
#include "hamr/control/discretize.hpp"
#include "linalg.hpp"
#include "reference_vehicle.hpp"

namespace hamr::control {
namespace {

using Eigen::MatrixXd;
using hamr::test::spectral_radius;

using test::kG;
using test::kInertia;
using test::kMass;  // reference vehicle (paper Table 1)

// Solves the DARE and verifies everything that defines the stabilising
// solution: symmetric, P >= 0, the equation holds (relative residual), and
// A - B K is Schur stable.
MatrixXd solve_and_verify(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, const MatrixXd& R) {
  const MatrixXd P = solve_dare(A, B, Q, R);
  EXPECT_EQ(P.rows(), A.rows());
  EXPECT_EQ(P.cols(), A.rows());
  EXPECT_EQ((P - P.transpose()).cwiseAbs().maxCoeff(), 0.0) << "P must be exactly symmetric";
  const Eigen::VectorXd eig = hamr::test::symmetric_eigenvalues(P);
  EXPECT_GE(eig.minCoeff(), -1e-10 * std::max(1.0, eig.cwiseAbs().maxCoeff())) << "P must be >= 0";

  const MatrixXd AtPA = A.transpose() * P * A;
  const MatrixXd BtPA = B.transpose() * P * A;
  const MatrixXd S = R + B.transpose() * P * B;
  const MatrixXd corr = BtPA.transpose() * S.inverse() * BtPA;
  const MatrixXd Y = AtPA - P - corr + Q;
  const double scale = Q.norm() + P.norm() + AtPA.norm() + corr.norm();
  EXPECT_LE(Y.norm(), 1e-12 * scale) << "DARE residual too large:\n" << Y;

  const MatrixXd K = S.inverse() * BtPA;
  EXPECT_LT(spectral_radius(A - B * K), 1.0) << "solution is not stabilising";
  return P;
}

void expect_invalid(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, const MatrixXd& R,
                    const std::string& keyword) {
  try {
    solve_dare(A, B, Q, R);
    ADD_FAILURE() << "expected std::invalid_argument mentioning '" << keyword << "'";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(keyword), std::string::npos) << e.what();
  }
}

TEST(Dare, KnownSolutionFibonacciSystem) {
  MatrixXd A(2, 2), B(2, 1), Q = MatrixXd::Identity(2, 2), R = MatrixXd::Identity(1, 1);
  A << 1, 1, 1, 0;
  B << 0, 1;
  MatrixXd expected(2, 2);
  expected << 6.9324421948, 4.3322465012, 4.3322465012, 4.5519333723;
  const MatrixXd P = solve_and_verify(A, B, Q, R);
  EXPECT_LE((P - expected).cwiseAbs().maxCoeff(), 1e-9) << P;
}

TEST(Dare, ScalarClosedForm) {
  // Scalar DARE p = a^2 p - a^2 b^2 p^2 / (r + b^2 p) + q reduces to
  // b^2 p^2 + (r - q b^2 - a^2 r) p - q r = 0; the stabilising root is the positive one.
  for (const auto& [a, b, q, r] : {std::tuple{2.0, 1.0, 1.0, 1.0}, std::tuple{0.5, 3.0, 2.0, 0.1},
                                   std::tuple{-1.5, 0.2, 1e-3, 5.0}, std::tuple{1.0, 1.0, 1.0, 1.0}}) {
    const double c1 = r - q * b * b - a * a * r;
    const double p_exact = (-c1 + std::sqrt(c1 * c1 + 4 * b * b * q * r)) / (2 * b * b);
    const MatrixXd P = solve_and_verify(MatrixXd::Constant(1, 1, a), MatrixXd::Constant(1, 1, b),
                                        MatrixXd::Constant(1, 1, q), MatrixXd::Constant(1, 1, r));
    EXPECT_NEAR(P(0, 0), p_exact, 1e-12 * std::max(1.0, p_exact)) << "a=" << a << " b=" << b;
  }
}

TEST(Dare, RandomStabilizableSystemsSeeded) {
  std::mt19937 gen(20200917);
  std::normal_distribution<double> nd(0.0, 1.0);
  auto randn = [&](int r, int c) {
    MatrixXd M(r, c);
    for (int i = 0; i < r; ++i)
      for (int j = 0; j < c; ++j) M(i, j) = nd(gen);
    return M;
  };
  int solved = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const int n = 2 + trial % 6;
    const int m = 1 + trial % 3;
    const MatrixXd A = 1.2 * randn(n, n) / std::sqrt(double(n));  // typically has unstable modes
    const MatrixXd B = randn(n, m);
    const MatrixXd C = randn(1 + trial % 2, n);  // rank-deficient Q = C^T C for n > 2
    const MatrixXd Q = C.transpose() * C;
    const MatrixXd L = randn(m, m);
    const MatrixXd R = L * L.transpose() + 0.1 * MatrixXd::Identity(m, m);
    ASSERT_TRUE(is_stabilizable_discrete(A, B));  // generic random pairs are controllable
    ASSERT_TRUE(is_detectable_discrete(A, C));
    solve_and_verify(A, B, Q, R);
    ++solved;
  }
  EXPECT_EQ(solved, 40);
}

TEST(Dare, MarginallyStableDoubleIntegrator) {
  // A has a Jordan block at lambda = 1; Q weights the position only (detectable).
  const double T = 0.1;
  MatrixXd A(2, 2), B(2, 1), Q = MatrixXd::Zero(2, 2), R = MatrixXd::Constant(1, 1, 0.5);
  A << 1, T, 0, 1;
  B << T * T / 2, T;
  Q(0, 0) = 1.0;
  solve_and_verify(A, B, Q, R);
}

TEST(Dare, PaperInnerLoopModelTable3) {
  // Eq. (20) at t_s_in = 0.05 s with Table 3 weights.
  const ContinuousModel m = inner_loop_model(kMass, kInertia);
  const DiscreteModel d = discretize_zoh(m.A, m.B, 0.05);
  solve_and_verify(d.Ad, d.Bd, table3_Q_in(), MatrixXd::Identity(4, 4));
}

TEST(Dare, PaperOuterLoopModelTable3) {
  // Eq. (23) at t_s_o = 0.25 s with Q_o = I4, R_o = I2 (Table 3).
  const ContinuousModel m = outer_loop_model(kG);
  const DiscreteModel d = discretize_zoh(m.A, m.B, 0.25);
  solve_and_verify(d.Ad, d.Bd, MatrixXd::Identity(4, 4), MatrixXd::Identity(2, 2));
}

TEST(Dare, RejectsRNotPositiveDefinite) {
  MatrixXd A = MatrixXd::Identity(2, 2), B = MatrixXd::Identity(2, 2), Q = MatrixXd::Identity(2, 2);
  MatrixXd R(2, 2);
  R << 1, 0, 0, -1;
  expect_invalid(A, B, Q, R, "R is not positive definite");
  expect_invalid(A, B, Q, MatrixXd::Zero(2, 2), "R is not positive definite");
}

TEST(Dare, RejectsIndefiniteQ) {
  MatrixXd A = MatrixXd::Identity(2, 2), B = MatrixXd::Identity(2, 2), R = MatrixXd::Identity(2, 2);
  MatrixXd Q(2, 2);
  Q << 1, 0, 0, -1;
  expect_invalid(A, B, Q, R, "Q is not positive semidefinite");
}

TEST(Dare, RejectsNonSymmetricWeights) {
  MatrixXd A = MatrixXd::Identity(2, 2), B = MatrixXd::Identity(2, 2), R = MatrixXd::Identity(2, 2);
  MatrixXd Q(2, 2);
  Q << 1, 0.5, 0, 1;
  expect_invalid(A, B, Q, R, "Q is not symmetric");
  expect_invalid(A, B, R, Q, "R is not symmetric");
}

TEST(Dare, RejectsUnstabilizablePair) {
  // Mode lambda = 2 is unstable and not reached by B.
  MatrixXd A(2, 2), B(2, 1);
  A << 2, 0, 0, 0.5;
  B << 0, 1;
  ASSERT_FALSE(is_stabilizable_discrete(A, B));
  expect_invalid(A, B, MatrixXd::Identity(2, 2), MatrixXd::Identity(1, 1), "not stabilisable");
  // Marginal mode lambda = -1 unreached: also not stabilisable in discrete time.
  A << -1, 0, 0, 0.5;
  expect_invalid(A, B, MatrixXd::Identity(2, 2), MatrixXd::Identity(1, 1), "not stabilisable");
  // An uncontrollable but stable mode is fine.
  A << 0.9, 0, 0, 2;
  EXPECT_TRUE(is_stabilizable_discrete(A, B));
  solve_and_verify(A, B, MatrixXd::Identity(2, 2), MatrixXd::Identity(1, 1));
}

TEST(Dare, RejectsUndetectablePair) {
  // Unstable mode lambda = 2 carries no weight in Q.
  MatrixXd A(2, 2), Q = MatrixXd::Zero(2, 2);
  A << 2, 0, 0, 0.5;
  Q(1, 1) = 1.0;
  ASSERT_FALSE(is_detectable_discrete(A, Q));
  expect_invalid(A, MatrixXd::Identity(2, 2), Q, MatrixXd::Identity(2, 2), "not detectable");
  // Double integrator weighted on velocity only: the position mode (lambda = 1) is unobserved.
  MatrixXd Ad(2, 2), Bd(2, 1), Qv = MatrixXd::Zero(2, 2);
  Ad << 1, 0.1, 0, 1;
  Bd << 0.005, 0.1;
  Qv(1, 1) = 1.0;
  expect_invalid(Ad, Bd, Qv, MatrixXd::Identity(1, 1), "not detectable");
}

TEST(Dare, RejectsSizeMismatch) {
  const MatrixXd I2 = MatrixXd::Identity(2, 2), I3 = MatrixXd::Identity(3, 3), I1 = MatrixXd::Identity(1, 1);
  expect_invalid(MatrixXd::Ones(2, 3), MatrixXd::Ones(2, 1), I2, I1, "A must be square");
  expect_invalid(I2, MatrixXd::Ones(3, 1), I2, I1, "B must be");
  expect_invalid(I2, MatrixXd::Ones(2, 1), I3, I1, "Q must be");
  expect_invalid(I2, MatrixXd::Ones(2, 1), I2, I2, "R must be");
  expect_invalid(MatrixXd(0, 0), MatrixXd(0, 1), MatrixXd(0, 0), I1, "A must be square");
}

TEST(Dare, RejectsNonFinite) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const MatrixXd I2 = MatrixXd::Identity(2, 2), I1 = MatrixXd::Identity(1, 1);
  MatrixXd A = I2, B = MatrixXd::Ones(2, 1), Q = I2, R = I1;
  A(0, 1) = nan;
  expect_invalid(A, B, Q, R, "A has a non-finite entry");
  B(1, 0) = nan;
  expect_invalid(I2, B, Q, R, "B has a non-finite entry");
  Q(0, 0) = inf;
  expect_invalid(I2, MatrixXd::Ones(2, 1), Q, R, "Q has a non-finite entry");
  R(0, 0) = nan;
  expect_invalid(I2, MatrixXd::Ones(2, 1), I2, R, "R has a non-finite entry");
}

TEST(Dare, ResidualHelperVanishesOnlyAtSolution) {
  MatrixXd A(2, 2), B(2, 1);
  A << 1, 1, 1, 0;
  B << 0, 1;
  const MatrixXd Q = MatrixXd::Identity(2, 2), R = MatrixXd::Identity(1, 1);
  const MatrixXd P = solve_dare(A, B, Q, R);
  EXPECT_LE(dare_residual(A, B, Q, R, P).norm(), 1e-12 * P.norm());
  EXPECT_GT(dare_residual(A, B, Q, R, 1.01 * P).norm(), 1e-3);
}

}  // namespace
}  // namespace hamr::control
