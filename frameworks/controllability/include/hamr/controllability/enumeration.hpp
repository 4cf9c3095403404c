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
/// reference octorotor). All lists are sorted lexicographically by their
/// 1-based rotor lists (hamr::sort_lexicographic).
///
/// Two enumerations give the same sets:
///  - enumerate_structure: level by level from the smallest candidates, a
///    (k+1)-set being a candidate only when each of its k-subsets is
///    uncontrollable (so no superset of a path set, nothing monotonicity
///    decides, is visited), one verdict per orbit of the airframe's symmetry
///    group (symmetry.hpp), no table of all subsets; its cost is the number
///    of orbits of uncontrollable sets, at most kMaxEnumeratedOrbits;
///  - enumerate_structure_exhaustive: every subset by increasing size with a
///    2^n table, supersets of a set found never evaluated (n <= 20): the
///    reference the first is tested against (tests/controllability).
/// The minimal cut sets are the minimal transversals of the path sets (the
/// dual of their decision diagram, hamr/bdd/decision_diagram.hpp).

#include <cstddef>
#include <vector>

#include "hamr/controllability/acai.hpp"
#include "hamr/controllability/symmetry.hpp"
#include "hamr/core/input_limits.hpp"

namespace hamr::controllability {

/// The most rotors enumerate_structure_exhaustive accepts: it visits up to 2^n rotor subsets.
inline constexpr int kMaxEnumeratedRotors = 20;

/// The most orbits of rotor sets enumerate_structure visits by default
/// (hamr/core/input_limits.hpp): beyond it, std::length_error.
inline constexpr std::size_t kMaxEnumeratedOrbits = limits::kMaxEnumeratedOrbits;

struct StructureSets {
  std::vector<RotorSet> min_path_sets;  ///< minimal controllable rotor sets, lexicographic
  std::vector<RotorSet> min_cut_sets;   ///< minimal sets whose loss makes the rest uncontrollable
  /// Per minimal path set P: its minimality rests on a boundary decision (some
  /// P \ {i} is on the boundary, Assessment::boundary).
  std::vector<bool> min_path_set_boundary;
  /// Per minimal cut set C: the rotors left after losing C are on the boundary.
  std::vector<bool> min_cut_set_boundary;
};

/// All minimal path and cut sets of phi for the given thrust limit under the
/// band (every verdict by assess(airframe, S, limit, band), one per orbit of
/// `symmetry`, by default RotorSymmetry::of(airframe, band)), with their
/// boundary flags. When the full set is not controllable, there are no path
/// sets and the only cut set is {}. Throws std::length_error when it would
/// visit more than max_orbits orbits.
StructureSets enumerate_structure(const Airframe& airframe, ThrustLimit limit, const VerdictBand& band);
StructureSets enumerate_structure(const Airframe& airframe, ThrustLimit limit, const VerdictBand& band,
                                  const RotorSymmetry& symmetry, std::size_t max_orbits = kMaxEnumeratedOrbits);

/// The same sets by the exhaustive enumeration (every subset, no symmetry).
/// Requires airframe.rotor_count() <= kMaxEnumeratedRotors (std::invalid_argument otherwise).
StructureSets enumerate_structure_exhaustive(const Airframe& airframe, ThrustLimit limit, const VerdictBand& band);

/// The same under the airframe's default band.
StructureSets enumerate_structure(const Airframe& airframe, ThrustLimit limit);

/// The 4-rotor subsets at the rated limit (the paper's quadrotor
/// configurations, eq. (38) for the reference airframe), lexicographic.
struct QuadrotorSets {
  std::vector<RotorSet> controllable;  ///< controllable
  std::vector<RotorSet> boundary;      ///< not controllable by a boundary decision (e.g. rank 3 within the band)
};
/// One verdict per orbit of `symmetry` (by default RotorSymmetry::of(airframe, band)).
QuadrotorSets quadrotor_sets(const Airframe& airframe, const VerdictBand& band);
QuadrotorSets quadrotor_sets(const Airframe& airframe, const VerdictBand& band, const RotorSymmetry& symmetry);

/// The controllable 4-rotor subsets under the airframe's default band.
std::vector<RotorSet> controllable_quadrotors(const Airframe& airframe);

/// Minimal cut sets = minimal transversals of the minimal path sets: the
/// inclusion-minimal subsets of {0..n-1} meeting every given set, as the
/// minimal solutions of the dual of the family's decision diagram
/// (hamr/bdd/decision_diagram.hpp; no subset enumeration), lexicographic.
/// No sets: {{}}; a set {} in the input: no transversal. Requires 0 <= n <= 31
/// and every set inside {0..n-1} (std::invalid_argument otherwise).
std::vector<RotorSet> minimal_transversals(const std::vector<RotorSet>& sets, int n);

}  // namespace hamr::controllability
