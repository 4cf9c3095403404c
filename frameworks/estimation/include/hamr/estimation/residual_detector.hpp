#pragma once
/// @file residual_detector.hpp
/// A model-based rotor-fault detector: the measured body wrench against the
/// one the commanded thrusts should have produced through the compiled wrench
/// map; isolation of the rotor(s) whose effectiveness columns explain the
/// difference and an estimate of their remaining effectiveness xi. It reads
/// the sensors, the commands and the airframe model only, never the fault
/// injector. (The paper's FDD is an oracle reporting every fault a fixed delay
/// later: sim::FaultDetector, mission key fdd.type: fixed_delay.)
///
/// Residual. Every sample t_k (period T) the detector has the gyroscope
/// samples omega_{k-1}, omega_k, the accelerometer's specific force f_k
/// averaged over [t_{k-1}, t_k], and the thrust commands u_{k-1} held over
/// that interval. Its own copy of the motor model turns the commands into the
/// mean thrust u_bar of every rotor over the interval (the command itself
/// without motor dynamics). From (1) and (5) of the paper's model, averaged
/// over the interval, the measured wrench about the centre of mass is
///   F_meas   = m f_k,
///   tau_meas = J (omega_k - omega_{k-1}) / T + w x (J w + h_r),
///   w = (omega_{k-1} + omega_k) / 2,
/// h_r = sum_i h_i the rotors' angular momentum (multirotor_model.hpp,
/// h_i = J_p,i s_i Omega_i a_i) at the thrusts xi0_i u_bar_i,
/// and with W the 6 x n wrench map and xi0 the effectiveness believed
/// before the current diagnosis episode,
///   r_k = [F_meas; tau_meas] - W diag(xi0) u_bar - r_base,
/// r_base a slow baseline (exponential average with time constant
/// baseline_time_constant, frozen while an alarm is being examined) that
/// absorbs the accelerometer's bias. A rotor that keeps the fraction
/// 1 - theta_i of its effectiveness changes the wrench by
///   r_k = -sum_i theta_i a_{i,k},
///   a_{i,k} = w_i xi0_i u_bar_{i,k} - [0; w x h_i]
/// plus the sensor noise: the thrust it no longer produces and its share of
/// the gyroscopic term (h_i taken linear in theta_i, exact for theta_i = 0 and
/// 1; the rotor speed goes as sqrt(1 - theta_i)). The noise covariance Sigma is that of the sensor
/// model: (m sigma_a)^2 I on the force, 2 (sigma_g / T)^2 J J^T on the torque
/// (sigma_a, sigma_g the per-sample white noise of accelerometer and
/// gyroscope); everything below is in the whitened space
/// r~ = Sigma^{-1/2} r, a~ = Sigma^{-1/2} a.
///
/// Detection (every sample): z_i = -(a~_i . r~_k) / |a~_i|, the normalised
/// projection of the residual on rotor i's loss direction; under no fault
/// z_i ~ N(0, 1). Alarm when max_i z_i > h, over
/// the rotors with u_bar_i > 0. The onset threshold h is set from the stated
/// false-alarm rate lambda_FA [per flight hour]: n Q(h) = lambda_FA T / 3600
/// (Q the standard normal tail, a union bound over the rotors), so that an
/// alarm in a flight without fault has at most the probability lambda_FA per
/// hour under the Gaussian noise model.
///
/// Isolation and estimation (an episode, from the first alarm on). The
/// sums over the episode's samples
///   G = sum_k A~_k^T A~_k,   c = sum_k A~_k^T r~_k
/// (A~_k the whitened columns a~_{i,k}) give for every hypothesis S of
/// one or two lost rotors the least-squares losses
///   theta_S = argmin_{theta in [0, 1]^S} sum_k |r~_k + A~_{S,k} theta|^2
/// (a 1 x 1 or 2 x 2 box-constrained quadratic: the interior solution or the
/// best point of the box edges) and the explained chi-square
///   Delta_S = -2 c_S^T theta_S - theta_S^T G_S theta_S.
/// The best single rotor S1 and the best pair S2 compete; the pair is taken
/// when Delta_S2 - Delta_S1 > h^2 (one more parameter must explain as much as
/// an onset does) and both its losses are at least min_loss. A hypothesis is
/// significant when Delta >= h^2.
///
/// Confirmation rule: the same significant hypothesis best for
/// confirmation_samples consecutive samples is declared: xi_i = xi0_i (1 -
/// theta_i) for its rotors (xi = 0 when theta_i >= 1 - min_loss: a total
/// loss). The episode goes on for revision_time after the declaration,
/// growing the sums: the estimates are refined, and a different hypothesis
/// that becomes best for confirmation_samples samples replaces the declared
/// one (this resolves the wrench-equivalent pairs of symmetric airframes,
/// e.g. {1,5} and {2,6} of the PPNNPPNN octorotor, once the allocation moves
/// the thrusts). Then the diagnosis is final (confirmed()), xi0 takes it and
/// monitoring resumes. An episode that is not confirmed within
/// 2 confirmation_samples + 2 samples is dropped without a report.
///
/// The detector is armed after warmup_time (the baseline settles). The
/// hypotheses assume at most two rotors fail in one episode. It cannot see a
/// rotor commanded to zero thrust. Steps do no heap allocation.

