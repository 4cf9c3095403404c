#include "hamr/campaign/fault_sets.hpp"

#include <stdexcept>
#include <string>

namespace hamr::campaign {

std::uint64_t binomial(int n, int k) {
  if (k < 0 || k > n) return 0;
  std::uint64_t c = 1;
  for (int j = 1; j <= k; ++j) c = c * static_cast<std::uint64_t>(n - k + j) / static_cast<std::uint64_t>(j);
  return c;
}

std::vector<RotorSet> subsets_of_size(int n, int size) {
  if (n < 1 || n > kMaxRotors || size < 1 || size > n) {
    throw std::invalid_argument("subsets_of_size: need 1 <= size <= n <= " + std::to_string(kMaxRotors));
  }
  std::vector<RotorSet> out;
  out.reserve(static_cast<std::size_t>(binomial(n, size)));
  std::vector<int> idx(static_cast<std::size_t>(size));
  for (int j = 0; j < size; ++j) idx[static_cast<std::size_t>(j)] = j;
  for (;;) {
    RotorSet s = 0;
    for (int i : idx) s |= RotorSet{1} << i;
    out.push_back(s);
    // Next combination in lexicographic order: bump the last index that can move.
    int j = size - 1;
    while (j >= 0 && idx[static_cast<std::size_t>(j)] == n - size + j) --j;
    if (j < 0) break;
    ++idx[static_cast<std::size_t>(j)];
    for (int l = j + 1; l < size; ++l) idx[static_cast<std::size_t>(l)] = idx[static_cast<std::size_t>(l - 1)] + 1;
  }
  return out;
}

}  // namespace hamr::campaign
