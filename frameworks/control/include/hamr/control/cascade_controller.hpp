#pragma once
/// @file cascade_controller.hpp
/// The paper's cascade LQR controller (Salazar et al. 2020, Section 3.1,
/// Fig. 2, Table 3): an outer position loop (23)-(25) producing roll/pitch
/// references at t_s_o and an inner altitude/attitude loop (20)-(22) producing
/// the virtual control u_v = [T tau_x tau_y tau_z] at t_s_in. Both loops are
/// discrete LQR designs on the zero-order-hold discretisation of the
/// continuous linearised models around hover.
///
/// Conventions (paper Section 3, docs/conventions.md): world frame z up, body x forward,
/// y left. State x = [x y z phi theta psi vx vy vz p q r]. Errors are
/// reference minus state (21), (24); the corrections are Delta u = +K e.

#include <Eigen/Core>

namespace hamr::control {

/// A continuous linear model x' = A x + B u.
struct ContinuousModel {
  Eigen::MatrixXd A;
  Eigen::MatrixXd B;
};

/// Wraps an angle to (-pi, pi]. Used for the yaw error e_psi.
double wrap_to_pi(double angle);

/// The Table 3 inner-loop weight Q_in = diag(100.0, 820.7, 820.7, 131.3, 25.0, 8.2, 8.2, 3.6)
/// over e_in = [e_z e_phi e_theta e_psi e_vz e_p e_q e_r].
Eigen::Matrix<double, 8, 8> table3_Q_in();

/// Design parameters of the cascade; the defaults are the paper's Table 3.
struct CascadeGains {
  Eigen::Matrix<double, 8, 8> Q_in = table3_Q_in();    ///< inner state weight
  Eigen::Matrix4d R_in = Eigen::Matrix4d::Identity();  ///< inner input weight
  Eigen::Matrix4d Q_o = Eigen::Matrix4d::Identity();   ///< outer state weight
  Eigen::Matrix2d R_o = Eigen::Matrix2d::Identity();   ///< outer input weight
  double t_s_in = 0.05;                                ///< inner-loop sample time [s]
  double t_s_o = 0.25;                                 ///< outer-loop sample time [s]
  /// Bound on the norm of the tilt reference (phi_ref, theta_ref) [rad]. Not in
  /// the paper (its references stay small); keeps the small-angle model valid.
  double max_tilt = 0.35;
};

/// Outer-loop set-point (24): horizontal position and velocity, world frame.
struct PositionReference {
  double x = 0.0, y = 0.0, vx = 0.0, vy = 0.0;
};

/// Inner-loop set-point (21): altitude, attitude and vertical speed; the
/// body-rate references p, q, r are 0.
struct AttitudeReference {
  double z = 0.0, phi = 0.0, theta = 0.0, psi = 0.0, vz = 0.0;
};

/// Inner-loop model (20): e_in = [e_z e_phi e_theta e_psi e_vz e_p e_q e_r],
/// A_in = [[0 I4], [0 0]], B_in = [0; beta_in], beta_in = diag(1/m, 1/Jxx, 1/Jyy, 1/Jzz).
/// @throws std::invalid_argument unless mass and inertias are positive and finite.
ContinuousModel inner_loop_model(double mass, const Eigen::Vector3d& inertia_diag);

/// Outer-loop model (23): e_o = [e_x e_y e_vx e_vy], Delta u_o = [phi_ref theta_ref],
/// A_o = [[0 I2], [0 0]], B_o = [[0 0], [0 0], [0 g], [-g 0]].
/// @throws std::invalid_argument unless gravity is positive and finite.
ContinuousModel outer_loop_model(double gravity);

/// Cascade LQR of Section 3.1, generic over the vehicle's mass and diagonal inertia.
///
/// Design (constructor, the only place that allocates):
///  - inner: (Ad_in, Bd_in) = ZOH of (20) at t_s_in, K_in = dlqr(Ad_in, Bd_in, Q_in, R_in);
///  - outer: (Ad_o, Bd_o) = ZOH of (23) at t_s_o, K_o = dlqr(Ad_o, Bd_o, Q_o, R_o).
///
/// Inner loop, (21)-(22): u_v = u_v_ff + K_in e_in with u_v_ff = [m g, 0, 0, 0] and
/// e_in = [z_ref - z, phi_ref - phi, theta_ref - theta, wrap(psi_ref - psi), vz_ref - vz, -p, -q, -r],
/// the yaw error wrapped to (-pi, pi].
///
/// Outer loop, (24)-(25) with heading compensation. The model (23) is (10)-(11)
/// linearised at hover with psi = 0. Linearised at T = m g and an arbitrary yaw psi,
/// (10)-(11) read
///   a_x = g (theta cos psi + phi sin psi),
///   a_y = g (theta sin psi - phi cos psi).
/// The world-frame design gives Delta u_o = K_o e_o = [phi_w, theta_w], meaning the
/// accelerations a_x = g theta_w and a_y = -g phi_w. Equating and solving the 2x2
/// rotation (multiply by cos/sin and add) gives
///   theta_ref = theta_w cos psi - phi_w sin psi,
///   phi_ref   = theta_w sin psi + phi_w cos psi,
/// so the commanded world acceleration is the same at every heading. Finally the
/// tilt vector (phi_ref, theta_ref) is scaled down (direction kept) when its norm
/// exceeds max_tilt; rotation preserves the norm, so the order does not matter.
class CascadeController {
 public:
  using State = Eigen::Matrix<double, 12, 1>;

