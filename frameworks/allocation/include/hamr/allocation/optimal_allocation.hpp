#pragma once
/// @file optimal_allocation.hpp
/// The optimal health-aware allocation (`policy: optimal`, docs/optimal_allocation.md):
/// at each inner sample, among the thrusts that give the demanded virtual
/// control (26) within the rotor bounds (33), the one that minimises the
/// predicted loss of the two objectives of the paper's cases, the system
/// reliability R_S(t_f) and the first maintenance time min_i t_m,i, traded by
/// one weight w. The case of the paper's heuristic weights (42)-(46) is
/// replaced by the gradient of the objectives themselves.
///
/// The predicted loss of system reliability. R_S = phi(R_1, ..., R_n) with
/// R_i = R_i^0 exp(-Lambda_i) (34), so
///   dR_S / dLambda_i = -I_B,i R_i,   I_B,i = d phi / d R_i               (41)
/// Under the load model (35)-(37) a thrust u_i held over one sample Delta at
/// time t raises the load integral of (36) and so Lambda_i at t + H by
///   dLambda_i(t + H) = lambda^0 beta (u_i / u_max,i) Delta k(t, H),
///   k = ln((t + H) / t)   (time_average: G_u = (1/t) int u_norm),
///   k = H / tau_u         (time_constant).
/// The factor lambda^0 beta Delta k(t, H) > 0 is the same for every rotor
/// (one lambda^0 and beta per airframe): the predicted loss over any horizon
/// H is, up to that factor, the linear form
///   L_S(u) = sum_i p_S,i u_i / u_max,i,   p_S,i = I_B,i R_i,
/// the factor absorbed in the weights below. Section 7.1's beta_factor
/// (beta 10 times larger once R_i < R_th) is left out of p_S on purpose:
/// it makes a rotor past its maintenance look ten times as costly to load,
/// which moves its load onto its healthy partners, and the reference
/// mission measured that this lowers R_S(t_f) (docs/optimal_allocation.md:
/// 0.266 against 0.342 for the best points of the same grid).
///
/// The protection of the rotor closest to R_th. While no usable rotor has
/// reached R_th, the first maintenance time is t_m,k of the rotor
/// k = argmin_i ln(R_i / R_th) (the smallest remaining failure integral
/// budget), and dt_m,k / dLambda_k = -1 / lambda_k: the protection term is
///   L_T(u) = u_k / u_max,k.
/// Once a usable rotor has reached R_th the first maintenance time is fixed
/// and L_T = 0.
///
/// The problem of one sample (solved exactly by bounded_quadratic_allocation.hpp),
/// with the direction p = (1 - w) p_S / max_j p_S,j + w e_k (each term scaled
/// to a largest entry of 1, so that the weight w trades the two):
///   minimise   1/2 sum_i (1 + rho p_i) (u_i / u_max,i)^2 + kappa sum_i p_i u_i / u_max,i
///   subject to B_CA u = u_v,   0 <= u <= u_max,                          (OA)
/// i.e. h_i = (1 + rho p_i) / u_max,i^2 and c_i = kappa p_i / u_max,i. The
/// linear term (the authority kappa, in units of u_max) moves the thrust
/// levels along the null space of B_CA away from the costly rotors. The
/// Hessian (the concentration rho) sets how the thrusts follow u_v: on a
/// fixed active set the solution is affine in u_v with the gain of the
/// weighted inverse (27) with W = H, so rho keeps the changes of the thrust,
/// which the rate term of (36) counts, and the level, off the costly rotors.
/// kappa = rho = 0 is the Nominal case's (27) with W = I (for equal u_max)
/// inside the bounds. Unusable rotors (xi_i = 0) have p_i = 0 and are fixed
/// at 0 by the solver; they are never the protected rotor.
///
/// When u_v is not attainable no thrust solves (OA); the allocation is then
/// the case's desaturation (bounded least squares, or prioritised with
/// Desaturation::Prioritized), status Saturated.
///
/// Preconditions (checked, std::invalid_argument): w in [0, 1], kappa and rho
/// finite and >= 0, R_th in (0, 1]; I_B, R, xi of size n
/// with I_B_i and R_i in [0, 1] (up to kProbabilityTolerance), xi_i in [0, 1].

#include <Eigen/Core>

#include "hamr/allocation/algorithm1.hpp"
#include "hamr/allocation/bounded_quadratic_allocation.hpp"
#include "hamr/allocation/generalized_inverse.hpp"

namespace hamr::allocation {

/// The parameters of (OA).
struct OptimalAllocationParameters {
  double weight = 0.5;         ///< w in [0, 1]: 0 the system reliability only, 1 the first maintenance only
  double authority = 0.0;      ///< kappa >= 0 [u_max]
  double R_th = 0.6;           ///< maintenance threshold (Table 3)
  double concentration = 1.0;  ///< rho >= 0: the Hessian's share of p (the variation kept off the costly rotors)
};

/// Checks the parameters (std::invalid_argument naming the one out of range).
void check(const OptimalAllocationParameters& p);

/// The index of the protected rotor k of L_T (the first on ties), or -1 when
/// L_T = 0 (some usable rotor has R_i <= R_th, or none is usable). Usable: xi_i > 0.
int protected_rotor(const Eigen::Ref<const Eigen::VectorXd>& R, const Eigen::Ref<const Eigen::VectorXd>& xi,
                    double R_th);

/// The direction p of (OA) into `p` (size n): (1 - w) p_S / max p_S + w e_k,
/// 0 for unusable rotors; rotors tied with k (the same ln(R_i / R_th) to
/// 1e-12 relative) are all protected. No heap allocation.
void predicted_loss_direction(const Eigen::Ref<const Eigen::VectorXd>& I_B, const Eigen::Ref<const Eigen::VectorXd>& R,
                              const Eigen::Ref<const Eigen::VectorXd>& xi, const OptimalAllocationParameters& params,
                              Eigen::Ref<Eigen::VectorXd> p);

/// The allocation (OA) for one airframe: (28) from xi, the direction p, the
/// solve. All storage allocated in the constructor.
class OptimalAllocator {
 public:
  /// B_str (4 x n, 1 <= n <= kMaxRotors, finite) and per-rotor u_max (> 0,
  /// finite) [N]; u_min = 0. Throws std::invalid_argument otherwise.
  OptimalAllocator(const EffectivenessMatrix& B_str, const Eigen::VectorXd& u_max);

  int rotor_count() const { return static_cast<int>(B_str_.cols()); }

  /// One allocation into out (out.u_T resized to n if needed). out.stage is
  /// PolicyWeights for a solution of (OA), BoundedLeastSquares or Prioritized
  /// for the desaturation of an unattainable u_v (`desaturation`:
  /// Prioritized selects the prioritised one, anything else bounded least
  /// squares). Returns the solver's report.
  QuadraticAllocationReport allocate(const Eigen::Vector4d& u_v, const Eigen::Ref<const Eigen::VectorXd>& xi,
                                     const Eigen::Ref<const Eigen::VectorXd>& I_B,
                                     const Eigen::Ref<const Eigen::VectorXd>& R,
                                     const OptimalAllocationParameters& params, Desaturation desaturation,
                                     AllocationResult& out);

  /// The direction p of the last allocate().
  const Eigen::VectorXd& direction() const { return p_; }

 private:
  EffectivenessMatrix B_str_, B_CA_;
  Eigen::VectorXd u_min_, u_max_, h_, c_, p_;
};

}  // namespace hamr::allocation
