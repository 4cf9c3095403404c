#pragma once
// Random multirotor effectiveness matrices for the bounded-allocation tests:
// n rotors with thrust rows 1, arms in [-0.5, 0.5] m and yaw rows +-0.015 m
// (a random spin per rotor), the shape of B_CA (eq. (29) of the paper).

#include <random>

#include "hamr/allocation/generalized_inverse.hpp"

namespace hamr::allocation::test {

inline EffectivenessMatrix random_B(std::mt19937_64& rng, int n) {
  std::uniform_real_distribution<double> pos(-0.5, 0.5);
  std::bernoulli_distribution spin(0.5);
  EffectivenessMatrix B(4, n);
  for (int i = 0; i < n; ++i) B.col(i) << 1.0, pos(rng), pos(rng), spin(rng) ? 0.015 : -0.015;
  return B;
}

}  // namespace hamr::allocation::test
