#include "hamr/estimation/fixed_delay_detector.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace hamr::estimation {

FixedDelayDetector::FixedDelayDetector(const sim::FaultInjector& injector, double delay)
    : injector_(injector), delay_(delay) {
  if (!(std::isfinite(delay) && delay >= 0.0)) {
    throw std::invalid_argument("FixedDelayDetector: detection delay must be finite and >= 0");
  }
  d_.effectiveness = Eigen::VectorXd::Ones(injector_.rotor_count());
}

void FixedDelayDetector::step(const DetectorInputs& in) {
  const RotorSet now = detected(in.t);
  if (now && !d_.first_declaration) d_.first_declaration = in.t;
  d_.declared = now;
  d_.confirmed = now;
  reported_effectiveness(in.t, d_.effectiveness);
}

void FixedDelayDetector::reported_effectiveness(double t, Eigen::VectorXd& xi_hat) const {
  xi_hat.resize(rotor_count());
  xi_hat.setOnes();
  for (const sim::RotorFault& f : injector_.faults()) {
    if (!(f.time + delay_ <= t)) break;
    xi_hat(f.rotor) = f.effectiveness;
  }
}

RotorSet FixedDelayDetector::detected(double t) const {
  RotorSet s = 0;
  for (const sim::RotorFault& f : injector_.faults()) {
    if (!(f.time + delay_ <= t)) break;
    s |= RotorSet{1} << f.rotor;
  }
  return s;
}

double FixedDelayDetector::detection_time(std::size_t k) const {
  if (k >= injector_.faults().size()) {
    throw std::out_of_range("FixedDelayDetector::detection_time: fault " + std::to_string(k) + " does not exist");
  }
  return injector_.faults()[k].time + delay_;
}

std::vector<double> FixedDelayDetector::detection_times() const {
  std::vector<double> t;
  t.reserve(injector_.faults().size());
  for (const sim::RotorFault& f : injector_.faults()) t.push_back(f.time + delay_);
  return t;
}

}  // namespace hamr::estimation
