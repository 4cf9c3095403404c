/// Literature cases of the verdict rule (docs/verdict_rule.md), each written
/// four ways (repr, 6 significant digits, turned by a seeded yaw angle, every
/// number moved by up to 8 ulps: symmetric_airframe.hpp) and loaded through
/// the real loader; every writing must give the same results.
///  - Du, Quan, Yang and Cai 2015 (J. Guid. Control Dyn. 38(5)), their
///    hexacopter (m = 1.535 kg, g = 9.8, d = 0.275 m, K = 6.125 N, k_mu =
///    0.1): PNPNPN has ACAI 1.4861 healthy and survives no single failure
///    (ACAI exactly 0 after any one); PPNNPN survives the failure of rotors
///    1-4 and not of rotors 5 and 6.
///  - A quadrotor survives no single failure (three columns: rank 3).
///  - The reference octorotor PPNNPPNN of Salazar et al. 2020 (Table 1, 670
///    rad/s): controllable quadrotors eq. (38), unbounded minimal cut sets
///    eq. (47), rated minimal cut sets (47) plus the eight triples of the
///    orbit of {1,3,8} under its symmetries.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "hamr/controllability/enumeration.hpp"
#include "symmetric_airframe.hpp"

namespace {

using hamr::RotorSet;
using hamr::test::SymmetricLayout;
using hamr::test::Writing;
namespace hc = hamr::controllability;

constexpr Writing kWritings[] = {Writing::Repr, Writing::SixDigits, Writing::Rotated, Writing::Perturbed};

/// Du et al.'s hexacopter with the given spins: K = k_b w^2 = 6.125e-6 * 1000^2 N, m = 1.535 kg
/// (rotor links of 5 g included), rotor 1 on +x, rotor i at -(i-1) 60 deg.
SymmetricLayout du_hexacopter(const std::string& spins) {
  SymmetricLayout L;
  L.name = "du2015_" + spins;
  L.arms = 6;
  L.spins = spins;
  L.arm = 0.275;
  L.yaw_ratio = 0.1;
  L.rotor_mass = 0.005;
  L.body_mass = 1.535 - 6 * 0.005;
  L.k_b = 6.125e-6;
  L.omega_max = 1000.0;
  return L;
}

hamr::Airframe load(const SymmetricLayout& L, Writing w, std::uint64_t seed, double gravity = 9.81) {
  std::mt19937_64 rng(seed);
  const double psi = std::uniform_real_distribution<double>(0.0, 360.0)(rng);
  hamr::LoadOptions options;
  options.gravity = gravity;
  return hamr::load_airframe_from_string(hamr::test::symmetric_urdf(L, w, psi, seed), L.name, options);
}

RotorSet without(int n, int rotor_number) { return hamr::all_rotors(n) & ~(RotorSet{1} << (rotor_number - 1)); }

std::vector<RotorSet> sets(std::initializer_list<std::vector<int>> lists, int n) {
  std::vector<RotorSet> out;
  for (const auto& l : lists) out.push_back(hamr::from_numbers(l, n));
  hamr::sort_lexicographic(out);
  return out;
}

// Du et al. 2015, Section V: the PNPNPN hexacopter has rho = 1.4861 healthy and rho = 0 after the
// failure of any one rotor (uncontrollable although rank(B) = 4).
TEST(VerdictLiterature, Du2015PnpnpnSurvivesNoSingleFailure) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    for (Writing w : kWritings) {
      SCOPED_TRACE(std::string("seed ") + std::to_string(seed) + ", " + to_string(w));
      const hamr::Airframe af = load(du_hexacopter("PNPNPN"), w, seed, 9.8);
      const hc::Assessment healthy = hc::assess(af, hamr::all_rotors(6), hc::ThrustLimit::Rated);
      EXPECT_TRUE(healthy.controllable);
      EXPECT_NEAR(healthy.acai, 1.4861, 1e-4);
      for (int i = 1; i <= 6; ++i) {
        const hc::Assessment a = hc::assess(af, without(6, i), hc::ThrustLimit::Rated);
        EXPECT_FALSE(a.controllable) << "rotor " << i;
        EXPECT_TRUE(a.boundary) << "rotor " << i;
        EXPECT_EQ(a.acai, 0.0) << "rotor " << i;
        EXPECT_EQ(a.rank, 4) << "rotor " << i;
        EXPECT_FALSE(hc::assess(af, without(6, i), hc::ThrustLimit::Unbounded).controllable) << "rotor " << i;
      }
    }
  }
}

// Du et al. 2015, Section V: the PPNNPN hexacopter stays controllable after the failure of rotor
// 1, 2, 3 or 4 and not after that of rotor 5 or 6. The mirror through the axis between rotors 2
// and 3 (1<->4, 2<->3, 5<->6, spins swapped) is a symmetry: the ACAIs of 1 and 4, 2 and 3, 5 and
// 6 agree; every writing gives the same values within epsilon.
TEST(VerdictLiterature, Du2015PpnnpnRotorsFiveAndSixAreFatal) {
  std::vector<double> reference;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    for (Writing w : kWritings) {
      SCOPED_TRACE(std::string("seed ") + std::to_string(seed) + ", " + to_string(w));
      const hamr::Airframe af = load(du_hexacopter("PPNNPN"), w, seed, 9.8);
      const double epsilon = hc::default_band(af).margin;
      std::vector<double> acai;
      for (int i = 1; i <= 6; ++i) {
        const hc::Assessment a = hc::assess(af, without(6, i), hc::ThrustLimit::Rated);
        EXPECT_EQ(a.controllable, i <= 4) << "rotor " << i;
        EXPECT_FALSE(a.boundary) << "rotor " << i;
        if (i <= 4) {
          EXPECT_GT(a.acai, epsilon) << "rotor " << i;
        } else {
          EXPECT_LT(a.acai, -epsilon) << "rotor " << i;
        }
        acai.push_back(a.acai);
      }
      EXPECT_NEAR(acai[0], acai[3], 1e-9);
      EXPECT_NEAR(acai[1], acai[2], 1e-9);
      EXPECT_NEAR(acai[4], acai[5], 1e-9);
      if (reference.empty()) {
        reference = acai;
        std::printf("Du et al. PPNNPN single-failure ACAI [N]: %.4f %.4f %.4f %.4f %.4f %.4f\n", acai[0], acai[1],
                    acai[2], acai[3], acai[4], acai[5]);
      }
      for (int i = 0; i < 6; ++i)
        EXPECT_NEAR(acai[static_cast<std::size_t>(i)], reference[static_cast<std::size_t>(i)], epsilon);
    }
  }
}

