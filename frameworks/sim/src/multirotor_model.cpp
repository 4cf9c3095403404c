#include "hamr/sim/multirotor_model.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace hamr::sim {

Eigen::Matrix3d rotation_body_to_inertial(double phi, double theta, double psi) {
  const double cf = std::cos(phi), sf = std::sin(phi);
  const double ct = std::cos(theta), st = std::sin(theta);
  const double cp = std::cos(psi), sp = std::sin(psi);
  Eigen::Matrix3d R;
  R << cp * ct, cp * st * sf - sp * cf, cp * st * cf + sp * sf,  //
      sp * ct, sp * st * sf + cp * cf, sp * st * cf - cp * sf,   //
      -st, ct * sf, ct * cf;
  return R;
}

Eigen::Matrix3d euler_rate_matrix(double phi, double theta) {
  const double cf = std::cos(phi), sf = std::sin(phi);
  const double ct = std::cos(theta), tt = std::tan(theta);
  Eigen::Matrix3d W;
  W << 1.0, sf * tt, cf * tt,  //
      0.0, cf, -sf,            //
      0.0, sf / ct, cf / ct;
  return W;
}

MultirotorModel::MultirotorModel(const Airframe& a) {
  const int n = a.rotor_count();
  if (n < 1) throw std::invalid_argument("MultirotorModel: airframe '" + a.name + "' has no rotors");
  if (a.wrench.cols() != n) {
    throw std::invalid_argument("MultirotorModel: airframe '" + a.name + "' wrench has " +
                                std::to_string(a.wrench.cols()) + " columns for " + std::to_string(n) +
                                " rotors; call Airframe::finalize() first");
  }
  if (!a.wrench.allFinite()) throw std::invalid_argument("MultirotorModel: wrench map is not finite");
  if (!(std::isfinite(a.mass) && a.mass > 0.0)) {
    throw std::invalid_argument("MultirotorModel: mass must be positive and finite");
  }
  if (!(std::isfinite(a.gravity) && a.gravity >= 0.0)) {
    throw std::invalid_argument("MultirotorModel: gravity must be finite and non-negative");
  }
  const Eigen::Matrix3d& J = a.inertia;
  if (!J.allFinite() || (J - J.transpose()).cwiseAbs().maxCoeff() > 1e-12 * J.cwiseAbs().maxCoeff()) {
    throw std::invalid_argument("MultirotorModel: inertia must be finite and symmetric");
  }
  Eigen::LLT<Eigen::Matrix3d> llt(J);
  if (llt.info() != Eigen::Success) {
    throw std::invalid_argument("MultirotorModel: inertia must be positive definite");
  }
  mass_ = a.mass;
  gravity_ = a.gravity;
  J_ = J;
  J_inv_ = llt.solve(Eigen::Matrix3d::Identity());
  wrench_ = a.wrench;
  axes_.resize(3, n);
  momentum_gain_.resize(3, n);
  spin_sign_.resize(n);
  k_b_.resize(n);
  u_max_.resize(n);
  J_p_.resize(n);
  for (int i = 0; i < n; ++i) {
    const Rotor& r = a.rotors[static_cast<std::size_t>(i)];
    const std::string where = "MultirotorModel: rotor " + std::to_string(i + 1) + ": ";
    if (!(std::isfinite(r.k_b) && r.k_b > 0.0)) throw std::invalid_argument(where + "k_b must be positive");
    if (!(std::isfinite(r.u_max) && r.u_max > 0.0)) throw std::invalid_argument(where + "u_max must be positive");
    if (!(std::isfinite(r.J_p) && r.J_p >= 0.0)) throw std::invalid_argument(where + "J_p must be >= 0");
    if (!r.axis.allFinite() || std::abs(r.axis.norm() - 1.0) > 1e-9) {
      throw std::invalid_argument(where + "axis must be a unit vector");
    }
    axes_.col(i) = r.axis;
    spin_sign_(i) = r.spin_sign();
    k_b_(i) = r.k_b;
    u_max_(i) = r.u_max;
    J_p_(i) = r.J_p;
    momentum_gain_.col(i) = (r.J_p * r.spin_sign() / std::sqrt(r.k_b)) * r.axis;
  }
}

void MultirotorModel::check_size(Eigen::Index n, const char* what) const {
  if (n != rotor_count()) {
    throw std::invalid_argument(std::string("MultirotorModel: ") + what + " has " + std::to_string(n) +
                                " entries, expected " + std::to_string(rotor_count()) + " (one per rotor)");
  }
}

