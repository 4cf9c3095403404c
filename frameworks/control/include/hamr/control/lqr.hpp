#pragma once
/// @file lqr.hpp
/// Infinite-horizon discrete-time LQR (the design method of both loops of the
/// paper's cascade controller, Section 3.1).

#include <Eigen/Core>

namespace hamr::control {

/// Gain and cost-to-go of a discrete LQR design.
struct DiscreteLqr {
  Eigen::MatrixXd K;  ///< m x n state-feedback gain: u = -K x.
  Eigen::MatrixXd P;  ///< n x n stabilising DARE solution (cost-to-go x^T P x).
};

/// Discrete LQR for x_{k+1} = Ad x_k + Bd u_k minimising
/// sum_k x_k^T Q x_k + u_k^T R u_k:
///
///   P = solve_dare(Ad, Bd, Q, R),  K = (R + Bd^T P Bd)^{-1} Bd^T P Ad,
///
/// with the optimal control u = -K x. For an error state e = ref - x (the
/// paper's (21), (24)) the correction is Delta u = +K e.
///
/// @pre the preconditions of solve_dare (see dare.hpp).
/// @throws std::invalid_argument / hamr::NumericalError as solve_dare does.
DiscreteLqr dlqr(const Eigen::MatrixXd& Ad, const Eigen::MatrixXd& Bd, const Eigen::MatrixXd& Q,
                 const Eigen::MatrixXd& R);

}  // namespace hamr::control
