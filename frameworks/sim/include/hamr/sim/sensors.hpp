#pragma once
/// @file sensors.hpp
/// Sensor models: a strapdown IMU (gyroscope and accelerometer at the centre
/// of mass, body axes), a GNSS receiver (position and velocity) and an
/// attitude reference (roll, pitch, heading), each sample with white noise
/// and bias, seeded and deterministic per run. Not in the paper, whose
/// controller reads the exact state (mission key `sensors: none`).
///
/// IMU channels (per axis, sampled every T = the inner control sample): the
/// model of RotorS's gazebo_imu_plugin (after the Kalibr IMU noise model):
///
///   y_k = s_k + b_on + b_k + sigma_d n_k,         sigma_d = N / sqrt(T)
///   b_{k+1} = phi b_k + sigma_bd w_k,             phi = exp(-T / tau_b),
///   sigma_bd^2 = sigma_b^2 tau_b / 2 (1 - exp(-2 T / tau_b))   (Maybeck 4-114)
///
/// with n_k, w_k independent standard normal draws, N the noise density
/// [unit/sqrt(Hz)], sigma_b the bias random walk [unit/s/sqrt(Hz)], tau_b the
/// bias correlation time and b_on ~ N(0, sigma_on^2) the turn-on bias, drawn
/// once per run. sigma_d = N / sqrt(T) is the noise of a sample that
/// integrates over T (RotorS's "integrating sampler").
///  - gyroscope: s_k = omega(t_k), the body rate at the sample;
///  - accelerometer: s_k = the specific force F_B / m averaged over the
///    interval that ends at t_k (an IMU's delta-velocity over the sample;
///    gravity is not sensed, there is no drag).
/// Defaults: RotorS's values "for use with ADIS16448 IMU" (gazebo_imu_plugin.h,
/// twice the Analog Devices ADIS16448 datasheet figures): gyroscope
/// N = 2 * 35 deg/h/sqrt(Hz) = 3.394e-4 rad/s/sqrt(Hz), sigma_b = 2 * 4
/// deg/h/sqrt(Hz)/s = 3.879e-5 rad/s^2/sqrt(Hz), tau_b = 1000 s, sigma_on =
/// 0.5 deg/s = 8.727e-3 rad/s; accelerometer N = 4e-3 m/s^2/sqrt(Hz),
/// sigma_b = 6e-3 m/s^3/sqrt(Hz), tau_b = 300 s, sigma_on = 0.196 m/s^2.
///
/// GNSS and attitude channels: y_k = s_k + b_on + sigma n_k (b_on ~
/// N(0, sigma_on^2) once per run). Defaults: an RTK GNSS receiver of the
/// u-blox ZED-F9P class (data sheet: RTK position 0.01 m + 1 ppm CEP,
/// velocity 0.05 m/s, navigation rate up to 20 Hz): sigma = 0.01 m per axis,
/// 0.05 m/s per axis, no bias; an attitude reference of the VectorNav VN-100
/// class (data sheet: pitch/roll 0.5 deg, magnetic heading 2 deg RMS): sigma
/// = 0.5 deg (roll, pitch), 2 deg (heading), no bias. The heading is reported
/// as the same (unwrapped) angle as the state's psi; estimators compare
/// angles through their wrapped difference.
/// The data-sheet figures are total accuracies and are modelled as white
/// noise; the bias terms are parameters (0 by default).
///
/// Draws: std::mt19937_64 seeded with the run's seed (its output sequence is
/// fixed by the C++ standard) through Boost.Random's normal_distribution
/// (ziggurat, defined by Boost), in a fixed order per sample (gyro x y z,
/// gyro bias x y z, accelerometer, its bias, position, velocity, attitude),
/// so a run depends only on its seed. measure() does no heap allocation.

#include <Eigen/Core>
#include <cstdint>
#include <numbers>
#include <random>

