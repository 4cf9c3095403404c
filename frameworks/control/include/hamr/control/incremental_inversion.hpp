#pragma once
/// @file incremental_inversion.hpp
/// Incremental nonlinear dynamic inversion (INDI) of the inner loop: the
/// virtual control u_v = [T tau_x tau_y tau_z] that makes the vehicle's
/// measured accelerations follow the ones a linear law demands, without a
/// model of the rotors' health (Smeur, Chu and de Croon 2016, "Adaptive
/// incremental nonlinear dynamic inversion for attitude control of micro air
/// vehicles", J. Guidance Control Dyn. 39(3), eqs. (6)-(10); Sun et al.,
/// "Incremental nonlinear fault-tolerant control of a quadrotor with complete
/// loss of two opposing rotors", IEEE Trans. Robotics 37(1), 2021, for the
/// loss of rotors). It replaces the inversion of the design model (20) of the
/// cascade (cascade_controller.hpp); the LQR law itself is unchanged.
///
/// Plant, over one inner interval [t_{k-1}, t_k] with the rotor thrusts u(t)
/// (paper (12), (16)-(18); multirotor_model.hpp):
///   m f_z     = B_true,T u                                  (thrust along body z)
///   J omega'  = B_true,tau u - omega x J omega - omega x h_r
/// with B_true = B_str Xi_true the effectiveness of the rotors as they are
/// (a blocked rotor a zero column), f the specific force, J the inertia.
/// In the stacked form M y = B_true u + g(x), M = blockdiag(m, J),
/// y = [f_z, omega'], g the gyroscopic terms.
///
/// Measurement of one interval (measure(), at t_k):
///   y_k  = [e_z . f_k, (omega_k - omega_{k-1}) / T]            (INDI-1)
/// with f_k the specific force averaged over the interval (an accelerometer's
/// delta-velocity, sensors.hpp) and omega the body rate at the samples, so
/// that y_k is exactly the mean of y over the interval; the actuator state
///   u0_k = the rotor thrusts averaged over the same interval   (INDI-2)
/// (the held commands for instant rotors; the output of a motor model for
/// first-order motors: the caller's estimate). Both pass through ONE
/// filter (butterworth_lowpass.hpp, channels [y, u0]):
///   (y_f, u0_f) = H(z) (y, u0)                                (INDI-3)
/// so that every channel carries the same delay (the delay matching INDI
/// needs: a filter on y alone would make M y_f - B u0_f non-zero whenever u
/// changes, and the increments would fight the law). Without a filter
/// (cutoff 0) H = 1; the mean values of (INDI-1)-(INDI-2) are then matched
/// exactly: both are the same interval's averages.
///
/// Law (command(), at t_k), with nu = [a_z, omega'_ref] the accelerations
/// the linear law demands and B_model = B_str Xi_hat the allocator's
/// effectiveness (28) with the FDD's report:
///   u_v,j = [B_model u0_f + M (nu - y_f)]_j    for the incremental rows j  (INDI-4)
///   u_v,j = [M nu]_j                           for the others
/// i.e. the commanded wrench is the measured one plus the increment
/// M (nu - y_f); by M y = B_true u0 + g it equals M nu + d_hat, with
///   d_hat = B_model u0_f - M y_f = (B_model - B_true) u0 - g   (INDI-5)
/// (unfiltered), the wrench the rotors were asked for and did not deliver
/// plus the unmodelled terms. u_v is then allocated by the case's allocator
/// (weights, Algorithm 1, its desaturation) as the cascade's u_v is, so
/// allocating the increment with B_model changes the thrusts by
/// B_model^+ M (nu - y_f) in the wrench (the null-space part of u0 is the
/// allocator's choice). With B_model = B_true and no filter the next
/// interval gives M y = M nu + (g_k+1 - g_k): one step inverts the
/// effectiveness exactly. With a mismatch the demand converges to M nu when
/// the increments contract (indi_stability.hpp: the eigenvalues of
/// B_true B_model^+ in the disc |lambda - 1| < 1).
///
/// Before the first measure() after start() there is no interval: command()
/// returns M nu (the plain inversion of the design model).
///
/// Preconditions (checked, std::invalid_argument): mass > 0 finite, inertia
/// symmetric positive definite, sample time > 0 finite, 1 <= rotors <=
/// hamr::kMaxRotors, filter cutoff 0 or inside (0, 1 / (2 T)); measure() and
/// command() check sizes and finiteness. measure() and command() do no heap
/// allocation.

