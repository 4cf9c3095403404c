#include "hamr/estimation/rpm_detector.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "hamr/sim/esc_telemetry.hpp"

namespace hamr::estimation {

void validate(const RpmDetectorParameters& p, double sample_time) {
  validate_confirmation("rpm detector", p.false_alarm_rate, p.confirmation_samples, sample_time);
  if (!(std::isfinite(p.revision_time) && p.revision_time >= 0.0)) {
    throw std::invalid_argument("rpm detector: revision_time must be finite and >= 0");
  }
  if (!(p.min_speed > 0.0 && p.min_speed < 1.0))
    throw std::invalid_argument("rpm detector: min_speed must lie in (0, 1)");
}

double rpm_threshold(const RpmDetectorParameters& p, double sample_time, int rotor_count) {
  if (rotor_count < 1) throw std::invalid_argument("rpm_threshold: rotor count must be >= 1");
  validate(p, sample_time);
  const double run = p.false_alarm_rate * sample_time / 3600.0 / rotor_count;  // Q(h)^M
  return normal_upper_quantile(std::pow(run, 1.0 / p.confirmation_samples));
}

RpmDetector::RpmDetector(const Airframe& airframe, const RpmDetectorParameters& p, const RpmNoise& noise,
                         double sample_time, const sim::MotorBank* motors)
    : n_(airframe.rotor_count()), T_(sample_time), revision_(p.revision_time), M_(p.confirmation_samples) {
  validate(p, sample_time);
  if (n_ < 1 || n_ > kMaxRotors) throw std::invalid_argument("rpm detector: rotor count outside [1, kMaxRotors]");
  if (!(noise.relative_sigma > 0.0 && noise.relative_sigma < 0.5) || noise.pole_pairs < 0) {
    throw std::invalid_argument("rpm detector: relative_sigma must lie in (0, 0.5) and pole_pairs be >= 0");
  }
  if (motors) {
    if (motors->rotor_count() != n_) throw std::invalid_argument("rpm detector: motor model of another airframe");
    motors_.emplace(*motors);
  }
  k_b_.resize(n_);
  u_max_.resize(n_);
  min_speed_.resize(n_);
  double omega_max = 0.0;
  for (int i = 0; i < n_; ++i) {
    const Rotor& r = airframe.rotors[static_cast<std::size_t>(i)];
    if (!(r.k_b > 0.0 && r.u_max > 0.0 && r.max_rot_velocity > 0.0)) {
      throw std::invalid_argument("rpm detector: rotor " + std::to_string(i + 1) +
                                  ": k_b, u_max and max_rot_velocity must be > 0");
    }
    k_b_(i) = r.k_b;
    u_max_(i) = r.u_max;
    min_speed_(i) = p.min_speed * r.max_rot_velocity;
    omega_max = std::max(omega_max, r.max_rot_velocity);
  }
  const double delta = noise.pole_pairs > 0 ? sim::relative_resolution(omega_max, noise.pole_pairs) : 0.0;
  const double h = rpm_threshold(p, T_, n_);
  rho_ = (1.0 - delta) * (1.0 - h * noise.relative_sigma);
  if (!(rho_ > 0.0)) throw std::invalid_argument("rpm detector: the noise leaves no ratio threshold above 0");
  d_.effectiveness = Eigen::VectorXd::Ones(n_);
  ratio_ = Eigen::VectorXd::Ones(n_);
  expected_ = Eigen::VectorXd::Zero(n_);
  sum_ = Eigen::VectorXd::Zero(n_);
  declared_at_ = Eigen::VectorXd::Zero(n_);
  count_ = Eigen::VectorXi::Zero(n_);
}

void RpmDetector::step(double t, const Eigen::Ref<const Eigen::VectorXd>& measured_speed,
                       const Eigen::Ref<const Eigen::VectorXd>& commanded) {
  if (measured_speed.size() != n_ || commanded.size() != n_) {
    throw std::invalid_argument("rpm detector: " + std::to_string(n_) + " rotors expected");
  }
  if (!started_) {
    started_ = true;
    return;
  }
  if (motors_) {
    motors_->command(commanded);
    for (int i = 0; i < n_; ++i) expected_(i) = motors_->speed_at(i, T_);
    motors_->finish(T_);
  } else {
    for (int i = 0; i < n_; ++i) expected_(i) = std::sqrt(std::clamp(commanded(i), 0.0, u_max_(i)) / k_b_(i));
  }
  for (int i = 0; i < n_; ++i) {
    const RotorSet bit = RotorSet{1} << i;
    ratio_(i) = 1.0;
    if (d_.confirmed & bit) continue;
    if (!(expected_(i) >= min_speed_(i)) || !std::isfinite(measured_speed(i))) {
      if (!(d_.declared & bit)) {  // the run of suspect samples is broken
        sum_(i) = 0.0;
        count_(i) = 0;
      }
      continue;
    }
    const double r = std::max(0.0, measured_speed(i)) / expected_(i);
    ratio_(i) = r;
    if (d_.declared & bit) {
      sum_(i) += r;
      ++count_(i);
    } else if (r < rho_) {
      sum_(i) += r;
      if (++count_(i) >= M_) {
        d_.declared |= bit;
        declared_at_(i) = t;
        if (!d_.first_declaration) d_.first_declaration = t;
      }
    } else {
      sum_(i) = 0.0;
      count_(i) = 0;
    }
    if (d_.declared & bit) {
      const double mean = sum_(i) / count_(i);
      d_.effectiveness(i) = std::clamp(mean * mean, 0.0, 1.0);
    }
  }
  for (int i = 0; i < n_; ++i) {
    const RotorSet bit = RotorSet{1} << i;
    if ((d_.declared & bit) && !(d_.confirmed & bit) && t - declared_at_(i) >= revision_ - 1e-9) d_.confirmed |= bit;
  }
}

}  // namespace hamr::estimation
