#include "hamr/estimation/residual_detector.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace hamr::estimation {

namespace {

/// The 1-D box problem of one rotor: maximise -2 c t - g t^2 over t in [lo, hi].
double best_on_segment(double c, double g, double lo, double hi) {
  return g > 0.0 ? std::clamp(-c / g, lo, hi) : (c < 0.0 ? hi : lo);
}

}  // namespace

void validate(const ResidualDetectorParameters& p, double sample_time) {
  validate_confirmation("residual detector", p.false_alarm_rate, p.confirmation_samples, sample_time);
  for (const auto& [v, name] : {std::pair{p.revision_time, "revision_time"}, std::pair{p.warmup_time, "warmup_time"}}) {
    if (!(std::isfinite(v) && v >= 0.0)) {
      throw std::invalid_argument(std::string("residual detector: ") + name + " must be finite and >= 0");
    }
  }
  if (!(std::isfinite(p.baseline_time_constant) && p.baseline_time_constant > 0.0)) {
    throw std::invalid_argument("residual detector: baseline_time_constant must be finite and > 0");
  }
  if (!(p.min_loss > 0.0 && p.min_loss < 1.0))
    throw std::invalid_argument("residual detector: min_loss must lie in (0, 1)");
}

double onset_threshold(double false_alarm_rate, double sample_time, int rotor_count) {
  if (rotor_count < 1) throw std::invalid_argument("onset_threshold: rotor count must be >= 1");
  const double per_rotor = false_alarm_rate * sample_time / 3600.0 / rotor_count;
  if (!(per_rotor > 0.0 && per_rotor < 0.5)) {
    throw std::invalid_argument("onset_threshold: false-alarm probability per sample outside (0, 1/2)");
  }
  return normal_upper_quantile(per_rotor);
}

ResidualDetector::ResidualDetector(const Airframe& airframe, const ResidualDetectorParameters& p,
                                   const ResidualNoise& noise, double sample_time, const sim::MotorBank* motors)
    : n_(airframe.rotor_count()), T_(sample_time), p_(p), model_(airframe) {
  validate(p, sample_time);
  if (n_ > kMaxRotors) throw std::invalid_argument("residual detector: too many rotors");
  if (!(std::isfinite(noise.accelerometer) && noise.accelerometer > 0.0 && std::isfinite(noise.gyroscope) &&
        noise.gyroscope > 0.0)) {
    throw std::invalid_argument("residual detector: the sensor noise levels must be finite and > 0");
  }
  h_ = onset_threshold(p.false_alarm_rate, T_, n_);
  if (motors) {
    if (motors->rotor_count() != n_) throw std::invalid_argument("residual detector: motor model of another airframe");
    motors_.emplace(*motors);
  }
  // Sigma^{-1/2}: force (m sigma_a)^{-1} I; torque, Sigma_tau = 2 (sigma_g / T)^2 J J^T with J
  // symmetric positive definite, so Sigma_tau^{-1/2} = T / (sqrt(2) sigma_g) J^{-1}.
  whitening_.setZero();
  whitening_.topLeftCorner<3, 3>() = Eigen::Matrix3d::Identity() / (model_.mass() * noise.accelerometer);
  whitening_.bottomRightCorner<3, 3>() = (T_ / (std::sqrt(2.0) * noise.gyroscope)) * model_.inertia_inverse();
  W_whitened_ = whitening_ * model_.wrench();
  columns_ = Eigen::Matrix<double, 6, Eigen::Dynamic>::Zero(6, n_);
  momentum_ = Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, n_);
  d_.effectiveness = Eigen::VectorXd::Ones(n_);
  xi0_ = Eigen::VectorXd::Ones(n_);
  ones_ = Eigen::VectorXd::Ones(n_);
  u_bar_ = Eigen::VectorXd::Zero(n_);
  scale_ = Eigen::VectorXd::Zero(n_);
  q_ = Eigen::VectorXd::Zero(n_);
  G_ = Eigen::MatrixXd::Zero(n_, n_);
  c_ = Eigen::VectorXd::Zero(n_);
}

