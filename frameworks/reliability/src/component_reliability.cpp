#include "hamr/reliability/component_reliability.hpp"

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

}  // namespace

ComponentReliability::ComponentReliability(const ReliabilityParameters& p, const Eigen::VectorXd& R0,
                                           const Eigen::VectorXd& u_max)
    : p_(p), R0_(R0), u_max_(u_max) {
  const Eigen::Index n = R0.size();
  require(n >= 1, "R0 is empty");
  require(u_max.size() == n, "u_max has size " + std::to_string(u_max.size()) + ", R0 has size " +
                                 std::to_string(n));
  for (Eigen::Index i = 0; i < n; ++i) {
    require(R0[i] >= 0.0 && R0[i] <= 1.0, "R0 of rotor " + std::to_string(i + 1) + " outside [0, 1]");
    require(finite_pos(u_max[i]), "u_max of rotor " + std::to_string(i + 1) + " must be positive");
  }
  require(finite_nonneg(p.lambda0), "lambda0 must be finite and >= 0");
  require(finite_nonneg(p.beta), "beta must be finite and >= 0");
  require(finite_nonneg(p.gamma), "gamma must be finite and >= 0");
  require(p.R_th > 0.0 && p.R_th <= 1.0, "R_th must lie in (0, 1]");
  require(finite_pos(p.beta_factor), "beta_factor must be positive");
  require(finite_pos(p.tau_u), "tau_u must be positive");
  require(finite_pos(p.tau_du), "tau_du must be positive");
  require(finite_pos(p.udot_ref_per_umax), "udot_ref_per_umax must be positive");

  R_ = R0_;
  lambda_ = Eigen::VectorXd::Constant(n, p.lambda0);
  G_u_ = Eigen::VectorXd::Zero(n);
  G_du_ = Eigen::VectorXd::Zero(n);
  Lambda_ = Eigen::VectorXd::Zero(n);
  u_prev_ = Eigen::VectorXd::Zero(n);
  t_m_.assign(static_cast<std::size_t>(n), -1.0);
  faulty_.assign(static_cast<std::size_t>(n), false);
  for (Eigen::Index i = 0; i < n; ++i) {
    if (R0_[i] <= p.R_th) t_m_[static_cast<std::size_t>(i)] = 0.0;
  }
}

void ComponentReliability::step(double dt, const Eigen::VectorXd& u) {
  const Eigen::Index n = R_.size();
  if (!finite_pos(dt)) throw std::invalid_argument("ComponentReliability::step: dt must be positive");
  if (u.size() != n) {
    throw std::invalid_argument("ComponentReliability::step: u has size " + std::to_string(u.size()) +
                                ", expected " + std::to_string(n));
  }
  if (!u.allFinite()) throw std::invalid_argument("ComponentReliability::step: non-finite thrust");

  for (Eigen::Index i = 0; i < n; ++i) {
    const auto si = static_cast<std::size_t>(i);
    if (faulty_[si]) continue;  // R_i = 0 for good; its state is frozen
    const double up = first_ ? u[i] : u_prev_[i];
    const double un0 = up / u_max_[i];
    const double un1 = u[i] / u_max_[i];
    const double udot_ref = p_.udot_ref_per_umax * u_max_[i];
    // Increments of the load integrals of (36) over the step, u linear inside it:
    // trapezoid of u_norm (exact), and |du_norm| dt = |u - u_prev| / udot_ref.
    const double dG_u = 0.5 * (un0 + un1) * dt / p_.tau_u;
    const double dG_du = std::abs(u[i] - up) / (udot_ref * p_.tau_du);
    const double Gu0 = G_u_[i], Gdu0 = G_du_[i];
    const double Gu1 = Gu0 + dG_u, Gdu1 = Gdu0 + dG_du;

    const bool switched = R_[i] < p_.R_th;
    const double beta_eff = p_.beta * (switched ? p_.beta_factor : 1.0);
    const double l0 = lambda_[i];
    double l1 = p_.lambda0 * (1.0 + beta_eff * Gu1 + p_.gamma * Gdu1);
    double Lambda1 = Lambda_[i] + 0.5 * (l0 + l1) * dt;
    double R1 = R0_[i] * std::exp(-Lambda1);

    if (!switched && R1 < p_.R_th) {
      // R_i crosses R_th inside the step: locate the crossing on the trapezoid
      // model (lambda linear in the step, Lambda quadratic), Lambda(s) =
      // Lambda_0 + dt (l0 s + (l1 - l0) s^2 / 2) = ln(R0 / R_th), then integrate
      // the rest of the step with beta_eff = beta_factor beta.
      const double target = std::log(R0_[i] / p_.R_th);
      const double dL = std::max(0.0, target - Lambda_[i]);
      const double a = l0 * dt, b = 0.5 * (l1 - l0) * dt;
      const double disc = std::max(0.0, a * a + 4.0 * b * dL);
      const double denom = a + std::sqrt(disc);
      const double s = denom > 0.0 ? std::min(1.0, 2.0 * dL / denom) : 1.0;
      if (t_m_[si] < 0.0) t_m_[si] = t_ + s * dt;
      // Load integrals at the crossing (u linear in the step).
      const double Gu_s = Gu0 + dt / p_.tau_u * (un0 * s + 0.5 * (un1 - un0) * s * s);
      const double Gdu_s = Gdu0 + s * dG_du;
      const double bf = p_.beta * p_.beta_factor;
      const double l_s = p_.lambda0 * (1.0 + bf * Gu_s + p_.gamma * Gdu_s);
      l1 = p_.lambda0 * (1.0 + bf * Gu1 + p_.gamma * Gdu1);
      Lambda1 = Lambda_[i] + dL + 0.5 * (l_s + l1) * (1.0 - s) * dt;
      R1 = R0_[i] * std::exp(-Lambda1);
    } else if (t_m_[si] < 0.0 && R1 <= p_.R_th) {
      // R_1 == R_th exactly at the end of the step.
      t_m_[si] = t_ + dt;
    }

    G_u_[i] = Gu1;
    G_du_[i] = Gdu1;
    lambda_[i] = l1;
    Lambda_[i] = Lambda1;
    R_[i] = R1;
  }
  for (Eigen::Index i = 0; i < n; ++i) u_prev_[i] = u[i];
  first_ = false;
  t_ += dt;
}

void ComponentReliability::set_faulty(int i) {
  if (i < 0 || i >= R_.size()) {
    throw std::invalid_argument("ComponentReliability::set_faulty: rotor index " + std::to_string(i) +
                                " outside [0, " + std::to_string(R_.size() - 1) + "]");
  }
  faulty_[static_cast<std::size_t>(i)] = true;
  R_[i] = 0.0;
}

}  // namespace hamr::reliability