#include "hamr/sim/multirotor_model.hpp"

namespace hamr::sim {

/// One IMU channel's noise model (per axis).
struct ImuNoise {
  double noise_density = 0.0;          ///< N [unit / sqrt(Hz)]
  double random_walk = 0.0;            ///< sigma_b [unit / s / sqrt(Hz)]
  double bias_correlation_time = 1.0;  ///< tau_b [s], > 0
  double turn_on_bias_sigma = 0.0;     ///< sigma_on [unit]
};

/// RotorS's ADIS16448 gyroscope [rad/s].
ImuNoise adis16448_gyroscope();
/// RotorS's ADIS16448 accelerometer [m/s^2].
ImuNoise adis16448_accelerometer();

/// A white-noise channel with a turn-on bias (per axis).
struct WhiteNoise {
  double sigma = 0.0;  ///< per sample
  double turn_on_bias_sigma = 0.0;
};

struct SensorParameters {
  ImuNoise gyroscope = adis16448_gyroscope();
  ImuNoise accelerometer = adis16448_accelerometer();
  WhiteNoise position{0.01, 0.0};                           ///< [m]   (RTK GNSS, ZED-F9P class)
  WhiteNoise velocity{0.05, 0.0};                           ///< [m/s]
  WhiteNoise tilt{0.5 * std::numbers::pi / 180.0, 0.0};     ///< roll, pitch [rad] (VN-100 class)
  WhiteNoise heading{2.0 * std::numbers::pi / 180.0, 0.0};  ///< yaw [rad]
};

/// Throws std::invalid_argument unless every sigma, density and random walk
/// is finite and >= 0 and every correlation time finite and > 0.
void validate(const SensorParameters& p);

/// One sample of every sensor.
struct Measurement {
  Eigen::Vector3d gyroscope = Eigen::Vector3d::Zero();  ///< body rates [rad/s] at t
  Eigen::Vector3d accelerometer =
      Eigen::Vector3d::Zero();                         ///< specific force, body [m/s^2], mean over the last interval
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< inertial [m]
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  ///< inertial [m/s]
  Eigen::Vector3d attitude = Eigen::Vector3d::Zero();  ///< [phi theta psi] [rad]
};

/// The exact measurement of a state (no noise): what `sensors: none` feeds.
void exact_measurement(const State& x, const Eigen::Vector3d& specific_force, Measurement& y);

/// The noisy sensors of one run.
class SensorModel {
 public:
  /// sample_time T > 0 (the inner control sample); throws std::invalid_argument
  /// for bad parameters. Draws the turn-on biases.
  SensorModel(const SensorParameters& p, double sample_time, std::uint64_t seed);

  const SensorParameters& parameters() const { return p_; }
  double sample_time() const { return T_; }
  /// Per-sample white-noise standard deviations of the IMU (N / sqrt(T)).
  double gyroscope_sigma() const { return gyro_sigma_d_; }
  double accelerometer_sigma() const { return accel_sigma_d_; }

  /// One sample: the state at t_k and the mean specific force of the interval
  /// that ends at t_k; advances the bias processes by T.
  void measure(const State& x, const Eigen::Vector3d& specific_force, Measurement& y);

  /// The current total IMU biases (turn-on + process), for tests.
  Eigen::Vector3d gyroscope_bias() const { return gyro_on_ + gyro_b_; }
  Eigen::Vector3d accelerometer_bias() const { return accel_on_ + accel_b_; }

 private:
  double normal();

  SensorParameters p_;
  double T_;
  std::mt19937_64 engine_;
  double gyro_sigma_d_, accel_sigma_d_, gyro_phi_, gyro_bd_, accel_phi_, accel_bd_;
  Eigen::Vector3d gyro_on_, gyro_b_ = Eigen::Vector3d::Zero(), accel_on_, accel_b_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d position_on_, velocity_on_, attitude_on_;
};

}  // namespace hamr::sim