ResidualDetector::Hypothesis ResidualDetector::isolate(const Eigen::Ref<const Eigen::MatrixXd>& G,
                                                       const Eigen::Ref<const Eigen::VectorXd>& c, RotorSet candidates,
                                                       double pair_margin, double min_loss) {
  const int n = static_cast<int>(c.size());
  Hypothesis single, pair;
  for (int i = 0; i < n; ++i) {
    if (!contains(candidates, i) || !(G(i, i) > 0.0)) continue;
    const double t = best_on_segment(c(i), G(i, i), 0.0, 1.0);
    const double explained = -2.0 * c(i) * t - G(i, i) * t * t;
    if (t >= min_loss && explained > single.explained) {
      single.rotors = RotorSet{1} << i;
      single.theta[0] = t;
      single.explained = explained;
    }
  }
  for (int i = 0; i < n; ++i) {
    if (!contains(candidates, i) || !(G(i, i) > 0.0)) continue;
    for (int j = i + 1; j < n; ++j) {
      if (!contains(candidates, j) || !(G(j, j) > 0.0)) continue;
      // maximise -2 c^T t - t^T G2 t over [0, 1]^2: the interior solution, else the best edge point.
      const double gii = G(i, i), gjj = G(j, j), gij = G(i, j), ci = c(i), cj = c(j);
      const auto value = [&](double a, double b) {
        return -2.0 * (ci * a + cj * b) - (gii * a * a + 2.0 * gij * a * b + gjj * b * b);
      };
      double best_a = 0.0, best_b = 0.0, best_v = -std::numeric_limits<double>::infinity();
      const auto consider = [&](double a, double b) {
        const double v = value(a, b);
        if (v > best_v) {
          best_v = v;
          best_a = a;
          best_b = b;
        }
      };
      const double det = gii * gjj - gij * gij;
      bool interior = false;
      if (det > 1e-12 * gii * gjj) {
        const double a = (-ci * gjj + cj * gij) / det, b = (-cj * gii + ci * gij) / det;
        if (a >= 0.0 && a <= 1.0 && b >= 0.0 && b <= 1.0) {
          consider(a, b);
          interior = true;
        }
      }
      if (!interior) {
        for (const double a : {0.0, 1.0}) consider(a, best_on_segment(cj + gij * a, gjj, 0.0, 1.0));
        for (const double b : {0.0, 1.0}) consider(best_on_segment(ci + gij * b, gii, 0.0, 1.0), b);
      }
      if (best_a >= min_loss && best_b >= min_loss && best_v > pair.explained) {
        pair.rotors = (RotorSet{1} << i) | (RotorSet{1} << j);
        pair.theta[0] = best_a;
        pair.theta[1] = best_b;
        pair.explained = best_v;
      }
    }
  }
  if (pair.rotors && pair.explained - single.explained > pair_margin) return pair;
  return single;
}

void ResidualDetector::start_episode() {
  episode_ = true;
  episode_samples_ = 0;
  streak_ = 0;
  streak_set_ = 0;
  episode_declared_ = 0;
  since_declaration_ = -1;
  G_.setZero();
  c_.setZero();
}

void ResidualDetector::end_episode(bool confirm) {
  episode_ = false;
  if (confirm) {
    xi0_ = d_.effectiveness;
    d_.confirmed |= episode_declared_;
  } else {
    d_.effectiveness = xi0_;
  }
  d_.declared = 0;
  for (int i = 0; i < n_; ++i) {
    if (d_.effectiveness(i) < 1.0) d_.declared |= RotorSet{1} << i;
  }
}

void ResidualDetector::declare(const Hypothesis& h, double t) {
  d_.effectiveness = xi0_;
  int k = 0;
  for (int i = 0; i < n_; ++i) {
    if (!contains(h.rotors, i)) continue;
    const double theta = h.theta[k++];
    d_.effectiveness(i) = theta >= 1.0 - p_.min_loss ? 0.0 : xi0_(i) * (1.0 - theta);
  }
  d_.declared = 0;
  for (int i = 0; i < n_; ++i) {
    if (d_.effectiveness(i) < 1.0) d_.declared |= RotorSet{1} << i;
  }
  if (!d_.first_declaration) d_.first_declaration = t;
}

