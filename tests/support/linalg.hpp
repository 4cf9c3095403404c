#pragma once
/// @file linalg.hpp
/// Reference linear algebra for the tests, compiled once in hamr_test_support
/// (the Eigen decompositions behind them are slow to instantiate; every test
/// file that needs one calls these instead). Plain Eigen, independent of the
/// library code under test.

#include <Eigen/Core>

namespace hamr::test {

/// max |lambda_i(M)| of a square matrix (EigenSolver, eigenvalues only).
double spectral_radius(const Eigen::MatrixXd& M);

/// Eigenvalues of a symmetric matrix, ascending (SelfAdjointEigenSolver).
Eigen::VectorXd symmetric_eigenvalues(const Eigen::MatrixXd& S);

/// The minimum-norm least-squares solution x of A x = b
/// (CompleteOrthogonalDecomposition).
Eigen::VectorXd min_norm_least_squares(const Eigen::MatrixXd& A, const Eigen::VectorXd& b);

/// The Moore-Penrose pseudo-inverse of A (CompleteOrthogonalDecomposition).
Eigen::MatrixXd pseudo_inverse(const Eigen::MatrixXd& A);

/// A basis of the null space of A, one column per dimension (FullPivLU).
Eigen::MatrixXd null_space(const Eigen::MatrixXd& A);

}  // namespace hamr::test
