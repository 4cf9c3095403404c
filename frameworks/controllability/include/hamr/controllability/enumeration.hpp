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

/// The most rotors the enumeration accepts: it visits up to 2^n rotor subsets.
inline constexpr int kMaxEnumeratedRotors = 20;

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
/// band (every verdict by assess(airframe, S, limit, band)), with their
/// boundary flags. Requires airframe.rotor_count() <= kMaxEnumeratedRotors
/// (std::invalid_argument otherwise; the enumeration visits up to 2^n
/// subsets). When the full set is not controllable, there are no path sets
/// and the only cut set is {}.
StructureSets enumerate_structure(const Airframe& airframe, ThrustLimit limit, const VerdictBand& band);

/// The same under the airframe's default band.
StructureSets enumerate_structure(const Airframe& airframe, ThrustLimit limit);

/// The 4-rotor subsets at the rated limit (the paper's quadrotor
/// configurations, eq. (38) for the reference airframe), lexicographic.
struct QuadrotorSets {
  std::vector<RotorSet> controllable;  ///< controllable
  std::vector<RotorSet> boundary;      ///< not controllable by a boundary decision (e.g. rank 3 within the band)
};
QuadrotorSets quadrotor_sets(const Airframe& airframe, const VerdictBand& band);

/// The controllable 4-rotor subsets under the airframe's default band.
std::vector<RotorSet> controllable_quadrotors(const Airframe& airframe);

/// Minimal cut sets = minimal transversals of the minimal path sets: the
/// inclusion-minimal subsets of {0..n-1} meeting every given set, as the
/// minimal solutions of the dual of the family's decision diagram
/// (hamr/bdd/decision_diagram.hpp; no subset enumeration), lexicographic.
/// No sets: {{}}; a set {} in the input: no transversal. Requires 0 <= n <= 20
/// and every set inside {0..n-1} (std::invalid_argument otherwise).
std::vector<RotorSet> minimal_transversals(const std::vector<RotorSet>& sets, int n);

}  // namespace hamr::controllability
