#pragma once
/// @file component_reliability.hpp
/// Load-dependent component reliability of the rotors (paper Section 5):
///
///   R_i(t) = R_i^0 exp(-Lambda_i(t)),  Lambda_i(t) = int_0^t lambda_i     (34)
///   lambda_i(t) = lambda_i^0 g_i                                         (35)
///   g_i = 1 + beta_i G_u,i + gamma_i G_du,i                              (36)-(37)
///
/// with beta_i multiplied by beta_factor (10) once R_i < R_th (Section 7.1).
/// The paper says only that the normalised values lie in [0, 1], 0 meaning
/// no contribution and 1 the maximum contribution to degradation. Every
/// reading below shares the normalised load and load rate
///
///   u_norm = u_T,i / u_max,i in [0, 1],   du_norm/dv = (du_T,i/dv) / udot_ref,i,
///   udot_ref,i = c u_max,i  (c = udot_ref_per_umax [1/s]),
///
/// and read the second integral of (36) as the integral of |du_norm/dv| (a
/// signed integral would telescope to u_norm(t) - u_norm(0) and could not
/// accumulate fatigue). They differ in how the integrals are normalised
/// (docs/prognostics.md explains the choice of the default):
///
///   time_average (default): the running time averages, each in [0, 1]
///     (G_du as long as the mean |du_norm/dv| does not exceed c):
///       G_u,i(t)  = (1/t) int_0^t u_norm,i dv,
///       G_du,i(t) = (1/t) int_0^t |du_norm,i/dv| dv,
///     one free constant c. G(0) = 0, so lambda_i(0) = lambda_i^0.
///   time_constant: the integrals divided by two time constants,
///       G_u,i(t) = (1/tau_u) int_0^t u_norm,i dv,
///       G_du,i(t) = (1/tau_du) int_0^t |du_norm,i/dv| dv,
///     free constants tau_u and tau_du (c tau_du is one constant).
///   instantaneous: the current values, Cox's proportional hazards with the
///     load of the moment as the covariate (the accumulation is (34)'s):
///       G_u,i(t) = u_norm,i(t),  G_du,i(t) = |du_norm,i/dv|(t),
///     so Lambda_i(t) = lambda0 (t + beta int u_norm + gamma int |du_norm|)
///     below R_th; one free constant c (udot_ref is then the rate that
///     counts as the full contribution 1).
///   instantaneous_load: G_u as instantaneous, G_du as time_average.
///   instantaneous_rate: G_u as time_average, G_du as instantaneous.
///   (docs/prognostics.md, "Both given rows", compares them on Table 2.)
///
/// Discretisation (one step of length dt from t0 to t1 = t0 + dt, the thrust
/// going linearly from the previous sample u_prev to u; on the first step
/// u_prev = u, so du = 0):
///   I_u  += (u_norm,prev + u_norm) / 2 * dt              (exact for linear u)
///   I_du += |v - v_prev| / udot_ref, v the load-rate signal of
///           load_rate_signal.hpp (v = u for rate_cutoff = rate_gate = 0:
///           exact for linear u)
///   G = I / t1 (time_average) or I / tau (time_constant), so G, and lambda,
///   are exact at the samples; an instantaneous term is u_norm at the sample
///   (exact for linear u) or the step's constant rate dI_du / dt;
///   lambda = lambda0 (1 + beta_eff G_u + gamma G_du),  beta_eff = beta (beta_factor beta if R_i < R_th)
///   Lambda += (lambda(t0) + lambda(t1)) / 2 * dt (trapezoid),  R_i = R_i^0 exp(-Lambda).
/// At t0 = 0 the time average is undefined; the trapezoid uses its right
/// limit G_u(0+) = u_norm(0), G_du(0+) = |du_norm/dv| of the first step (a
/// single point does not change the integral), while lambda() reports
/// lambda(0) = lambda0 before the first step.
/// The step in which R_i crosses R_th is split at the crossing (the root of
/// the quadratic Lambda of lambda linear in the step), which is the
/// maintenance time t_m; the remainder of the step already uses
/// beta_factor beta. For a constant thrust the scheme reproduces the closed
/// form of (34)-(37) up to rounding, t_m included: lambda is constant under
/// time_average and linear in t under time_constant.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "hamr/core/enum_names.hpp"
#include "hamr/reliability/load_rate_signal.hpp"