  /// @pre mass, gravity, inertia_diag entries positive and finite; t_s_in, t_s_o
  ///      positive and finite; 0 < max_tilt < pi/2; the weights satisfy the
  ///      preconditions of solve_dare (Q >= 0 symmetric, R > 0 symmetric).
  /// @throws std::invalid_argument on a violated precondition (the message names
  ///         the loop), hamr::NumericalError if a Riccati solve fails (the
  ///         message names the loop too).
  CascadeController(double mass, double gravity, const Eigen::Vector3d& inertia_diag,
                    const CascadeGains& gains = CascadeGains{});

  /// Outer loop (24)-(25): returns [phi_ref, theta_ref] for state x and the
  /// horizontal set-point, compensated for the heading x(5) and tilt-limited.
  /// No heap allocation. @throws std::invalid_argument on non-finite input.
  Eigen::Vector2d outer(const State& x, const PositionReference& ref) const;

  /// Inner loop (21)-(22): returns u_v = [T tau_x tau_y tau_z].
  /// No heap allocation. @throws std::invalid_argument on non-finite input.
  Eigen::Vector4d inner(const State& x, const AttitudeReference& ref) const;

  const Eigen::Matrix<double, 4, 8>& K_in() const { return K_in_; }
  const Eigen::Matrix<double, 2, 4>& K_o() const { return K_o_; }
  const Eigen::Matrix<double, 8, 8>& P_in() const { return P_in_; }
  const Eigen::Matrix<double, 4, 4>& P_o() const { return P_o_; }
  const Eigen::Matrix<double, 8, 8>& Ad_in() const { return Ad_in_; }
  const Eigen::Matrix<double, 8, 4>& Bd_in() const { return Bd_in_; }
  const Eigen::Matrix<double, 4, 4>& Ad_o() const { return Ad_o_; }
  const Eigen::Matrix<double, 4, 2>& Bd_o() const { return Bd_o_; }
  const Eigen::Vector4d& u_v_ff() const { return u_v_ff_; }

  double mass() const { return mass_; }
  double gravity() const { return gravity_; }
  const Eigen::Vector3d& inertia_diag() const { return inertia_diag_; }
  const CascadeGains& gains() const { return gains_; }

 private:
  double mass_;
  double gravity_;
  Eigen::Vector3d inertia_diag_;
  CascadeGains gains_;
  Eigen::Matrix<double, 4, 8> K_in_;
  Eigen::Matrix<double, 2, 4> K_o_;
  Eigen::Matrix<double, 8, 8> P_in_;
  Eigen::Matrix<double, 4, 4> P_o_;
  Eigen::Matrix<double, 8, 8> Ad_in_;
  Eigen::Matrix<double, 8, 4> Bd_in_;
  Eigen::Matrix<double, 4, 4> Ad_o_;
  Eigen::Matrix<double, 4, 2> Bd_o_;
  Eigen::Vector4d u_v_ff_;
};

}  // namespace hamr::control
