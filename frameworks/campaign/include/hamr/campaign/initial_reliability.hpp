#pragma once
/// @file initial_reliability.hpp
/// The random initial reliabilities R^0 of a campaign's samples
/// (random_initial_reliability): reproducible from the seed alone.

#include <cstdint>
#include <vector>

namespace hamr::campaign {

/// R^0 of sample k: R_i = min + (max - min) u_i, i = 1..n, with u_i in [0, 1)
/// the top 53 bits of successive outputs of std::mt19937_64 seeded with
/// splitmix64(splitmix64(seed) + k). The generator's output sequence is fixed
/// by the C++ standard, so the draw depends only on (seed, k, n, min, max):
/// not on the platform, the thread count or the other samples.
std::vector<double> initial_reliability_sample(std::uint64_t seed, std::uint64_t k, int n, double min, double max);

}  // namespace hamr::campaign
