#pragma once
/// @file dare.hpp
/// Discrete-time algebraic Riccati equation (DARE), solved by the
/// structure-preserving doubling algorithm. Used by the discrete LQR design of
/// the paper's cascade controller (Salazar et al. 2020, Section 3.1).

#include <Eigen/Core>

namespace hamr::control {

/// Computes the unique stabilising solution P = P^T >= 0 of the discrete-time
/// algebraic Riccati equation
///
///   A^T P A - P - A^T P B (R + B^T P B)^{-1} B^T P A + Q = 0,
///
/// i.e. the cost-to-go matrix of the infinite-horizon LQR problem
/// x_{k+1} = A x_k + B u_k, J = sum x_k^T Q x_k + u_k^T R u_k. "Stabilising"
/// means that A - B K with K = (R + B^T P B)^{-1} B^T P A has all eigenvalues
/// strictly inside the unit circle.
///
/// Method: the structure-preserving doubling algorithm (SDA; Chu, Fan and Lin,
/// "A structure-preserving doubling algorithm for discrete-time algebraic
/// Riccati equations", Linear Algebra Appl. 396, 2005). With G = B R^{-1} B^T,
/// A_0 = A, G_0 = G, H_0 = Q and W_k = I + G_k H_k it iterates
///   A_{k+1} = A_k W_k^{-1} A_k,
///   G_{k+1} = G_k + A_k W_k^{-1} G_k A_k^T,
///   H_{k+1} = H_k + A_k^T H_k W_k^{-1} A_k,
/// and H_k -> P quadratically (the error decays like rho(A - B K)^{2^k}).
/// W_k is always invertible because G_k, H_k >= 0.
///
/// @pre A is n x n, B is n x m, Q is n x n, R is m x m, with n, m >= 1.
/// @pre every entry is finite.
/// @pre Q = Q^T and R = R^T (to 1e-10 relative to the largest entry).
/// @pre R > 0 (Cholesky factorisation succeeds).
/// @pre Q >= 0 (smallest eigenvalue >= -1e-10 * max(1, ||Q||_2)).
/// @pre (A, B) stabilisable: PBH test rank [lambda I - A, B] = n for every
///      eigenvalue lambda of A with |lambda| >= 1 - sqrt(eps).
/// @pre (A, Q) detectable: rank [lambda I - A; Q] = n for the same eigenvalues
///      (equivalent to (A, C) detectable for any factor Q = C^T C).
///      The rank tests call a singular value "zero" when it is below
///      sqrt(eps) * max(1, largest singular value).
///
/// @throws std::invalid_argument naming the violated precondition.
/// @throws hamr::NumericalError if the doubling iteration does not converge in
///         100 steps, produces non-finite numbers, the relative residual of
///         the equation exceeds 1e-8, or A - B K is not Schur stable.
/// @return P, exactly symmetric.
Eigen::MatrixXd solve_dare(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                           const Eigen::MatrixXd& R);

/// The DARE residual A^T P A - P - A^T P B (R + B^T P B)^{-1} B^T P A + Q.
/// No precondition checks beyond sizes (throws std::invalid_argument on a size
/// mismatch); intended for verification.
Eigen::MatrixXd dare_residual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                              const Eigen::MatrixXd& R, const Eigen::MatrixXd& P);

/// PBH test: true when rank [lambda I - A, B] = n for every eigenvalue lambda of
/// A with |lambda| >= 1 - sqrt(eps), i.e. (A, B) is stabilisable in discrete
/// time. Throws std::invalid_argument on a size mismatch or non-finite entry.
bool is_stabilizable_discrete(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B);

/// PBH test: true when rank [lambda I - A; C] = n for every eigenvalue lambda
/// of A with |lambda| >= 1 - sqrt(eps), i.e. (A, C) is detectable in discrete
/// time. C may be any p x n matrix (for the DARE: C = Q).
bool is_detectable_discrete(const Eigen::MatrixXd& A, const Eigen::MatrixXd& C);

}  // namespace hamr::control
