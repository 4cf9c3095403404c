#pragma once
/// @file diagram_builder.hpp
/// Building a decision diagram (decision_diagram.hpp) with BuDDy: the only
/// translation unit of hamr that includes BuDDy (src/diagram_builder.cpp).
///
/// BuDDy keeps one process-global node table (bdd_init, not thread-safe).
/// Every build here holds one process-wide mutex from bdd_init to bdd_done,
/// copies the result into a plain node array and shuts BuDDy down again, so
/// no BuDDy state outlives a call and concurrent callers (campaign threads)
/// are serialised; evaluation reads only the exported array.

#include <cstddef>
#include <span>

#include "hamr/bdd/decision_diagram.hpp"
#include "hamr/core/input_limits.hpp"
#include "hamr/core/rotor_set.hpp"

namespace hamr::bdd {

/// The most BuDDy nodes one build may allocate (hamr/core/input_limits.hpp;
/// about 20 bytes each). A build that needs more throws std::length_error.
inline constexpr int kMaxBuildNodes = limits::kMaxDiagramBuildNodes;

/// The diagram of the monotone function "some set of `sets` is contained in
/// the argument", OR over the sets of AND of their rotors (eq. (39) when the
/// sets are path sets), over n rotors, 1 <= n <= kMaxRotors, variable order
/// = rotor index. No sets: the constant 0; an empty set: the constant 1.
/// Throws std::invalid_argument for n outside [1, kMaxRotors] or a set
/// holding a rotor outside 0..n-1, std::length_error beyond kMaxBuildNodes.
DecisionDiagram diagram_of_path_sets(int n, std::span<const RotorSet> sets);

}  // namespace hamr::bdd
