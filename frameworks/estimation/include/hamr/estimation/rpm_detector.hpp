#pragma once
/// @file rpm_detector.hpp
/// A rotor-fault detector from ESC speed telemetry (sim/esc_telemetry.hpp):
/// the measured speed of every rotor against the speed its command should
/// produce. It reads the telemetry, the commands and the airframe model only,
/// never the fault injector.
///
/// Expected speed. At the sample t_k the detector has the telemetry
/// Omega_meas,k and the commands u_{k-1} held over [t_{k-1}, t_k]. Its own
/// copy of the plant's motor model (motor_dynamics.hpp) advanced with those
/// commands gives the expected speed Omega_exp,k at t_k (so a commanded step
/// is followed, not flagged); without motor dynamics Omega_exp =
/// sqrt(clamp(u, 0, u_max) / k_b).
///
/// Test. Per rotor the speed ratio r_k = Omega_meas,k / Omega_exp,k, taken
/// only while Omega_exp >= min_speed Omega_max (a rotor commanded near zero
/// says nothing). With the telemetry model Omega_meas = D(Omega (1 + sigma_r
/// n)), a healthy rotor has r = (1 + sigma_r n)(1 + eta), |eta| <= delta
/// (delta the quantisation bound relative_resolution() at Omega_max). A
/// rotor is suspect at a sample when
///   r_k < rho = (1 - delta)(1 - h sigma_r),
/// and declared after confirmation_samples = M suspect samples in a row. The
/// threshold h is set from the stated false-alarm rate lambda_FA [per flight
/// hour]: a run of M suspect samples starts at a given sample of a given
/// healthy rotor with probability at most Q(h)^M (independent draws), so with
/// n Q(h)^M = lambda_FA T / 3600 (a union bound over the rotors and the
/// samples) the flight without fault has at most lambda_FA false alarms per
/// hour under the noise model.
///
/// Estimate. A motor that keeps the effectiveness xi turns at sqrt(xi)
/// Omega_cmd (sim/faults.hpp, FaultKind::Motor), so r = sqrt(xi) and
///   xi_hat = clamp(mean(r)^2, 0, 1)
/// over the samples of the episode (the M confirming ones at the
/// declaration, then every tested sample for revision_time seconds, after
/// which the diagnosis is final: confirmed). With the mean over N samples,
/// mean(r) = sqrt(xi)(1 + e), |e| <= delta + k sigma_r / sqrt(N) with
/// probability 1 - 2 Q(k), and |xi_hat - xi| <= xi (2 |e| + e^2).
/// Rotors are tested independently, so any number of rotors are isolated at
/// once.
///
/// Limits. Blind to propeller loss by construction: a damaged or lost
/// propeller leaves the motor at (or above) the commanded speed, r >= 1, and
/// nothing is declared (FaultKind::Propeller; use the residual detector for
/// those). A confirmed rotor is not tested again (an escalation of its loss
/// is not reported). The noise model is white: the threshold assumes
/// independent samples. Steps do no heap allocation.

#include <Eigen/Core>
#include <optional>

#include "hamr/airframe/airframe.hpp"
#include "hamr/core/rotor_set.hpp"
#include "hamr/estimation/diagnosis.hpp"
#include "hamr/estimation/rotor_fault_detector.hpp"
#include "hamr/sim/motor_dynamics.hpp"

namespace hamr::estimation {

struct RpmDetectorParameters {
  double false_alarm_rate = 1e-3;  ///< lambda_FA: false alarms per flight hour (> 0, < 1800 / T)
  int confirmation_samples = 2;    ///< M in [1, 100]: consecutive suspect samples
  double revision_time = 0.5;      ///< [s] of estimation after the declaration, >= 0
  double min_speed = 0.1;          ///< tested while Omega_exp >= min_speed Omega_max, in (0, 1)
};

/// Throws std::invalid_argument for parameters outside their ranges.
void validate(const RpmDetectorParameters& p, double sample_time);

/// The telemetry's noise figures (sim::EscTelemetryParameters).
struct RpmNoise {
  double relative_sigma = 0.0;  ///< sigma_r, in (0, 0.5)
  int pole_pairs = 7;           ///< for the quantisation bound delta; 0: no quantisation
};

/// h of the file comment: n Q(h)^M = lambda_FA T / 3600.
double rpm_threshold(const RpmDetectorParameters& p, double sample_time, int rotor_count);

class RpmDetector final : public RotorFaultDetector {
 public:
  /// `motors`: the plant's motor model (copied; nullptr: no motor
  /// dynamics). Throws std::invalid_argument for bad parameters or noise, an
  /// airframe with more than kMaxRotors rotors or a motor model of another
  /// airframe.
  RpmDetector(const Airframe& airframe, const RpmDetectorParameters& p, const RpmNoise& noise, double sample_time,
              const sim::MotorBank* motors = nullptr);

  int rotor_count() const override { return n_; }
  /// rho of the file comment.
  double ratio_threshold() const { return rho_; }
  const Diagnosis& diagnosis() const override { return d_; }
  /// r_k of the last sample per rotor (1 for a rotor not tested).
  const Eigen::VectorXd& ratios() const { return ratio_; }
  const Eigen::VectorXd& expected_speeds() const { return expected_; }

  /// Sample t_k: the telemetry at t_k and the commands u_{k-1} held over the
  /// last interval (size n each). The first call only marks the start (no
  /// command precedes it). No heap allocation.
  void step(double t, const Eigen::Ref<const Eigen::VectorXd>& measured_speed,
            const Eigen::Ref<const Eigen::VectorXd>& commanded);
  /// The same from the loop's signals (in.esc_speed and in.commanded).
  void step(const DetectorInputs& in) override { step(in.t, *in.esc_speed, *in.commanded); }

 private:
  int n_;
  double T_, rho_, revision_;
  int M_;
  std::optional<sim::MotorBank> motors_;
  Eigen::VectorXd k_b_, u_max_, min_speed_;
  Diagnosis d_;
  Eigen::VectorXd ratio_, expected_, sum_, declared_at_;
  Eigen::VectorXi count_;
  bool started_ = false;
};

}  // namespace hamr::estimation
