// The symmetry group of an airframe's controllability (symmetry.hpp) and the
// enumeration over orbits (enumerate_structure) against today's exhaustive
// enumeration (enumerate_structure_exhaustive): the same minimal path and cut
// sets, boundary flags and quadrotor verdicts on every airframe the tests
// have: the files of airframes/, the large airframes of issue 25
// (tests/data/large_airframes), and the airframes built in code
// (tests/support/test_airframes.hpp).
#include "hamr/controllability/symmetry.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "hamr/airframe/urdf_loader.hpp"
#include "hamr/controllability/enumeration.hpp"
#include "test_airframes.hpp"

namespace hamr::controllability {
namespace {

RotorSet permuted(RotorSet s, const std::vector<int>& perm) {
  RotorSet out = 0;
  for (int k = 0; k < static_cast<int>(perm.size()); ++k) {
    if (contains(s, k)) out |= RotorSet{1} << perm[static_cast<std::size_t>(k)];
  }
  return out;
}

// A flat ring of n alternating rotors: the rotations by two arms (n/2) and
// the reflections through the mid-lines between neighbours (n/2, they
// exchange the spins) are symmetries of the data; every permutation found
// keeps every verdict, and image() is the permutation applied to a set.
TEST(RotorSymmetry, AlternatingRingHasItsDihedralGroup) {
  for (int n : {4, 6, 8, 12}) {
    std::string spins;
    for (int k = 0; k < n; ++k) spins += k % 2 == 0 ? 'P' : 'N';
    const Airframe ring = test::planar_multirotor("ring", spins, 2.0, 9.81, 0.3, 0.016, 2.5 * 2.0 * 9.81 / n);
    const VerdictBand band = default_band(ring);
    const RotorSymmetry sym = RotorSymmetry::of(ring, band);
    EXPECT_GE(sym.order(), static_cast<std::size_t>(n)) << n;
    // Rotation by two arms: rotor k -> k + 2.
    std::vector<int> turn(static_cast<std::size_t>(n));
    for (int k = 0; k < n; ++k) turn[static_cast<std::size_t>(k)] = (k + 2) % n;
    bool has_turn = false;
    for (const auto& p : sym.permutations()) has_turn = has_turn || p == turn;
    EXPECT_TRUE(has_turn) << n;
    std::mt19937 rng(static_cast<unsigned>(n));
    std::uniform_int_distribution<RotorSet> any(0, all_rotors(n));
    for (std::size_t g = 0; g < sym.order(); ++g) {
      for (int draw = 0; draw < 20; ++draw) {
        const RotorSet s = any(rng);
        const RotorSet t = permuted(s, sym.permutations()[g]);
        ASSERT_EQ(sym.image(g, s), t);
        EXPECT_EQ(sym.canonical(s), sym.canonical(t));
        for (ThrustLimit limit : {ThrustLimit::Rated, ThrustLimit::Unbounded}) {
          const Assessment a = assess(ring, s, limit, band), b = assess(ring, t, limit, band);
          EXPECT_EQ(a.controllable, b.controllable) << to_string(s) << " -> " << to_string(t);
          EXPECT_EQ(a.boundary, b.boundary) << to_string(s) << " -> " << to_string(t);
        }
      }
    }
  }
}

// The exact rule (zero band) uses no symmetry; nor does an airframe without one.
TEST(RotorSymmetry, TrivialWithoutBandOrSymmetry) {
  const Airframe octo = test::reference_octorotor();
  EXPECT_EQ(RotorSymmetry::of(octo, VerdictBand::exact()).order(), 1u);
  EXPECT_GT(RotorSymmetry::of(octo, default_band(octo)).order(), 1u);
  const Airframe lopsided = test::random_airframe(6, 3, 2.5);
  EXPECT_EQ(RotorSymmetry::of(lopsided, default_band(lopsided)).order(), 1u);
  const RotorSymmetry trivial(5);
  EXPECT_EQ(trivial.canonical(0b10110), 0b10110u);
  EXPECT_EQ(trivial.orbit(0b101), std::vector<RotorSet>{0b101});
}

std::vector<Airframe> every_test_airframe() {
  std::vector<Airframe> out;
  for (const char* dir : {"/airframes", "/tests/data/large_airframes"}) {
    for (const auto& e : std::filesystem::directory_iterator(std::string(HAMR_SOURCE_DIR) + dir)) {
      if (e.path().extension() == ".urdf") out.push_back(load_airframe(e.path().string()));
    }
  }
  out.push_back(test::reference_octorotor());
  out.push_back(test::reference_octorotor(9.81));  // thrust limit m g / 8: the quadrotors fail
  for (const char* spins : {"PNPNPN", "PPNNPN"}) out.push_back(test::du_hexarotor(spins));
  out.push_back(test::quadrotor_x());
  out.push_back(test::coaxial_x8(2.0));
  out.push_back(test::coaxial_multirotor("coax_y6", 3, 2.0));
  out.push_back(test::coaxial_multirotor("coax_y6_weak", 3, 1.3));
  for (unsigned seed = 1; seed <= 6; ++seed) out.push_back(test::random_airframe(6, seed, 2.0 + 0.3 * seed));
  return out;
}

void expect_same(const StructureSets& a, const StructureSets& b, const std::string& what) {
  EXPECT_EQ(a.min_path_sets, b.min_path_sets) << what;
  EXPECT_EQ(a.min_cut_sets, b.min_cut_sets) << what;
  EXPECT_EQ(a.min_path_set_boundary, b.min_path_set_boundary) << what;
  EXPECT_EQ(a.min_cut_set_boundary, b.min_cut_set_boundary) << what;
}

// The enumeration over orbits gives today's sets, flags and quadrotor verdicts,
// under the default band and (up to 12 rotors, to keep the test short) under
// a wider one (--margin ten times the default).
TEST(EnumerationOverOrbits, SameSetsAsTheExhaustiveEnumeration) {
  int symmetric = 0;
  for (const Airframe& a : every_test_airframe()) {
    const VerdictBand base = default_band(a);
    std::vector<VerdictBand> bands = {base};
    if (a.rotor_count() <= 12) bands.push_back(band_with_margin(a, 10.0 * base.margin));
    for (const VerdictBand& band : bands) {
      const RotorSymmetry sym = RotorSymmetry::of(a, band);
      if (sym.order() > 1) ++symmetric;
      const std::string what =
          a.name + " (group of " + std::to_string(sym.order()) + ", margin " + std::to_string(band.margin) + ")";
      for (ThrustLimit limit : {ThrustLimit::Rated, ThrustLimit::Unbounded}) {
        expect_same(enumerate_structure(a, limit, band, sym), enumerate_structure_exhaustive(a, limit, band),
                    what + (limit == ThrustLimit::Rated ? " rated" : " unbounded"));
      }
      const QuadrotorSets q = quadrotor_sets(a, band, sym),
                          q1 = quadrotor_sets(a, band, RotorSymmetry(a.rotor_count()));
      EXPECT_EQ(q.controllable, q1.controllable) << what;
      EXPECT_EQ(q.boundary, q1.boundary) << what;
    }
  }
  EXPECT_GE(symmetric, 20);  // the comparison exercises the orbits, not only the trivial group
}

}  // namespace
}  // namespace hamr::controllability
