#pragma once
/// @file rotor_fault_detector.hpp
/// The fault detection and diagnosis of the loop (Section 7.3's FDD) as one
/// interface with one class per method, in the shape of PX4's
/// ControlAllocation (an interface, ControlAllocationPseudoInverse,
/// ControlAllocationSequentialDesaturation, ...):
///  - FixedDelayDetector (fixed_delay_detector.hpp): the paper's oracle,
///    each fault of the injector reported a fixed delay later with its
///    effectiveness (mission key fdd.type: fixed_delay);
///  - ResidualDetector (residual_detector.hpp): the residual of the
///    measured wrench against the compiled wrench map (fdd.type: residual);
///  - RpmDetector (rpm_detector.hpp): the ESC speed telemetry against the
///    commanded speeds (fdd.type: rpm).
/// At every inner sample t_k the loop calls step() with the signals of the
/// sample, then reads diagnosis(): xi_hat for the allocator's Xi (28), the
/// declared rotors, the confirmed ones (prognostics' R_i = 0) and the time
/// of the first declaration.

#include <Eigen/Core>

#include "hamr/estimation/diagnosis.hpp"
#include "hamr/sim/sensors.hpp"

namespace hamr::estimation {

/// What a detector may read at the sample t_k. A real detector reads only
/// the flight computer's signals (never the plant's truth); the oracle reads
/// its own copy of the fault injector and only the time from here.
struct DetectorInputs {
  double t = 0.0;                                 ///< t_k [s]
  const sim::Measurement* measurement = nullptr;  ///< the sensors at t_k (gyroscope, accelerometer)
  const Eigen::VectorXd* esc_speed = nullptr;     ///< ESC speed telemetry at t_k [rad/s] (rpm only)
  const Eigen::VectorXd* commanded = nullptr;     ///< thrust commands u_{k-1} held over the last interval [N]
};

class RotorFaultDetector {
 public:
  virtual ~RotorFaultDetector() = default;
  virtual int rotor_count() const = 0;
  /// Sample t_k (t non-decreasing from call to call). No heap allocation.
  virtual void step(const DetectorInputs& in) = 0;
  /// What the detector believes after the last step().
  virtual const Diagnosis& diagnosis() const = 0;
};

}  // namespace hamr::estimation
