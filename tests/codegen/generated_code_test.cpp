/// The generated airframe headers (hamr_add_airframe / `hamr compile`), used
/// exactly as a consumer does: linked by name (hamr::airframe::<name>) and
/// included as <hamr/airframes/<name>.hpp>. Their data must be the compiler's
/// (B_str bit for bit, eq. (29)), R_S must be eq. (40) and equal the library's
/// StructureFunction, I_B must be eq. (41) (Birnbaum: R_S(1_i) - R_S(0_i) and
/// the derivative, by finite differences), I_B_relaxed must be Algorithm 2,
/// and all of it must be usable in constant expressions.
///
/// Which headers are included depends on the targets CMake created
/// (HAMR_HAVE_<name>); octo_ppnnppnn and the uncontrollable same_spin_quad
/// (tests/codegen/data) are always there.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "hamr/compiler/compiled_airframe.hpp"
#include "hamr/reliability/rbd.hpp"

#include <hamr/airframes/octo_ppnnppnn.hpp>
#include <hamr/airframes/same_spin_quad.hpp>
#ifdef HAMR_HAVE_hexa_ppnnpn
#include <hamr/airframes/hexa_ppnnpn.hpp>
#endif
#ifdef HAMR_HAVE_octoquad_x8
#include <hamr/airframes/octoquad_x8.hpp>
#endif
#ifdef HAMR_HAVE_dodeca_y12
#include <hamr/airframes/dodeca_y12.hpp>
#endif
#ifdef HAMR_HAVE_du2015_hexarotor
#include <hamr/airframes/du2015_hexarotor.hpp>
#endif
#ifdef HAMR_HAVE_quad_x
#include <hamr/airframes/quad_x.hpp>
#endif
#ifdef HAMR_HAVE_coax_x8_repr
#include <hamr/airframes/coax_x8_repr.hpp>
#endif
#ifdef HAMR_HAVE_hexa_pnpnpn_repr
#include <hamr/airframes/hexa_pnpnpn_repr.hpp>
#endif

