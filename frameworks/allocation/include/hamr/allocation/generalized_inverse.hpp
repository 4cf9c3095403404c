#pragma once
/// @file generalized_inverse.hpp
/// The weighted generalized inverse of the control allocation problem (paper
/// Section 4, Johansen and Fossen 2013):
///
///   min_{u_T}  1/2 u_T^T W u_T   subject to   u_v = B_CA u_T            (26)
///
///   u_T = W_inv B_CA^T (B_CA W_inv B_CA^T)^{-1} u_v,   W_inv = W^{-1}   (27)
///
///   B_CA = B_str Xi,   Xi = diag(xi_1, ..., xi_n)                       (28)
///
/// xi_i in [0, 1] is the effectiveness of rotor i (1 nominal, 0 complete
/// failure). W_inv is diagonal and given as the vector of its diagonal entries
/// (>= 0; a zero entry forbids the use of that rotor). A rotor with xi_i = 0
/// has a zero column in B_CA and therefore gets u_T,i = 0 from (27).
///
/// Numerics: M = B_CA W_inv B_CA^T (4 x 4, symmetric positive semi-definite)
/// is accumulated column by column, equilibrated symmetrically,
/// M_s = D M D with D = diag(M_kk^{-1/2}) (so that the condition test does not
/// depend on the units of thrust and torque rows), and factorised by the
/// pivoted LDL^T decomposition. Its reciprocal condition number in the
/// 1-norm is estimated (Eigen's LDLT::rcond, Hager/Higham estimator). M is
/// declared singular when some M_kk is zero (a virtual control component that
/// no usable rotor produces), when rcond < rcond_threshold
/// (kDefaultRcondThreshold = 1e-10 unless the caller says otherwise), or when
/// anything is non-finite. A singular M returns the status Singular and
/// u_T = 0 instead of huge or NaN thrusts (compare PX4 issue 28589).
///
/// M and its factorisation depend on (B_CA, W_inv) only, not on u_v:
/// GeneralizedInverseFactor keeps them, so that a loop whose weights and
/// effectiveness do not change between samples (the Nominal case, the
/// identity redefinition of Algorithm 1) solves (27) for each new u_v
/// without factorising again, with the same arithmetic and the same result.
///
/// The kernels below do no heap allocation once sized; generalized_inverse()
/// (the convenience form returning a VectorXd) does.

#include <Eigen/Cholesky>
#include <Eigen/Core>

namespace hamr::allocation {

/// 4 x n effectiveness matrix: rows T, tau_x, tau_y, tau_z per newton of rotor
/// thrust (the same type as hamr::EffectivenessMatrix of the airframe module).
using EffectivenessMatrix = Eigen::Matrix<double, 4, Eigen::Dynamic>;

/// Default threshold on the reciprocal condition estimate of the equilibrated
/// M below which M counts as singular (1e-10: about 1e6 times the unit
/// roundoff, so that the solution keeps at least ~6 significant digits).
inline constexpr double kDefaultRcondThreshold = 1e-10;

/// Outcome of one solve of (27).
enum class InverseStatus {
  Regular,   ///< M regular and well conditioned; u_T solves (26)
  Singular,  ///< M singular, ill-conditioned or non-finite; u_T set to 0
};

/// Status and reciprocal condition estimate of one solve of (27).
struct InverseReport {
  InverseStatus status = InverseStatus::Singular;
  double rcond = 0.0;  ///< 1-norm rcond estimate of the equilibrated M (0 when singular by structure)
};

/// u_T, status and rcond of one solve of (27) (convenience form).
struct GeneralizedInverseResult {
  Eigen::VectorXd u_T;
  InverseStatus status = InverseStatus::Singular;
  double rcond = 0.0;
};

/// B_CA = B_str diag(xi), eq. (28), written into B_CA (must be 4 x n already
/// or resizable). Throws std::invalid_argument when xi has the wrong size or an
/// entry outside [0, 1] or non-finite. No heap allocation when B_CA is sized.
void effective_matrix(const Eigen::Ref<const EffectivenessMatrix>& B_str, const Eigen::Ref<const Eigen::VectorXd>& xi,
                      EffectivenessMatrix& B_CA);

/// M = B_CA W_inv B_CA^T of (27), equilibrated and factorised (see the file
/// comment), for one (B_CA, W_inv, rcond_threshold).
class GeneralizedInverseFactor {
 public:
  /// Sized for n rotors (nothing factorised yet).
  explicit GeneralizedInverseFactor(Eigen::Index n = 0) : B_CA_(4, n), W_inv_(n) {}
  /// Factorises for these inputs (preconditions of solve_generalized_inverse,
  /// checked: std::invalid_argument). No heap allocation once sized for n rotors.
  void factor(const Eigen::Ref<const EffectivenessMatrix>& B_CA, const Eigen::Ref<const Eigen::VectorXd>& W_inv,
              double rcond_threshold = kDefaultRcondThreshold);
  /// True when the last factor() had exactly these inputs (entrywise equal).
  bool factors(const Eigen::Ref<const EffectivenessMatrix>& B_CA, const Eigen::Ref<const Eigen::VectorXd>& W_inv,
               double rcond_threshold) const;
  /// u_T of (27) for u_v (finite, checked) with the factorised M; u_T = 0 and
  /// Singular when M is singular or the result is not finite.
  InverseReport solve(const Eigen::Vector4d& u_v, Eigen::Ref<Eigen::VectorXd> u_T) const;

 private:
  EffectivenessMatrix B_CA_;
  Eigen::VectorXd W_inv_;
  double rcond_threshold_ = 0.0;
  bool factored_ = false;
  InverseReport report_;  ///< status Regular when M is regular and well conditioned
  Eigen::Vector4d d_ = Eigen::Vector4d::Zero();
  Eigen::LDLT<Eigen::Matrix4d> ldlt_;
};

/// Kernel: solves (27) for u_T (size n, written in place). Preconditions,
/// checked (std::invalid_argument): W_inv.size() == u_T.size() == B_CA.cols(),
/// W_inv entries finite and >= 0, u_v finite, rcond_threshold in (0, 1).
/// Never writes NaN or inf into u_T. No heap allocation.
InverseReport solve_generalized_inverse(const Eigen::Ref<const EffectivenessMatrix>& B_CA,
                                        const Eigen::Ref<const Eigen::VectorXd>& W_inv, const Eigen::Vector4d& u_v,
                                        Eigen::Ref<Eigen::VectorXd> u_T,
                                        double rcond_threshold = kDefaultRcondThreshold);

/// Convenience form of solve_generalized_inverse() returning a new vector.
GeneralizedInverseResult generalized_inverse(const Eigen::Ref<const EffectivenessMatrix>& B_CA,
                                             const Eigen::Ref<const Eigen::VectorXd>& W_inv, const Eigen::Vector4d& u_v,
                                             double rcond_threshold = kDefaultRcondThreshold);

}  // namespace hamr::allocation
