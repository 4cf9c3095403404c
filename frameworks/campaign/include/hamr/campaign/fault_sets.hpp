#pragma once
/// @file fault_sets.hpp
/// The fault sets of a given size a campaign enumerates, in the reports' order.

#include <cstdint>
#include <vector>

#include "hamr/core/rotor_set.hpp"

namespace hamr::campaign {

/// Every subset of the n rotors with `size` elements, in the reports'
/// lexicographic order of their ascending rotor lists ({1,2} < {1,3} < ... < {7,8}).
/// Requires 1 <= size <= n <= kMaxRotors (std::invalid_argument).
std::vector<RotorSet> subsets_of_size(int n, int size);

/// Binomial coefficient C(n, k) (0 for k outside [0, n]).
std::uint64_t binomial(int n, int k);

}  // namespace hamr::campaign
