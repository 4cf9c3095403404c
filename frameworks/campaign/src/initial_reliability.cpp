#include "hamr/campaign/initial_reliability.hpp"

#include <random>

namespace hamr::campaign {
namespace {

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

}  // namespace

std::vector<double> initial_reliability_sample(std::uint64_t seed, std::uint64_t k, int n, double min, double max) {
  std::mt19937_64 gen(splitmix64(splitmix64(seed) + k));
  std::vector<double> R(static_cast<std::size_t>(n));
  for (double& r : R) {
    const double u = static_cast<double>(gen() >> 11) * 0x1.0p-53;  // [0, 1)
    r = min + (max - min) * u;
  }
  return R;
}

}  // namespace hamr::campaign
