#pragma once
/// @file enumeration.hpp
/// Enumeration over rotor subsets of the controllability structure function
/// phi(S) = [the rotors S alone keep the hover point controllable]. phi is
/// monotone (adding a rotor can only enlarge the attainable set), which prunes
/// the enumeration: a set containing a known minimal path set is controllable.
///
/// Minimal path sets are the minimal sets S with phi(S) = 1; minimal cut sets
/// the minimal sets C whose complement has phi = 0, i.e. the minimal transversals of
/// the minimal path sets (Salazar et al. 2020, eqs. (38) and (47) for the
/// reference octorotor). Subsets are visited by increasing size; supersets of a
/// set already found are never evaluated. All lists are sorted
/// lexicographically by their 1-based rotor lists (hamr::sort_lexicographic).

#include <vector>

#include "hamr/controllability/acai.hpp"

namespace hamr::controllability {

struct StructureSets {
  std::vector<RotorSet> min_path_sets;  ///< minimal controllable rotor sets, lexicographic
  std::vector<RotorSet> min_cut_sets;   ///< minimal sets whose loss makes the rest uncontrollable
};

/// All minimal path and cut sets of phi for the given thrust limit.
/// Requires airframe.rotor_count() <= 20 (std::invalid_argument otherwise;
/// the enumeration visits up to 2^n subsets). When the full set is not
/// controllable, there are no path sets and the only cut set is {}.
StructureSets enumerate_structure(const Airframe& airframe, ThrustLimit limit);

/// The controllable 4-rotor subsets at the rated limit (the paper's quadrotor
/// configurations, eq. (38) for the reference airframe), lexicographic.
std::vector<RotorSet> controllable_quadrotors(const Airframe& airframe);

/// Minimal cut sets = minimal transversals of the minimal path sets: the
/// inclusion-minimal subsets of {0..n-1} meeting every given set, by
/// enumeration over subsets of increasing size with superset pruning.
/// No sets: {{}}; a set {} in the input: no transversal. Requires 0 <= n <= 20
/// and every set inside {0..n-1} (std::invalid_argument otherwise).
std::vector<RotorSet> minimal_transversals(const std::vector<RotorSet>& sets, int n);

}  // namespace hamr::controllability
