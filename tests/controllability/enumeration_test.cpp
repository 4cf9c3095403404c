// Minimal path and cut sets of the controllability structure function
// (Salazar et al. 2020, eqs. (38), (47)) and their enumeration against brute force.
#include "hamr/controllability/enumeration.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "hamr/airframe/urdf_loader.hpp"
#include "test_airframes.hpp"

namespace hamr::controllability {
namespace {

std::vector<RotorSet> sets(std::initializer_list<std::vector<int>> lists, int n) {
  std::vector<RotorSet> out;
  for (const auto& l : lists) out.push_back(from_numbers(l, n));
  return out;
}

std::string str(const std::vector<RotorSet>& v) {
  std::string s;
  for (RotorSet x : v) s += to_string(x) + " ";
  return s;
}

// ---------------------------------------------------------------------------
// Salazar et al. 2020, eq. (38): the controllable quadrotor configurations of
// the PPNNPPNN octorotor (Fig. 4) at the rated limit 24.33 N.
TEST(ReferenceOctorotor, ControllableQuadrotorsAreEq38) {
  const Airframe octo = test::reference_octorotor();
  EXPECT_EQ(controllable_quadrotors(octo), sets({{1, 3, 5, 7}, {1, 4, 5, 8}, {2, 3, 6, 7}, {2, 4, 6, 8}}, 8));
}

// Eq. (47): the order-2 minimal cut sets are the pairs of contiguous rotors with
// the same spin; no single failure is a cut (the octorotor survives any one
// failure). At the rated limit there are further cut sets of order 3.
TEST(ReferenceOctorotor, RatedOrderTwoCutSetsAreEq47) {
  const Airframe octo = test::reference_octorotor();
  const StructureSets s = enumerate_structure(octo, ThrustLimit::Rated);
  std::vector<RotorSet> order2;
  for (RotorSet c : s.min_cut_sets) {
    EXPECT_GE(set_size(c), 2) << to_string(c);
    if (set_size(c) == 2) order2.push_back(c);
  }
  EXPECT_EQ(order2, sets({{1, 2}, {3, 4}, {5, 6}, {7, 8}}, 8));
  // Eq. (38) sets are among the minimal path sets.
  for (RotorSet p : controllable_quadrotors(octo)) {
    EXPECT_NE(std::find(s.min_path_sets.begin(), s.min_path_sets.end(), p), s.min_path_sets.end()) << to_string(p);
  }
  // Defining properties: a minimal path set is controllable and loses it
  // without any one of its rotors; the complement of a minimal cut set is not
  // controllable and becomes so when any one cut rotor is restored.
  const RotorSet all = all_rotors(8);
  for (RotorSet p : s.min_path_sets) {
    EXPECT_TRUE(assess(octo, p, ThrustLimit::Rated).controllable) << to_string(p);
    for (int i : indices(p)) {
      EXPECT_FALSE(assess(octo, p & ~(RotorSet{1} << i), ThrustLimit::Rated).controllable) << to_string(p);
    }
  }
  for (RotorSet c : s.min_cut_sets) {
    EXPECT_FALSE(assess(octo, all & ~c, ThrustLimit::Rated).controllable) << to_string(c);
    for (int i : indices(c)) {
      EXPECT_TRUE(assess(octo, (all & ~c) | (RotorSet{1} << i), ThrustLimit::Rated).controllable) << to_string(c);
    }
  }
}

// Eq. (47) is the complete list of minimal cut sets when the rotor thrust has
// no upper limit (the cut sets are then purely structural).
TEST(ReferenceOctorotor, UnboundedMinimalCutSetsAreExactlyEq47) {
  const Airframe octo = test::reference_octorotor();
  const StructureSets s = enumerate_structure(octo, ThrustLimit::Unbounded);
  EXPECT_EQ(s.min_cut_sets, sets({{1, 2}, {3, 4}, {5, 6}, {7, 8}}, 8)) << str(s.min_cut_sets);
}

// The same conclusions from the airframe description file airframes/octo_ppnnppnn.urdf.
TEST(ReferenceOctorotor, FromUrdfFile) {
  const std::string path = std::string(HAMR_SOURCE_DIR) + "/airframes/octo_ppnnppnn.urdf";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not present";
  const Airframe octo = load_airframe(path);
  ASSERT_EQ(octo.rotor_count(), 8);
  EXPECT_EQ(controllable_quadrotors(octo), sets({{1, 3, 5, 7}, {1, 4, 5, 8}, {2, 3, 6, 7}, {2, 4, 6, 8}}, 8));
  EXPECT_EQ(enumerate_structure(octo, ThrustLimit::Unbounded).min_cut_sets, sets({{1, 2}, {3, 4}, {5, 6}, {7, 8}}, 8));
}

// Du et al. 2015: the PNPNPN hexarotor has no redundancy: the only path set is
// all six rotors, every single rotor is a cut set.
TEST(DuHexarotor, PNPNPNEveryRotorIsACutSet) {
  const Airframe hexa = test::du_hexarotor("PNPNPN");
  for (ThrustLimit limit : {ThrustLimit::Rated, ThrustLimit::Unbounded}) {
    const StructureSets s = enumerate_structure(hexa, limit);
    EXPECT_EQ(s.min_path_sets, std::vector<RotorSet>{all_rotors(6)});
    EXPECT_EQ(s.min_cut_sets, sets({{1}, {2}, {3}, {4}, {5}, {6}}, 6));
  }
}

// ---------------------------------------------------------------------------
// Brute force: phi on every subset by assess(); minimal path sets = controllable
// sets with no controllable proper subset; minimal cut sets = sets whose
// complement is uncontrollable with no proper subset of that kind. Checked on
// 6-rotor airframes of different kinds, for both thrust limits.
TEST(Enumeration, AgreesWithBruteForceOnSixRotorAirframes) {
  std::vector<Airframe> frames = {test::du_hexarotor("PNPNPN"), test::du_hexarotor("PPNNPN"),
                                  test::coaxial_multirotor("coax_y6", 3, 2.0),
                                  test::coaxial_multirotor("coax_y6_weak", 3, 1.3)};
  for (unsigned seed = 1; seed <= 6; ++seed) frames.push_back(test::random_airframe(6, seed, 2.0 + 0.3 * seed));
  int nontrivial = 0;
  for (const Airframe& a : frames) {
    const int n = a.rotor_count();
    const RotorSet all = all_rotors(n);
    for (ThrustLimit limit : {ThrustLimit::Rated, ThrustLimit::Unbounded}) {
      std::vector<bool> phi(std::size_t{1} << n);
      for (RotorSet s = 0; s <= all; ++s) phi[s] = assess(a, s, limit).controllable;
      // The structure function is monotone (more rotors, larger attainable set).
      for (RotorSet s = 0; s <= all; ++s) {
        for (int i = 0; i < n; ++i) {
          EXPECT_TRUE(!phi[s] || phi[s | (RotorSet{1} << i)]) << a.name << " " << to_string(s);
        }
      }
      std::vector<RotorSet> paths, cuts;
      for (RotorSet s = 0; s <= all; ++s) {
        bool min_path = phi[s], min_cut = !phi[all & ~s];
        for (RotorSet t = 0; t <= all; ++t) {
          if (t == s || !is_subset(t, s)) continue;
          if (phi[t]) min_path = false;
          if (!phi[all & ~t]) min_cut = false;
        }
        if (min_path) paths.push_back(s);
        if (min_cut) cuts.push_back(s);
      }
      sort_lexicographic(paths);
      sort_lexicographic(cuts);
      const StructureSets e = enumerate_structure(a, limit);
      EXPECT_EQ(e.min_path_sets, paths) << a.name;
      EXPECT_EQ(e.min_cut_sets, cuts) << a.name;
      if (paths.size() > 1) ++nontrivial;
    }
  }
  EXPECT_GT(nontrivial, 4);  // the cases exercise redundant airframes, not only series systems
}

// ---------------------------------------------------------------------------
// Minimal transversals (hitting sets) against brute force on random families.
TEST(MinimalTransversals, AgreeWithBruteForce) {
  std::mt19937 rng(47);
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 3 + trial % 6;
    const RotorSet all = all_rotors(n);
    std::uniform_int_distribution<RotorSet> pick(1, all);
    std::vector<RotorSet> family(1 + trial % 7);
    for (RotorSet& f : family) f = pick(rng);
    std::vector<RotorSet> brute;
    for (RotorSet t = 0; t <= all; ++t) {
      bool hits = true;
      for (RotorSet f : family) hits = hits && (f & t) != 0;
      if (hits) brute.push_back(t);
    }
    brute = minimal_sets(brute);
    sort_lexicographic(brute);
    const std::vector<RotorSet> mt = minimal_transversals(family, n);
    EXPECT_EQ(mt, brute) << "trial " << trial;
    // Berge duality: the transversals of the transversals are the minimal sets.
    std::vector<RotorSet> back = minimal_sets(family);
    sort_lexicographic(back);
    EXPECT_EQ(minimal_transversals(mt, n), back) << "trial " << trial;
  }
}

TEST(MinimalTransversals, EdgeCases) {
  // Nothing to hit: the empty set is the only minimal transversal.
  EXPECT_EQ(minimal_transversals({}, 4), std::vector<RotorSet>{0});
  // The empty set cannot be hit: no transversal.
  EXPECT_TRUE(minimal_transversals({0b11, 0}, 4).empty());
  // Series system of one path set: every element is a cut.
  EXPECT_EQ(minimal_transversals({0b111}, 3), (std::vector<RotorSet>{0b001, 0b010, 0b100}));
  // Output in lexicographic order of the 1-based lists: {1,10} before {2}.
  EXPECT_EQ(minimal_transversals({from_numbers({1, 2}, 10), from_numbers({10, 2}, 10)}, 10), sets({{1, 10}, {2}}, 10));
  EXPECT_THROW(minimal_transversals({0b1}, 32), std::invalid_argument);
  EXPECT_EQ(minimal_transversals({0b1}, 31), std::vector<RotorSet>{0b1});
  EXPECT_THROW(minimal_transversals({0b10000}, 4), std::invalid_argument);
}

TEST(Enumeration, ExhaustiveRejectsMoreThanTwentyRotors) {
  const Airframe big = test::coaxial_multirotor("coax_22", 11, 2.0);
  EXPECT_THROW(enumerate_structure_exhaustive(big, ThrustLimit::Rated, default_band(big)), std::invalid_argument);
  // Quadrotor subsets have no such limit.
  EXPECT_NO_THROW(controllable_quadrotors(big));
}

}  // namespace
}  // namespace hamr::controllability
