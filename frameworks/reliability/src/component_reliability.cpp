#include "hamr/reliability/component_reliability.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace hamr::reliability {
namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("ComponentReliability: " + what);
}

bool finite_nonneg(double x) { return std::isfinite(x) && x >= 0.0; }
bool finite_pos(double x) { return std::isfinite(x) && x > 0.0; }

/// The load terms (G_u, G_du) of (36) at time t > 0 from the integrals
/// I_u = int u_norm and I_du = int |du_norm/dv| (file comment).
struct LoadTerms {
  double u, du;
};
LoadTerms load_terms(const ReliabilityParameters& p, double I_u, double I_du, double t) {
  if (p.reading == LoadReading::TimeConstant) return {I_u / p.tau_u, I_du / p.tau_du};
  return {I_u / t, I_du / t};
}

/// Which terms of (36) are read on the current load instead of its running mean.
bool instantaneous_u(LoadReading r) { return r == LoadReading::Instantaneous || r == LoadReading::InstantaneousLoad; }
bool instantaneous_du(LoadReading r) { return r == LoadReading::Instantaneous || r == LoadReading::InstantaneousRate; }

}  // namespace

ComponentReliability::ComponentReliability(const ReliabilityParameters& p, const Eigen::VectorXd& R0,
                                           const Eigen::VectorXd& u_max)
    : p_(p), R0_(R0), u_max_(u_max) {
  const Eigen::Index n = R0.size();
  require(n >= 1, "R0 is empty");
  require(u_max.size() == n, "u_max has size " + std::to_string(u_max.size()) + ", R0 has size " + std::to_string(n));
  for (Eigen::Index i = 0; i < n; ++i) {
    require(R0[i] >= 0.0 && R0[i] <= 1.0, "R0 of rotor " + std::to_string(i + 1) + " outside [0, 1]");
    require(finite_pos(u_max[i]), "u_max of rotor " + std::to_string(i + 1) + " must be positive");
  }
  require(name_of(kLoadReadingNames, p.reading) != "?", "unknown load reading");
  require(finite_nonneg(p.lambda0), "lambda0 must be finite and >= 0");
  require(finite_nonneg(p.beta), "beta must be finite and >= 0");
  require(finite_nonneg(p.gamma), "gamma must be finite and >= 0");
  require(p.R_th > 0.0 && p.R_th <= 1.0, "R_th must lie in (0, 1]");
  require(finite_pos(p.beta_factor), "beta_factor must be positive");
  require(finite_pos(p.udot_ref_per_umax), "udot_ref_per_umax must be positive");
  if (p.reading == LoadReading::TimeConstant) {
    require(finite_pos(p.tau_u), "tau_u must be positive");
    require(finite_pos(p.tau_du), "tau_du must be positive");
  }
  require(finite_nonneg(p.rate_cutoff), "rate_cutoff must be finite and >= 0");
  require(finite_nonneg(p.rate_gate) && p.rate_gate < 1.0, "rate_gate must lie in [0, 1)");
  rate_signal_.reserve(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i)
    rate_signal_.emplace_back(LoadRateSignalParameters{p.rate_cutoff, p.rate_gate * u_max[i]});

  R_ = R0_;
  lambda_ = Eigen::VectorXd::Constant(n, p.lambda0);
  for (Eigen::VectorXd* v :
       {&I_u_, &I_du_, &G_u_, &G_du_, &Lambda_, &u_prev_, &Lambda_base_, &Lambda_load_, &Lambda_rate_}) {
    *v = Eigen::VectorXd::Zero(n);
  }
  t_m_.assign(static_cast<std::size_t>(n), -1.0);
  faulty_.assign(static_cast<std::size_t>(n), false);
  for (Eigen::Index i = 0; i < n; ++i) {
    if (R0_[i] <= p.R_th) t_m_[static_cast<std::size_t>(i)] = 0.0;
  }
}