namespace {

namespace octo = hamr::airframes::octo_ppnnppnn;

template <class Rel>
constexpr Rel filled(double v) {
  Rel r{};
  r.fill(v);
  return r;
}

constexpr double cabs(double x) { return x < 0.0 ? -x : x; }

// ------------------------------------------------------------ compile-time checks

// A coherent system: R_S(1) = 1 where an RBD exists, R_S(0) = 0 always.
#define HAMR_STATIC_CHECKS(NS)                                                                     \
  static_assert(NS::kStructureTerms.size() == 0 || NS::R_S(filled<NS::Reliabilities>(1.0)) == 1.0, \
                #NS ": R_S(all ones) must be 1");                                                  \
  static_assert(NS::R_S(filled<NS::Reliabilities>(0.0)) == 0.0, #NS ": R_S(all zeros) must be 0");

HAMR_STATIC_CHECKS(hamr::airframes::octo_ppnnppnn)
HAMR_STATIC_CHECKS(hamr::airframes::same_spin_quad)
#ifdef HAMR_HAVE_hexa_ppnnpn
HAMR_STATIC_CHECKS(hamr::airframes::hexa_ppnnpn)
#endif
#ifdef HAMR_HAVE_octoquad_x8
HAMR_STATIC_CHECKS(hamr::airframes::octoquad_x8)
#endif
#ifdef HAMR_HAVE_dodeca_y12
HAMR_STATIC_CHECKS(hamr::airframes::dodeca_y12)
#endif
#ifdef HAMR_HAVE_du2015_hexarotor
HAMR_STATIC_CHECKS(hamr::airframes::du2015_hexarotor)
#endif
#ifdef HAMR_HAVE_quad_x
HAMR_STATIC_CHECKS(hamr::airframes::quad_x)
#endif
#ifdef HAMR_HAVE_coax_x8_repr
HAMR_STATIC_CHECKS(hamr::airframes::coax_x8_repr)
#endif
#ifdef HAMR_HAVE_hexa_pnpnpn_repr
HAMR_STATIC_CHECKS(hamr::airframes::hexa_pnpnpn_repr)
#endif

// Eq. (40) written out literally (R[0] is R_1).
constexpr double eq40(const octo::Reliabilities& R) {
  const double R1 = R[0], R2 = R[1], R3 = R[2], R4 = R[3], R5 = R[4], R6 = R[5], R7 = R[6], R8 = R[7];
  return R1 * R3 * R5 * R7 + R1 * R4 * R5 * R8 + R2 * R3 * R6 * R7 + R2 * R4 * R6 * R8 - R1 * R2 * R3 * R5 * R6 * R7 -
         R1 * R2 * R4 * R5 * R6 * R8 - R1 * R3 * R4 * R5 * R7 * R8 - R2 * R3 * R4 * R6 * R7 * R8 +
         R1 * R2 * R3 * R4 * R5 * R6 * R7 * R8;
}

// Initial reliabilities of Table 3.
constexpr octo::Reliabilities kTable3R0 = {0.83, 0.95, 0.89, 0.97, 0.94, 1.0, 1.0, 0.72};

static_assert(octo::kRotorCount == 8);
static_assert(octo::kStructureTerms.size() == 9, "eq. (40) has 9 terms");
static_assert(octo::kMeshes.size() == 2 && octo::kMeshes[0] == 0x33u && octo::kMeshes[1] == 0xCCu,
              "meshes {1,2,5,6} and {3,4,7,8} (Algorithm 2)");
static_assert(cabs(octo::R_S(kTable3R0) - eq40(kTable3R0)) < 1e-15, "R_S is eq. (40)");
// I_B usable in a constant expression too: (41) at R = 1 for the reference. With every other
// rotor perfect, losing one rotor loses its two path sets but keeps the other two: I_B = 0.
static_assert([] {
  octo::Reliabilities ib{};
  octo::I_B(filled<octo::Reliabilities>(1.0), ib);
  for (double v : ib) {
    if (v != 0.0) return false;
  }
  return true;
}());
static_assert([] {
  octo::Reliabilities ib{};
  octo::I_B_relaxed(kTable3R0, 0x1u, ib);
  return cabs(ib[0]) < 1e-15 && ib[2] > 0.0;  // exact up to the rounding of cancelling terms
}());

// ------------------------------------------------------------ run-time checks against the library

/// The data and functions of one generated namespace, as a type (a namespace cannot be a
/// template argument).
#define HAMR_GENERATED_TRAITS(NAME, URDF)                                                                        \
  struct NAME##_traits {                                                                                         \
    static constexpr const char* urdf = URDF;                                                                    \
    static constexpr int n = hamr::airframes::NAME::kRotorCount;                                                 \
    using Rel = hamr::airframes::NAME::Reliabilities;                                                            \
    static constexpr const auto& kBStr = hamr::airframes::NAME::kBStr;                                           \
    static constexpr const auto& kUMax = hamr::airframes::NAME::kUMax;                                           \
    static constexpr const auto& kReactionSign = hamr::airframes::NAME::kReactionSign;                           \
    static constexpr double kMass = hamr::airframes::NAME::kMass;                                                \
    static constexpr double kAcaiHealthy = hamr::airframes::NAME::kAcaiHealthy;                                  \
    static constexpr const auto& kAcaiSingleFailure = hamr::airframes::NAME::kAcaiSingleFailure;                 \
    static constexpr const auto& kSingleFailureControllable = hamr::airframes::NAME::kSingleFailureControllable; \
    static constexpr const auto& kSingleFailureBoundary = hamr::airframes::NAME::kSingleFailureBoundary;         \
    static constexpr double kVerdictMargin = hamr::airframes::NAME::kVerdictMargin;                              \
    static constexpr double kVolumeTolerance = hamr::airframes::NAME::kVolumeTolerance;                          \
    static constexpr const auto& kControllableQuadrotors = hamr::airframes::NAME::kControllableQuadrotors;       \
    static constexpr const auto& kBoundaryQuadrotors = hamr::airframes::NAME::kBoundaryQuadrotors;               \
    static constexpr const auto& kRatedMinPathSets = hamr::airframes::NAME::kRatedMinPathSets;                   \
    static constexpr const auto& kRatedMinCutSets = hamr::airframes::NAME::kRatedMinCutSets;                     \
    static constexpr const auto& kUnboundedMinCutSets = hamr::airframes::NAME::kUnboundedMinCutSets;             \
    static constexpr const auto& kPathSets = hamr::airframes::NAME::kPathSets;                                   \
    static constexpr const auto& kRbdMinCutSets = hamr::airframes::NAME::kRbdMinCutSets;                         \
    static constexpr const auto& kMeshes = hamr::airframes::NAME::kMeshes;                                       \
    static constexpr const auto& kStructureTerms = hamr::airframes::NAME::kStructureTerms;                       \
    static constexpr double R_S(const Rel& R) { return hamr::airframes::NAME::R_S(R); }                          \
    static constexpr void I_B(const Rel& R, Rel& out) { hamr::airframes::NAME::I_B(R, out); }                    \
    static constexpr void I_B_relaxed(const Rel& R, std::uint32_t down, Rel& out) {                              \
      hamr::airframes::NAME::I_B_relaxed(R, down, out);                                                          \
    }                                                                                                            \
  };

#define HAMR_AIRFRAME_URDF(NAME) HAMR_SOURCE_DIR "/airframes/" #NAME ".urdf"

HAMR_GENERATED_TRAITS(octo_ppnnppnn, HAMR_AIRFRAME_URDF(octo_ppnnppnn))
HAMR_GENERATED_TRAITS(same_spin_quad, HAMR_SOURCE_DIR "/tests/codegen/data/same_spin_quad.urdf")
#ifdef HAMR_HAVE_hexa_ppnnpn
HAMR_GENERATED_TRAITS(hexa_ppnnpn, HAMR_AIRFRAME_URDF(hexa_ppnnpn))
#endif
#ifdef HAMR_HAVE_octoquad_x8
HAMR_GENERATED_TRAITS(octoquad_x8, HAMR_AIRFRAME_URDF(octoquad_x8))
#endif
#ifdef HAMR_HAVE_dodeca_y12
HAMR_GENERATED_TRAITS(dodeca_y12, HAMR_AIRFRAME_URDF(dodeca_y12))
#endif
#ifdef HAMR_HAVE_du2015_hexarotor
HAMR_GENERATED_TRAITS(du2015_hexarotor, HAMR_AIRFRAME_URDF(du2015_hexarotor))
#endif
#ifdef HAMR_HAVE_quad_x
HAMR_GENERATED_TRAITS(quad_x, HAMR_AIRFRAME_URDF(quad_x))
#endif
#ifdef HAMR_HAVE_coax_x8_repr
HAMR_GENERATED_TRAITS(coax_x8_repr, HAMR_AIRFRAME_URDF(coax_x8_repr))
#endif
#ifdef HAMR_HAVE_hexa_pnpnpn_repr
HAMR_GENERATED_TRAITS(hexa_pnpnpn_repr, HAMR_AIRFRAME_URDF(hexa_pnpnpn_repr))
#endif

template <std::size_t N>
std::vector<hamr::RotorSet> as_vector(const std::array<std::uint32_t, N>& a) {
  return std::vector<hamr::RotorSet>(a.begin(), a.end());
}

std::vector<hamr::RotorSet> lexicographic(std::vector<hamr::RotorSet> s) {
  hamr::sort_lexicographic(s);
  return s;
}

/// Random reliabilities in [0, 1], with some entries exactly 0 or 1 (failed / perfect rotors).
template <class Rel>
Rel random_reliabilities(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::uniform_int_distribution<int> pick(0, 9);
  Rel R{};
  for (double& r : R) {
    const int k = pick(rng);
    r = k == 0 ? 0.0 : k == 1 ? 1.0 : u(rng);
  }
  return R;
}

/// sum_T |c_T| prod_{i in T} |R_i|: the scale of the rounding error of R_S(R).
template <class G>
double abs_sum(const typename G::Rel& R) {
  double sum = 0.0;
  for (const auto& t : G::kStructureTerms) {
    double p = std::abs(static_cast<double>(t.coefficient));
    for (int i = 0; i < G::n; ++i) {
      if ((t.rotors >> i) & 1u) p *= std::abs(R[static_cast<std::size_t>(i)]);
    }
    sum += p;
  }
  return sum;
}

template <class G>
void check_generated() {
  using Rel = typename G::Rel;
  const hamr::CompiledAirframe c = hamr::compile_airframe_file(G::urdf);
  const int n = c.rotor_count();
  ASSERT_EQ(G::n, n);

  // Data: exactly the compiler's (shortest round-trip literals).
  for (int r = 0; r < 4; ++r) {
    for (int k = 0; k < n; ++k) {
      EXPECT_EQ(G::kBStr[static_cast<std::size_t>(r)][static_cast<std::size_t>(k)], c.airframe.B_str(r, k))
          << "B_str(" << r << ", " << k << ")";
    }
  }
  EXPECT_EQ(G::kMass, c.airframe.mass);
  EXPECT_EQ(G::kAcaiHealthy, c.healthy.acai);
  for (std::size_t i = 0; i < static_cast<std::size_t>(n); ++i) {
    EXPECT_EQ(G::kUMax[i], c.airframe.rotors[i].u_max);
    EXPECT_EQ(G::kReactionSign[i], c.airframe.rotors[i].reaction_sign());
    EXPECT_EQ(G::kAcaiSingleFailure[i], c.single_failure[i].acai);
    EXPECT_EQ(G::kSingleFailureControllable[i], c.single_failure[i].controllable);
    EXPECT_EQ(G::kSingleFailureBoundary[i], c.single_failure[i].boundary);
    // The rule as stated in the header: controllable iff ACAI > kVerdictMargin, 0 on the boundary.
    EXPECT_EQ(G::kSingleFailureControllable[i], G::kAcaiSingleFailure[i] > G::kVerdictMargin);
    if (G::kSingleFailureBoundary[i]) {
      EXPECT_EQ(G::kAcaiSingleFailure[i], 0.0);
    }
  }
  EXPECT_EQ(G::kVerdictMargin, c.band.margin);
  EXPECT_EQ(G::kVolumeTolerance, c.band.volume);
  EXPECT_EQ(as_vector(G::kControllableQuadrotors), lexicographic(c.controllable_quadrotors));
  EXPECT_EQ(as_vector(G::kBoundaryQuadrotors), lexicographic(c.boundary_quadrotors));
  EXPECT_EQ(as_vector(G::kRatedMinPathSets), lexicographic(c.rated.min_path_sets));
  EXPECT_EQ(as_vector(G::kRatedMinCutSets), lexicographic(c.rated.min_cut_sets));
  EXPECT_EQ(as_vector(G::kUnboundedMinCutSets), lexicographic(c.unbounded.min_cut_sets));

  if (!c.structure) {
    EXPECT_EQ(G::kPathSets.size(), 0u);
    EXPECT_EQ(G::kMeshes.size(), 0u);
    EXPECT_EQ(G::kStructureTerms.size(), 0u);
    Rel ib{};
    G::I_B(filled<Rel>(0.5), ib);
    for (double v : ib) EXPECT_EQ(v, 0.0);
    EXPECT_EQ(G::R_S(filled<Rel>(1.0)), 0.0);
    return;
  }
  const hamr::reliability::StructureFunction& phi = *c.structure;
  EXPECT_EQ(as_vector(G::kPathSets), lexicographic(phi.min_path_sets()));
  EXPECT_EQ(as_vector(G::kRbdMinCutSets), lexicographic(phi.min_cut_sets()));
  std::vector<hamr::RotorSet> mesh_sets;
  for (const auto& m : c.meshes) mesh_sets.push_back(m.rotors);
  EXPECT_EQ(as_vector(G::kMeshes), lexicographic(mesh_sets));
  ASSERT_EQ(G::kStructureTerms.size(), phi.terms().size());
  for (std::size_t k = 0; k < phi.terms().size(); ++k) {
    EXPECT_EQ(G::kStructureTerms[k].rotors, phi.terms()[k].rotors);
    EXPECT_EQ(G::kStructureTerms[k].coefficient, phi.terms()[k].coefficient);
  }

  std::mt19937 rng(20200529);
  std::uniform_int_distribution<std::uint32_t> down_dist(0u, hamr::all_rotors(n));
  std::vector<double> lib_ib(static_cast<std::size_t>(n)), scratch(static_cast<std::size_t>(n));
  for (int trial = 0; trial < 500; ++trial) {
    const Rel R = random_reliabilities<Rel>(rng);
    SCOPED_TRACE("trial " + std::to_string(trial));
    // R_S (40) against the library.
    EXPECT_NEAR(G::R_S(R), phi.reliability(R), 1e-12);
    // I_B (41) against the library.
    Rel ib{};
    G::I_B(R, ib);
    phi.birnbaum(R, lib_ib);
    for (std::size_t i = 0; i < static_cast<std::size_t>(n); ++i) {
      EXPECT_NEAR(ib[i], lib_ib[i], 1e-12) << "I_B," << i + 1;
      // (41) by its definition: R_S(1_i) - R_S(0_i).
      Rel one = R, zero = R;
      one[i] = 1.0;
      zero[i] = 0.0;
      EXPECT_NEAR(ib[i], G::R_S(one) - G::R_S(zero), 1e-12) << "I_B," << i + 1;
      // (41) as the derivative: central finite difference. R_S is multilinear, so the difference
      // quotient has no truncation error; what remains is the rounding of the two evaluations,
      // bounded by (terms + n) eps sum_T |c_T| prod_{j in T} (R_j + h) each, divided by 2h.
      const double h = 1e-4;
      Rel plus = R, minus = R;
      plus[i] += h;
      minus[i] -= h;
      const double rounding = 2.0 * static_cast<double>(G::kStructureTerms.size() + n) *
                              std::numeric_limits<double>::epsilon() * abs_sum<G>(plus) / (2.0 * h);
      EXPECT_NEAR(ib[i], (G::R_S(plus) - G::R_S(minus)) / (2.0 * h), rounding) << "I_B," << i + 1;
    }
    // Algorithm 2 against the library's relaxed_importance, for a random DOWN set.
    const std::uint32_t down = down_dist(rng);
    Rel relaxed{};
    G::I_B_relaxed(R, down, relaxed);
    hamr::reliability::relaxed_importance(phi, c.meshes, R, down, scratch, lib_ib);
    for (std::size_t i = 0; i < static_cast<std::size_t>(n); ++i) {
      EXPECT_NEAR(relaxed[i], lib_ib[i], 1e-12) << "relaxed I_B," << i + 1 << " down " << down;
    }
  }
}

TEST(GeneratedCode, OctoPpnnppnn) { check_generated<octo_ppnnppnn_traits>(); }
TEST(GeneratedCode, SameSpinQuadHasNoRbd) { check_generated<same_spin_quad_traits>(); }
#ifdef HAMR_HAVE_hexa_ppnnpn
TEST(GeneratedCode, HexaPpnnpn) { check_generated<hexa_ppnnpn_traits>(); }
#endif
#ifdef HAMR_HAVE_octoquad_x8
TEST(GeneratedCode, OctoquadX8) { check_generated<octoquad_x8_traits>(); }
#endif
#ifdef HAMR_HAVE_dodeca_y12
TEST(GeneratedCode, DodecaY12) { check_generated<dodeca_y12_traits>(); }
#endif
#ifdef HAMR_HAVE_du2015_hexarotor
TEST(GeneratedCode, Du2015Hexarotor) { check_generated<du2015_hexarotor_traits>(); }
#endif
#ifdef HAMR_HAVE_quad_x
TEST(GeneratedCode, QuadX) { check_generated<quad_x_traits>(); }
#endif
#ifdef HAMR_HAVE_coax_x8_repr
TEST(GeneratedCode, CoaxX8Repr) { check_generated<coax_x8_repr_traits>(); }
#endif
#ifdef HAMR_HAVE_hexa_pnpnpn_repr
TEST(GeneratedCode, HexaPnpnpnRepr) { check_generated<hexa_pnpnpn_repr_traits>(); }
#endif

// Eq. (29) literally, in the generated constants.
TEST(GeneratedCode, ReferenceBStrIsEquation29) {
  const double l = 0.4, s = std::sqrt(2.0) / 2.0, k = 0.015;
  const double eq29[4][8] = {
      {1, 1, 1, 1, 1, 1, 1, 1},
      {0, -l * s, -l, -l * s, 0, l * s, l, l * s},
      {-l, -l * s, 0, +l * s, l, l * s, 0, -l * s},
      {+k, +k, -k, -k, +k, +k, -k, -k},
  };
  for (std::size_t r = 0; r < 4; ++r) {
    for (std::size_t i = 0; i < 8; ++i) EXPECT_NEAR(octo::kBStr[r][i], eq29[r][i], 1e-12) << r << ", " << i;
  }
}

// R_S is eq. (40) for random R (the static_assert above checks one point at compile time).
TEST(GeneratedCode, ReferenceRsIsEquation40) {
  std::mt19937 rng(40);
  for (int trial = 0; trial < 1000; ++trial) {
    const auto R = random_reliabilities<octo::Reliabilities>(rng);
    EXPECT_NEAR(octo::R_S(R), eq40(R), 1e-14);
  }
}

// Algorithm 2 with rotor 1 DOWN (Fig. 10): mesh {1,2,5,6} is relaxed to reliability 1, so its
// rotors lose all importance, and R_S = Phi_{3,4,7,8} = 1 - (1 - R_3 R_7)(1 - R_4 R_8), whose
// derivatives are the importances of mesh {3,4,7,8}.
TEST(GeneratedCode, RelaxedImportanceAlgorithm2Rotor1Down) {
  const octo::Reliabilities& R = kTable3R0;
  octo::Reliabilities relaxed{};
  octo::I_B_relaxed(R, /*rotor 1 DOWN*/ 0x1u, relaxed);
  for (std::size_t i : {0u, 1u, 4u, 5u}) EXPECT_NEAR(relaxed[i], 0.0, 1e-15) << "rotor " << i + 1;
  const double R3 = R[2], R4 = R[3], R7 = R[6], R8 = R[7];
  EXPECT_NEAR(relaxed[2], R7 * (1.0 - R4 * R8), 1e-15);
  EXPECT_NEAR(relaxed[6], R3 * (1.0 - R4 * R8), 1e-15);
  EXPECT_NEAR(relaxed[3], R8 * (1.0 - R3 * R7), 1e-15);
  EXPECT_NEAR(relaxed[7], R4 * (1.0 - R3 * R7), 1e-15);
  // Without the relaxation the rotors of mesh {1,2,5,6} do matter.
  octo::Reliabilities plain{};
  octo::I_B(R, plain);
  for (std::size_t i : {0u, 1u, 4u, 5u}) EXPECT_GT(plain[i], 1e-3) << "rotor " << i + 1;
  // A DOWN rotor of the other mesh relaxes that mesh instead.
  octo::I_B_relaxed(R, /*rotor 8 DOWN*/ 0x80u, relaxed);
  for (std::size_t i : {2u, 3u, 6u, 7u}) EXPECT_NEAR(relaxed[i], 0.0, 1e-15) << "rotor " << i + 1;
  EXPECT_GT(relaxed[0], 0.0);
}

}  // namespace
