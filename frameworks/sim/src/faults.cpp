#include "hamr/sim/faults.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace hamr::sim {

FaultInjector::FaultInjector(int rotor_count, std::vector<RotorFault> faults)
    : n_(rotor_count), faults_(std::move(faults)) {
  if (n_ < 1 || n_ > kMaxRotors) {
    throw std::invalid_argument("FaultInjector: rotor count " + std::to_string(n_) + " outside [1, " +
                                std::to_string(kMaxRotors) + "]");
  }
  for (std::size_t k = 0; k < faults_.size(); ++k) {
    const RotorFault& f = faults_[k];
    const std::string where = "FaultInjector: fault " + std::to_string(k + 1) + ": ";
    if (f.rotor < 0 || f.rotor >= n_) {
      throw std::invalid_argument(where + "rotor index " + std::to_string(f.rotor) + " outside [0, " +
                                  std::to_string(n_ - 1) + "] (0-based)");
    }
    if (!(std::isfinite(f.time) && f.time >= 0.0)) {
      throw std::invalid_argument(where + "time must be finite and >= 0");
    }
    if (!(std::isfinite(f.effectiveness) && f.effectiveness >= 0.0 && f.effectiveness <= 1.0)) {
      throw std::invalid_argument(where + "effectiveness must lie in [0, 1]");
    }
  }
  std::stable_sort(faults_.begin(), faults_.end(),
                   [](const RotorFault& a, const RotorFault& b) { return a.time < b.time; });
  for (std::size_t k = 1; k < faults_.size(); ++k) {
    for (std::size_t j = 0; j < k; ++j) {
      if (faults_[j].rotor == faults_[k].rotor && faults_[j].time == faults_[k].time) {
        throw std::invalid_argument("FaultInjector: two faults on rotor " + std::to_string(faults_[k].rotor + 1) +
                                    " at the same time");
      }
    }
  }
}

void FaultInjector::true_effectiveness(double t, Eigen::VectorXd& xi) const {
  xi.resize(n_);
  xi.setOnes();
  // Sorted by time: later faults overwrite earlier ones on the same rotor.
  for (const RotorFault& f : faults_) {
    if (!(f.time <= t)) break;
    xi(f.rotor) = f.effectiveness;
  }
}

void FaultInjector::speed_factor(double t, Eigen::VectorXd& f) const {
  f.resize(n_);
  f.setOnes();
  for (const RotorFault& r : faults_) {
    if (!(r.time <= t)) break;
    f(r.rotor) = r.kind == FaultKind::Motor ? std::sqrt(r.effectiveness) : 1.0;
  }
}

RotorSet FaultInjector::faulty(double t) const {
  RotorSet s = 0;
  for (const RotorFault& f : faults_) {
    if (!(f.time <= t)) break;
    s |= RotorSet{1} << f.rotor;
  }
  return s;
}

}  // namespace hamr::sim
