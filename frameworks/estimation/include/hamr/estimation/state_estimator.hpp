#pragma once
/// @file state_estimator.hpp
/// The state estimator that feeds the controller from the sensors
/// (sensors.hpp) instead of the exact state: steady-state Kalman filters,
/// strapdown-propagated with the IMU and corrected by the attitude reference
/// and the GNSS receiver at every sample t_k (period T).
///
/// Attitude, per Euler angle j (phi, theta, psi), state [eta_j, b_j] (b the
/// gyroscope bias on the matching body axis, the small-angle decoupling):
///   predict  eta^- = eta + T [W_eta(eta) (w - b)]_j,  b^- = b,
///            w = (omega_{k-1} + omega_k) / 2 the mean measured rate, W_eta of (6);
///   correct  e = wrap(eta_meas - eta^-),  [eta; b] = [eta^-; b^-] + K_att e.
/// Position and velocity, per inertial axis, state [p, v, b_a] (b_a the
/// accelerometer bias seen in the inertial frame):
///   a = [R_B^I(eta) f_k]_j - g [j = z]   (f_k the mean specific force, (1)),
///   predict  p^- = p + T v + T^2/2 (a - b_a),  v^- = v + T (a - b_a),  b_a^- = b_a,
///   correct  [p; v; b_a] = [p^-; v^-; b_a^-] + K_pos [p_meas - p^-; v_meas - v^-].
/// The gains are the steady-state Kalman gains K = P C^T (C P C^T + R)^{-1}
/// of these linear models, P the stabilising solution of the dual DARE
/// (control::solve_dare(A^T, C^T, Q, R)), from the sensor model's noise:
/// attitude Q = diag(T N_g^2, max(sigma_bg^2 T, q_min)), R = sigma_att^2
/// (tilt or heading); position Q = g g^T N_a^2 / T + diag(0, 0,
/// max(sigma_ba^2 T, q_min)), g = [T^2/2, T, 0], R = diag(sigma_p^2,
/// sigma_v^2). The floors q_min (1e-9 of the other diagonal entry) and
/// R >= 1e-12 keep the filters detectable for noise-free channels.
/// The output is the controller's state [p, eta, v, omega_k - b].
/// Stationary alignment (optional, before the first update()): align() takes
/// samples of the vehicle at rest (zero rate and velocity, any attitude), as
/// an autopilot's estimator converges on the ground before it may arm. The
/// first update() then starts from their means: attitude, position and
/// velocity the mean measurements, the gyroscope bias the mean rate (the
/// true rate is 0), the accelerometer bias R_B^I(eta) mean(f) - g e_z (the
/// true specific force at rest is g up); the errors are the sensors' white
/// noise over sqrt(N) samples. Without alignment the first sample
/// initialises the estimate with the measurement (biases 0).
/// update() and align() do no heap allocation.

#include <Eigen/Core>

#include "hamr/sim/multirotor_model.hpp"
#include "hamr/sim/sensors.hpp"

namespace hamr::estimation {

class StateEstimator {
 public:
  /// Throws std::invalid_argument for a bad sample time, gravity or sensor
  /// parameters (sim::validate), hamr::NumericalError if a gain design fails.
  StateEstimator(const sim::SensorParameters& sensors, double sample_time, double gravity);

  /// The estimate at t_k from the sample y_k into x_hat.
  void update(const sim::Measurement& y, sim::State& x_hat);
  /// One sample of the vehicle at rest before the flight (see the file
  /// comment); throws std::logic_error after the first update().
  void align(const sim::Measurement& y);
  int alignment_samples() const { return align_n_; }

  const Eigen::Vector2d& tilt_gain() const { return K_tilt_; }
  const Eigen::Vector2d& heading_gain() const { return K_heading_; }
  const Eigen::Matrix<double, 3, 2>& position_gain() const { return K_pos_; }
  const Eigen::Vector3d& gyroscope_bias() const { return b_gyro_; }
  const Eigen::Vector3d& accelerometer_bias() const { return b_accel_; }

 private:
  double T_, g_;
  Eigen::Vector2d K_tilt_, K_heading_;
  Eigen::Matrix<double, 3, 2> K_pos_;
  bool started_ = false;
  Eigen::Vector3d p_ = Eigen::Vector3d::Zero(), v_ = Eigen::Vector3d::Zero(), eta_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d b_gyro_ = Eigen::Vector3d::Zero(), b_accel_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d omega_prev_ = Eigen::Vector3d::Zero();
  // Sums of the alignment samples (attitude relative to the first, wrapped).
  int align_n_ = 0;
  Eigen::Vector3d sum_gyro_ = Eigen::Vector3d::Zero(), sum_accel_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d att0_ = Eigen::Vector3d::Zero(), sum_datt_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d sum_pos_ = Eigen::Vector3d::Zero(), sum_vel_ = Eigen::Vector3d::Zero();
};

}  // namespace hamr::estimation