// A quadrotor (X or +, any spin arrangement with yaw authority, random dimensions) survives no
// single failure, rated or unbounded: three columns have rank 3.
TEST(VerdictLiterature, QuadrotorSingleFailureIsFatal) {
  for (std::uint64_t seed = 40; seed < 46; ++seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    SymmetricLayout L;
    L.name = "quad";
    L.arms = 4;
    L.spins = "PNPN";
    L.offset_deg = seed % 2 == 0 ? 0.0 : 45.0;
    L.arm = 0.1 + 0.4 * unit(rng);
    L.yaw_ratio = 0.01 + 0.02 * unit(rng);
    L.k_b = (1.5 + 2.0 * unit(rng)) * L.total_mass() * 9.81 / (4 * L.omega_max * L.omega_max);
    for (Writing w : kWritings) {
      SCOPED_TRACE(std::string("seed ") + std::to_string(seed) + ", " + to_string(w));
      const hamr::Airframe af = load(L, w, seed);
      EXPECT_TRUE(hc::assess(af, hamr::all_rotors(4), hc::ThrustLimit::Rated).controllable);
      for (int i = 1; i <= 4; ++i) {
        for (hc::ThrustLimit limit : {hc::ThrustLimit::Rated, hc::ThrustLimit::Unbounded}) {
          const hc::Assessment a = hc::assess(af, without(4, i), limit);
          EXPECT_FALSE(a.controllable) << "rotor " << i;
          EXPECT_EQ(a.rank, 3) << "rotor " << i;
          EXPECT_FALSE(a.boundary) << "rotor " << i;  // G is off the span of the three columns
        }
      }
    }
  }
}

// Salazar et al. 2020, the reference PPNNPPNN octorotor (Table 1: m = 8 kg, l = 0.4 m, k_b =
// 54.2e-6, k_d = 813e-9; 670 rad/s), in every writing.
TEST(VerdictLiterature, ReferenceOctorotorUnchanged) {
  SymmetricLayout L;
  L.name = "octo_ppnnppnn";
  L.arms = 8;
  L.spins = "PPNNPPNN";
  L.arm = 0.4;
  L.yaw_ratio = 813e-9 / 54.2e-6;
  L.rotor_mass = 0.01;
  L.body_mass = 8.0 - 8 * 0.01;
  L.k_b = 54.2e-6;
  L.omega_max = 670.0;
  const std::vector<RotorSet> eq38 = sets({{1, 3, 5, 7}, {2, 4, 6, 8}, {2, 3, 6, 7}, {1, 4, 5, 8}}, 8);
  const std::vector<RotorSet> eq47 = sets({{1, 2}, {3, 4}, {5, 6}, {7, 8}}, 8);
  // The orbit of {1,3,8} under the symmetries of the layout (the quarter turn i -> i+2 and the
  // mirrors, which swap P and N), found on the repr writing.
  std::set<RotorSet> orbit;
  const hamr::Airframe repr = load(L, Writing::Repr, 0);
  for (const auto& p : hamr::test::candidate_permutations(L)) {
    if (hamr::test::is_symmetry(repr, p)) orbit.insert(hamr::test::permuted(hamr::from_numbers({1, 3, 8}, 8), p));
  }
  ASSERT_EQ(orbit.size(), 8u);
  std::vector<RotorSet> rated_cuts(orbit.begin(), orbit.end());
  rated_cuts.insert(rated_cuts.end(), eq47.begin(), eq47.end());
  hamr::sort_lexicographic(rated_cuts);
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    for (Writing w : kWritings) {
      SCOPED_TRACE(std::string("seed ") + std::to_string(seed) + ", " + to_string(w));
      const hamr::Airframe af = load(L, w, seed);
      EXPECT_EQ(hc::controllable_quadrotors(af), eq38);
      const hc::StructureSets unbounded = hc::enumerate_structure(af, hc::ThrustLimit::Unbounded);
      EXPECT_EQ(unbounded.min_cut_sets, eq47);
      const hc::StructureSets rated = hc::enumerate_structure(af, hc::ThrustLimit::Rated);
      EXPECT_EQ(rated.min_cut_sets, rated_cuts);
      // No verdict of the reference is a boundary decision.
      for (bool b : rated.min_cut_set_boundary) EXPECT_FALSE(b);
      for (bool b : unbounded.min_cut_set_boundary) EXPECT_FALSE(b);
      for (int i = 1; i <= 8; ++i) EXPECT_TRUE(hc::assess(af, without(8, i), hc::ThrustLimit::Rated).controllable);
    }
  }
}

}  // namespace