void ResidualDetector::step(double t, const Eigen::Vector3d& omega, const Eigen::Vector3d& f,
                            const Eigen::Ref<const Eigen::VectorXd>& commanded) {
  if (commanded.size() != n_) throw std::invalid_argument("residual detector: command of the wrong size");
  if (!omega.allFinite() || !f.allFinite() || !commanded.allFinite()) {
    throw std::invalid_argument("residual detector: non-finite measurement or command");
  }
  if (!have_prev_) {
    omega_prev_ = omega;
    have_prev_ = true;
    return;
  }
  // Mean thrust of the last interval, as the motor model delivers the commands.
  if (motors_) {
    motors_->command(commanded);
    motors_->mean_thrust(T_, ones_, u_bar_);
    motors_->finish(T_);
  } else {
    for (int i = 0; i < n_; ++i) u_bar_(i) = std::clamp(commanded(i), 0.0, model_.u_max()(i));
  }
  // Measured wrench (1), (5) averaged over the interval, minus the predicted one
  // (thrusts xi0 u_bar, their rotors' momentum h_r).
  const Eigen::Vector3d w = 0.5 * (omega_prev_ + omega);
  Eigen::Vector3d h_r = Eigen::Vector3d::Zero();
  for (int i = 0; i < n_; ++i) {
    scale_(i) = xi0_(i) * u_bar_(i);
    momentum_.col(i) =
        (model_.J_p()(i) * model_.spin_sign()(i) * std::sqrt(scale_(i) / model_.k_b()(i))) * model_.axes().col(i);
    h_r += momentum_.col(i);
  }
  Eigen::Matrix<double, 6, 1> r;
  r.head<3>() = model_.mass() * f;
  r.tail<3>() = model_.inertia() * ((omega - omega_prev_) / T_) + w.cross(model_.inertia() * w + h_r);
  for (int i = 0; i < n_; ++i) r.noalias() -= model_.wrench().col(i) * scale_(i);
  omega_prev_ = omega;

  if (t < p_.warmup_time) {
    // Warm-up: the baseline is the running mean of the residual.
    ++warmup_samples_;
    baseline_ += (r - baseline_) / static_cast<double>(warmup_samples_);
    return;
  }
  // Whitened loss columns a~_i: the wrench rotor i stops producing when lost,
  // its thrust and (linear in theta, exact at 0 and 1) its share w x h_i of the
  // gyroscopic term.
  const Eigen::Matrix<double, 6, 1> white = whitening_ * (r - baseline_);
  last_z_ = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < n_; ++i) {
    columns_.col(i) = W_whitened_.col(i) * scale_(i);
    columns_.col(i).tail<3>().noalias() -= whitening_.bottomRightCorner<3, 3>() * w.cross(momentum_.col(i));
    q_(i) = columns_.col(i).dot(white);
    const double norm = columns_.col(i).norm();
    if (scale_(i) > 0.0 && norm > 0.0) last_z_ = std::max(last_z_, -q_(i) / norm);
  }
  if (!episode_) {
    if (!(last_z_ > h_)) {
      baseline_ += (T_ / p_.baseline_time_constant) * (r - baseline_);
      return;
    }
    start_episode();
  }
  // Episode: grow the sums, isolate, confirm, revise.
  ++episode_samples_;
  c_ += q_;
  G_.noalias() += columns_.transpose() * columns_;
  RotorSet candidates = 0;
  for (int i = 0; i < n_; ++i) {
    if (xi0_(i) > 0.0) candidates |= RotorSet{1} << i;
  }
  const double h2 = h_ * h_;
  best_ = isolate(G_, c_, candidates, h2, p_.min_loss);
  if (best_.rotors && best_.explained >= h2) {
    streak_ = best_.rotors == streak_set_ ? streak_ + 1 : 1;
    streak_set_ = best_.rotors;
  } else {
    streak_ = 0;
    streak_set_ = 0;
  }
  if (streak_ >= p_.confirmation_samples) {
    if (since_declaration_ < 0) since_declaration_ = 0;  // the revision window starts at the first declaration
    episode_declared_ = best_.rotors;
    declare(best_, t);  // a new or revised diagnosis, or the refined estimate of the declared one
  }
  if (since_declaration_ >= 0) {
    if (since_declaration_ * T_ >= p_.revision_time - 1e-9 * T_) {
      end_episode(true);
      return;
    }
    ++since_declaration_;
  } else if (episode_samples_ > 2 * p_.confirmation_samples + 2) {
    end_episode(false);
  }
}

}  // namespace hamr::estimation