#include <Eigen/Core>
#include <array>
#include <optional>

#include "hamr/control/butterworth_lowpass.hpp"

namespace hamr::control {

/// The rows of u_v = [T tau_x tau_y tau_z] closed incrementally (INDI-4).
using IncrementRows = std::array<bool, 4>;
inline constexpr IncrementRows kThrustAndTorqueRows{true, true, true, true};
inline constexpr IncrementRows kTorqueRows{false, true, true, true};

struct IncrementalInversionParameters {
  double mass = 0.0;                                  ///< m [kg]
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  ///< J about the centre of mass [kg m^2]
  double sample_time = 0.0;                           ///< T, the inner sample [s]
  double filter_cutoff = 0.0;                         ///< f_c of (INDI-3) [Hz]; 0: no filter
  IncrementRows rows = kThrustAndTorqueRows;          ///< the incremental rows of (INDI-4)
};

class IncrementalInversion {
 public:
  using EffectivenessMatrix = Eigen::Matrix<double, 4, Eigen::Dynamic>;

  IncrementalInversion(const IncrementalInversionParameters& p, int rotors);

  const IncrementalInversionParameters& parameters() const { return p_; }
  int rotor_count() const { return static_cast<int>(u0_f_.size()); }
  /// M = blockdiag(m, J).
  const Eigen::Matrix4d& M() const { return M_; }

  /// Forgets every interval; omega0 is the body rate at the first sample.
  void start(const Eigen::Vector3d& omega0);
  /// The interval that ends at t_k: the body rate omega at t_k, the specific
  /// force averaged over the interval [m/s^2] and the rotor thrusts averaged
  /// over it [N] (size rotor_count()). Throws on a size mismatch, on
  /// non-finite input, or before start().
  void measure(const Eigen::Vector3d& omega, const Eigen::Vector3d& specific_force,
               const Eigen::Ref<const Eigen::VectorXd>& u_mean);
  /// True after the first measure() since start().
  bool ready() const { return ready_; }

  /// (INDI-4) for the accelerations nu = [a_z, omega'_ref] and the
  /// allocator's effectiveness B_model (4 x rotor_count(), finite).
  Eigen::Vector4d command(const Eigen::Vector4d& nu, const Eigen::Ref<const EffectivenessMatrix>& B_model) const;
  /// (INDI-5) on the incremental rows (0 on the others, and before ready()).
  Eigen::Vector4d wrench_deficit(const Eigen::Ref<const EffectivenessMatrix>& B_model) const;

  /// y_f and u0_f of (INDI-3).
  const Eigen::Vector4d& measured_acceleration() const { return y_f_; }
  const Eigen::VectorXd& actuator_state() const { return u0_f_; }

 private:
  IncrementalInversionParameters p_;
  Eigen::Matrix4d M_ = Eigen::Matrix4d::Zero();
  std::optional<ButterworthLowpass> filter_;
  Eigen::VectorXd channels_;  ///< [y, u0] of the interval, then filtered in place
  Eigen::Vector4d y_f_ = Eigen::Vector4d::Zero();
  Eigen::VectorXd u0_f_;
  Eigen::Vector3d omega_prev_ = Eigen::Vector3d::Zero();
  bool started_ = false, ready_ = false;
};

}  // namespace hamr::control
