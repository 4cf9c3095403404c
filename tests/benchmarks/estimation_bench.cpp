// The flight computer beyond the paper (docs/fault_tolerance.md), per inner
// sample (0.05 s) of the reference octorotor (8 rotors) at hover:
//  - one step of the residual detector while it monitors (no alarm: noise-
//    only data of the sensor model at hover), target < 1 us;
//  - the isolation kernel it adds to every sample of an alarm episode (the
//    best single rotor and pair of the 8, box-constrained least squares);
//  - one update of the Kalman state estimator;
//  - one step of the rpm detector on noisy, quantised ESC telemetry at hover
//    with the first-order motor model (no alarm), target < 1 us.
// The measurements are drawn before the timed loop.
#include <benchmark/benchmark.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <random>
#include <vector>

#include "hamr/compiler/compiled_airframe.hpp"
#include "hamr/estimation/residual_detector.hpp"
#include "hamr/estimation/rpm_detector.hpp"
#include "hamr/estimation/state_estimator.hpp"
#include "hamr/sim/esc_telemetry.hpp"
#include "hamr/sim/motor_dynamics.hpp"
#include "hamr/sim/multirotor_model.hpp"
#include "hamr/sim/sensors.hpp"

namespace {

constexpr double kSample = 0.05;  // inner control sample [s]
constexpr int kSamples = 4096;    // 205 s of hover

/// Noise-only hover data: exact hover thrusts, the vehicle at rest at 10 m.
struct HoverData {
  hamr::CompiledAirframe compiled = hamr::compile_airframe_file(HAMR_SOURCE_DIR "/airframes/octo_ppnnppnn.urdf");
  const hamr::Airframe& airframe = compiled.airframe;
  hamr::sim::MultirotorModel model{airframe};
  hamr::sim::SensorModel sensors{hamr::sim::SensorParameters{}, kSample, 1};
  Eigen::VectorXd u = Eigen::VectorXd::Constant(8, airframe.mass* airframe.gravity / 8.0);
  std::vector<hamr::sim::Measurement> y;

  HoverData() {
    hamr::sim::State x = hamr::sim::State::Zero();
    x(hamr::sim::idx::z) = 10.0;
    const Eigen::Vector3d f = (model.wrench() * u).head<3>() / model.mass();
    y.resize(kSamples);
    for (auto& m : y) sensors.measure(x, f, m);
  }
};

const HoverData& hover() {
  static const HoverData d;
  return d;
}

void BM_ResidualDetectorStep_Monitoring(benchmark::State& state) {
  const HoverData& d = hover();
  hamr::estimation::ResidualDetector det(d.airframe, {}, {d.sensors.accelerometer_sigma(), d.sensors.gyroscope_sigma()},
                                         kSample);
  int k = 0;
  for (auto _ : state) {
    const hamr::sim::Measurement& m = d.y[static_cast<std::size_t>(k % kSamples)];
    det.step(k * kSample, m.gyroscope, m.accelerometer, d.u);
    benchmark::DoNotOptimize(det.last_statistic());
    ++k;
  }
  state.counters["alarms"] = det.diagnosis().first_declaration ? 1.0 : 0.0;
}
BENCHMARK(BM_ResidualDetectorStep_Monitoring)->Unit(benchmark::kNanosecond);

void BM_ResidualDetectorIsolate8Rotors(benchmark::State& state) {
  // A positive-definite G and a c of the size of an episode's sums.
  std::mt19937_64 gen(7);
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::MatrixXd A(6 * 4, 8);
  for (int i = 0; i < A.rows(); ++i) {
    for (int j = 0; j < 8; ++j) A(i, j) = n(gen);
  }
  const Eigen::MatrixXd G = A.transpose() * A;
  Eigen::VectorXd c(8);
  for (int j = 0; j < 8; ++j) c(j) = -std::abs(n(gen)) * 10.0;
  for (auto _ : state) {
    const auto h = hamr::estimation::ResidualDetector::isolate(G, c, hamr::RotorSet{0xFF}, 25.0, 0.1);
    benchmark::DoNotOptimize(h.explained);
  }
}
BENCHMARK(BM_ResidualDetectorIsolate8Rotors)->Unit(benchmark::kNanosecond);

void BM_RpmDetectorStep8Rotors(benchmark::State& state) {
  const HoverData& d = hover();
  const hamr::sim::EscTelemetryParameters esc;
  hamr::sim::EscTelemetry telemetry(8, esc, 1);
  Eigen::VectorXd speed(8);
  for (int i = 0; i < 8; ++i) speed(i) = std::sqrt(d.u(i) / d.airframe.rotors[static_cast<std::size_t>(i)].k_b);
  std::vector<Eigen::VectorXd> measured(kSamples, Eigen::VectorXd(8));
  for (auto& m : measured) telemetry.measure(speed, m);
  const hamr::sim::MotorBank motors(d.airframe);
  hamr::estimation::RpmDetector det(d.airframe, {}, {esc.relative_noise, esc.pole_pairs}, kSample, &motors);
  int k = 0;
  for (auto _ : state) {
    det.step(k * kSample, measured[static_cast<std::size_t>(k % kSamples)], d.u);
    benchmark::DoNotOptimize(det.ratios().data());
    ++k;
  }
  state.counters["alarms"] = det.diagnosis().first_declaration ? 1.0 : 0.0;
}
BENCHMARK(BM_RpmDetectorStep8Rotors)->Unit(benchmark::kNanosecond);

void BM_StateEstimatorUpdate(benchmark::State& state) {
  const HoverData& d = hover();
  hamr::estimation::StateEstimator est(hamr::sim::SensorParameters{}, kSample, d.airframe.gravity);
  hamr::sim::State x_hat = hamr::sim::State::Zero();
  int k = 0;
  for (auto _ : state) {
    est.update(d.y[static_cast<std::size_t>(k % kSamples)], x_hat);
    benchmark::DoNotOptimize(x_hat.data());
    ++k;
  }
}
BENCHMARK(BM_StateEstimatorUpdate)->Unit(benchmark::kNanosecond);

}  // namespace
