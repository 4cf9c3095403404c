/// Property test of the verdict rule (docs/verdict_rule.md): verdicts belong
/// to the airframe, not to the rounding of its file.
///
/// Symmetric airframes (symmetric_airframe.hpp) with seeded random dimensions:
/// regular n-gons (n = 4, 6, 8 with every spin pattern that has a symmetry,
/// n = 12 with a seeded sample of them), coaxial X8 and Y6 (every pattern of
/// opposite spins per arm that has a symmetry) and alternately tilted
/// hexarotors. Each is written four ways (full repr decimals, 6 significant
/// digits, turned by a random yaw angle, every number moved by up to 8 ulps)
/// and loaded through the real loader. For every rotor subset, rated and
/// unbounded, the verdict (controllable, boundary) must
///  - be invariant under every symmetry permutation of the airframe (an
///    isometry of the virtual-control space fixing G maps one attainable set
///    onto the other), and
///  - be identical across the four writings;
/// and the ACAI of a controllable set may move between writings by at most
/// epsilon (the premise of the band's derivation, verdict_band.hpp), and the
/// verdicts are monotone (adding a rotor never loses controllability). Thrust
/// limits include u_max = m g / 4 exactly, where the balanced quadrotors are
/// on the boundary. The seed of every airframe is printed on failure.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "hamr/controllability/acai.hpp"
#include "symmetric_airframe.hpp"

