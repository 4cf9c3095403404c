#include "hamr/estimation/state_estimator.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>

#include "hamr/control/cascade_controller.hpp"
#include "hamr/control/dare.hpp"

namespace hamr::estimation {

namespace {

/// Steady-state Kalman gain of x+ = A x + w (cov Q), y = C x + v (cov R).
/// The gain does not change when Q and R are scaled together; they are
/// scaled so that the largest measurement variance is 1, which keeps the
/// DARE's rank tests (absolute tolerances) meaningful for tiny covariances.
Eigen::MatrixXd steady_state_gain(const Eigen::MatrixXd& A, const Eigen::MatrixXd& C, const Eigen::MatrixXd& Q,
                                  const Eigen::MatrixXd& R) {
  const double s = R.diagonal().maxCoeff();
  const Eigen::MatrixXd Qs = Q / s, Rs = R / s;
  const Eigen::MatrixXd P = control::solve_dare(A.transpose(), C.transpose(), Qs, Rs);  // a-priori covariance / s
  return P * C.transpose() * (C * P * C.transpose() + Rs).inverse();
}

Eigen::Vector2d attitude_gain(double T, double noise_density, double random_walk, double sigma) {
  Eigen::MatrixXd A(2, 2), C(1, 2), Q = Eigen::MatrixXd::Zero(2, 2), R(1, 1);
  A << 1.0, -T, 0.0, 1.0;
  C << 1.0, 0.0;
  Q(0, 0) = std::max(T * noise_density * noise_density, 1e-18);
  Q(1, 1) = std::max(random_walk * random_walk * T, 1e-9 * Q(0, 0));
  R(0, 0) = std::max(sigma * sigma, 1e-12);
  return steady_state_gain(A, C, Q, R);
}

}  // namespace

StateEstimator::StateEstimator(const sim::SensorParameters& s, double sample_time, double gravity)
    : T_(sample_time), g_(gravity) {
  sim::validate(s);
  if (!(std::isfinite(T_) && T_ > 0.0)) throw std::invalid_argument("state estimator: sample time must be > 0");
  if (!(std::isfinite(g_) && g_ >= 0.0)) throw std::invalid_argument("state estimator: gravity must be >= 0");
  K_tilt_ = attitude_gain(T_, s.gyroscope.noise_density, s.gyroscope.random_walk, s.tilt.sigma);
  K_heading_ = attitude_gain(T_, s.gyroscope.noise_density, s.gyroscope.random_walk, s.heading.sigma);
  Eigen::MatrixXd A(3, 3), C = Eigen::MatrixXd::Zero(2, 3), R = Eigen::MatrixXd::Zero(2, 2);
  A << 1.0, T_, -0.5 * T_ * T_, 0.0, 1.0, -T_, 0.0, 0.0, 1.0;
  C(0, 0) = 1.0;
  C(1, 1) = 1.0;
  const Eigen::Vector3d g(0.5 * T_ * T_, T_, 0.0);
  const double Na = s.accelerometer.noise_density;
  Eigen::MatrixXd Q = g * g.transpose() * std::max(Na * Na / T_, 1e-18);
  Q(2, 2) = std::max(s.accelerometer.random_walk * s.accelerometer.random_walk * T_, 1e-9 * Q(1, 1));
  R(0, 0) = std::max(s.position.sigma * s.position.sigma, 1e-12);
  R(1, 1) = std::max(s.velocity.sigma * s.velocity.sigma, 1e-12);
  K_pos_ = steady_state_gain(A, C, Q, R);
}

void StateEstimator::align(const sim::Measurement& y) {
  if (started_) throw std::logic_error("StateEstimator::align: the estimator has started");
  if (align_n_ == 0) att0_ = y.attitude;
  for (int j = 0; j < 3; ++j) sum_datt_(j) += control::wrap_to_pi(y.attitude(j) - att0_(j));
  sum_gyro_ += y.gyroscope;
  sum_accel_ += y.accelerometer;
  sum_pos_ += y.position;
  sum_vel_ += y.velocity;
  ++align_n_;
}

void StateEstimator::update(const sim::Measurement& y, sim::State& x_hat) {
  if (!started_ && align_n_ > 0) {
    // Start from the stationary alignment, then process y as any sample.
    const double n = align_n_;
    eta_ = att0_ + sum_datt_ / n;
    b_gyro_ = sum_gyro_ / n;
    b_accel_ =
        sim::rotation_body_to_inertial(eta_(0), eta_(1), eta_(2)) * (sum_accel_ / n) - Eigen::Vector3d(0.0, 0.0, g_);
    p_ = sum_pos_ / n;
    v_ = sum_vel_ / n;
    omega_prev_ = b_gyro_;
    started_ = true;
  }
  if (!started_) {
    p_ = y.position;
    v_ = y.velocity;
    eta_ = y.attitude;
    omega_prev_ = y.gyroscope;
    started_ = true;
  } else {
    // Attitude: strapdown with the mean rate, then the attitude reference.
    const Eigen::Vector3d w = 0.5 * (omega_prev_ + y.gyroscope) - b_gyro_;
    eta_ += T_ * (sim::euler_rate_matrix(eta_(0), eta_(1)) * w);
    for (int j = 0; j < 3; ++j) {
      const Eigen::Vector2d& K = j < 2 ? K_tilt_ : K_heading_;
      const double e = control::wrap_to_pi(y.attitude(j) - eta_(j));
      eta_(j) += K(0) * e;
      b_gyro_(j) += K(1) * e;
    }
    omega_prev_ = y.gyroscope;
    // Position and velocity: the inertial acceleration of (1), then GNSS.
    const Eigen::Vector3d a =
        sim::rotation_body_to_inertial(eta_(0), eta_(1), eta_(2)) * y.accelerometer - Eigen::Vector3d(0.0, 0.0, g_);
    for (int j = 0; j < 3; ++j) {
      const double acc = a(j) - b_accel_(j);
      const double p_pred = p_(j) + T_ * v_(j) + 0.5 * T_ * T_ * acc, v_pred = v_(j) + T_ * acc;
      const double ep = y.position(j) - p_pred, ev = y.velocity(j) - v_pred;
      p_(j) = p_pred + K_pos_(0, 0) * ep + K_pos_(0, 1) * ev;
      v_(j) = v_pred + K_pos_(1, 0) * ep + K_pos_(1, 1) * ev;
      b_accel_(j) += K_pos_(2, 0) * ep + K_pos_(2, 1) * ev;
    }
  }
  x_hat.segment<3>(sim::idx::x) = p_;
  x_hat.segment<3>(sim::idx::phi) = eta_;
  x_hat.segment<3>(sim::idx::vx) = v_;
  x_hat.segment<3>(sim::idx::p) = y.gyroscope - b_gyro_;
}

}  // namespace hamr::estimation
