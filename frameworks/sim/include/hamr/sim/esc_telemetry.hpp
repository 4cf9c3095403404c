#pragma once
/// @file esc_telemetry.hpp
/// Simulated ESC speed telemetry: the per-rotor speed an ESC reports over
/// bidirectional DShot (BLHeli_32, Bluejay, AM32 firmware), sampled every
/// inner control sample T. Not in the paper.
///
/// Per rotor i at the sample t_k, from the true mechanical rotor speed
/// Omega_i(t_k) [rad/s] (the motor-dynamics state with
/// plant.motor_dynamics: first_order, else the speed of the held command;
/// times FaultInjector::speed_factor(): a motor fault slows the rotor, a
/// propeller fault does not):
///
///   Omega_meas = D(Omega_i (1 + sigma_r n_k)),
///
/// n_k standard normal, sigma_r the relative white noise, D the DShot
/// quantisation: the ESC reports the electrical period
///   P = 2 pi 1e6 / (p Omega)  [us]   (p the motor's pole pairs)
/// as a 16-bit frame [3-bit shift e][9-bit period base m][4-bit CRC],
/// P = m 2^e us (the eRPM frame of bidirectional DShot: Betaflight PR 8554,
/// and e.g. the dshot-frame crate's ErpmTelemetry); the encoder takes the
/// smallest e with round(P / 2^e) <= 511, m = round(P / 2^e), and m = 0 (or a
/// period beyond 511 2^7 us) reads as a stopped motor. The relative error of
/// D is at most 1/511 for e >= 1 and 0.5 / P for e = 0
/// (relative_resolution()).
///
/// Assumed figures (defaults): p = 7 (the common 12N14P outrunner);
/// sigma_r = 0.5 % per sample. The latter is an assumption, not a data-sheet
/// figure: ESC firmware publishes no accuracy for its eRPM value; 0.5 % is
/// an order of magnitude for the commutation-timing jitter of a sensorless
/// ESC at hover speed (a few microseconds on a period of about 1 ms), and
/// the detector derives its threshold from whatever is set here.
///
/// Draws: std::mt19937_64 seeded with seed XOR kStreamSalt (a stream of its
/// own, so that turning the telemetry on leaves the IMU's draws unchanged),
/// through Boost.Random's normal_distribution, one draw per rotor per
/// sample in rotor order. measure() does no heap allocation.

#include <Eigen/Core>
#include <cstdint>
#include <random>

namespace hamr::sim {

struct EscTelemetryParameters {
  int pole_pairs = 7;             ///< p, in [1, 50]
  double relative_noise = 0.005;  ///< sigma_r, in [0, 0.5)
  bool quantise = true;           ///< apply the DShot quantisation D
};

/// Throws std::invalid_argument for parameters outside their ranges.
void validate(const EscTelemetryParameters& p);

/// D(omega): the speed [rad/s] the DShot frame of omega >= 0 decodes to.
double dshot_speed(double omega, int pole_pairs);
/// The largest |D(omega) / omega - 1| for omega in (0, omega_max] above the
/// DShot range's low end (omega_max > 0): max(1/511, 0.5 / P(omega_max)),
/// as a bound on the relative speed error e / (1 - e) of a period error e.
double relative_resolution(double omega_max, int pole_pairs);

class EscTelemetry {
 public:
  static constexpr std::uint64_t kStreamSalt = 0x9e3779b97f4a7c15ULL;

  /// rotor_count >= 1; throws std::invalid_argument for bad parameters.
  EscTelemetry(int rotor_count, const EscTelemetryParameters& p, std::uint64_t seed);

  const EscTelemetryParameters& parameters() const { return p_; }
  int rotor_count() const { return n_; }

  /// One sample: true speeds (size n, >= 0) to the measured ones (size n).
  void measure(const Eigen::Ref<const Eigen::VectorXd>& speed, Eigen::Ref<Eigen::VectorXd> measured);

 private:
  int n_;
  EscTelemetryParameters p_;
  std::mt19937_64 engine_;
};

}  // namespace hamr::sim