namespace {

using hamr::RotorSet;
using hamr::test::SymmetricLayout;
using hamr::test::Writing;
namespace hc = hamr::controllability;

/// Verdict bits of one subset: rated controllable, rated boundary, unbounded controllable, unbounded boundary.
struct VerdictTable {
  std::vector<std::uint8_t> bits;
  std::vector<double> acai;  ///< rated
  double margin = 0.0;
};

VerdictTable verdicts(const hamr::Airframe& af) {
  const int n = af.rotor_count();
  const hc::VerdictBand band = hc::default_band(af);
  VerdictTable t;
  t.margin = band.margin;
  t.bits.resize(std::size_t{1} << n);
  t.acai.resize(std::size_t{1} << n);
  for (RotorSet s = 0; s <= hamr::all_rotors(n); ++s) {
    const hc::Assessment r = hc::assess(af, s, hc::ThrustLimit::Rated, band);
    const hc::Assessment u = hc::assess(af, s, hc::ThrustLimit::Unbounded, band);
    t.bits[s] = static_cast<std::uint8_t>((r.controllable ? 1 : 0) | (r.boundary ? 2 : 0) | (u.controllable ? 4 : 0) |
                                          (u.boundary ? 8 : 0));
    t.acai[s] = r.acai;
  }
  return t;
}

std::string bits_text(std::uint8_t b) {
  return std::string("rated ") +
         ((b & 1)   ? "controllable"
          : (b & 2) ? "boundary"
                    : "uncontrollable") +
         ", unbounded " +
         ((b & 4)   ? "controllable"
          : (b & 8) ? "boundary"
                    : "uncontrollable");
}

/// What the checks saw, over all airframes.
struct Stats {
  int airframes = 0;
  long long verdicts = 0;
  long long boundary = 0;         ///< boundary decisions (rated or unbounded) in the repr writing
  long long controllable = 0;     ///< rated controllable sets
  int nontrivial_symmetries = 0;  ///< over all airframes
  double max_acai_shift = 0.0;    ///< max |ACAI_w - ACAI_repr| / epsilon over controllable sets
  double min_clear_acai = 1e300;  ///< min |ACAI| / epsilon over decided sets (not boundary)
};

/// Every check of the file comment on one layout.
void check_layout(const SymmetricLayout& L, std::uint64_t seed, Stats& st) {
  SCOPED_TRACE("seed " + std::to_string(seed) + " layout " + L.name + " spins " + L.spins);
  std::mt19937_64 rng(seed);
  const double psi = std::uniform_real_distribution<double>(0.0, 360.0)(rng);
  const Writing writings[] = {Writing::Repr, Writing::SixDigits, Writing::Rotated, Writing::Perturbed};
  std::vector<hamr::Airframe> frames;
  std::vector<VerdictTable> tables;
  for (Writing w : writings) {
    frames.push_back(hamr::test::load_symmetric(L, w, psi, seed ^ 0x5bd1e995u));
    tables.push_back(verdicts(frames.back()));
  }
  const hamr::Airframe& ref = frames[0];
  const VerdictTable& t0 = tables[0];
  const int n = ref.rotor_count();
  std::vector<std::vector<int>> symmetries;
  for (const auto& p : hamr::test::candidate_permutations(L)) {
    if (hamr::test::is_symmetry(ref, p)) symmetries.push_back(p);
  }
  ASSERT_GE(symmetries.size(), 2u) << "the layout must have a symmetry besides the identity";
  st.nontrivial_symmetries += static_cast<int>(symmetries.size()) - 1;
  ++st.airframes;

  int failures = 0;
  for (RotorSet s = 0; s <= hamr::all_rotors(n) && failures < 5; ++s) {
    ++st.verdicts;
    st.boundary += (t0.bits[s] & 2) ? 1 : 0;
    st.boundary += (t0.bits[s] & 8) ? 1 : 0;
    st.controllable += (t0.bits[s] & 1) ? 1 : 0;
    if (!(t0.bits[s] & 2) && hamr::set_size(s) >= 4) {
      st.min_clear_acai = std::min(st.min_clear_acai, std::abs(t0.acai[s]) / t0.margin);
    }
    // phi is monotone (a rotor more never loses controllability), which the enumeration relies on.
    for (int i = 0; i < n; ++i) {
      const RotorSet more = s | (RotorSet{1} << i);
      for (std::uint8_t bit : {std::uint8_t{1}, std::uint8_t{4}}) {
        if ((t0.bits[s] & bit) && !(t0.bits[more] & bit)) {
          ++failures;
          ADD_FAILURE() << hamr::to_string(s) << " is controllable (" << bits_text(t0.bits[s]) << ") but "
                        << hamr::to_string(more) << " is not (" << bits_text(t0.bits[more]) << ")";
        }
      }
    }
    for (const auto& p : symmetries) {
      const RotorSet image = hamr::test::permuted(s, p);
      if (t0.bits[image] != t0.bits[s]) {
        ++failures;
        ADD_FAILURE() << hamr::to_string(s) << ": " << bits_text(t0.bits[s]) << " (ACAI " << t0.acai[s]
                      << ") but its symmetric image " << hamr::to_string(image) << ": " << bits_text(t0.bits[image])
                      << " (ACAI " << t0.acai[image] << "), margin " << t0.margin;
      }
    }
    for (std::size_t w = 1; w < tables.size(); ++w) {
      const VerdictTable& t = tables[w];
      if (t.bits[s] != t0.bits[s]) {
        ++failures;
        ADD_FAILURE() << hamr::to_string(s) << ": " << bits_text(t0.bits[s]) << " (ACAI " << t0.acai[s] << ") in repr, "
                      << bits_text(t.bits[s]) << " (ACAI " << t.acai[s] << ") when written " << to_string(writings[w])
                      << ", margin " << t0.margin;
      }
      if (t0.bits[s] & 1) {
        const double shift = std::abs(t.acai[s] - t0.acai[s]) / t0.margin;
        st.max_acai_shift = std::max(st.max_acai_shift, shift);
        EXPECT_LE(shift, 1.0) << hamr::to_string(s) << " written " << to_string(writings[w]);
      }
    }
  }
}

/// Spin patterns (P/N per arm) of an n-gon with a nontrivial symmetry, one per class of the
/// dihedral group combined with the global spin flip (a mirror or a turn may map P onto N).
std::vector<std::string> symmetric_patterns(int n) {
  std::vector<std::string> out;
  std::vector<char> seen(std::size_t{1} << n, 0);
  const auto flip_mask = static_cast<unsigned>((1u << n) - 1u);
  for (unsigned bits = 0; bits < (1u << n); ++bits) {
    if (seen[bits]) continue;
    int stabiliser = 0;
    for (int reflect = 0; reflect < 2; ++reflect) {
      for (int k = 0; k < n; ++k) {
        unsigned image = 0;
        for (int i = 0; i < n; ++i) {
          const int j = reflect ? ((k - i) % n + n) % n : (i + k) % n;
          if ((bits >> j) & 1u) image |= 1u << i;
        }
        seen[image] = 1;
        seen[image ^ flip_mask] = 1;
        stabiliser += (image == bits || image == (bits ^ flip_mask)) ? 1 : 0;
      }
    }
    if (stabiliser < 2) continue;
    std::string p;
    for (int i = 0; i < n; ++i) p += ((bits >> i) & 1u) ? 'N' : 'P';
    out.push_back(p);
  }
  return out;
}

/// Random dimensions for a layout of n rotors; every third seed puts u_max at exactly m g / 4
/// (k_b = m g / (4 w^2), the balanced quadrotors on the boundary) when n > 4 (for n = 4 that
/// would put the whole airframe on the boundary, which the loader refuses as unable to hover
/// whenever the file's rounding makes the lift fall short of m g).
void randomise(SymmetricLayout& L, std::uint64_t seed) {
  std::mt19937_64 rng(seed * 0x9E3779B97F4A7C15ull + 1);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * unit(rng); };
  L.arm = uniform(0.15, 0.6);
  L.height = uniform(0.03, 0.08);
  L.yaw_ratio = uniform(0.008, 0.03);
  L.body_mass = uniform(0.8, 6.0);
  L.rotor_mass = uniform(0.005, 0.03);
  const int n = L.rotor_count();
  const double tw = seed % 3 == 0 && n > 4 ? n / 4.0 : uniform(1.3, 3.0);
  L.omega_max = 1000.0;
  L.k_b = tw * L.total_mass() * 9.81 / (n * L.omega_max * L.omega_max);
  L.offset_deg = seed % 2 == 0 ? 0.0 : 180.0 / L.arms;  // a rotor on the x axis, or the "X" orientation
}

