// Tests of dlqr (hamr/control/lqr.hpp): the gain is checked through
// properties that define the optimal controller rather than against its
// own formula: the closed-loop Lyapunov (Bellman) identity, the cost of a
// simulated trajectory, and agreement with the finite-horizon Riccati
// recursion (value iteration), an independent algorithm.

#include "hamr/control/lqr.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <random>
#include <stdexcept>

#include "linalg.hpp"

namespace hamr::control {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

struct Problem {
  MatrixXd A, B, Q, R;
};

Problem random_problem(std::mt19937& gen, int n, int m) {
  std::normal_distribution<double> nd(0.0, 1.0);
  auto randn = [&](int r, int c) {
    MatrixXd M(r, c);
    for (int i = 0; i < r; ++i)
      for (int j = 0; j < c; ++j) M(i, j) = nd(gen);
    return M;
  };
  Problem p;
  p.A = 1.1 * randn(n, n) / std::sqrt(double(n));
  p.B = randn(n, m);
  const MatrixXd C = randn(n, n);
  p.Q = C.transpose() * C / n;
  const MatrixXd L = randn(m, m);
  p.R = L * L.transpose() + MatrixXd::Identity(m, m);
  return p;
}

TEST(Dlqr, BellmanIdentityAndStability) {
  // Optimal closed loop: P = Q + K^T R K + (A - B K)^T P (A - B K).
  std::mt19937 gen(7);
  for (int trial = 0; trial < 20; ++trial) {
    const Problem p = random_problem(gen, 2 + trial % 5, 1 + trial % 3);
    const DiscreteLqr lqr = dlqr(p.A, p.B, p.Q, p.R);
    ASSERT_EQ(lqr.K.rows(), p.B.cols());
    ASSERT_EQ(lqr.K.cols(), p.A.rows());
    const MatrixXd Acl = p.A - p.B * lqr.K;
    const MatrixXd lyap = p.Q + lqr.K.transpose() * p.R * lqr.K + Acl.transpose() * lqr.P * Acl - lqr.P;
    EXPECT_LE(lyap.norm(), 1e-11 * lqr.P.norm()) << "trial " << trial;
    EXPECT_LT(hamr::test::spectral_radius(Acl), 1.0);
  }
}

TEST(Dlqr, MatchesValueIteration) {
  // Finite-horizon Riccati recursion from P = 0 converges to the stabilising DARE solution.
  std::mt19937 gen(11);
  for (int trial = 0; trial < 5; ++trial) {
    const Problem p = random_problem(gen, 3 + trial, 2);
    MatrixXd P = MatrixXd::Zero(p.A.rows(), p.A.rows());
    MatrixXd K;
    for (int k = 0; k < 5000; ++k) {
      const MatrixXd S = p.R + p.B.transpose() * P * p.B;
      K = S.lu().solve(p.B.transpose() * P * p.A);
      P = p.Q + p.A.transpose() * P * (p.A - p.B * K);
      P = 0.5 * (P + P.transpose()).eval();
    }
    const DiscreteLqr lqr = dlqr(p.A, p.B, p.Q, p.R);
    EXPECT_LE((lqr.P - P).norm(), 1e-9 * P.norm()) << "trial " << trial;
    EXPECT_LE((lqr.K - K).norm(), 1e-9 * std::max(1.0, K.norm())) << "trial " << trial;
  }
}

TEST(Dlqr, SimulatedCostEqualsCostToGo) {
  // J(x0) = sum_k x_k^T Q x_k + u_k^T R u_k with u = -K x equals x0^T P x0,
  // and any perturbed gain costs more.
  std::mt19937 gen(3);
  const Problem p = random_problem(gen, 4, 2);
  const DiscreteLqr lqr = dlqr(p.A, p.B, p.Q, p.R);
  auto cost = [&](const MatrixXd& K, VectorXd x) {
    double J = 0.0;
    for (int k = 0; k < 20000; ++k) {
      const VectorXd u = -K * x;
      J += x.dot(p.Q * x) + u.dot(p.R * u);
      x = p.A * x + p.B * u;
    }
    return J;
  };
  const VectorXd x0 = VectorXd::LinSpaced(4, 1.0, -0.5);
  const double J = cost(lqr.K, x0);
  EXPECT_NEAR(J, x0.dot(lqr.P * x0), 1e-9 * J);
  MatrixXd K2 = lqr.K;
  K2(0, 0) *= 1.05;
  EXPECT_GT(cost(K2, x0), J);
}

TEST(Dlqr, PropagatesPreconditionFailures) {
  EXPECT_THROW(
      dlqr(MatrixXd::Identity(2, 2), MatrixXd::Ones(2, 1), MatrixXd::Identity(2, 2), MatrixXd::Constant(1, 1, -1.0)),
      std::invalid_argument);
}

}  // namespace
}  // namespace hamr::control
