// Tests of the state estimator (state_estimator.hpp): its steady-state gains
// are the limit of the Kalman covariance recursion, it is exact on exact
// data, it reduces the measurement noise and it learns the IMU biases.

#include "hamr/estimation/state_estimator.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>

#include "malloc_counter.hpp"

namespace hamr::estimation {
namespace {

constexpr double kEstimatorSample = 0.05;
constexpr double kG = 9.81;

/// A level flight at constant velocity with a slow yaw: the truth at t.
sim::State truth(double t) {
  sim::State x = sim::State::Zero();
  x(sim::idx::x) = 0.8 * t;
  x(sim::idx::y) = -0.3 * t;
  x(sim::idx::z) = 10.0;
  x(sim::idx::psi) = 0.05 * t;
  x(sim::idx::vx) = 0.8;
  x(sim::idx::vy) = -0.3;
  x(sim::idx::r) = 0.05;
  return x;
}

// The time-varying Kalman filter of the attitude model, iterated to
// convergence, has the gain the DARE gave.
TEST(StateEstimator, GainsAreTheLimitOfTheKalmanRecursion) {
  const sim::SensorParameters s;
  const StateEstimator e(s, kEstimatorSample, kG);
  Eigen::Matrix2d A, Q, P = Eigen::Matrix2d::Identity();
  A << 1.0, -kEstimatorSample, 0.0, 1.0;
  Q << kEstimatorSample * std::pow(s.gyroscope.noise_density, 2), 0.0, 0.0,
      std::pow(s.gyroscope.random_walk, 2) * kEstimatorSample;
  const double R = s.tilt.sigma * s.tilt.sigma;
  Eigen::Vector2d K = Eigen::Vector2d::Zero();
  for (int k = 0; k < 200000; ++k) {
    K = P.col(0) / (P(0, 0) + R);
    const Eigen::Matrix2d posterior = P - K * P.row(0);
    P = A * posterior * A.transpose() + Q;
  }
  EXPECT_NEAR(e.tilt_gain()(0), K(0), 1e-6 * std::abs(K(0)));
  EXPECT_NEAR(e.tilt_gain()(1), K(1), 1e-4 * std::abs(K(1)));
  EXPECT_GT(e.tilt_gain()(0), 0.0);
  EXPECT_LT(e.tilt_gain()(0), 1.0);
  EXPECT_LT(e.tilt_gain()(1), 0.0);  // a too small bias estimate shows as a too large angle
}

TEST(StateEstimator, ExactOnExactData) {
  StateEstimator e(sim::SensorParameters{}, kEstimatorSample, kG);
  sim::State x_hat;
  for (int k = 0; k <= 400; ++k) {
    sim::Measurement y;
    sim::exact_measurement(truth(k * kEstimatorSample), Eigen::Vector3d(0.0, 0.0, kG), y);
    e.update(y, x_hat);
  }
  // The mean-rate strapdown of a constant yaw rate is exact; so is constant velocity.
  EXPECT_LT((x_hat - truth(400 * kEstimatorSample)).cwiseAbs().maxCoeff(), 1e-9);
}

// With the default sensors (white noise and turn-on biases) over 200 s the
// estimate is closer to the truth than the raw measurements, and the gyroscope
// bias is learnt.
TEST(StateEstimator, FiltersNoiseAndLearnsBiases) {
  const sim::SensorParameters s;
  sim::SensorModel sensors(s, kEstimatorSample, 11);
  StateEstimator e(s, kEstimatorSample, kG);
  sim::State x_hat;
  double att_est = 0.0, att_raw = 0.0, vel_est = 0.0, vel_raw = 0.0;
  int count = 0;
  for (int k = 0; k <= 4000; ++k) {
    const sim::State x = truth(k * kEstimatorSample);
    sim::Measurement y;
    sensors.measure(x, Eigen::Vector3d(0.0, 0.0, kG), y);
    e.update(y, x_hat);
    if (k < 1000) continue;  // 50 s to settle
    att_est += (x_hat.segment<2>(sim::idx::phi) - x.segment<2>(sim::idx::phi)).squaredNorm();
    att_raw += (y.attitude.head<2>() - x.segment<2>(sim::idx::phi)).squaredNorm();
    vel_est += (x_hat.segment<3>(sim::idx::vx) - x.segment<3>(sim::idx::vx)).squaredNorm();
    vel_raw += (y.velocity - x.segment<3>(sim::idx::vx)).squaredNorm();
    ++count;
  }
  EXPECT_LT(std::sqrt(att_est / count), 0.5 * std::sqrt(att_raw / count));
  EXPECT_LT(std::sqrt(vel_est / count), 0.5 * std::sqrt(vel_raw / count));
  EXPECT_LT((e.gyroscope_bias() - sensors.gyroscope_bias()).norm(), 0.2 * sensors.gyroscope_bias().norm());
}

// Stationary alignment: after 30 s at rest the biases are the sensors' to
// within a few standard errors of the mean (white noise sigma / sqrt(600)),
// and the first in-flight estimate starts there. Without alignment the first
// estimate is the raw measurement and the biases are 0.
TEST(StateEstimator, StationaryAlignmentLearnsTheBiasesAtRest) {
  const sim::SensorParameters s;
  const double T = kEstimatorSample;
  const int n = 600;
  sim::SensorModel sensors(s, T, 5);
  StateEstimator aligned(s, T, kG), cold(s, T, kG);
  sim::Measurement y;
  for (int k = 0; k < n; ++k) {
    sensors.measure(sim::State::Zero(), Eigen::Vector3d(0.0, 0.0, kG), y);
    aligned.align(y);
  }
  EXPECT_EQ(aligned.alignment_samples(), n);
  sensors.measure(sim::State::Zero(), Eigen::Vector3d(0.0, 0.0, kG), y);
  sim::State x_aligned, x_cold;
  aligned.update(y, x_aligned);
  cold.update(y, x_cold);
  // Each bias to within 5 standard errors of the mean of its white noise
  // (sigma_d = N / sqrt(T) per sample) plus twice its random walk over the
  // window (sigma_b sqrt(n T): the mean is the window's, the sensor's the
  // last sample's); the accelerometer also through the tilt's error (g times it).
  const double window = n * T;
  const double gyro_se = s.gyroscope.noise_density / std::sqrt(T) / std::sqrt(double(n));
  EXPECT_LT((aligned.gyroscope_bias() - sensors.gyroscope_bias()).cwiseAbs().maxCoeff(),
            5.0 * gyro_se + 2.0 * s.gyroscope.random_walk * std::sqrt(window));
  EXPECT_GT(sensors.gyroscope_bias().norm(), 20.0 * gyro_se);  // the check sees a real bias
  const double acc_se = s.accelerometer.noise_density / std::sqrt(T) / std::sqrt(double(n));
  const double tilt_se = s.tilt.sigma / std::sqrt(double(n));
  EXPECT_LT((aligned.accelerometer_bias() - sensors.accelerometer_bias()).cwiseAbs().maxCoeff(),
            5.0 * acc_se + 2.0 * s.accelerometer.random_walk * std::sqrt(window) + 5.0 * kG * tilt_se);
  EXPECT_GT(sensors.accelerometer_bias().norm(), 5.0 * acc_se);  // the check sees a real bias
  // Heading: white noise of 2 deg per sample, averaged.
  EXPECT_LT(std::abs(x_aligned(sim::idx::psi)), 5.0 * s.heading.sigma / std::sqrt(double(n)) + 1e-4);
  EXPECT_EQ(cold.gyroscope_bias(), Eigen::Vector3d::Zero());
  EXPECT_DOUBLE_EQ(x_cold(sim::idx::psi), y.attitude(2));
  EXPECT_THROW(aligned.align(y), std::logic_error);
}

TEST(StateEstimator, UpdateDoesNoHeapAllocation) {
  if (!hamr::test::malloc_counting_supported()) GTEST_SKIP() << "allocation counting unavailable";
  const sim::SensorParameters s;
  sim::SensorModel sensors(s, kEstimatorSample, 2);
  StateEstimator e(s, kEstimatorSample, kG);
  sim::State x_hat;
  sim::Measurement y;
  hamr::test::MallocCounter counter;
  for (int k = 0; k < 100; ++k) {
    sensors.measure(truth(k * kEstimatorSample), Eigen::Vector3d(0.0, 0.0, kG), y);
    e.update(y, x_hat);
  }
  EXPECT_EQ(counter.count(), 0);
}

}  // namespace
}  // namespace hamr::estimation
