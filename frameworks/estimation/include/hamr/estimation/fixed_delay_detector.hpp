#pragma once
/// @file fixed_delay_detector.hpp
/// The paper's fault detection and diagnosis (Section 7.3): an oracle that
/// reports each fault of the fault injector `delay` seconds after it occurs,
/// with its true effectiveness, and whose diagnosis is final at once
/// (declared = confirmed). Mission key fdd.type: fixed_delay (detection_delay).

#include <vector>

#include "hamr/estimation/rotor_fault_detector.hpp"
#include "hamr/sim/faults.hpp"

namespace hamr::estimation {

class FixedDelayDetector final : public RotorFaultDetector {
 public:
  /// Throws std::invalid_argument when delay is negative or not finite.
  FixedDelayDetector(const sim::FaultInjector& injector, double delay);

  int rotor_count() const override { return injector_.rotor_count(); }
  double delay() const { return delay_; }
  const sim::FaultInjector& injector() const { return injector_; }

  /// Reads only in.t.
  void step(const DetectorInputs& in) override;
  const Diagnosis& diagnosis() const override { return d_; }

  /// Effectiveness the FDD reports at t: the true effectiveness at t - delay
  /// (1 everywhere before the first detection). xi_hat is resized to
  /// rotor_count() (no allocation when it already has that size).
  void reported_effectiveness(double t, Eigen::VectorXd& xi_hat) const;
  /// Rotors with at least one fault reported by t (detection time <= t).
  RotorSet detected(double t) const;
  /// Detection time of faults()[k] (= time + delay); std::out_of_range for bad k.
  double detection_time(std::size_t k) const;
  /// Detection times of all faults, in the order of injector().faults().
  std::vector<double> detection_times() const;

 private:
  sim::FaultInjector injector_;
  double delay_;
  Diagnosis d_;
};

}  // namespace hamr::estimation
