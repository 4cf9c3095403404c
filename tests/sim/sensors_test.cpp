// Tests of the sensor models (sensors.hpp): seeded determinism, the white
// noise level N / sqrt(T), the turn-on bias spread and the Gauss-Markov bias
// variance of the RotorS/Kalibr IMU model, the GNSS and attitude channels.

#include "hamr/sim/sensors.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "malloc_counter.hpp"

namespace hamr::sim {
namespace {

constexpr double kT = 0.05;  // the inner control sample of the reference mission

State sample_state() {
  State x = State::Zero();
  x << 1.0, 2.0, 10.0, 0.05, -0.03, 1.2, 0.5, -0.2, 0.1, 0.02, -0.01, 0.3;
  return x;
}

/// Standard deviation of a sample.
double stddev(const std::vector<double>& v) {
  double mean = 0.0, sq = 0.0;
  for (double e : v) mean += e;
  mean /= static_cast<double>(v.size());
  for (double e : v) sq += (e - mean) * (e - mean);
  return std::sqrt(sq / static_cast<double>(v.size() - 1));
}

TEST(Sensors, AdisDefaultsAreRotorS) {
  const ImuNoise g = adis16448_gyroscope(), a = adis16448_accelerometer();
  EXPECT_NEAR(g.noise_density, 3.3937e-4, 1e-8);  // 2 * 35 deg/h/sqrt(Hz)
  EXPECT_NEAR(g.turn_on_bias_sigma, 8.7266e-3, 1e-7);
  EXPECT_EQ(g.bias_correlation_time, 1000.0);
  EXPECT_EQ(a.noise_density, 4e-3);
  EXPECT_EQ(a.random_walk, 6e-3);
  EXPECT_EQ(a.bias_correlation_time, 300.0);
  EXPECT_NEAR(a.turn_on_bias_sigma, 0.196, 1e-12);
}

TEST(Sensors, SameSeedSameSamplesOtherSeedOthers) {
  const SensorParameters p;
  SensorModel a(p, kT, 42), b(p, kT, 42), c(p, kT, 43);
  Measurement ya, yb, yc;
  const State x = sample_state();
  for (int k = 0; k < 100; ++k) {
    a.measure(x, Eigen::Vector3d(0, 0, 9.81), ya);
    b.measure(x, Eigen::Vector3d(0, 0, 9.81), yb);
    c.measure(x, Eigen::Vector3d(0, 0, 9.81), yc);
    EXPECT_EQ(ya.gyroscope, yb.gyroscope);
    EXPECT_EQ(ya.accelerometer, yb.accelerometer);
    EXPECT_EQ(ya.position, yb.position);
    EXPECT_EQ(ya.attitude, yb.attitude);
  }
  EXPECT_NE(ya.gyroscope, yc.gyroscope);
}

// Without bias terms each channel is the truth plus N(0, sigma_d^2), sigma_d =
// N / sqrt(T) for the IMU, sigma for the others (20000 samples: the sample
// standard deviation is within 2 % of sigma with probability > 0.99).
TEST(Sensors, WhiteNoiseLevels) {
  SensorParameters p;
  p.gyroscope.turn_on_bias_sigma = p.gyroscope.random_walk = 0.0;
  p.accelerometer.turn_on_bias_sigma = p.accelerometer.random_walk = 0.0;
  SensorModel s(p, kT, 7);
  const State x = sample_state();
  const Eigen::Vector3d f(0.1, -0.2, 9.7);
  std::vector<double> gx, az, py, vz, th, ps;
  Measurement y;
  for (int k = 0; k < 20000; ++k) {
    s.measure(x, f, y);
    gx.push_back(y.gyroscope(0) - x(idx::p));
    az.push_back(y.accelerometer(2) - f(2));
    py.push_back(y.position(1) - x(idx::y));
    vz.push_back(y.velocity(2) - x(idx::vz));
    th.push_back(y.attitude(1) - x(idx::theta));
    ps.push_back(y.attitude(2) - x(idx::psi));
  }
  EXPECT_NEAR(stddev(gx) / (p.gyroscope.noise_density / std::sqrt(kT)), 1.0, 0.02);
  EXPECT_NEAR(s.gyroscope_sigma(), p.gyroscope.noise_density / std::sqrt(kT), 1e-15);
  EXPECT_NEAR(stddev(az) / (p.accelerometer.noise_density / std::sqrt(kT)), 1.0, 0.02);
  EXPECT_NEAR(stddev(py) / 0.01, 1.0, 0.02);
  EXPECT_NEAR(stddev(vz) / 0.05, 1.0, 0.02);
  EXPECT_NEAR(stddev(th) / (0.5 * std::numbers::pi / 180.0), 1.0, 0.02);
  EXPECT_NEAR(stddev(ps) / (2.0 * std::numbers::pi / 180.0), 1.0, 0.02);
}

// The turn-on bias is N(0, sigma_on^2) per run, the process bias after K
// samples has the variance sigma_b^2 tau / 2 (1 - exp(-2 K T / tau)) of the
// exactly discretised Gauss-Markov process (400 seeds: the sample standard
// deviation is within 15 % (over 4 standard errors) of it).
TEST(Sensors, BiasSpreadOverRuns) {
  const SensorParameters p;
  std::vector<double> on, process;
  const int K = 2000;  // 100 s
  const State x = State::Zero();
  Measurement y;
  for (std::uint64_t seed = 1; seed <= 400; ++seed) {
    SensorModel s(p, kT, seed);
    const Eigen::Vector3d b0 = s.accelerometer_bias();
    on.push_back(b0(0));
    for (int k = 0; k < K; ++k) s.measure(x, Eigen::Vector3d::Zero(), y);
    process.push_back(s.accelerometer_bias()(0) - b0(0));
  }
  EXPECT_NEAR(stddev(on) / p.accelerometer.turn_on_bias_sigma, 1.0, 0.15);
  const double tau = p.accelerometer.bias_correlation_time, sb = p.accelerometer.random_walk;
  const double expected = std::sqrt(sb * sb * tau / 2.0 * (1.0 - std::exp(-2.0 * K * kT / tau)));
  EXPECT_NEAR(stddev(process) / expected, 1.0, 0.15);
}

TEST(Sensors, ExactMeasurementIsTheState) {
  const State x = sample_state();
  Measurement y;
  exact_measurement(x, Eigen::Vector3d(0.1, 0.2, 9.0), y);
  EXPECT_EQ(y.gyroscope, x.segment<3>(idx::p));
  EXPECT_EQ(y.position, x.head<3>());
  EXPECT_EQ(y.velocity, x.segment<3>(idx::vx));
  EXPECT_EQ(y.attitude, x.segment<3>(idx::phi));
  EXPECT_EQ(y.accelerometer, Eigen::Vector3d(0.1, 0.2, 9.0));
}

TEST(Sensors, RejectsBadParameters) {
  SensorParameters p;
  p.gyroscope.noise_density = -1.0;
  EXPECT_THROW(SensorModel(p, kT, 1), std::invalid_argument);
  p = SensorParameters{};
  p.accelerometer.bias_correlation_time = 0.0;
  EXPECT_THROW(SensorModel(p, kT, 1), std::invalid_argument);
  p = SensorParameters{};
  p.position.sigma = std::nan("");
  EXPECT_THROW(SensorModel(p, kT, 1), std::invalid_argument);
  EXPECT_THROW(SensorModel(SensorParameters{}, 0.0, 1), std::invalid_argument);
}

TEST(Sensors, MeasureDoesNoHeapAllocation) {
  if (!hamr::test::malloc_counting_supported()) GTEST_SKIP() << "allocation counting unavailable";
  SensorModel s(SensorParameters{}, kT, 3);
  Measurement y;
  const State x = sample_state();
  hamr::test::MallocCounter counter;
  for (int k = 0; k < 100; ++k) s.measure(x, Eigen::Vector3d(0, 0, 9.81), y);
  EXPECT_EQ(counter.count(), 0);
}

}  // namespace
}  // namespace hamr::sim
