#pragma once
/// @file component_reliability.hpp
/// Load-dependent component reliability of the rotors (paper Section 5):
///
///   R_i(t) = R_i^0 exp(-int_0^t lambda_i)                                (34)
///   lambda_i(t) = lambda_i^0 g_i                                         (35)
///   g_i = 1 + beta_i G_u,i + gamma_i G_du,i                              (36)-(37)
///
/// with the normalised load integrals (NOTES.md)
///   G_u,i(t)  = (1/tau_u)  int_0^t u_norm,i dv,       u_norm = u_T,i / u_max,i
///   G_du,i(t) = (1/tau_du) int_0^t |du_norm,i/dv| dv, du_norm = du_T,i/dt / udot_ref,i
/// and beta_i multiplied by beta_factor (10) once R_i < R_th.
/// The normalisation constants tau_u, tau_du and udot_ref are parameters.
/// A rotor declared faulty has R_i = 0 from then on.
///
/// Discretisation (one step of length dt, thrust going linearly from the
/// previous sample u_prev to u; on the first step u_prev = u, so du = 0):
///   G_u  += (u_norm,prev + u_norm) / 2 * dt / tau_u               (exact)
///   G_du += |u - u_prev| / (dt udot_ref) * dt / tau_du,  udot_ref = udot_ref_per_umax u_max
///   lambda = lambda0 (1 + beta_eff G_u + gamma G_du),  beta_eff = beta (beta_factor beta if R_i < R_th)
///   Lambda += (lambda_prev + lambda) / 2 * dt,  R_i = R_i^0 exp(-Lambda)
/// The step in which R_i crosses R_th is split at the crossing (the root of
/// the quadratic Lambda of the trapezoid model), which is the maintenance time
/// t_m; the remainder of the step already uses beta_factor beta. For a constant
/// thrust lambda is linear in t, and the scheme reproduces the closed form of
/// (34)-(37) up to rounding, t_m included.

#include <Eigen/Core>
#include <vector>

namespace hamr::reliability {

struct ReliabilityParameters {
  double lambda0 = 1.86e-4;     ///< baseline failure rate lambda_i^0 [1/s] (Table 3)
  double beta = 3.0;            ///< load coefficient (Table 3)
  double gamma = 323.0;         ///< load-rate coefficient (Table 3)
  double R_th = 0.6;            ///< maintenance threshold (Table 3)
  double beta_factor = 10.0;    ///< beta multiplier below R_th (Section 7.1)
  double tau_u = 1.0;           ///< normalisation of int u_norm [s]
  double tau_du = 1.0;          ///< normalisation of int |du_norm| [s]
  double udot_ref_per_umax = 20.0;  ///< udot_ref = this * u_max [1/s]
};

/// State of the n component reliabilities, advanced at the control sample.
class ComponentReliability {
 public:
  /// n = R0.size() rotors. Throws std::invalid_argument unless n >= 1,
  /// u_max.size() == n, every R0_i in [0, 1], every u_max_i > 0, lambda0, beta,
  /// gamma >= 0, R_th in (0, 1], beta_factor, tau_u, tau_du, udot_ref_per_umax > 0.
  /// A rotor with R0_i <= R_th has t_m = 0.
  ComponentReliability(const ReliabilityParameters& p, const Eigen::VectorXd& R0,
                       const Eigen::VectorXd& u_max);

  /// Advances by dt > 0 with the thrusts u (size n, finite; expected in
  /// [0, u_max], used as given) reached at the end of the step: trapezoidal
  /// integration of (36), then of lambda in (34). Allocation-free; throws
  /// std::invalid_argument for dt <= 0, a wrong size or a non-finite thrust.
  void step(double dt, const Eigen::VectorXd& u);
  /// Rotor i (0-based) is faulty (FDD): R_i = 0 from now on; its lambda, load
  /// integrals and t_m are frozen. Throws std::invalid_argument for i outside [0, n).
  void set_faulty(int i);

  const Eigen::VectorXd& R() const { return R_; }
  const Eigen::VectorXd& lambda() const { return lambda_; }
  double time() const { return t_; }
  /// First time R_i reached R_th (located inside the step on the trapezoid
  /// model), or a negative value when it has not.
  double maintenance_time(int i) const { return t_m_[static_cast<std::size_t>(i)]; }
  bool faulty(int i) const { return faulty_[static_cast<std::size_t>(i)]; }

 private:
  ReliabilityParameters p_;
  Eigen::VectorXd R0_, u_max_, R_, lambda_, G_u_, G_du_, Lambda_, u_prev_;
  std::vector<double> t_m_;
  std::vector<bool> faulty_;
  bool first_ = true;
  double t_ = 0.0;
};

}  // namespace hamr::reliability
