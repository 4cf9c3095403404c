#pragma once
/// @file multirotor_model.hpp
/// The nonlinear rigid-body multirotor plant (paper Section 2).
///
/// State (paper Section 3 order), inertial position and velocity, ZYX Euler
/// angles, body angular velocity:
///
///   x = [x y z phi theta psi vx vy vz p q r]^T.
///
/// Inputs: the thrust u_i >= 0 [N] each rotor actually delivers (after
/// saturation and faults, see delivered_thrust()). With W the airframe's
/// 6 x n wrench map about the centre of mass (F_B = W_F u, tau_B = W_tau u),
///
///   xi_dot    = v                                              (2), (7)-(9)
///   v_dot     = (1/m) R_B^I(eta) F_B - g e_z                   (1), (3), (10)-(12)
///   eta_dot   = W_eta(eta) omega                               (4), (6), (13)-(15)
///   omega_dot = J^{-1} (tau_B - omega x J omega - omega x h_r) (5), (16)-(18)
///
/// with the rotors' angular momentum (body frame)
///
///   h_r = sum_i J_p,i s_i Omega_i a_i,   Omega_i = sqrt(u_i / k_b,i),
///
/// a_i the unit thrust axis and s_i = Rotor::spin_sign() (-1 for P / `cw`
/// rotors, which spin clockwise about a_i, +1 for N / `ccw`).
///
/// Equivalence with the paper: for vertical rotors (a_i = e_z), one J_p for all
/// rotors and a diagonal J = diag(Jxx, Jyy, Jzz), h_r = J_p Omega_p e_z with
/// Omega_p = sum_i s_i |Omega_i| exactly eq. (19), F_B = [0 0 T]^T with
/// T = sum_i u_i, and expanding the cross products gives
///   -omega x J omega = [-(Jzz-Jyy) q r, (Jzz-Jxx) p r, -(Jyy-Jxx) p q]^T,
///   -omega x h_r     = [-J_p q Omega_p, J_p p Omega_p, 0]^T,
/// i.e. eqs. (16)-(18); the third column of R_B^I in (1) gives (10)-(12). The
/// generic form additionally covers tilted rotors, a full inertia tensor and
/// per-rotor constants. Rotor (motor) dynamics and drag are neglected, as in
/// the paper's assumptions.

#include <Eigen/Core>

#include "hamr/airframe/airframe.hpp"

namespace hamr::sim {

/// x = [x y z phi theta psi vx vy vz p q r]^T (SI units, rad).
using State = Eigen::Matrix<double, 12, 1>;

/// Indices into State.
namespace idx {
inline constexpr int x = 0, y = 1, z = 2, phi = 3, theta = 4, psi = 5;
inline constexpr int vx = 6, vy = 7, vz = 8, p = 9, q = 10, r = 11;
}  // namespace idx

/// R_B^I of eq. (1): ZYX Euler angles, maps body vectors to the inertial frame.
Eigen::Matrix3d rotation_body_to_inertial(double phi, double theta, double psi);

/// W_eta of eq. (6): eta_dot = W_eta omega_B. Singular at cos(theta) = 0.
Eigen::Matrix3d euler_rate_matrix(double phi, double theta);

/// The plant of eqs. (7)-(19) in generic rigid-body form (see file comment).
/// Immutable after construction; derivative() is allocation-free and
/// thread-safe.
class MultirotorModel {
 public:
  /// Copies mass, gravity, inertia (and its inverse), the wrench map, the rotor
  /// axes, spin signs, k_b, u_max and J_p. Throws std::invalid_argument when
  /// the airframe is not finalized (wrench size mismatch), when mass, gravity
  /// or J_p are not finite / positive (J_p >= 0), or when the inertia is not
  /// symmetric positive definite.
  explicit MultirotorModel(const Airframe& airframe);

  int rotor_count() const { return static_cast<int>(k_b_.size()); }
  double mass() const { return mass_; }
  double gravity() const { return gravity_; }
  const Eigen::Matrix3d& inertia() const { return J_; }
  const Eigen::Matrix3d& inertia_inverse() const { return J_inv_; }
  const WrenchMatrix& wrench() const { return wrench_; }
  const Eigen::Matrix<double, 3, Eigen::Dynamic>& axes() const { return axes_; }
  const Eigen::VectorXd& spin_sign() const { return spin_sign_; }
  const Eigen::VectorXd& k_b() const { return k_b_; }
  const Eigen::VectorXd& u_max() const { return u_max_; }
  const Eigen::VectorXd& J_p() const { return J_p_; }

  /// dxdt = f(x, u) of the file comment. Precondition: u_delivered has
  /// rotor_count() entries, all >= 0 (a negative entry is treated as 0 in the
  /// rotor speed, as in |Omega_i| of (19)). Throws std::invalid_argument on a
  /// size mismatch. No heap allocation.
  void derivative(const State& x, const Eigen::VectorXd& u_delivered, State& dxdt) const;

  /// Thrust the rotors deliver: u_i = xi_i * clamp(u_cmd_i, 0, u_max_i), with
  /// xi the true effectiveness in [0, 1] (1 healthy, 0 blocked; the fault).
  /// Throws std::invalid_argument on size mismatch, non-finite u_cmd, or xi
  /// outside [0, 1]. The Ref overload writes into `out` (sized rotor_count())
  /// without allocating.
  void delivered_thrust(const Eigen::Ref<const Eigen::VectorXd>& u_cmd,
                        const Eigen::Ref<const Eigen::VectorXd>& xi_true, Eigen::Ref<Eigen::VectorXd> out) const;
  Eigen::VectorXd delivered_thrust(const Eigen::VectorXd& u_cmd, const Eigen::VectorXd& xi_true) const;

  /// Rotor speeds Omega_i = sqrt(max(u_i, 0) / k_b,i) [rad/s] (u = k_b Omega^2).
  void rotor_speeds(const Eigen::Ref<const Eigen::VectorXd>& u, Eigen::Ref<Eigen::VectorXd> omega) const;
  Eigen::VectorXd rotor_speeds(const Eigen::VectorXd& u) const;

  /// Rotor angular momentum h_r = sum_i J_p,i s_i Omega_i a_i (body frame).
  /// For vertical rotors and one J_p: J_p Omega_p e_z with Omega_p of (19).
  Eigen::Vector3d rotor_momentum(const Eigen::VectorXd& u) const;

 private:
  void check_size(Eigen::Index n, const char* what) const;

  double mass_ = 0.0;
  double gravity_ = 0.0;
  Eigen::Matrix3d J_ = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d J_inv_ = Eigen::Matrix3d::Zero();
  WrenchMatrix wrench_;
  Eigen::Matrix<double, 3, Eigen::Dynamic> axes_;
  Eigen::VectorXd spin_sign_, k_b_, u_max_, J_p_;
  /// Column i = J_p,i s_i a_i / sqrt(k_b,i), so that h_r = G sqrt(u).
  Eigen::Matrix<double, 3, Eigen::Dynamic> momentum_gain_;
};

}  // namespace hamr::sim
