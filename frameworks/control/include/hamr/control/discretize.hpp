#pragma once
/// @file discretize.hpp
/// Zero-order-hold (ZOH) discretisation of a continuous linear model, used to
/// turn the paper's inner (20) and outer (23) loop models into the sampled
/// models the discrete LQR is designed on (Table 3: t_s = 0.05 s and 0.25 s).

#include <Eigen/Core>

namespace hamr::control {

/// A discrete-time linear model x_{k+1} = Ad x_k + Bd u_k.
struct DiscreteModel {
  Eigen::MatrixXd Ad;
  Eigen::MatrixXd Bd;
};

/// Zero-order-hold discretisation of x' = A x + B u at sample time T (u held
/// constant over each sample):
///
///   Ad = e^{A T},  Bd = int_0^T e^{A s} ds B,
///
/// both read from one matrix exponential of the augmented matrix
///
///   exp( [[A, B], [0, 0]] T ) = [[Ad, Bd], [0, I]]
///
/// (Van Loan's block method; computed with Eigen's scaling-and-squaring Pade
/// exponential from unsupported/Eigen/MatrixFunctions).
///
/// @pre A is n x n (n >= 1), B is n x m (m >= 1), all entries finite.
/// @pre T > 0 and finite.
/// @throws std::invalid_argument on a violated precondition;
///         hamr::NumericalError if the exponential is not finite.
DiscreteModel discretize_zoh(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double T);

}  // namespace hamr::control
