// Tests of the load-rate signal (load_rate_signal.hpp): the defining
// properties of the band limit and the gate, on signals with known answers.

#include "hamr/reliability/load_rate_signal.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

namespace hamr::reliability {
namespace {

/// Total variation of the signal's output for the samples u at step dt.
double total_variation(const LoadRateSignalParameters& p, const std::vector<double>& u, double dt) {
  LoadRateSignal s(p);
  s.reset(u.front());
  double tv = 0.0;
  for (std::size_t k = 1; k < u.size(); ++k) tv += s.step(dt, u[k]);
  return tv;
}

// Without band limit and gate the output is the input: the sum of
// |u_k - u_(k-1)| (the paper's literal reading), bit for bit.
TEST(LoadRateSignal, WithoutBandLimitAndGateIsTheSampleToSampleChange) {
  const std::vector<double> u{1.0, 3.0, 2.5, 2.5, 7.0, 0.1};
  LoadRateSignal s({0.0, 0.0});
  s.reset(u[0]);
  for (std::size_t k = 1; k < u.size(); ++k) {
    EXPECT_EQ(s.step(0.05, u[k]), std::abs(u[k] - u[k - 1]));
    EXPECT_EQ(s.value(), u[k]);
  }
}

// The critically damped low-pass has no overshoot: a step of height H
// contributes exactly H to the variation once settled (fatigue counts the
// step as one load reversal, whatever the band).
TEST(LoadRateSignal, AStepCountsItsHeightOnce) {
  std::vector<double> u(2000, 9.0);
  for (std::size_t k = 100; k < u.size(); ++k) u[k] = 12.5;
  for (double fc : {0.05, 0.2, 1.0, 5.0}) {
    EXPECT_NEAR(total_variation({fc, 0.0}, u, 0.05), 3.5, 3.5 * 1e-6 + (fc < 0.1 ? 0.02 : 0.0)) << fc;
  }
}

// The first stage is exact for a thrust linear in the step, the second to
// second order: a ramp's output is monotone, so its variation is its range,
// the closed form of the critically damped pair, at 100 Hz and at 10 Hz.
TEST(LoadRateSignal, ARampIsIndependentOfTheSampleRate) {
  auto ramp = [](double t) { return 5.0 + 0.3 * t; };
  const double fc = 0.2;
  double tv_fine = 0.0, tv_coarse = 0.0;
  {
    std::vector<double> u;
    for (int k = 0; k <= 2000; ++k) u.push_back(ramp(k * 0.01));
    tv_fine = total_variation({fc, 0.0}, u, 0.01);
  }
  {
    std::vector<double> u;
    for (int k = 0; k <= 200; ++k) u.push_back(ramp(k * 0.1));
    tv_coarse = total_variation({fc, 0.0}, u, 0.1);
  }
  // The output of a ramp through the critically damped pair: y(t) = u(t) - (2r/w) + (2r/w + r t) e^{-wt}.
  const double w = 2.0 * std::numbers::pi * fc, r = 0.3, t = 20.0;
  const double y_end = ramp(t) - 2.0 * r / w + (2.0 * r / w + r * t) * std::exp(-w * t);
  EXPECT_NEAR(tv_fine, y_end - 5.0, 1e-4);
  EXPECT_NEAR(tv_coarse, y_end - 5.0, 5e-3);
}

// The gate: a cycle of range S counts 2 (S - h) per period (play operator),
// a cycle smaller than h nothing.
TEST(LoadRateSignal, TheGateShortensEveryReversalByItsWidth) {
  const double h = 0.4;
  for (double S : {0.3, 1.0, 2.0}) {
    std::vector<double> u;
    for (int c = 0; c < 10; ++c) {
      u.push_back(10.0);
      u.push_back(10.0 + S);
    }
    u.push_back(10.0);
    // First rise: from the start value the output moves S - h/2; every
    // later reversal moves S - h; 20 reversals in all.
    const double first = S <= h / 2.0 ? 0.0 : S - h / 2.0;
    const double rest = S <= h ? 0.0 : 19.0 * (S - h);
    EXPECT_NEAR(total_variation({0.0, h}, u, 0.05), first + rest, 1e-12) << S;
  }
}

// White noise below the gate after the band limit adds nothing to a slow
// manoeuvre's variation; the same noise unfiltered and ungated multiplies it.
TEST(LoadRateSignal, BandLimitedGatedSignalIsBlindToSmallWhiteNoise) {
  const double dt = 0.05, sigma = 0.06;  // about the thrust jitter of the noisy reference flights
  std::mt19937_64 rng(3);
  std::normal_distribution<double> noise(0.0, sigma);
  std::vector<double> clean, noisy;
  for (int k = 0; k * dt <= 600.0; ++k) {
    const double t = k * dt;
    const double u = 9.8 + 1.5 * std::sin(2.0 * std::numbers::pi * t / 60.0);  // one cycle per minute
    clean.push_back(u);
    noisy.push_back(u + noise(rng));
  }
  const LoadRateSignalParameters p{0.2, 0.24};
  const double tv_clean = total_variation(p, clean, dt), tv_noisy = total_variation(p, noisy, dt);
  EXPECT_NEAR(tv_noisy / tv_clean, 1.0, 0.02);
  EXPECT_GT(total_variation({0.0, 0.0}, noisy, dt) / total_variation({0.0, 0.0}, clean, dt), 3.0);
}

TEST(LoadRateSignal, RefusesBadParameters) {
  EXPECT_THROW(LoadRateSignal({-1.0, 0.0}), std::invalid_argument);
  EXPECT_THROW(LoadRateSignal({0.0, -0.1}), std::invalid_argument);
  EXPECT_THROW(LoadRateSignal({std::nan(""), 0.0}), std::invalid_argument);
}

}  // namespace
}  // namespace hamr::reliability
