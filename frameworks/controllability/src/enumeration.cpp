// Minimal path and cut sets of the controllability structure function by
// enumeration over rotor subsets (see enumeration.hpp).
#include "hamr/controllability/enumeration.hpp"

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <unordered_set>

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

/// The verdicts of one limit, one per orbit of the symmetry group: the
/// assessment of a set is that of its orbit's least member (symmetry.hpp).
class OrbitVerdicts {
 public:
  OrbitVerdicts(const Airframe& airframe, ThrustLimit limit, const VerdictBand& band, const RotorSymmetry& symmetry)
      : airframe_(airframe), limit_(limit), band_(band), symmetry_(symmetry) {}
  const Assessment& at(RotorSet s) {
    const RotorSet rep = symmetry_.canonical(s);
    auto it = cache_.find(rep);
    if (it == cache_.end()) it = cache_.emplace(rep, assess(airframe_, rep, limit_, band_)).first;
    return it->second;
  }

 private:
  const Airframe& airframe_;
  ThrustLimit limit_;
  VerdictBand band_;
  const RotorSymmetry& symmetry_;
  std::unordered_map<RotorSet, Assessment> cache_;
};

/// minimal_true_sets over orbits, level by level without a table of all
/// 2^n subsets: `below` holds the least members of the orbits of the k-sets
/// that contain no minimal set found so far (for a monotone pred: the false
/// k-sets). A (k+1)-set is a candidate only when every k-subset is in
/// `below`; it is passed to pred (k + 1 >= min_size) once per orbit. The
/// minimal sets are the orbits of the candidates pred accepts. The same sets
/// as minimal_true_sets when pred is invariant under the group.
template <class Pred>
std::vector<RotorSet> minimal_true_sets_by_orbits(int n, int min_size, const RotorSymmetry& symmetry,
                                                  std::size_t max_orbits, Pred&& pred) {
  std::unordered_set<RotorSet> below = {RotorSet{0}};
  std::vector<RotorSet> found;
  std::size_t visited = 0;
  for (int k = 0; k < n && !below.empty(); ++k) {
    std::unordered_set<RotorSet> next, seen;
    for (RotorSet f : below) {
      for (int i = 0; i < n; ++i) {
        if (contains(f, i)) continue;
        const RotorSet c = symmetry.canonical(f | (RotorSet{1} << i));
        if (!seen.insert(c).second) continue;
        bool candidate = true;
        for (RotorSet t = c; t != 0 && candidate; t &= t - 1u) {
          candidate = below.count(symmetry.canonical(c & ~(t & (~t + 1u)))) != 0;
        }
        if (!candidate) continue;
        if (++visited > max_orbits) {
          throw std::length_error("the enumeration of controllable rotor sets would visit more than " +
                                  std::to_string(max_orbits) + " orbits of rotor sets");
        }
        if (k + 1 >= min_size && pred(c)) {
          found.push_back(c);
        } else {
          next.insert(c);
        }
      }
    }
    below = std::move(next);
  }
  std::vector<RotorSet> out;
  for (RotorSet c : found) {
    for (RotorSet s : symmetry.orbit(c)) out.push_back(s);
  }
  sort_lexicographic(out);
  return out;
}

void check_rotor_count(int n, const char* where) {
  if (n < 0 || n > kMaxEnumeratedRotors) {
    throw std::invalid_argument(std::string(where) + ": " + std::to_string(n) +
                                " rotors; subset enumeration accepts at most " + std::to_string(kMaxEnumeratedRotors));
  }
}

}  // namespace

StructureSets enumerate_structure(const Airframe& airframe, ThrustLimit limit, const VerdictBand& band) {
  return enumerate_structure(airframe, limit, band, RotorSymmetry::of(airframe, band));
}

StructureSets enumerate_structure(const Airframe& airframe, ThrustLimit limit, const VerdictBand& band,
                                  const RotorSymmetry& symmetry, std::size_t max_orbits) {
  const int n = airframe.rotor_count();
  if (n < 0 || n > kMaxRotors || symmetry.rotor_count() != n) {
    throw std::invalid_argument("hamr::controllability::enumerate_structure: " + std::to_string(n) +
                                " rotors and a symmetry group of " + std::to_string(symmetry.rotor_count()));
  }
  OrbitVerdicts verdicts(airframe, limit, band, symmetry);
  StructureSets out;
  // Fewer than 4 rotors have rank < 4 and are never controllable.
  out.min_path_sets =
      minimal_true_sets_by_orbits(n, 4, symmetry, max_orbits, [&](RotorSet s) { return verdicts.at(s).controllable; });
  out.min_cut_sets = minimal_transversals(out.min_path_sets, n);
  for (RotorSet p : out.min_path_sets) {
    bool b = false;
    for (RotorSet t = p; t != 0 && !b; t &= t - 1u) b = verdicts.at(p & ~(t & (~t + 1u))).boundary;
    out.min_path_set_boundary.push_back(b);
  }
  const RotorSet all = all_rotors(n);
  for (RotorSet c : out.min_cut_sets) out.min_cut_set_boundary.push_back(verdicts.at(all & ~c).boundary);
  return out;
}

StructureSets enumerate_structure_exhaustive(const Airframe& airframe, ThrustLimit limit, const VerdictBand& band) {
  const int n = airframe.rotor_count();
  check_rotor_count(n, "hamr::controllability::enumerate_structure_exhaustive");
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
  return quadrotor_sets(airframe, band, RotorSymmetry::of(airframe, band));
}

QuadrotorSets quadrotor_sets(const Airframe& airframe, const VerdictBand& band, const RotorSymmetry& symmetry) {
  const int n = airframe.rotor_count();
  if (n > kMaxRotors || symmetry.rotor_count() != n) {
    throw std::invalid_argument("hamr::controllability::quadrotor_sets: " + std::to_string(n) + " rotors; at most " +
                                std::to_string(kMaxRotors) + " are supported");
  }
  OrbitVerdicts verdicts(airframe, ThrustLimit::Rated, band, symmetry);
  QuadrotorSets out;
  for_each_k_subset(n, 4, [&](RotorSet s) {
    const Assessment& a = verdicts.at(s);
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
  if (n < 0 || n > kMaxRotors) {
    throw std::invalid_argument("hamr::controllability::minimal_transversals: " + std::to_string(n) +
                                " rotors; at most " + std::to_string(kMaxRotors));
  }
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
  if (n == 0)
    return std::any_of(sets.begin(), sets.end(), [](RotorSet s) { return s == 0; }) ? std::vector<RotorSet>{}
                                                                                    : std::vector<RotorSet>{0};
  return bdd::diagram_of_path_sets(n, sets).dual().minimal_solutions();
}

}  // namespace hamr::controllability