#include <Eigen/Core>
#include <optional>

#include "hamr/airframe/airframe.hpp"
#include "hamr/core/rotor_set.hpp"
#include "hamr/estimation/diagnosis.hpp"
#include "hamr/estimation/rotor_fault_detector.hpp"
#include "hamr/sim/motor_dynamics.hpp"
#include "hamr/sim/multirotor_model.hpp"

namespace hamr::estimation {

struct ResidualDetectorParameters {
  double false_alarm_rate = 1e-3;       ///< lambda_FA: false alarms per flight hour (> 0, < 3600 / T)
  int confirmation_samples = 2;         ///< M >= 1: consecutive samples of the same hypothesis
  double revision_time = 0.5;           ///< [s] after the declaration
  double warmup_time = 2.0;             ///< [s] before the detector is armed
  double baseline_time_constant = 2.0;  ///< [s] of the residual baseline
  double min_loss = 0.1;                ///< smallest reported loss of effectiveness (theta)
};

/// Throws std::invalid_argument for parameters outside their ranges.
void validate(const ResidualDetectorParameters& p, double sample_time);

/// Per-sample white-noise standard deviations of the sensors the residual is
/// built from (sim::SensorModel::accelerometer_sigma(), gyroscope_sigma()).
struct ResidualNoise {
  double accelerometer = 0.0;  ///< [m/s^2], > 0
  double gyroscope = 0.0;      ///< [rad/s], > 0
};

/// The onset threshold h of the file comment: n Q(h) = lambda_FA T / 3600.
double onset_threshold(double false_alarm_rate, double sample_time, int rotor_count);

class ResidualDetector final : public RotorFaultDetector {
 public:
  /// `motors`: the motor model of the plant (copied; nullptr: the commanded
  /// thrust is delivered at once, plant.motor_dynamics: none). Throws
  /// std::invalid_argument for bad parameters, noise <= 0, or an airframe
  /// with more rotors than kMaxRotors.
  ResidualDetector(const Airframe& airframe, const ResidualDetectorParameters& p, const ResidualNoise& noise,
                   double sample_time, const sim::MotorBank* motors = nullptr);

  int rotor_count() const override { return n_; }
  double threshold() const { return h_; }
  const Diagnosis& diagnosis() const override { return d_; }
  /// The largest z_i of the last sample (0 before the detector has one).
  double last_statistic() const { return last_z_; }
  bool in_episode() const { return episode_; }

  /// Sample t_k: gyroscope omega_k, accelerometer f_k (mean over the last
  /// interval) and the commands u_{k-1} held over it (size n). The first call
  /// only stores omega. No heap allocation.
  void step(double t, const Eigen::Vector3d& gyroscope, const Eigen::Vector3d& accelerometer,
            const Eigen::Ref<const Eigen::VectorXd>& commanded);
  /// The same from the loop's signals (in.measurement and in.commanded).
  void step(const DetectorInputs& in) override {
    step(in.t, in.measurement->gyroscope, in.measurement->accelerometer, *in.commanded);
  }

  /// Kernel, exposed for tests: the best hypothesis for the sums G, c of the
  /// file comment (sizes n x n and n), among the rotors in `candidates`.
  struct Hypothesis {
    RotorSet rotors = 0;
    double theta[2] = {0.0, 0.0};  ///< losses of the rotors, ascending rotor index
    double explained = 0.0;        ///< Delta_S
  };
  static Hypothesis isolate(const Eigen::Ref<const Eigen::MatrixXd>& G, const Eigen::Ref<const Eigen::VectorXd>& c,
                            RotorSet candidates, double pair_margin, double min_loss);

 private:
  void start_episode();
  void end_episode(bool confirm);
  void declare(const Hypothesis& h, double t);

  int n_;
  double T_, h_;
  ResidualDetectorParameters p_;
  sim::MultirotorModel model_;
  std::optional<sim::MotorBank> motors_;                 ///< own copy of the plant's motor model, or none
  Eigen::Matrix<double, 6, Eigen::Dynamic> W_whitened_;  ///< Sigma^{-1/2} W
  Eigen::Matrix<double, 6, 6> whitening_;                ///< Sigma^{-1/2}
  Eigen::Matrix<double, 6, Eigen::Dynamic> columns_;     ///< a~_i of the current sample
  Eigen::Matrix<double, 3, Eigen::Dynamic> momentum_;    ///< h_i of the current sample
  // state
  Diagnosis d_;
  Eigen::VectorXd xi0_, ones_, u_bar_, scale_, q_;
  Eigen::MatrixXd G_;
  Eigen::VectorXd c_;
  Eigen::Matrix<double, 6, 1> baseline_ = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::Vector3d omega_prev_ = Eigen::Vector3d::Zero();
  bool have_prev_ = false, episode_ = false;
  int warmup_samples_ = 0, episode_samples_ = 0, streak_ = 0, since_declaration_ = -1;
  RotorSet streak_set_ = 0, episode_declared_ = 0;
  double last_z_ = 0.0;
  Hypothesis best_;
};

}  // namespace hamr::estimation
