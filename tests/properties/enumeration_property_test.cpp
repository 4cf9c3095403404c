/// Property test: enumerate_structure() against brute force on random small
/// airframes (n = 4..7 rotors, random_airframe.hpp).
///
/// Brute force: phi(S) = assess(S).controllable for all 2^n subsets S. The
/// minimal path sets are the inclusion-minimal S with phi(S) = 1; the minimal
/// cut sets are the inclusion-minimal C with phi(complement of C) = 0 (the
/// definition in enumeration.hpp, eqs. (38)/(47) of the paper for the
/// reference octorotor), and, independently, the minimal transversals of the
/// brute-force path sets, computed here over all 2^n subsets. For a monotone
/// phi the two cut-set definitions agree; the test also checks monotonicity
/// of the brute-force phi (adding a rotor never loses controllability), which
/// the pruned enumeration relies on.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "hamr/controllability/enumeration.hpp"
#include "random_airframe.hpp"

namespace {

using hamr::RotorSet;
namespace hc = hamr::controllability;

std::string list(const std::vector<RotorSet>& sets) {
  std::string s;
  for (RotorSet x : sets) s += hamr::to_string(x) + " ";
  return s;
}

/// Inclusion-minimal members of {S subset of {0..n-1} : pred(S)}.
template <class Pred>
std::vector<RotorSet> minimal_by_brute_force(int n, Pred pred) {
  std::vector<RotorSet> hits;
  for (RotorSet s = 0; s <= hamr::all_rotors(n); ++s) {
    if (pred(s)) hits.push_back(s);
  }
  std::vector<RotorSet> minimal;
  for (RotorSet s : hits) {
    bool is_min = true;
    for (RotorSet t : hits) {
      if (t != s && hamr::is_subset(t, s)) {
        is_min = false;
        break;
      }
    }
    if (is_min) minimal.push_back(s);
  }
  hamr::sort_lexicographic(minimal);
  return minimal;
}

TEST(EnumerationProperty, PathAndCutSetsMatchBruteForce_Eq38_47) {
  int nontrivial = 0;
  for (std::uint64_t seed = 2000; seed < 2150; ++seed) {
    const int n = hamr::test::random_rotor_count(seed, 4, 7);
    // Wider thrust margins than the allocation test so that rotor losses are
    // survivable and the structure sets are non-trivial.
    const hamr::Airframe af = hamr::test::random_property_airframe(n, seed, {1.5, 4.0});
    for (hc::ThrustLimit limit : {hc::ThrustLimit::Rated, hc::ThrustLimit::Unbounded}) {
      SCOPED_TRACE("seed " + std::to_string(seed) + " n " + std::to_string(n) +
                   (limit == hc::ThrustLimit::Rated ? " rated" : " unbounded"));
      std::vector<char> phi(std::size_t{1} << n);
      for (RotorSet s = 0; s <= hamr::all_rotors(n); ++s) phi[s] = hc::assess(af, s, limit).controllable;
      // Monotonicity of phi.
      for (RotorSet s = 0; s <= hamr::all_rotors(n); ++s) {
        for (int i = 0; i < n; ++i) {
          if (phi[s] && !hamr::contains(s, i)) {
            EXPECT_TRUE(phi[s | (RotorSet{1} << i)]) << hamr::to_string(s) << " + rotor " << i + 1;
          }
        }
      }
      const std::vector<RotorSet> paths = minimal_by_brute_force(n, [&](RotorSet s) { return phi[s] != 0; });
      const RotorSet all = hamr::all_rotors(n);
      const std::vector<RotorSet> cuts_by_phi =
          minimal_by_brute_force(n, [&](RotorSet c) { return phi[all & ~c] == 0; });
      const std::vector<RotorSet> cuts_by_transversal = minimal_by_brute_force(n, [&](RotorSet c) {
        for (RotorSet p : paths) {
          if ((p & c) == 0) return false;
        }
        return true;
      });
      EXPECT_EQ(cuts_by_phi, cuts_by_transversal)
          << "phi: " << list(cuts_by_phi) << " transversal: " << list(cuts_by_transversal);

      const hc::StructureSets e = hc::enumerate_structure(af, limit);
      EXPECT_EQ(e.min_path_sets, paths) << "enumerated: " << list(e.min_path_sets) << " brute: " << list(paths);
      EXPECT_EQ(e.min_cut_sets, cuts_by_phi)
          << "enumerated: " << list(e.min_cut_sets) << " brute: " << list(cuts_by_phi);
      EXPECT_EQ(hc::minimal_transversals(paths, n), cuts_by_transversal);
      if (!paths.empty() && paths.front() != all) ++nontrivial;
    }
  }
  std::printf("non-trivial structure sets: %d\n", nontrivial);
  // Not vacuous: many cases where some rotor can be lost.
  EXPECT_GE(nontrivial, 20);
}

}  // namespace