namespace hamr::reliability {

/// How the integrals of (36) are read (see the file comment).
enum class LoadReading { TimeAverage, TimeConstant, Instantaneous, InstantaneousLoad, InstantaneousRate };

/// The names in mission files (`reliability.reading`) and reports.
inline constexpr EnumNames<LoadReading, 5> kLoadReadingNames{
    "load reading",
    {{{LoadReading::TimeAverage, "time_average"},
      {LoadReading::TimeConstant, "time_constant"},
      {LoadReading::Instantaneous, "instantaneous"},
      {LoadReading::InstantaneousLoad, "instantaneous_load"},
      {LoadReading::InstantaneousRate, "instantaneous_rate"}}}};
/// "time_average" | "time_constant" | "instantaneous" | "instantaneous_load" |
/// "instantaneous_rate" (kLoadReadingNames).
inline const char* to_string(LoadReading r) { return name_of(kLoadReadingNames, r).data(); }

struct ReliabilityParameters {
  LoadReading reading = LoadReading::TimeAverage;
  double lambda0 = 1.86e-4;         ///< baseline failure rate lambda_i^0 [1/s] (Table 3)
  double beta = 3.0;                ///< load coefficient (Table 3)
  double gamma = 323.0;             ///< load-rate coefficient (Table 3)
  double R_th = 0.6;                ///< maintenance threshold (Table 3)
  double beta_factor = 10.0;        ///< beta multiplier below R_th (Section 7.1)
  double udot_ref_per_umax = 20.0;  ///< c: udot_ref = c u_max [1/s] (both readings)
  double tau_u = 1.0;               ///< time_constant only: normalisation of int u_norm [s]
  double tau_du = 1.0;              ///< time_constant only: normalisation of int |du_norm| [s]
  /// The load-rate signal (load_rate_signal.hpp), both readings: the band
  /// limit f_c [Hz] and the gate h as a fraction of u_max,i. (0, 0) counts
  /// every sample-to-sample change of the thrust (the paper's literal reading).
  double rate_cutoff = 0.0;
  double rate_gate = 0.0;
};

/// Lambda_i(t) = int_0^t lambda_i split along the three terms of (37).
struct FailureIntegralTerms {
  double baseline = 0.0;  ///< int lambda0
  double load = 0.0;      ///< int lambda0 beta_eff G_u
  double rate = 0.0;      ///< int lambda0 gamma G_du
  double total() const { return baseline + load + rate; }
};

/// State of the n component reliabilities, advanced at the control sample.
class ComponentReliability {
 public:
  /// n = R0.size() rotors. Throws std::invalid_argument unless n >= 1,
  /// u_max.size() == n, every R0_i in [0, 1], every u_max_i > 0, lambda0, beta,
  /// gamma >= 0, R_th in (0, 1], beta_factor, udot_ref_per_umax > 0, and for
  /// the time_constant reading tau_u, tau_du > 0, rate_cutoff >= 0 and
  /// rate_gate in [0, 1) (all finite).
  /// A rotor with R0_i <= R_th has t_m = 0.
  ComponentReliability(const ReliabilityParameters& p, const Eigen::VectorXd& R0, const Eigen::VectorXd& u_max);

  /// Advances by dt > 0 with the thrusts u (size n, finite; expected in
  /// [0, u_max], used as given) reached at the end of the step: the load
  /// integrals of (36), then the trapezoid of lambda in (34). Allocation-free;
  /// throws std::invalid_argument for dt <= 0, a wrong size or a non-finite thrust.
  void step(double dt, const Eigen::Ref<const Eigen::VectorXd>& u);
  /// Rotor i (0-based) is faulty (FDD): R_i = 0 from now on; its lambda, load
  /// integrals and t_m are frozen. Throws std::invalid_argument for i outside [0, n).
  void set_faulty(int i);

  const ReliabilityParameters& parameters() const { return p_; }
  const Eigen::VectorXd& R() const { return R_; }
  const Eigen::VectorXd& lambda() const { return lambda_; }
  /// The load terms G_u, G_du of (36) at time() (0 before the first step).
  const Eigen::VectorXd& G_u() const { return G_u_; }
  const Eigen::VectorXd& G_du() const { return G_du_; }
  /// Lambda_i(time()) split along the terms of (37) (same trapezoid).
  FailureIntegralTerms failure_integral_terms(int i) const;
  double time() const { return t_; }
  /// First time R_i reached R_th (located inside the step on the trapezoid
  /// model), or a negative value when it has not.
  double maintenance_time(int i) const { return t_m_[static_cast<std::size_t>(i)]; }
  bool faulty(int i) const { return faulty_[static_cast<std::size_t>(i)]; }

 private:
  ReliabilityParameters p_;
  Eigen::VectorXd R0_, u_max_, R_, lambda_, I_u_, I_du_, G_u_, G_du_, Lambda_, u_prev_;
  Eigen::VectorXd Lambda_base_, Lambda_load_, Lambda_rate_;
  std::vector<LoadRateSignal> rate_signal_;
  std::vector<double> t_m_;
  std::vector<bool> faulty_;
  bool first_ = true;
  double t_ = 0.0;
};

}  // namespace hamr::reliability
