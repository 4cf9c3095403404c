// Minimal path and cut sets of the controllability structure function by
// enumeration over rotor subsets (see enumeration.hpp).
#include "hamr/controllability/enumeration.hpp"

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "hamr/bdd/diagram_builder.hpp"

namespace hamr::controllability {

namespace {

/// Calls f(s) for every k-subset s of {0, ..., n-1} (Gosper's hack), n <= 31.
template <class F>
void for_each_k_subset(int n, int k, F&& f) {
  if (k < 0 || k > n) return;
  if (k == 0) {
    f(RotorSet{0});
    return;
  }
  const std::uint64_t limit = std::uint64_t{1} << n;
  std::uint64_t s = (std::uint64_t{1} << k) - 1u;
  while (s < limit) {
    f(static_cast<RotorSet>(s));
    const std::uint64_t c = s & (~s + 1u);
    const std::uint64_t r = s + c;
    s = (((r ^ s) >> 2u) / c) | r;
  }
}

/// The inclusion-minimal sets s of {0..n-1} with pred(s), for a monotone pred
/// (s true => every superset true). Subsets are visited by increasing size;
/// up[s] records "s contains a minimal set found so far", obtained from the
/// one-smaller subsets, so such s are never passed to pred. Sets smaller than
/// min_size are known to be false and are not passed to pred either.
template <class Pred>
std::vector<RotorSet> minimal_true_sets(int n, int min_size, Pred&& pred) {
  std::vector<std::uint8_t> up(std::size_t{1} << n, 0);
  std::vector<RotorSet> out;
  for (int k = 0; k <= n; ++k) {
    for_each_k_subset(n, k, [&](RotorSet s) {
      for (RotorSet t = s; t != 0; t &= t - 1u) {
        if (up[s ^ (t & (~t + 1u))]) {
          up[s] = 1;
          return;
        }
      }
      if (k >= min_size && pred(s)) {
        up[s] = 1;
        out.push_back(s);
      }
    });
  }
  sort_lexicographic(out);
  return out;
}

void check_rotor_count(int n, const char* where) {
  if (n < 0 || n > kMaxEnumeratedRotors) {
    throw std::invalid_argument(std::string(where) + ": " + std::to_string(n) +
                                " rotors; subset enumeration accepts at most " +
                                std::to_string(kMaxEnumeratedRotors));
  }
}

}  // namespace

StructureSets enumerate_structure(const Airframe& airframe, ThrustLimit limit, const VerdictBand& band) {
  const int n = airframe.rotor_count();
  check_rotor_count(n, "hamr::controllability::enumerate_structure");
  StructureSets out;
  const auto boundary = [&](RotorSet s) { return assess(airframe, s, limit, band).boundary; };
  // Fewer than 4 rotors have rank < 4 and are never controllable.
  out.min_path_sets =
      minimal_true_sets(n, 4, [&](RotorSet s) { return assess(airframe, s, limit, band).controllable; });
  out.min_cut_sets = minimal_transversals(out.min_path_sets, n);
  for (RotorSet p : out.min_path_sets) {
    bool b = false;
    for (RotorSet t = p; t != 0 && !b; t &= t - 1u) b = boundary(p & ~(t & (~t + 1u)));
    out.min_path_set_boundary.push_back(b);
  }
  const RotorSet all = all_rotors(n);
  for (RotorSet c : out.min_cut_sets) out.min_cut_set_boundary.push_back(boundary(all & ~c));
  return out;
}

StructureSets enumerate_structure(const Airframe& airframe, ThrustLimit limit) {
  return enumerate_structure(airframe, limit, default_band(airframe));
}

QuadrotorSets quadrotor_sets(const Airframe& airframe, const VerdictBand& band) {
  const int n = airframe.rotor_count();
  if (n > kMaxRotors) {
    throw std::invalid_argument("hamr::controllability::quadrotor_sets: " + std::to_string(n) +
                                " rotors; at most " + std::to_string(kMaxRotors) + " are supported");
  }
  QuadrotorSets out;
  for_each_k_subset(n, 4, [&](RotorSet s) {
    const Assessment a = assess(airframe, s, ThrustLimit::Rated, band);
    if (a.controllable) out.controllable.push_back(s);
    if (a.boundary) out.boundary.push_back(s);
  });
  sort_lexicographic(out.controllable);
  sort_lexicographic(out.boundary);
  return out;
}

std::vector<RotorSet> controllable_quadrotors(const Airframe& airframe) {
  return quadrotor_sets(airframe, default_band(airframe)).controllable;
}

std::vector<RotorSet> minimal_transversals(const std::vector<RotorSet>& sets, int n) {
  check_rotor_count(n, "hamr::controllability::minimal_transversals");
  const RotorSet all = all_rotors(n);
  for (RotorSet s : sets) {
    if (!is_subset(s, all)) {
      throw std::invalid_argument("hamr::controllability::minimal_transversals: set " + to_string(s) +
                                  " is not a subset of the " + std::to_string(n) + " rotors");
    }
  }
  // The minimal transversals of a family are the minimal solutions of the
  // dual of "contains a set of the family" (hamr::bdd: the diagram of the
  // family, children and terminals exchanged).
  if (n == 0) return std::any_of(sets.begin(), sets.end(), [](RotorSet s) { return s == 0; })
                          ? std::vector<RotorSet>{}
                          : std::vector<RotorSet>{0};
  return bdd::diagram_of_path_sets(n, sets).dual().minimal_solutions();
}

}  // namespace hamr::controllability
