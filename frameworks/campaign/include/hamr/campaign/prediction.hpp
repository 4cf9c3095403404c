#pragma once
/// @file prediction.hpp
/// The compiler's prediction for a fault set of a campaign: are the
/// remaining rotors controllable at the rated thrust limit (rank 4 and ACAI
/// of Du et al. 2015 > epsilon, hamr::controllability::assess under the
/// compiled airframe's band: the verdict rule of docs/verdict_rule.md)? For
/// the reference octorotor a double failure is predicted uncontrollable
/// exactly when it contains a minimal cut set of eq. (47) (paper Section 5.1).

#include "hamr/compiler/compiled_airframe.hpp"
#include "hamr/core/rotor_set.hpp"

namespace hamr::campaign {

/// The compiler's verdict on a fault set (controllability::Assessment at ThrustLimit::Rated).
struct Prediction {
  bool controllable = false;  ///< rank 4 and hover point strictly inside the attainable set
  double acai = 0.0;          ///< > epsilon iff controllable; exactly 0 on the boundary
  int rank = 0;               ///< rank of the effective columns of B_str
  bool exact = false;         ///< exact (rational) arithmetic decided
  bool operator==(const Prediction&) const = default;
};

/// Prediction for the rotors `failed` left with effectiveness e in [0, 1):
/// e = 0 removes them (assess the complement); e > 0 keeps them with the
/// thrust range [0, e u_max]. Throws std::invalid_argument for e outside [0, 1).
Prediction predict(const CompiledAirframe& ca, RotorSet failed, double effectiveness);

}  // namespace hamr::campaign
