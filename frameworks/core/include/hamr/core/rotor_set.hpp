#pragma once
/// @file rotor_set.hpp
/// A set of rotors as a bit mask: bit i is rotor index i (0-based), i.e. rotor
/// number i + 1 in the paper's and the reports' 1-based numbering.

#include <bit>
#include <cstdint>
#include <string>
#include <vector>

namespace hamr {

/// Bit i set <=> rotor index i (rotor number i + 1) belongs to the set.
using RotorSet = std::uint32_t;

/// The largest rotor count any hamr algorithm accepts (one bit per rotor).
inline constexpr int kMaxRotors = 31;

/// The set {0, ..., n-1} of all n rotors.
constexpr RotorSet all_rotors(int n) { return n >= 32 ? ~RotorSet{0} : (RotorSet{1} << n) - 1u; }

/// Number of rotors in the set.
constexpr int set_size(RotorSet s) { return std::popcount(s); }

/// True when rotor index i is in s.
constexpr bool contains(RotorSet s, int i) { return (s >> i) & 1u; }

/// True when a is a subset of b.
constexpr bool is_subset(RotorSet a, RotorSet b) { return (a & ~b) == 0; }

/// Rotor indices (0-based) of the set, ascending.
std::vector<int> indices(RotorSet s);

/// Rotor numbers (1-based) of the set, ascending.
std::vector<int> numbers(RotorSet s);

/// Set from 1-based rotor numbers; throws std::out_of_range on numbers outside [1, n].
RotorSet from_numbers(const std::vector<int>& numbers, int n);

/// "{1,3,5,7}" with 1-based numbers.
std::string to_string(RotorSet s);

/// Sorts sets lexicographically by their ascending 1-based rotor lists
/// (the order the reports use).
void sort_lexicographic(std::vector<RotorSet>& sets);

/// Keeps only the inclusion-minimal sets (removes duplicates and supersets).
std::vector<RotorSet> minimal_sets(std::vector<RotorSet> sets);

}  // namespace hamr