void MultirotorModel::derivative(const State& x, const Eigen::VectorXd& u, State& dxdt) const {
  check_size(u.size(), "thrust vector");
  const int n = rotor_count();

  // Wrench about the CoM (body frame) and rotor angular momentum h_r.
  Eigen::Matrix<double, 6, 1> w = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::Vector3d h = Eigen::Vector3d::Zero();
  for (int i = 0; i < n; ++i) {
    const double ui = u(i);
    w.noalias() += wrench_.col(i) * ui;
    h.noalias() += momentum_gain_.col(i) * std::sqrt(ui > 0.0 ? ui : 0.0);
  }

  const double cf = std::cos(x(idx::phi)), sf = std::sin(x(idx::phi));
  const double ct = std::cos(x(idx::theta)), st = std::sin(x(idx::theta));
  const double cp = std::cos(x(idx::psi)), sp = std::sin(x(idx::psi));
  const double Fx = w(0), Fy = w(1), Fz = w(2);

  // (7)-(9)
  dxdt.segment<3>(idx::x) = x.segment<3>(idx::vx);
  // (10)-(12): v_dot = R_B^I(eta) F_B / m - g e_z, R of (1).
  const double inv_m = 1.0 / mass_;
  dxdt(idx::vx) = inv_m * (cp * ct * Fx + (cp * st * sf - sp * cf) * Fy + (cp * st * cf + sp * sf) * Fz);
  dxdt(idx::vy) = inv_m * (sp * ct * Fx + (sp * st * sf + cp * cf) * Fy + (sp * st * cf - cp * sf) * Fz);
  dxdt(idx::vz) = inv_m * (-st * Fx + ct * sf * Fy + ct * cf * Fz) - gravity_;
  // (13)-(15): eta_dot = W_eta omega, W of (6).
  const double p = x(idx::p), q = x(idx::q), r = x(idx::r);
  const double tt = st / ct;
  dxdt(idx::phi) = p + sf * tt * q + cf * tt * r;
  dxdt(idx::theta) = cf * q - sf * r;
  dxdt(idx::psi) = (sf * q + cf * r) / ct;
  // (16)-(18): omega_dot = J^{-1} (tau - omega x (J omega + h_r)).
  const Eigen::Vector3d omega(p, q, r);
  const Eigen::Vector3d L = J_ * omega + h;
  dxdt.segment<3>(idx::p) = J_inv_ * (w.tail<3>() - omega.cross(L));
}

void MultirotorModel::delivered_thrust(const Eigen::Ref<const Eigen::VectorXd>& u_cmd,
                                       const Eigen::Ref<const Eigen::VectorXd>& xi_true,
                                       Eigen::Ref<Eigen::VectorXd> out) const {
  check_size(u_cmd.size(), "commanded thrust");
  check_size(xi_true.size(), "effectiveness");
  check_size(out.size(), "delivered-thrust output");
  for (int i = 0; i < rotor_count(); ++i) {
    if (!std::isfinite(u_cmd(i))) {
      throw std::invalid_argument("delivered_thrust: commanded thrust of rotor " + std::to_string(i + 1) +
                                  " is not finite");
    }
    if (!(xi_true(i) >= 0.0 && xi_true(i) <= 1.0)) {
      throw std::invalid_argument("delivered_thrust: effectiveness of rotor " + std::to_string(i + 1) +
                                  " must lie in [0, 1]");
    }
  }
  for (int i = 0; i < rotor_count(); ++i) out(i) = xi_true(i) * std::clamp(u_cmd(i), 0.0, u_max_(i));
}

Eigen::VectorXd MultirotorModel::delivered_thrust(const Eigen::VectorXd& u_cmd, const Eigen::VectorXd& xi_true) const {
  Eigen::VectorXd out(rotor_count());
  delivered_thrust(u_cmd, xi_true, out);
  return out;
}

void MultirotorModel::rotor_speeds(const Eigen::Ref<const Eigen::VectorXd>& u,
                                   Eigen::Ref<Eigen::VectorXd> omega) const {
  check_size(u.size(), "thrust vector");
  check_size(omega.size(), "rotor-speed output");
  for (int i = 0; i < rotor_count(); ++i) omega(i) = std::sqrt(std::max(u(i), 0.0) / k_b_(i));
}

Eigen::VectorXd MultirotorModel::rotor_speeds(const Eigen::VectorXd& u) const {
  Eigen::VectorXd omega(rotor_count());
  rotor_speeds(u, omega);
  return omega;
}

Eigen::Vector3d MultirotorModel::rotor_momentum(const Eigen::VectorXd& u) const {
  check_size(u.size(), "thrust vector");
  Eigen::Vector3d h = Eigen::Vector3d::Zero();
  for (int i = 0; i < rotor_count(); ++i) h += momentum_gain_.col(i) * std::sqrt(std::max(u(i), 0.0));
  return h;
}

}  // namespace hamr::sim
