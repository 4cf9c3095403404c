/// The compile pipeline (hamr::compile_airframe / compile_airframe_file) on
/// every airframe of airframes/, the physics facts it must reproduce (Du et
/// al. 2015 for the hexarotors, the fault tolerance of quadrotors and coaxial
/// octorotors) and the choice of the RBD path sets (Section 5.1, eq. (38)).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "codegen_test_util.hpp"
#include "hamr/codegen/report.hpp"
#include "hamr/compiler/compiled_airframe.hpp"
#include "hamr/core/error.hpp"
#include "hamr/reliability/rbd.hpp"

namespace hamr {
namespace {

CompiledAirframe compile(const std::string& name) { return compile_airframe_file(test::airframe_path(name)); }

TEST(Pipeline, EveryAirframeCompiles) {
  const auto files = test::all_airframe_files();
  ASSERT_GE(files.size(), 10u);
  for (const auto& f : files) {
    SCOPED_TRACE(f.string());
    CompiledAirframe c;
    ASSERT_NO_THROW(c = compile_airframe_file(f.string()));
    const int n = c.rotor_count();
    EXPECT_EQ(c.airframe.name, f.stem().string());  // hamr_add_airframe relies on it
    EXPECT_EQ(c.single_failure.size(), static_cast<std::size_t>(n));
    // Every shipped airframe flies with all rotors, so it has an RBD.
    EXPECT_TRUE(c.healthy.controllable);
    EXPECT_GT(c.healthy.acai, 0.0);
    ASSERT_TRUE(c.structure.has_value());
    EXPECT_NE(c.rbd_source, RbdSource::None);
    // A rotor set of rank < 4 cannot be controllable: every path set has >= 4 rotors.
    for (RotorSet p : c.structure->min_path_sets()) EXPECT_GE(set_size(p), 4) << to_string(p);
    for (RotorSet q : c.controllable_quadrotors) EXPECT_EQ(set_size(q), 4) << to_string(q);
    // Controllable quadrotors are controllable rotor sets: each contains a rated minimal path set,
    // and since no smaller set can be controllable, each is one.
    for (RotorSet q : c.controllable_quadrotors) {
      EXPECT_NE(std::find(c.rated.min_path_sets.begin(), c.rated.min_path_sets.end(), q), c.rated.min_path_sets.end())
          << to_string(q);
    }
    // Removing the rated thrust limit can only enlarge the attainable set: every rated
    // minimal path set contains an unbounded one.
    for (RotorSet p : c.rated.min_path_sets) {
      bool covered = false;
      for (RotorSet u : c.unbounded.min_path_sets) covered = covered || is_subset(u, p);
      EXPECT_TRUE(covered) << to_string(p);
    }
    // Single failure i is controllable iff the remaining rotors contain a rated path set.
    for (int i = 0; i < n; ++i) {
      const RotorSet rest = all_rotors(n) & ~(RotorSet{1} << i);
      bool contains_path = false;
      for (RotorSet p : c.rated.min_path_sets) contains_path = contains_path || is_subset(p, rest);
      EXPECT_EQ(c.single_failure[static_cast<std::size_t>(i)].controllable, contains_path) << "rotor " << i + 1;
      EXPECT_EQ(c.single_failure[static_cast<std::size_t>(i)].acai > 0.0, contains_path) << "rotor " << i + 1;
    }
  }
}

// A quadrotor has no redundancy: any rotor failure leaves three columns, rank < 4.
TEST(Pipeline, QuadrotorsTolerateNoSingleFailure) {
  for (const char* name : {"quad_x", "quad_plus"}) {
    SCOPED_TRACE(name);
    const CompiledAirframe c = compile(name);
    ASSERT_EQ(c.rotor_count(), 4);
    EXPECT_TRUE(c.healthy.controllable);
    for (const auto& f : c.single_failure) {
      EXPECT_FALSE(f.controllable);
      EXPECT_LE(f.acai, 0.0);
    }
    const nlohmann::json report = codegen::report_json(c);  // the loop below must not iterate a temporary's member
    for (const auto& v : report.at("acai").at("single_failure_controllable")) {
      EXPECT_FALSE(v.get<bool>());
    }
    ASSERT_EQ(c.controllable_quadrotors.size(), 1u);
    EXPECT_EQ(c.controllable_quadrotors[0], all_rotors(4));
    // The RBD is the series system of the four rotors: R_S = R_1 R_2 R_3 R_4.
    const std::vector<double> R = {0.9, 0.8, 0.7, 0.6};
    EXPECT_NEAR(c.system_reliability(R), 0.9 * 0.8 * 0.7 * 0.6, 1e-15);
  }
}

// Du et al. 2015: the PNPNPN hexarotor is controllable healthy and uncontrollable after any
// single rotor failure; the hover point lies on the boundary of the attainable set.
TEST(Pipeline, PnpnpnHexarotorsLoseControlAfterAnySingleFailure) {
  for (const char* name : {"hexa_pnpnpn", "du2015_hexarotor"}) {
    SCOPED_TRACE(name);
    const CompiledAirframe c = compile(name);
    ASSERT_EQ(c.rotor_count(), 6);
    EXPECT_TRUE(c.healthy.controllable);
    for (std::size_t i = 0; i < 6; ++i) {
      EXPECT_FALSE(c.single_failure[i].controllable) << "rotor " << i + 1;
      EXPECT_LE(c.single_failure[i].acai, 0.0) << "rotor " << i + 1;
    }
  }
}

// Du et al. 2015, Table 3 (all rotors healthy): ACAI = 1.4861 for their hexacopter.
TEST(Pipeline, Du2015HexarotorHealthyAcai) { EXPECT_NEAR(compile("du2015_hexarotor").healthy.acai, 1.4861, 1e-4); }

// Du et al. 2015 / Schneider et al. 2012: the PPNNPN layout keeps control after some single failures.
TEST(Pipeline, PpnnpnHexarotorToleratesSomeSingleFailures) {
  const CompiledAirframe c = compile("hexa_ppnnpn");
  int tolerated = 0;
  for (const auto& f : c.single_failure) tolerated += f.controllable ? 1 : 0;
  EXPECT_GT(tolerated, 0);
}

// The coaxial X8 with T/W >= 2: after any single failure the coaxial partner (opposite spin,
// same arm) keeps the arm's thrust and enough yaw authority.
TEST(Pipeline, OctoquadX8SurvivesEverySingleFailure) {
  const CompiledAirframe c = compile("octoquad_x8");
  ASSERT_EQ(c.rotor_count(), 8);
  double lift = 0.0;
  for (const Rotor& r : c.airframe.rotors) lift += r.u_max * r.axis.z();
  EXPECT_GE(lift / (c.airframe.mass * c.airframe.gravity), 2.0);
  for (std::size_t i = 0; i < 8; ++i) {
    EXPECT_TRUE(c.single_failure[i].controllable) << "rotor " << i + 1;
    EXPECT_GT(c.single_failure[i].acai, 0.0) << "rotor " << i + 1;
  }
}

// Section 5.1: the RBD of the reference is built on the controllable quadrotors (38), and its
// meshes are those of Algorithm 2.
TEST(Pipeline, ReferenceRbdFromControllableQuadrotors) {
  const CompiledAirframe c = compile("octo_ppnnppnn");
  EXPECT_EQ(c.rbd_source, RbdSource::ControllableQuadrotors);
  ASSERT_TRUE(c.structure.has_value());
  std::vector<RotorSet> eq38 = {from_numbers({1, 3, 5, 7}, 8), from_numbers({2, 4, 6, 8}, 8),
                                from_numbers({2, 3, 6, 7}, 8), from_numbers({1, 4, 5, 8}, 8)};
  sort_lexicographic(eq38);
  EXPECT_EQ(c.structure->min_path_sets(), eq38);
  ASSERT_EQ(c.meshes.size(), 2u);
  EXPECT_EQ(c.meshes[0].rotors, from_numbers({1, 2, 5, 6}, 8));
  EXPECT_EQ(c.meshes[1].rotors, from_numbers({3, 4, 7, 8}, 8));
  // R_S, eq. (40), at the initial reliabilities of Table 3, against (39) evaluated directly.
  const std::vector<double> R = {0.83, 0.95, 0.89, 0.97, 0.94, 1.0, 1.0, 0.72};
  double q = 1.0;
  for (RotorSet z : eq38) {
    double p = 1.0;
    for (int i : indices(z)) p *= R[static_cast<std::size_t>(i)];
    q *= 1.0 - p;
  }
  // (39) with products of the R_i is not R_S (the path sets share rotors); expand by brute force:
  // R_S = sum over up-sets S of Phi(S) prod_{i in S} R_i prod_{i not in S} (1 - R_i).
  double rs = 0.0;
  for (RotorSet up = 0; up < 256u; ++up) {
    bool phi = false;
    for (RotorSet z : eq38) phi = phi || is_subset(z, up);
    if (!phi) continue;
    double p = 1.0;
    for (int i = 0; i < 8; ++i)
      p *= contains(up, i) ? R[static_cast<std::size_t>(i)] : 1.0 - R[static_cast<std::size_t>(i)];
    rs += p;
  }
  EXPECT_NEAR(c.system_reliability(R), rs, 1e-14);
  EXPECT_GT(std::abs(rs - (1.0 - q)), 1e-3) << "the test must distinguish (40) from the unexpanded (39)";
}

// A hand-built hexarotor (PNPNPN, 0.3 m arms) whose four rotors together cannot lift it
// (4 u_max < m g < 6 u_max): no controllable quadrotor exists, and the RBD falls back to the
// rated minimal path sets, each of 5 or 6 rotors.
Airframe weak_hexarotor() {
  Airframe a;
  a.name = "weak_hexa";
  a.mass = 1.0;
  a.gravity = 10.0;
  a.inertia = Eigen::Vector3d(0.02, 0.02, 0.04).asDiagonal();
  for (int i = 0; i < 6; ++i) {
    Rotor r;
    r.number = i + 1;
    r.joint = "rotor_" + std::to_string(i + 1) + "_joint";
    r.link = "rotor_" + std::to_string(i + 1);
    const double angle = -i * std::numbers::pi / 3.0;
    r.position = {0.3 * std::cos(angle), 0.3 * std::sin(angle), 0.0};
    r.spin = i % 2 == 0 ? Spin::CW : Spin::CCW;
    r.k_b = 2.2e-6;
    r.max_rot_velocity = 1000.0;
    r.u_max = 2.2;  // 4 x 2.2 = 8.8 N < m g = 10 N < 6 x 2.2 = 13.2 N
    r.yaw_ratio = 0.016;
    r.J_p = 1e-5;
    a.rotors.push_back(r);
  }
  a.finalize();
  return a;
}

TEST(Pipeline, RbdFallsBackToRatedMinimalPathSets) {
  const CompiledAirframe c = compile_airframe(weak_hexarotor());
  EXPECT_TRUE(c.healthy.controllable);
  EXPECT_TRUE(c.controllable_quadrotors.empty());
  EXPECT_EQ(c.rbd_source, RbdSource::MinimalPathSets);
  ASSERT_TRUE(c.structure.has_value());
  EXPECT_FALSE(c.rated.min_path_sets.empty());
  EXPECT_EQ(c.structure->min_path_sets(), c.rated.min_path_sets);
  for (RotorSet p : c.rated.min_path_sets) {
    // 4 u_max < m g: fewer than 5 rotors cannot even carry the weight.
    EXPECT_GE(set_size(p), 5) << to_string(p);
  }
  EXPECT_STREQ(to_string(c.rbd_source), "min_path_sets_rated");
}

// A quadrotor whose rotors all spin the same way hovers in thrust but has no yaw authority:
// a valid airframe with no controllable rotor set, hence no RBD and R_S = 0.
TEST(Pipeline, UncontrollableAirframeIsAValidResult) {
  Airframe a = weak_hexarotor();
  a.rotors.resize(4);
  for (int i = 0; i < 4; ++i) {
    Rotor& r = a.rotors[static_cast<std::size_t>(i)];
    const double angle = -i * std::numbers::pi / 2.0;
    r.position = {0.3 * std::cos(angle), 0.3 * std::sin(angle), 0.0};
    r.spin = Spin::CW;
    r.u_max = 5.0;
  }
  a.finalize();
  const CompiledAirframe c = compile_airframe(a);
  EXPECT_FALSE(c.healthy.controllable);
  EXPECT_EQ(c.healthy.rank, 3);
  EXPECT_TRUE(c.controllable_quadrotors.empty());
  EXPECT_TRUE(c.rated.min_path_sets.empty());
  EXPECT_EQ(c.rbd_source, RbdSource::None);
  EXPECT_FALSE(c.structure.has_value());
  EXPECT_TRUE(c.meshes.empty());
  const std::vector<double> ones(4, 1.0);
  EXPECT_EQ(c.system_reliability(ones), 0.0);
  EXPECT_STREQ(to_string(c.rbd_source), "none");
}

// Verdicts belong to the airframe, not to the rounding of its file (docs/verdict_rule.md):
// hexa_pnpnpn_repr and coax_x8_repr are hexa_pnpnpn and octoquad_x8 with every rotor position
// written as the Python repr of cos/sin products instead of exactly symmetric decimals. Every
// verdict, boundary flag, rotor set list and the RBD are the same; the ACAIs agree within epsilon.
TEST(Pipeline, ReprFilesGiveTheVerdictsOfTheirSymmetricTwins) {
  for (const auto& [repr, twin] :
       {std::pair{"hexa_pnpnpn_repr", "hexa_pnpnpn"}, std::pair{"coax_x8_repr", "octoquad_x8"}}) {
    SCOPED_TRACE(repr);
    const CompiledAirframe a = compile(repr);
    const CompiledAirframe b = compile(twin);
    EXPECT_NE(a.airframe.B_str, b.airframe.B_str);  // the numbers do differ in their last digits
    const double epsilon = b.band.margin;
    EXPECT_NEAR(a.band.margin, epsilon, 1e-12 * epsilon);
    EXPECT_EQ(a.healthy.controllable, b.healthy.controllable);
    EXPECT_NEAR(a.healthy.acai, b.healthy.acai, epsilon);
    for (std::size_t i = 0; i < a.single_failure.size(); ++i) {
      EXPECT_EQ(a.single_failure[i].controllable, b.single_failure[i].controllable) << "rotor " << i + 1;
      EXPECT_EQ(a.single_failure[i].boundary, b.single_failure[i].boundary) << "rotor " << i + 1;
      EXPECT_NEAR(a.single_failure[i].acai, b.single_failure[i].acai, epsilon) << "rotor " << i + 1;
    }
    EXPECT_EQ(a.controllable_quadrotors, b.controllable_quadrotors);
    EXPECT_EQ(a.boundary_quadrotors, b.boundary_quadrotors);
    for (const auto& [x, y] : {std::pair{&a.rated, &b.rated}, std::pair{&a.unbounded, &b.unbounded}}) {
      EXPECT_EQ(x->min_path_sets, y->min_path_sets);
      EXPECT_EQ(x->min_cut_sets, y->min_cut_sets);
      EXPECT_EQ(x->min_path_set_boundary, y->min_path_set_boundary);
      EXPECT_EQ(x->min_cut_set_boundary, y->min_cut_set_boundary);
    }
    EXPECT_EQ(a.rbd_source, b.rbd_source);
    ASSERT_EQ(a.structure.has_value(), b.structure.has_value());
    if (a.structure) {
      EXPECT_EQ(a.structure->min_path_sets(), b.structure->min_path_sets());
    }
    ASSERT_EQ(a.meshes.size(), b.meshes.size());
    for (std::size_t m = 0; m < a.meshes.size(); ++m) EXPECT_EQ(a.meshes[m].rotors, b.meshes[m].rotors);
  }
}

// The coaxial X8 in repr precision: opposite rotors of opposite spins sum to [2, 0, 0, 0], so
// col1 + col7 = col4 + col6 and {1,4,6,7} has rank 3 in the airframe's geometry: a boundary
// quadrotor, not a controllable one (exact arithmetic on the rounded numbers finds rank 4 and,
// before the verdict rule, a controllable quadrotor). The
// four arms are equivalent: losing any one arm ({k, k+4}) is fatal, every single failure has
// the same ACAI.
TEST(Pipeline, CoaxX8ReprHasNoRankFourQuadrotorFromRounding) {
  const CompiledAirframe c = compile("coax_x8_repr");
  const RotorSet q = from_numbers({1, 4, 6, 7}, 8);
  const controllability::Assessment a =
      controllability::assess(c.airframe, q, controllability::ThrustLimit::Rated, c.band);
  EXPECT_EQ(a.rank, 3);
  EXPECT_FALSE(a.controllable);
  EXPECT_TRUE(a.boundary);
  EXPECT_EQ(a.acai, 0.0);
  EXPECT_NE(std::find(c.boundary_quadrotors.begin(), c.boundary_quadrotors.end(), q), c.boundary_quadrotors.end());
  EXPECT_EQ(std::find(c.controllable_quadrotors.begin(), c.controllable_quadrotors.end(), q),
            c.controllable_quadrotors.end());
  // As written the four columns are independent (exact rank 4 under the zero band), and exact
  // arithmetic on those numbers calls the set controllable: the last digits decided.
  const controllability::Assessment e = controllability::assess(c.airframe, q, controllability::ThrustLimit::Rated,
                                                                controllability::VerdictBand::exact());
  EXPECT_EQ(e.rank, 4);
  EXPECT_TRUE(e.controllable);
  for (int arm = 0; arm < 4; ++arm) {
    const RotorSet lost = (RotorSet{1} << arm) | (RotorSet{1} << (arm + 4));
    EXPECT_NE(std::find(c.rated.min_cut_sets.begin(), c.rated.min_cut_sets.end(), lost), c.rated.min_cut_sets.end())
        << "arm " << arm + 1;
  }
  for (const auto& f : c.single_failure) EXPECT_NEAR(f.acai, c.single_failure[0].acai, 1e-12);
}

// hexa_tilted (+-15 deg alternately): in the 4-row model the tilt adds -+ l sin(15 deg) of yaw per
// newton alternately, a PNPNPN pattern again, so after any single failure the hover point is on
// the boundary of the attainable set, for every rotor alike (before the verdict rule, rounding
// made rotors 2 and 3 "tolerable" and the others not).
TEST(Pipeline, TiltedHexarotorSingleFailuresAreAlike) {
  const CompiledAirframe c = compile("hexa_tilted");
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_FALSE(c.single_failure[i].controllable) << "rotor " << i + 1;
    EXPECT_TRUE(c.single_failure[i].boundary) << "rotor " << i + 1;
  }
  EXPECT_EQ(c.rated.min_path_sets, std::vector<RotorSet>{all_rotors(6)});
  EXPECT_EQ(c.unbounded.min_path_sets, std::vector<RotorSet>{all_rotors(6)});
}

// CompileOptions::margin (hamr compile --margin) sets epsilon, and rho in proportion (rho / epsilon
// = 4 / F); a zero margin is the exact rule on the numbers as written, under which the rounding of
// hexa_pnpnpn_repr decides some single failures one way and others the other way.
TEST(Pipeline, MarginOption) {
  CompileOptions wide;
  wide.margin = 0.5;
  const CompiledAirframe w = compile_airframe_file(test::airframe_path("octo_ppnnppnn"), {}, wide);
  EXPECT_TRUE(w.margin_overridden);
  EXPECT_EQ(w.band.margin, 0.5);
  EXPECT_DOUBLE_EQ(w.band.volume, 4.0 * 0.5 / controllability::force_scale(w.airframe));
  // Losing the adjacent opposite-spin pair {1,8} leaves an ACAI of about 0.28 N: within a 0.5 N
  // margin that is a boundary decision, and {1,8} becomes a (flagged) minimal cut set.
  const RotorSet pair = from_numbers({1, 8}, 8);
  const auto at = std::find(w.rated.min_cut_sets.begin(), w.rated.min_cut_sets.end(), pair);
  ASSERT_NE(at, w.rated.min_cut_sets.end());
  EXPECT_TRUE(w.rated.min_cut_set_boundary[static_cast<std::size_t>(at - w.rated.min_cut_sets.begin())]);
  const CompiledAirframe d = compile("octo_ppnnppnn");
  EXPECT_EQ(std::find(d.rated.min_cut_sets.begin(), d.rated.min_cut_sets.end(), pair), d.rated.min_cut_sets.end());
  EXPECT_TRUE(w.healthy.controllable);

  CompileOptions zero;
  zero.margin = 0.0;
  const CompiledAirframe e = compile_airframe_file(test::airframe_path("hexa_pnpnpn_repr"), {}, zero);
  EXPECT_EQ(e.band.margin, 0.0);
  EXPECT_EQ(e.band.volume, 0.0);
  int tolerated = 0;
  for (const auto& f : e.single_failure) tolerated += f.controllable ? 1 : 0;
  EXPECT_GT(tolerated, 0);
  EXPECT_LT(tolerated, 6);
  for (const auto& f : compile("hexa_pnpnpn_repr").single_failure) EXPECT_FALSE(f.controllable);

  CompileOptions huge;
  huge.margin = 1e9;
  EXPECT_THROW((void)compile_airframe_file(test::airframe_path("octo_ppnnppnn"), {}, huge), InputError);
  huge.margin = -1.0;
  EXPECT_THROW((void)compile_airframe_file(test::airframe_path("octo_ppnnppnn"), {}, huge), InputError);
}

// Numbers the verdicts cannot handle (magnitudes above 2^100) are bad input naming the file, not a
// crash inside the exact arithmetic.
TEST(Pipeline, NumbersOutsideTheVerdictDomainAreInputErrors) {
  Airframe a = weak_hexarotor();
  a.source_file = "far.urdf";
  a.rotors[0].position = {1e40, 0.0, 0.0};
  a.finalize();
  try {
    (void)compile_airframe(a);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("far.urdf"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("2^100"), std::string::npos) << e.what();
  }
}

TEST(Pipeline, BadFileIsAnInputError) {
  EXPECT_THROW((void)compile_airframe_file(test::airframe_path("no_such_airframe")), InputError);
}

// Gravity is a load option: the hover point moves, B_str does not.
TEST(Pipeline, GravityOption) {
  LoadOptions moon;
  moon.gravity = 1.62;
  const CompiledAirframe c = compile_airframe_file(test::airframe_path("octo_ppnnppnn"), moon);
  const CompiledAirframe e = compile("octo_ppnnppnn");
  EXPECT_EQ(c.airframe.gravity, 1.62);
  EXPECT_EQ(c.airframe.B_str, e.airframe.B_str);
  EXPECT_DOUBLE_EQ(c.airframe.hover_point()(0), 8.0 * 1.62);
  EXPECT_TRUE(c.healthy.controllable);
  EXPECT_NE(c.healthy.acai, e.healthy.acai);
}

// The large airframes of issue 25 (tests/data/large_airframes, 16 to 20
// rotors): R_S from the structure function's decision diagram equals the
// expectation of Phi over all 2^n rotor states at random reliabilities, Phi
// from the path sets alone (their truth table closed upwards); I_B (41) of
// rotor 1 equals R_S(1_1) - R_S(0_1) by the same expectation; with the
// polynomial (<= 16 rotors) the diagram equals it too.
TEST(Pipeline, LargeAirframesStructureFunctionAgainstTheTruthTable) {
  for (const char* name : {"ring16_tw33", "coax16_8arms", "ring18_tw25", "tworing18_6_12", "ring20_tw5"}) {
    SCOPED_TRACE(name);
    const CompiledAirframe c =
        compile_airframe_file(std::string(HAMR_SOURCE_DIR) + "/tests/data/large_airframes/" + name + ".urdf");
    ASSERT_TRUE(c.structure.has_value());
    const reliability::StructureFunction& phi = *c.structure;
    const int n = c.rotor_count();
    const std::size_t N = std::size_t{1} << n;
    std::vector<std::uint8_t> works(N, 0);
    for (RotorSet p : phi.min_path_sets()) works[p] = 1;
    for (int i = 0; i < n; ++i) {
      for (std::size_t s = 0; s < N; ++s) {
        if ((s >> i) & 1u) works[s] |= works[s ^ (std::size_t{1} << i)];
      }
    }
    std::mt19937 rng(25);
    std::uniform_real_distribution<double> U(0.5, 1.0);
    std::vector<double> R(static_cast<std::size_t>(n));
    for (double& r : R) r = U(rng);
    // E[Phi] with rotor 0's reliability r0: the states' probabilities built bit by bit.
    const auto expectation = [&](double r0) {
      std::vector<double> P(N);
      P[0] = 1.0;
      for (int i = 0; i < n; ++i) {
        const double r = i == 0 ? r0 : R[static_cast<std::size_t>(i)];
        const std::size_t half = std::size_t{1} << i;
        for (std::size_t s = 0; s < half; ++s) {
          P[s | half] = P[s] * r;
          P[s] *= 1.0 - r;
        }
      }
      double sum = 0.0;
      for (std::size_t s = 0; s < N; ++s) sum += works[s] ? P[s] : 0.0;
      return sum;
    };
    EXPECT_NEAR(phi.reliability(R), expectation(R[0]), 1e-12);
    EXPECT_NEAR(c.system_reliability(R), expectation(R[0]), 1e-12);
    std::vector<double> I_B(static_cast<std::size_t>(n));
    phi.birnbaum(R, I_B);
    EXPECT_NEAR(I_B[0], expectation(1.0) - expectation(0.0), 1e-12);
    EXPECT_EQ(phi.has_polynomial(), n <= reliability::kMaxPolynomialRotors);
    if (phi.has_polynomial()) {
      double poly = 0.0;
      for (const reliability::Term& t : phi.terms()) {
        double p = static_cast<double>(t.coefficient);
        for (int i : indices(t.rotors)) p *= R[static_cast<std::size_t>(i)];
        poly += p;
      }
      EXPECT_NEAR(phi.diagram_reliability(R), poly, 1e-12);
    }
  }
}

// The enumeration's size limit (CompileOptions::max_orbits, by default
// kMaxEnumeratedOrbits) is bad input naming the file.
TEST(Pipeline, EnumerationBeyondItsOrbitLimitIsAnInputError) {
  const std::string file = std::string(HAMR_SOURCE_DIR) + "/tests/data/large_airframes/ring18_tw25.urdf";
  CompileOptions small;
  small.max_orbits = 100;
  try {
    (void)compile_airframe(load_airframe(file), small);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("would visit more than 100 orbits of rotor sets"), std::string::npos)
        << e.what();
  }
  EXPECT_NO_THROW((void)compile_airframe(load_airframe(file)));
}

}  // namespace
}  // namespace hamr
