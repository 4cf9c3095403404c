#include "hamr/sim/sensors.hpp"

#include <boost/random/normal_distribution.hpp>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace hamr::sim {

namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

void check_nonnegative(double v, const char* what) {
  if (!(std::isfinite(v) && v >= 0.0))
    throw std::invalid_argument(std::string("sensors: ") + what + " must be finite and >= 0");
}

void check_imu(const ImuNoise& n, const char* which) {
  const std::string w(which);
  check_nonnegative(n.noise_density, (w + " noise density").c_str());
  check_nonnegative(n.random_walk, (w + " random walk").c_str());
  check_nonnegative(n.turn_on_bias_sigma, (w + " turn-on bias sigma").c_str());
  if (!(std::isfinite(n.bias_correlation_time) && n.bias_correlation_time > 0.0)) {
    throw std::invalid_argument("sensors: " + w + " bias correlation time must be finite and > 0");
  }
}

}  // namespace

ImuNoise adis16448_gyroscope() {
  ImuNoise n;
  n.noise_density = 2.0 * 35.0 / 3600.0 * kDegree;  // 2 x 35 deg/h/sqrt(Hz)
  n.random_walk = 2.0 * 4.0 / 3600.0 * kDegree;     // 2 x 4 deg/h/sqrt(Hz) per s
  n.bias_correlation_time = 1.0e3;
  n.turn_on_bias_sigma = 0.5 * kDegree;  // 0.5 deg/s
  return n;
}

ImuNoise adis16448_accelerometer() {
  ImuNoise n;
  n.noise_density = 2.0 * 2.0e-3;
  n.random_walk = 2.0 * 3.0e-3;
  n.bias_correlation_time = 300.0;
  n.turn_on_bias_sigma = 20.0e-3 * 9.8;
  return n;
}

void validate(const SensorParameters& p) {
  check_imu(p.gyroscope, "gyroscope");
  check_imu(p.accelerometer, "accelerometer");
  for (const auto& [w, name] : {std::pair{p.position, "position"}, std::pair{p.velocity, "velocity"},
                                std::pair{p.tilt, "tilt"}, std::pair{p.heading, "heading"}}) {
    check_nonnegative(w.sigma, name);
    check_nonnegative(w.turn_on_bias_sigma, name);
  }
}

void exact_measurement(const State& x, const Eigen::Vector3d& specific_force, Measurement& y) {
  y.gyroscope = x.segment<3>(idx::p);
  y.accelerometer = specific_force;
  y.position = x.segment<3>(idx::x);
  y.velocity = x.segment<3>(idx::vx);
  y.attitude = x.segment<3>(idx::phi);
}

SensorModel::SensorModel(const SensorParameters& p, double sample_time, std::uint64_t seed)
    : p_(p), T_(sample_time), engine_(seed) {
  validate(p);
  if (!(std::isfinite(sample_time) && sample_time > 0.0)) {
    throw std::invalid_argument("sensors: sample time must be finite and > 0");
  }
  const auto discretise = [this](const ImuNoise& n, double& sigma_d, double& phi, double& sigma_bd) {
    sigma_d = n.noise_density / std::sqrt(T_);
    phi = std::exp(-T_ / n.bias_correlation_time);
    sigma_bd = std::sqrt(n.random_walk * n.random_walk * n.bias_correlation_time / 2.0 *
                         -std::expm1(-2.0 * T_ / n.bias_correlation_time));
  };
  discretise(p.gyroscope, gyro_sigma_d_, gyro_phi_, gyro_bd_);
  discretise(p.accelerometer, accel_sigma_d_, accel_phi_, accel_bd_);
  for (int i = 0; i < 3; ++i) gyro_on_(i) = p.gyroscope.turn_on_bias_sigma * normal();
  for (int i = 0; i < 3; ++i) accel_on_(i) = p.accelerometer.turn_on_bias_sigma * normal();
  for (int i = 0; i < 3; ++i) position_on_(i) = p.position.turn_on_bias_sigma * normal();
  for (int i = 0; i < 3; ++i) velocity_on_(i) = p.velocity.turn_on_bias_sigma * normal();
  for (int i = 0; i < 3; ++i) {
    attitude_on_(i) = (i < 2 ? p.tilt.turn_on_bias_sigma : p.heading.turn_on_bias_sigma) * normal();
  }
}

double SensorModel::normal() {
  boost::random::normal_distribution<double> standard(0.0, 1.0);
  return standard(engine_);
}

void SensorModel::measure(const State& x, const Eigen::Vector3d& specific_force, Measurement& y) {
  for (int i = 0; i < 3; ++i) {
    y.gyroscope(i) = x(idx::p + i) + gyro_on_(i) + gyro_b_(i) + gyro_sigma_d_ * normal();
  }
  for (int i = 0; i < 3; ++i) gyro_b_(i) = gyro_phi_ * gyro_b_(i) + gyro_bd_ * normal();
  for (int i = 0; i < 3; ++i) {
    y.accelerometer(i) = specific_force(i) + accel_on_(i) + accel_b_(i) + accel_sigma_d_ * normal();
  }
  for (int i = 0; i < 3; ++i) accel_b_(i) = accel_phi_ * accel_b_(i) + accel_bd_ * normal();
  for (int i = 0; i < 3; ++i) y.position(i) = x(idx::x + i) + position_on_(i) + p_.position.sigma * normal();
  for (int i = 0; i < 3; ++i) y.velocity(i) = x(idx::vx + i) + velocity_on_(i) + p_.velocity.sigma * normal();
  for (int i = 0; i < 3; ++i) {
    const double sigma = i < 2 ? p_.tilt.sigma : p_.heading.sigma;
    y.attitude(i) = x(idx::phi + i) + attitude_on_(i) + sigma * normal();
  }
}

}  // namespace hamr::sim
