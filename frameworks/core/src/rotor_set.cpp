#include "hamr/core/rotor_set.hpp"

#include <algorithm>
#include <stdexcept>

namespace hamr {

std::vector<int> indices(RotorSet s) {
  std::vector<int> out;
  out.reserve(static_cast<std::size_t>(set_size(s)));
  for (int i = 0; s != 0; ++i, s >>= 1u) {
    if (s & 1u) out.push_back(i);
  }
  return out;
}

std::vector<int> numbers(RotorSet s) {
  std::vector<int> out = indices(s);
  for (int& i : out) ++i;
  return out;
}

RotorSet from_numbers(const std::vector<int>& nums, int n) {
  RotorSet s = 0;
  for (int k : nums) {
    if (k < 1 || k > n) {
      throw std::out_of_range("rotor number " + std::to_string(k) + " outside [1, " + std::to_string(n) + "]");
    }
    s |= RotorSet{1} << (k - 1);
  }
  return s;
}

std::string to_string(RotorSet s) {
  std::string out = "{";
  bool first = true;
  for (int k : numbers(s)) {
    if (!first) out += ",";
    out += std::to_string(k);
    first = false;
  }
  return out + "}";
}

void sort_lexicographic(std::vector<RotorSet>& sets) {
  // numbers(a) < numbers(b) without building the lists: below the lowest
  // rotor where a and b differ the lists agree; the set holding that rotor
  // comes first unless the other list ends there (a prefix comes first).
  std::sort(sets.begin(), sets.end(), [](RotorSet a, RotorSet b) {
    if (a == b) return false;
    const RotorSet d = a ^ b;
    const RotorSet low = d & (~d + 1u);
    const RotorSet at_or_above = ~(low - 1u);
    return (a & low) != 0 ? (b & at_or_above) != 0 : (a & at_or_above) == 0;
  });
}

std::vector<RotorSet> minimal_sets(std::vector<RotorSet> sets) {
  std::sort(sets.begin(), sets.end(),
            [](RotorSet a, RotorSet b) { return set_size(a) < set_size(b) || (set_size(a) == set_size(b) && a < b); });
  sets.erase(std::unique(sets.begin(), sets.end()), sets.end());
  std::vector<RotorSet> out;
  for (RotorSet s : sets) {
    bool dominated = std::any_of(out.begin(), out.end(), [s](RotorSet m) { return is_subset(m, s); });
    if (!dominated) out.push_back(s);
  }
  return out;
}

}  // namespace hamr
