#pragma once
/// @file enumeration.hpp
/// Enumeration over rotor subsets of the controllability structure function
/// phi(S) = [the rotors S alone keep the hover point controllable]. phi is
/// monotone (adding a rotor can only enlarge the attainable set), which prunes
/// the enumeration: a set containing a known minimal path set is controllable.

#include <vector>

#include "hamr/controllability/acai.hpp"

namespace hamr::controllability {

struct StructureSets {
  std::vector<RotorSet> min_path_sets;  ///< minimal controllable rotor sets, lexicographic
  std::vector<RotorSet> min_cut_sets;   ///< minimal sets whose loss makes the rest uncontrollable
};

/// All minimal path and cut sets of phi for the given thrust limit.
/// Requires airframe.rotor_count() <= 20.
StructureSets enumerate_structure(const Airframe& airframe, ThrustLimit limit);

/// The controllable 4-rotor subsets at the rated limit (the paper's quadrotor
/// configurations, eq. (38) for the reference airframe), lexicographic.
std::vector<RotorSet> controllable_quadrotors(const Airframe& airframe);

/// Minimal cut sets = minimal transversals of the minimal path sets.
std::vector<RotorSet> minimal_transversals(const std::vector<RotorSet>& sets, int n);

}  // namespace hamr::controllability
