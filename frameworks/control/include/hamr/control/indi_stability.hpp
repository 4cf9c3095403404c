#pragma once
/// @file indi_stability.hpp
/// The stability condition of the incremental inner loop
/// (incremental_inversion.hpp) on the effectiveness mismatch: the allocator
/// believes B_model = B_str Xi_hat (the FDD's report), the rotors deliver
/// B_true = B_str Xi_true (a blocked rotor a zero column, before the report
/// a column the allocator still uses).
///
/// Near an operating point where the allocation is not saturated, the
/// allocator is linear: u_T = A u_v, A (n x 4) the generalized inverse (27)
/// with the case's weights (with the partition (44): column 1 of A from
/// W1_inv, columns 2-4 from W2_inv; Algorithm 1's redefinition W = I is
/// another such A), so B_model A = I when M of (27) is regular. Let
///   Lambda = B_true A                                              (S-1)
/// (for A the pseudo-inverse: the standard INDI mismatch B_true B_model^+).
/// The wrench the rotors fail to deliver, e_k = (B_model - B_true) u_k =
/// (I - Lambda) u_v,k, is measured one interval later and added to the next
/// demand on the incremental rows S (INDI-4, INDI-5), so, with the gyroscopic
/// terms and the law's own change left out (time-scale separation),
///   e_S,k = (I - Lambda)_SS e_S,k-1 + (I - Lambda)_S. M nu.
/// The increments converge, and the delivered wrench on the rows S tends to
/// the demanded one, iff
///   rho((I - Lambda)_SS) < 1,  i.e. every eigenvalue lambda of Lambda_SS
///   lies in the open disc |lambda - 1| < 1                        (S-2)
/// (the discrete form of the condition of Sieberling, Chu and Mulder 2010
/// and Wang, van Kampen et al. 2019 that B_true B_model^-1 stay close to I).
/// Filter and motors: with one filter H(z) on both sides and actuators M(z),
/// both with DC gain 1 and |H|, |M| <= 1 on the unit circle, the loop's
/// characteristic polynomial factors over the eigenvalues mu = 1 - lambda
/// (Schur form) into z - mu H(z) M(z), and |mu| < 1 keeps each factor's
/// roots inside the unit circle (small gain): (S-2) is sufficient for the
/// filtered loop with first-order motors too.
/// For a diagonal positive W (no partition), Lambda is similar to the
/// symmetric (B W B^T)^{-1/2} B Xi_true W B^T (B W B^T)^{-1/2}, whose
/// eigenvalues lie in [0, 1]: (S-2) holds exactly when B_true has rank 4, at
/// every weight; the partition (44) makes Lambda non-symmetric and (S-2) is
/// then checked numerically. (S-2) says nothing about the bounds: a set that
/// satisfies it can still be uncontrollable at the rated thrust (the
/// condition is on the increments, the ACAI on the attainable set).

#include <Eigen/Core>
#include <complex>

#include "hamr/allocation/generalized_inverse.hpp"
#include "hamr/control/incremental_inversion.hpp"

namespace hamr::control {

/// A of the file comment: column j the solution of (27) for the unit demand
/// e_j with W1_inv (j = 1, and every j unless partitioned) or W2_inv (j = 2..4
/// when partitioned). Throws std::invalid_argument on bad sizes or weights,
/// hamr::NumericalError when some (27) is singular.
Eigen::Matrix<double, Eigen::Dynamic, 4> allocation_map(const allocation::EffectivenessMatrix& B_model,
                                                        const Eigen::VectorXd& W1_inv, const Eigen::VectorXd& W2_inv,
                                                        bool partitioned);

/// (S-1): Lambda = B_model diag(xi_true) A.
Eigen::Matrix4d effectiveness_mismatch(const allocation::EffectivenessMatrix& B_model, const Eigen::VectorXd& xi_true,
                                       const Eigen::Matrix<double, Eigen::Dynamic, 4>& A);

/// Margin of the test rho < 1 of (S-2) against rounding: a rank-deficient
/// Lambda has rho = 1 exactly, which the eigenvalue solver may return as
/// 1 - 1e-16.
inline constexpr double kContractionTolerance = 1e-9;

/// (S-2) on the rows S of Lambda.
struct IncrementContraction {
  Eigen::VectorXcd eigenvalues;  ///< of Lambda_SS
  double spectral_radius = 0.0;  ///< rho((I - Lambda)_SS)
  bool contracts() const { return spectral_radius < 1.0 - kContractionTolerance; }
};
IncrementContraction increment_contraction(const Eigen::Matrix4d& Lambda, const IncrementRows& rows);

}  // namespace hamr::control
