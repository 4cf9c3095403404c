/// Property test: solve_dare() on random stabilisable / detectable systems
/// (n = 2..8 states, m = 1..3 inputs), the DARE of dare.hpp (used by the
/// paper's cascade LQR, Section 3.1):
///   A^T P A - P - A^T P B (R + B^T P B)^{-1} B^T P A + Q = 0.
/// Asserted for the returned P: the residual relative to ||P|| below 1e-9,
/// P = P^T, P >= 0 (smallest eigenvalue >= -1e-12 ||P||, i.e. rounding), and
/// the closed loop A - B K, K = (R + B^T P B)^{-1} B^T P A, Schur stable
/// (spectral radius < 1) -- the defining properties of the stabilising
/// solution.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cstdint>
#include <random>
#include <string>

#include "hamr/control/dare.hpp"
#include "linalg.hpp"

namespace {

namespace ctl = hamr::control;
using hamr::test::spectral_radius;

Eigen::MatrixXd random_matrix(std::mt19937_64& rng, int r, int c) {
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::MatrixXd M(r, c);
  for (int i = 0; i < r; ++i)
    for (int j = 0; j < c; ++j) M(i, j) = normal(rng);
  return M;
}

TEST(DareProperty, RandomStabilisableDetectableSystems) {
  int unstable_open_loop = 0;
  for (std::uint64_t seed = 3000; seed < 3300; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    std::mt19937_64 rng(seed);
    const int n = std::uniform_int_distribution<int>(2, 8)(rng);
    const int m = std::uniform_int_distribution<int>(1, 3)(rng);
    const int p = std::uniform_int_distribution<int>(1, n)(rng);  // rank of Q = C^T C
    std::uniform_real_distribution<double> radius(0.3, 1.5);
    Eigen::MatrixXd A = random_matrix(rng, n, n);
    A *= radius(rng) / spectral_radius(A);  // open-loop spectral radius in [0.3, 1.5]
    const Eigen::MatrixXd B = random_matrix(rng, n, m);
    const Eigen::MatrixXd C = random_matrix(rng, p, n);
    const Eigen::MatrixXd Q = C.transpose() * C;
    const Eigen::MatrixXd L = random_matrix(rng, m, m);
    const Eigen::MatrixXd R = L * L.transpose() + 0.1 * Eigen::MatrixXd::Identity(m, m);
    // Random systems are generically controllable/observable; the test is
    // about systems meeting the preconditions, so check them rather than assume.
    ASSERT_TRUE(ctl::is_stabilizable_discrete(A, B));
    ASSERT_TRUE(ctl::is_detectable_discrete(A, C));
    if (spectral_radius(A) >= 1.0) ++unstable_open_loop;

    const Eigen::MatrixXd P = ctl::solve_dare(A, B, Q, R);
    ASSERT_EQ(P.rows(), n);
    ASSERT_EQ(P.cols(), n);
    ASSERT_TRUE(P.allFinite());
    const double Pn = P.norm();
    EXPECT_LT(ctl::dare_residual(A, B, Q, R, P).norm() / Pn, 1e-9) << "n " << n << " m " << m;
    EXPECT_EQ((P - P.transpose()).norm(), 0.0);
    EXPECT_GE(hamr::test::symmetric_eigenvalues(P).minCoeff(), -1e-12 * Pn);
    const Eigen::MatrixXd S = R + B.transpose() * P * B;
    const Eigen::MatrixXd K = S.ldlt().solve(B.transpose() * P * A);
    EXPECT_LT(spectral_radius(A - B * K), 1.0) << "n " << n << " m " << m;
  }
  EXPECT_GE(unstable_open_loop, 20);  // the unstable cases are the interesting ones
}

}  // namespace
