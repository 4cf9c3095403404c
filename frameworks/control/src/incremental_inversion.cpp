#include "hamr/control/incremental_inversion.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <stdexcept>

#include "hamr/core/rotor_set.hpp"

namespace hamr::control {

IncrementalInversion::IncrementalInversion(const IncrementalInversionParameters& p, int rotors) : p_(p) {
  if (!std::isfinite(p.mass) || !(p.mass > 0.0)) {
    throw std::invalid_argument("IncrementalInversion: mass must be positive and finite");
  }
  if (!p.inertia.allFinite() || !p.inertia.isApprox(p.inertia.transpose(), 1e-12) ||
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(p.inertia, Eigen::EigenvaluesOnly).eigenvalues().minCoeff() <=
          0.0) {
    throw std::invalid_argument("IncrementalInversion: inertia must be symmetric positive definite");
  }
  if (!std::isfinite(p.sample_time) || !(p.sample_time > 0.0)) {
    throw std::invalid_argument("IncrementalInversion: sample time must be positive and finite");
  }
  if (rotors < 1 || rotors > kMaxRotors) {
    throw std::invalid_argument("IncrementalInversion: rotor count must lie in [1, kMaxRotors]");
  }
  if (!std::isfinite(p.filter_cutoff) || p.filter_cutoff < 0.0) {
    throw std::invalid_argument("IncrementalInversion: filter cutoff must be 0 or positive");
  }
  if (p.filter_cutoff > 0.0) filter_.emplace(4 + rotors, p.filter_cutoff, p.sample_time);  // checks f_c < Nyquist
  M_(0, 0) = p.mass;
  M_.bottomRightCorner<3, 3>() = p.inertia;
  channels_ = Eigen::VectorXd::Zero(4 + rotors);
  u0_f_ = Eigen::VectorXd::Zero(rotors);
}

void IncrementalInversion::start(const Eigen::Vector3d& omega0) {
  if (!omega0.allFinite()) throw std::invalid_argument("IncrementalInversion::start: non-finite body rate");
  omega_prev_ = omega0;
  if (filter_) filter_->reset();
  y_f_.setZero();
  u0_f_.setZero();
  started_ = true;
  ready_ = false;
}

void IncrementalInversion::measure(const Eigen::Vector3d& omega, const Eigen::Vector3d& specific_force,
                                   const Eigen::Ref<const Eigen::VectorXd>& u_mean) {
  if (!started_) throw std::invalid_argument("IncrementalInversion::measure: called before start()");
  if (u_mean.size() != u0_f_.size())
    throw std::invalid_argument("IncrementalInversion::measure: thrusts size mismatch");
  if (!omega.allFinite() || !specific_force.allFinite() || !u_mean.allFinite()) {
    throw std::invalid_argument("IncrementalInversion::measure: non-finite input");
  }
  const int n = rotor_count();
  channels_(0) = specific_force.z();                                 // (INDI-1), thrust row
  channels_.segment<3>(1) = (omega - omega_prev_) / p_.sample_time;  // (INDI-1), torque rows
  channels_.tail(n) = u_mean;                                        // (INDI-2)
  if (filter_) filter_->step(channels_, channels_);                  // (INDI-3), one filter for both
  y_f_ = channels_.head<4>();
  u0_f_ = channels_.tail(n);
  omega_prev_ = omega;
  ready_ = true;
}

Eigen::Vector4d IncrementalInversion::wrench_deficit(const Eigen::Ref<const EffectivenessMatrix>& B_model) const {
  if (B_model.cols() != u0_f_.size()) throw std::invalid_argument("IncrementalInversion: B_model has the wrong size");
  if (!B_model.allFinite()) throw std::invalid_argument("IncrementalInversion: non-finite B_model");
  Eigen::Vector4d d = Eigen::Vector4d::Zero();
  if (!ready_) return d;
  for (Eigen::Index i = 0; i < u0_f_.size(); ++i) d += B_model.col(i) * u0_f_(i);  // B_model u0_f
  d -= M_ * y_f_;                                                                  // (INDI-5)
  for (int j = 0; j < 4; ++j) {
    if (!p_.rows[static_cast<std::size_t>(j)]) d(j) = 0.0;
  }
  return d;
}

Eigen::Vector4d IncrementalInversion::command(const Eigen::Vector4d& nu,
                                              const Eigen::Ref<const EffectivenessMatrix>& B_model) const {
  if (!nu.allFinite()) throw std::invalid_argument("IncrementalInversion::command: non-finite demand");
  return M_ * nu + wrench_deficit(B_model);  // (INDI-4) = M nu + d_hat on the incremental rows
}

}  // namespace hamr::control
