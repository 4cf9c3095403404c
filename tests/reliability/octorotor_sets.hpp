#pragma once
/// @file octorotor_sets.hpp
/// Rotor sets of the reliability tests, written with the paper's 1-based
/// rotor numbers, and the minimal path sets (38) of the PPNNPPNN octorotor.

#include <initializer_list>
#include <vector>

#include "hamr/core/rotor_set.hpp"

namespace hamr::reliability::test {

/// The set of rotors `numbers_1based` of an n-rotor airframe.
inline RotorSet S(std::initializer_list<int> numbers_1based, int n = 8) {
  return from_numbers(std::vector<int>(numbers_1based), n);
}

/// Minimal path sets (38) of the PPNNPPNN octorotor.
inline std::vector<RotorSet> paths38() { return {S({1, 3, 5, 7}), S({2, 4, 6, 8}), S({2, 3, 6, 7}), S({1, 4, 5, 8})}; }

}  // namespace hamr::reliability::test
