// Tests of the INDI filter (hamr/control/butterworth_lowpass.hpp): the
// defining equations of the sampled second-order Butterworth low-pass
// (bilinear transform with the cutoff prewarped).

#include "hamr/control/butterworth_lowpass.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>

namespace hamr::control {
namespace {

std::complex<double> response(const ButterworthLowpass& f, double hz) {
  const std::complex<double> z = std::polar(1.0, 2.0 * std::numbers::pi * hz * f.sample_time());
  const Eigen::Vector3d b = f.numerator(), a = f.denominator();
  const std::complex<double> zi = 1.0 / z;
  return (b(0) + b(1) * zi + b(2) * zi * zi) / (a(0) + a(1) * zi + a(2) * zi * zi);
}

TEST(ButterworthLowpass, UnitDcGainAndHalfPowerAtTheCutoffAtAnySampleRate) {
  for (const double T : {0.05, 0.01, 0.002}) {
    const ButterworthLowpass f(1, 5.0, T);
    EXPECT_NEAR(std::abs(response(f, 0.0)), 1.0, 1e-12) << T;
    EXPECT_NEAR(std::abs(response(f, 5.0)), 1.0 / std::numbers::sqrt2, 1e-12) << T;  // prewarped cutoff
    // Butterworth: |H| <= 1 and decreasing up to the Nyquist frequency.
    double last = 1.0 + 1e-12;
    for (int k = 0; k <= 200; ++k) {
      const double m = std::abs(response(f, 0.5 / T * k / 200.0));
      EXPECT_LE(m, last) << T << " " << k;
      last = m;
    }
  }
}

TEST(ButterworthLowpass, IsTheDifferenceEquationOfItsCoefficients) {
  ButterworthLowpass f(2, 3.0, 0.05);
  const Eigen::Vector3d b = f.numerator(), a = f.denominator();
  EXPECT_DOUBLE_EQ(b(1), 2.0 * b(0));
  EXPECT_DOUBLE_EQ(b(2), b(0));
  // Direct form I, primed at rest on the first sample (x_-1 = x_-2 = y_-1 = y_-2 = x_0).
  double x1 = 0.0, x2 = 0.0, y1 = 0.0, y2 = 0.0;
  Eigen::VectorXd x(2), y(2);
  for (int k = 0; k < 60; ++k) {
    x << std::sin(0.7 * k) + 0.3 * k, -2.0;
    if (k == 0) x1 = x2 = y1 = y2 = x(0);
    const double ref = b(0) * x(0) + b(1) * x1 + b(2) * x2 - a(1) * y1 - a(2) * y2;
    f.step(x, y);
    EXPECT_NEAR(y(0), ref, 1e-12 * (1.0 + std::abs(ref))) << k;
    EXPECT_NEAR(y(1), -2.0, 1e-12) << k;  // a constant channel stays at rest
    x2 = x1;
    x1 = x(0);
    y2 = y1;
    y1 = ref;
  }
}

TEST(ButterworthLowpass, StepResponseSettlesOnTheStepAndResetPrimesAgain) {
  ButterworthLowpass f(1, 2.0, 0.05);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(1), y(1);
  f.step(x, y);
  x(0) = 1.0;
  for (int k = 0; k < 200; ++k) f.step(x, y);
  EXPECT_NEAR(y(0), 1.0, 1e-9);
  f.reset();
  EXPECT_FALSE(f.primed());
  x(0) = 7.0;
  f.step(x, y);
  EXPECT_DOUBLE_EQ(y(0), 7.0);
}

TEST(ButterworthLowpass, RefusesCutoffsAtOrAboveNyquistAndBadSizes) {
  EXPECT_THROW(ButterworthLowpass(1, 10.0, 0.05), std::invalid_argument);  // = Nyquist
  EXPECT_THROW(ButterworthLowpass(1, 0.0, 0.05), std::invalid_argument);
  EXPECT_THROW(ButterworthLowpass(0, 1.0, 0.05), std::invalid_argument);
  EXPECT_THROW(ButterworthLowpass(1, 1.0, -1.0), std::invalid_argument);
  EXPECT_THROW(ButterworthLowpass(1, std::nan(""), 0.05), std::invalid_argument);
  ButterworthLowpass f(2, 1.0, 0.05);
  Eigen::VectorXd x(3), y(3);
  x.setZero();
  EXPECT_THROW(f.step(x, y), std::invalid_argument);
}

}  // namespace
}  // namespace hamr::control
