#pragma once
/// @file motor_dynamics.hpp
/// Rotor-speed dynamics: the first-order motor response of RotorS
/// (gazebo_motor_model: a first-order filter of the commanded rotor speed
/// with time constant timeConstantUp while the speed rises and
/// timeConstantDown while it falls), with a speed limit and an optional rate
/// limit. Not in the paper, whose plant (7)-(18) delivers the commanded
/// thrust at once (Section 2's assumptions); plant.motor_dynamics: none keeps
/// that.
///
/// Per rotor i, over one control interval [t_k, t_k + dt] with the thrust
/// command u_cmd held (zero-order hold):
///
///   Omega_ref = sqrt(clamp(u_cmd, 0, u_max) / k_b)     (in [0, Omega_max])
///   dOmega/dt = clamp((Omega_ref - Omega) / tau, -a_max, a_max),
///   tau = tau_up if Omega_ref > Omega(t_k), tau_down otherwise,
///
/// and the rotor delivers u_i(t) = xi_i k_b Omega_i(t)^2 (xi the true
/// effectiveness: a fault scales the thrust, as in the paper's model). The
/// approach to Omega_ref is monotone, so tau is fixed within the interval
/// and the solution is in closed form: with e0 = Omega_ref - Omega(t_k) and
/// s the time into the interval,
///   |e0| <= a_max tau:  Omega(s) = Omega_ref - e0 exp(-s / tau);
///   otherwise a ramp at a_max until the error is a_max tau (at
///   t_1 = (|e0| - a_max tau) / a_max), then the exponential from there:
///     Omega(s) = Omega(t_k) + sign(e0) a_max s                 (s <= t_1),
///     Omega(s) = Omega_ref - sign(e0) a_max tau exp(-(s - t_1) / tau).
/// Without a rate limit (a_max = inf) this is exactly RotorS's discrete
/// filter Omega <- alpha Omega + (1 - alpha) Omega_ref, alpha = exp(-dt/tau),
/// at any step. The mean thrust over the interval is the exact integral of
/// k_b Omega^2 (mean_thrust()), which is what an accelerometer averaging over
/// the interval sees.
///
/// The speeds start at the speed of the first command (initialize(): the
/// motors are spun up before the flight starts).
///
/// All storage is allocated in the constructor; the per-step calls do no heap
/// allocation.

#include <Eigen/Core>
#include <limits>

#include "hamr/airframe/airframe.hpp"

namespace hamr::sim {

class MotorBank {
 public:
  /// The rotors of the airframe (k_b, maxRotVelocity, time_constant_up/down),
  /// with the rate limit max_acceleration [rad/s^2] (> 0; infinity for none).
  /// Throws std::invalid_argument for non-positive or non-finite constants.
  explicit MotorBank(const Airframe& airframe, double max_acceleration = std::numeric_limits<double>::infinity());

  int rotor_count() const { return static_cast<int>(k_b_.size()); }
  /// Current rotor speeds Omega_i [rad/s] (at the start of the interval).
  const Eigen::VectorXd& speeds() const { return omega_; }
  const Eigen::VectorXd& references() const { return omega_ref_; }
  bool initialized() const { return initialized_; }

  /// Sets every speed to the speed of u_cmd (clamped to [0, u_max]).
  void initialize(const Eigen::Ref<const Eigen::VectorXd>& u_cmd);
  /// Starts an interval with the command u_cmd held (size n, finite; clamped
  /// into [0, u_max]). The first call initialises the speeds when not done.
  void command(const Eigen::Ref<const Eigen::VectorXd>& u_cmd);
  /// Omega_i(s), s in [0, dt] into the current interval.
  double speed_at(int i, double s) const;
  /// u_i(s) = xi_i k_b Omega_i(s)^2 into out (size n).
  void thrust_at(double s, const Eigen::Ref<const Eigen::VectorXd>& xi, Eigen::Ref<Eigen::VectorXd> out) const;
  /// (1/T) int_0^T xi_i k_b Omega_i(s)^2 ds, exact, into out (T > 0).
  void mean_thrust(double T, const Eigen::Ref<const Eigen::VectorXd>& xi, Eigen::Ref<Eigen::VectorXd> out) const;
  /// Ends the interval after dt: Omega <- Omega(dt).
  void finish(double dt);

 private:
  /// The closed-form profile of rotor i in the current interval.
  struct Profile {
    double omega0 = 0.0, omega_ref = 0.0, tau = 1.0, rate = 0.0, ramp_end = 0.0;  // rate = sign(e0) a_max
  };
  Profile profile(int i) const;

  Eigen::VectorXd k_b_, u_max_, tau_up_, tau_down_;
  double max_acceleration_;
  Eigen::VectorXd omega_, omega_ref_;
  bool initialized_ = false;
};

}  // namespace hamr::sim
