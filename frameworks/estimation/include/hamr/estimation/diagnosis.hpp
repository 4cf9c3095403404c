#pragma once
/// @file diagnosis.hpp
/// What a rotor-fault detector reports (residual_detector.hpp,
/// rpm_detector.hpp) and the Gaussian tail quantile their thresholds are
/// derived from.

#include <Eigen/Core>
#include <optional>

#include "hamr/core/rotor_set.hpp"

namespace hamr::estimation {

/// What the detector believes after a sample.
struct Diagnosis {
  Eigen::VectorXd effectiveness;            ///< xi_hat per rotor, in [0, 1]
  RotorSet declared = 0;                    ///< rotors with xi_hat < 1 (reported to the allocator)
  RotorSet confirmed = 0;                   ///< rotors whose diagnosis is final
  std::optional<double> first_declaration;  ///< time of the first declaration [s]
};

/// Q^{-1}(p): the z with P(N(0,1) > z) = p, for p in (0, 1/2].
double normal_upper_quantile(double p);

/// The checks every detector's parameters share: sample_time finite and > 0,
/// false_alarm_rate [per hour] > 0 and below 1800 / sample_time,
/// confirmation_samples in [1, 100]. Throws std::invalid_argument whose text
/// starts with `detector` ("residual detector: ...").
void validate_confirmation(const char* detector, double false_alarm_rate, int confirmation_samples, double sample_time);

}  // namespace hamr::estimation