void report(const char* what, const Stats& st) {
  std::printf(
      "%s: %d airframes, %lld subsets x 2 limits x 4 writings, %lld boundary decisions, %lld controllable, "
      "%d symmetries checked; max ACAI shift between writings %.3g epsilon; smallest decided |ACAI| %.3g epsilon\n",
      what, st.airframes, st.verdicts, st.boundary, st.controllable, st.nontrivial_symmetries, st.max_acai_shift,
      st.min_clear_acai);
}

TEST(VerdictSymmetry, RegularPolygonsEverySymmetricSpinPattern) {
  Stats st;
  std::uint64_t seed = 9000;
  for (int n : {4, 6, 8}) {
    for (const std::string& spins : symmetric_patterns(n)) {
      SymmetricLayout L;
      L.name = "ngon" + std::to_string(n);
      L.arms = n;
      L.spins = spins;
      randomise(L, ++seed);
      check_layout(L, seed, st);
    }
  }
  report("n-gons 4, 6, 8", st);
  EXPECT_EQ(st.airframes, 4 + 8 + 16);
  EXPECT_GT(st.boundary, 100);  // the band decides often: the test is not vacuous
  EXPECT_GT(st.controllable, 100);
}

TEST(VerdictSymmetry, DodecagonsSampledSymmetricSpinPatterns) {
  Stats st;
  const std::vector<std::string> all = symmetric_patterns(12);
  ASSERT_EQ(all.size(), 65u);
  // Alternating PNPN... (the most symmetric, every hexarotor-like failure on the boundary) and
  // seeded picks among the other 64 classes.
  std::vector<std::string> picks = {"PNPNPNPNPNPN"};
  std::mt19937_64 rng(12012);
  for (int k = 0; k < 3; ++k) {
    picks.push_back(all[std::uniform_int_distribution<std::size_t>(0, all.size() - 1)(rng)]);
  }
  std::uint64_t seed = 12100;
  for (const std::string& spins : picks) {
    SymmetricLayout L;
    L.name = "dodecagon";
    L.arms = 12;
    L.spins = spins;
    randomise(L, ++seed);
    check_layout(L, seed, st);
  }
  report("dodecagons", st);
  EXPECT_EQ(st.airframes, 4);
}

TEST(VerdictSymmetry, CoaxialX8AndY6) {
  Stats st;
  std::uint64_t seed = 8800;
  for (int arms : {4, 3}) {
    // Opposite spins on each arm: the upper spin per arm, patterns with a symmetry.
    for (const std::string& upper : symmetric_patterns(arms)) {
      SymmetricLayout L;
      L.name = arms == 4 ? "coax_x8" : "coax_y6";
      L.arms = arms;
      L.levels = 2;
      for (char c : upper) L.spins += std::string{c, c == 'P' ? 'N' : 'P'};
      for (int rep = 0; rep < 2; ++rep) {
        randomise(L, ++seed);
        check_layout(L, seed, st);
      }
    }
  }
  report("coaxial X8 / Y6", st);
  EXPECT_GE(st.airframes, 8);
}

TEST(VerdictSymmetry, AlternatelyTiltedHexarotors) {
  Stats st;
  std::uint64_t seed = 6600;
  for (const char* spins : {"PNPNPN", "PPNNPN", "PPPNNN"}) {
    for (int rep = 0; rep < 3; ++rep) {
      SymmetricLayout L;
      L.name = "tilted_hexa";
      L.arms = 6;
      L.spins = spins;
      randomise(L, ++seed);
      std::mt19937_64 tilt_rng(seed);
      L.tilt_deg = std::uniform_real_distribution<double>(5.0, 35.0)(tilt_rng);
      check_layout(L, seed, st);
    }
  }
  report("tilted hexarotors", st);
  EXPECT_EQ(st.airframes, 9);
}

}  // namespace