void ComponentReliability::step(double dt, const Eigen::Ref<const Eigen::VectorXd>& u) {
  const Eigen::Index n = R_.size();
  if (!finite_pos(dt)) throw std::invalid_argument("ComponentReliability::step: dt must be positive");
  if (u.size() != n) {
    throw std::invalid_argument("ComponentReliability::step: u has size " + std::to_string(u.size()) + ", expected " +
                                std::to_string(n));
  }
  if (!u.allFinite()) throw std::invalid_argument("ComponentReliability::step: non-finite thrust");

  const double t0 = t_, t1 = t_ + dt;
  const double lambda0 = p_.lambda0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto si = static_cast<std::size_t>(i);
    if (faulty_[si]) continue;  // R_i = 0 for good; its state is frozen
    const double up = first_ ? u[i] : u_prev_[i];
    const double un0 = up / u_max_[i];
    const double un1 = u[i] / u_max_[i];
    const double udot_ref = p_.udot_ref_per_umax * u_max_[i];
    // Increments of the load integrals of (36) over the step, u linear inside it:
    // trapezoid of u_norm (exact), and |du_norm/dv| dv integrated on the load-rate
    // signal v: |v - v_prev| / udot_ref (|u - u_prev| / udot_ref without band limit and gate).
    LoadRateSignal& v = rate_signal_[si];
    if (first_) v.reset(u[i]);
    const double dI_u = 0.5 * (un0 + un1) * dt;
    const double dI_du = v.step(dt, u[i]) / udot_ref;
    const double Iu0 = I_u_[i], Idu0 = I_du_[i];
    const double Iu1 = Iu0 + dI_u, Idu1 = Idu0 + dI_du;
    // Load terms at both ends of the step; at t0 = 0 the running average's
    // right limit (u_norm and |du_norm/dv| of this step).
    // An instantaneous term is u_norm at the sample (u linear in the step) or
    // the step's constant |du_norm/dv|.
    LoadTerms G0 = t0 > 0.0 || p_.reading == LoadReading::TimeConstant ? load_terms(p_, Iu0, Idu0, t0)
                                                                       : LoadTerms{un0, dI_du / dt};
    LoadTerms G1 = load_terms(p_, Iu1, Idu1, t1);
    const bool inst_u = instantaneous_u(p_.reading), inst_du = instantaneous_du(p_.reading);
    if (inst_u) {
      G0.u = un0;
      G1.u = un1;
    }
    if (inst_du) G0.du = G1.du = dI_du / dt;

    const bool switched = R_[i] < p_.R_th;
    const double beta_eff = p_.beta * (switched ? p_.beta_factor : 1.0);
    // The three terms of lambda / lambda0 at both ends: 1, beta G_u, gamma G_du.
    double load0 = beta_eff * G0.u, rate0 = p_.gamma * G0.du;
    double load1 = beta_eff * G1.u, rate1 = p_.gamma * G1.du;
    double l1 = lambda0 * (1.0 + load1 + rate1);
    double d_base = lambda0 * dt;
    double d_load = 0.5 * lambda0 * (load0 + load1) * dt;
    double d_rate = 0.5 * lambda0 * (rate0 + rate1) * dt;
    double Lambda1 = Lambda_[i] + (d_base + d_load + d_rate);
    double R1 = R0_[i] * std::exp(-Lambda1);

    if (!switched && R1 < p_.R_th) {
      // R_i crosses R_th inside the step: locate the crossing on the trapezoid
      // model (lambda linear in the step, Lambda quadratic), Lambda(s) =
      // Lambda_0 + dt (l0 s + (l1 - l0) s^2 / 2) = ln(R0 / R_th), then integrate
      // the rest of the step with beta_eff = beta_factor beta.
      const double l0 = lambda0 * (1.0 + load0 + rate0);
      const double target = std::log(R0_[i] / p_.R_th);
      const double dL = std::max(0.0, target - Lambda_[i]);
      const double a = l0 * dt, b = 0.5 * (l1 - l0) * dt;
      const double disc = std::max(0.0, a * a + 4.0 * b * dL);
      const double denom = a + std::sqrt(disc);
      const double s = denom > 0.0 ? std::min(1.0, 2.0 * dL / denom) : 1.0;
      if (t_m_[si] < 0.0) t_m_[si] = t0 + s * dt;
      // Terms of the first part [0, s] on the same linear model (their sum is dL).
      const double part = 0.5 * s * s * dt;
      d_base = lambda0 * s * dt;
      d_load = lambda0 * (load0 * s * dt + (load1 - load0) * part);
      d_rate = lambda0 * (rate0 * s * dt + (rate1 - rate0) * part);
      // Load integrals and terms at the crossing (u linear in the step).
      const double Iu_s = Iu0 + dt * (un0 * s + 0.5 * (un1 - un0) * s * s);
      const double Idu_s = Idu0 + s * dI_du;
      const double t_s = t0 + s * dt;
      LoadTerms Gs = t_s > 0.0 ? load_terms(p_, Iu_s, Idu_s, t_s) : G0;
      if (inst_u) Gs.u = un0 + s * (un1 - un0);
      if (inst_du) Gs.du = dI_du / dt;
      const double bf = p_.beta * p_.beta_factor;
      load1 = bf * G1.u;
      l1 = lambda0 * (1.0 + load1 + rate1);
      const double rest = 0.5 * (1.0 - s) * dt;
      d_base += lambda0 * (1.0 - s) * dt;
      d_load += lambda0 * (bf * Gs.u + load1) * rest;
      d_rate += lambda0 * (p_.gamma * Gs.du + rate1) * rest;
      const double l_s = lambda0 * (1.0 + bf * Gs.u + p_.gamma * Gs.du);
      Lambda1 = Lambda_[i] + dL + (l_s + l1) * rest;
      R1 = R0_[i] * std::exp(-Lambda1);
    } else if (t_m_[si] < 0.0 && R1 <= p_.R_th) {
      // R_1 == R_th exactly at the end of the step.
      t_m_[si] = t1;
    }

    I_u_[i] = Iu1;
    I_du_[i] = Idu1;
    G_u_[i] = G1.u;
    G_du_[i] = G1.du;
    lambda_[i] = l1;
    Lambda_[i] = Lambda1;
    Lambda_base_[i] += d_base;
    Lambda_load_[i] += d_load;
    Lambda_rate_[i] += d_rate;
    R_[i] = R1;
  }
  for (Eigen::Index i = 0; i < n; ++i) u_prev_[i] = u[i];
  first_ = false;
  t_ = t1;
}

FailureIntegralTerms ComponentReliability::failure_integral_terms(int i) const {
  if (i < 0 || i >= R_.size()) {
    throw std::invalid_argument("ComponentReliability::failure_integral_terms: rotor index " + std::to_string(i) +
                                " outside [0, " + std::to_string(R_.size() - 1) + "]");
  }
  return {Lambda_base_[i], Lambda_load_[i], Lambda_rate_[i]};
}

void ComponentReliability::set_faulty(int i) {
  if (i < 0 || i >= R_.size()) {
    throw std::invalid_argument("ComponentReliability::set_faulty: rotor index " + std::to_string(i) + " outside [0, " +
                                std::to_string(R_.size() - 1) + "]");
  }
  faulty_[static_cast<std::size_t>(i)] = true;
  R_[i] = 0.0;
}

}  // namespace hamr::reliability
