/// The JSON report of the airframe compiler (hamr::codegen::report_json),
/// checked against the paper's literal results for the reference octorotor
/// PPNNPPNN (Salazar et al. 2020): B_str eq. (29), the path sets (38), the
/// structure polynomial (40), the minimal cut sets (47) and the meshes of
/// Fig. 3 / Algorithm 2; and, on every airframe in airframes/, the report's
/// format rules (1-based rotor numbers, ascending sets, lexicographic lists,
/// no NaN or infinity anywhere).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "codegen_test_util.hpp"
#include "hamr/codegen/report.hpp"
#include "hamr/compiler/compiled_airframe.hpp"

namespace hamr {
namespace {

using nlohmann::json;
using Sets = std::vector<std::vector<int>>;

const json& reference_report() {
  static const json j = codegen::report_json(compile_airframe_file(test::airframe_path("octo_ppnnppnn")));
  return j;
}

// Eq. (38), in the paper's order zeta_1 .. zeta_4.
const Sets kPaperPathSets = {{1, 3, 5, 7}, {2, 4, 6, 8}, {2, 3, 6, 7}, {1, 4, 5, 8}};
// Eq. (47).
const Sets kPaperCutSets = {{1, 2}, {3, 4}, {5, 6}, {7, 8}};

Sets sorted(Sets s) {
  std::sort(s.begin(), s.end());
  return s;
}

TEST(ReportReference, RequiredKeys) {
  const json& j = reference_report();
  for (const char* key : {"name", "rotor_count", "mass", "rotors", "B_str", "acai", "controllable_quadrotors",
                          "controllability", "rbd"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j.at("name"), "octo_ppnnppnn");
  EXPECT_EQ(j.at("rotor_count"), 8);
  EXPECT_NEAR(j.at("mass").get<double>(), 8.0, 1e-12);  // Table 1
  for (const char* key : {"healthy", "single_failure", "healthy_controllable", "single_failure_controllable",
                          "healthy_boundary", "single_failure_boundary"}) {
    EXPECT_TRUE(j.at("acai").contains(key)) << key;
  }
  for (const char* limit : {"rated", "unbounded"}) {
    for (const char* key : {"min_path_sets", "min_cut_sets", "min_path_sets_boundary", "min_cut_sets_boundary"}) {
      EXPECT_TRUE(j.at("controllability").at(limit).contains(key)) << limit << "." << key;
    }
  }
  EXPECT_TRUE(j.contains("boundary_quadrotors"));
  for (const char* key :
       {"rule", "margin", "volume_tolerance", "force_scale", "data_precision", "margin_source", "boundary_decisions"}) {
    EXPECT_TRUE(j.at("verdict_rule").contains(key)) << key;
  }
  // The default band of the reference (verdict_band.hpp): epsilon = 6 delta F, rho = 24 delta.
  const json& rule = j.at("verdict_rule");
  EXPECT_EQ(rule.at("margin_source"), "default");
  EXPECT_DOUBLE_EQ(rule.at("margin").get<double>(), 6.0 * 5e-6 * rule.at("force_scale").get<double>());
  EXPECT_DOUBLE_EQ(rule.at("volume_tolerance").get<double>(), 24.0 * 5e-6);
  EXPECT_EQ(rule.at("boundary_decisions").at("total"), 0);  // no verdict of the reference is on the boundary
  for (const char* key : {"source", "path_sets", "min_cut_sets", "meshes", "mesh_chains", "structure_function"}) {
    EXPECT_TRUE(j.at("rbd").contains(key)) << key;
  }
}

// Table 1 and the rotor layout of docs/conventions.md "Numbering": rotor i at angle -(i-1) 45 deg, arm 0.4 m,
// P rotors 1, 2, 5, 6 = `cw`, k_b = 54.2e-6, k_d/k_b = 0.015 m, u_max = k_b 670^2.
TEST(ReportReference, RotorsTable1) {
  const json& rotors = reference_report().at("rotors");
  ASSERT_EQ(rotors.size(), 8u);
  for (int i = 1; i <= 8; ++i) {
    const json& r = rotors.at(static_cast<std::size_t>(i - 1));
    SCOPED_TRACE("rotor " + std::to_string(i));
    for (const char* key : {"number", "joint", "position", "axis", "spin", "k_b", "yaw_ratio", "u_max"}) {
      ASSERT_TRUE(r.contains(key)) << key;
    }
    EXPECT_EQ(r.at("number"), i);
    EXPECT_EQ(r.at("joint"), "rotor_" + std::to_string(i) + "_joint");
    const double angle = -(i - 1) * std::numbers::pi / 4.0;
    const auto p = r.at("position").get<std::vector<double>>();
    ASSERT_EQ(p.size(), 3u);
    EXPECT_NEAR(p[0], 0.4 * std::cos(angle), 1e-12);
    EXPECT_NEAR(p[1], 0.4 * std::sin(angle), 1e-12);
    EXPECT_EQ(p[2], 0.0);
    EXPECT_EQ(r.at("axis").get<std::vector<double>>(), (std::vector<double>{0.0, 0.0, 1.0}));
    const bool P = i == 1 || i == 2 || i == 5 || i == 6;
    EXPECT_EQ(r.at("spin"), P ? "cw" : "ccw");
    EXPECT_DOUBLE_EQ(r.at("k_b").get<double>(), 54.2e-6);
    EXPECT_DOUBLE_EQ(r.at("yaw_ratio").get<double>(), 0.015);
    EXPECT_NEAR(r.at("u_max").get<double>(), 54.2e-6 * 670.0 * 670.0, 1e-12);
  }
}

// Eq. (29), both 4x4 halves written out literally: l = 0.4, s(45) = c(45) = sqrt(2)/2,
// k_d/k_b = 813e-9 / 54.2e-6 = 0.015.
TEST(ReportReference, BStrEquation29) {
  const double l = 0.4, s = std::sqrt(2.0) / 2.0, c = std::sqrt(2.0) / 2.0, k = 813e-9 / 54.2e-6;
  const double eq29[4][8] = {
      {1, 1, 1, 1, 1, 1, 1, 1},
      {0, -l * s, -l, -l * s, 0, l * s, l, l * s},
      {-l, -l * c, 0, +l * c, l, l * c, 0, -l * c},
      {+k, +k, -k, -k, +k, +k, -k, -k},
  };
  const json& B = reference_report().at("B_str");
  ASSERT_EQ(B.size(), 4u);
  for (int r = 0; r < 4; ++r) {
    ASSERT_EQ(B.at(static_cast<std::size_t>(r)).size(), 8u) << "row " << r;
    for (int i = 0; i < 8; ++i) {
      EXPECT_NEAR(B.at(static_cast<std::size_t>(r)).at(static_cast<std::size_t>(i)).get<double>(), eq29[r][i], 1e-12)
          << "B_str(" << r << ", " << i << ")";
    }
  }
}

// ACAI (Du et al. 2015): the reference is controllable healthy and after any single failure
// (every minimal cut set (47) has two rotors), and removing a rotor can only shrink the
// attainable set, so every single-failure ACAI is below the healthy one.
TEST(ReportReference, AcaiHealthyAndSingleFailures) {
  const json& a = reference_report().at("acai");
  const double healthy = a.at("healthy").get<double>();
  EXPECT_GT(healthy, 0.0);
  EXPECT_TRUE(a.at("healthy_controllable").get<bool>());
  ASSERT_EQ(a.at("single_failure").size(), 8u);
  ASSERT_EQ(a.at("single_failure_controllable").size(), 8u);
  for (std::size_t i = 0; i < 8; ++i) {
    const double f = a.at("single_failure").at(i).get<double>();
    EXPECT_GT(f, 0.0) << "rotor " << i + 1;
    EXPECT_LT(f, healthy) << "rotor " << i + 1;
    EXPECT_TRUE(a.at("single_failure_controllable").at(i).get<bool>()) << "rotor " << i + 1;
  }
  // Symmetry: the quarter turn (rotor i -> i+2) and the mirror 1<->4, 2<->3, 5<->8, 6<->7 map
  // the PPNNPPNN layout onto itself with P and N swapped, i.e. onto the same attainable set with
  // tau_x, tau_y permuted / negated and tau_z negated: isometries of the virtual-control space
  // fixing G = [m g, 0, 0, 0]. They act transitively on the rotors, so all single-failure ACAIs agree.
  for (std::size_t i = 1; i < 8; ++i) {
    EXPECT_NEAR(a.at("single_failure").at(i).get<double>(), a.at("single_failure").at(0).get<double>(), 1e-9);
  }
}

TEST(ReportReference, ControllableQuadrotorsEquation38) {
  EXPECT_EQ(reference_report().at("controllable_quadrotors").get<Sets>(),
            (Sets{{1, 3, 5, 7}, {1, 4, 5, 8}, {2, 3, 6, 7}, {2, 4, 6, 8}}));
  EXPECT_EQ(reference_report().at("controllable_quadrotors").get<Sets>(), sorted(kPaperPathSets));
}

// Without an upper thrust limit the octorotor loses control exactly when two contiguous
// rotors spinning the same way fail: minimal cut sets (47). Its minimal path sets are then
// the blocker of (47): one rotor from each pair (16 quadrotors).
TEST(ReportReference, UnboundedCutSetsEquation47) {
  const json& u = reference_report().at("controllability").at("unbounded");
  EXPECT_EQ(u.at("min_cut_sets").get<Sets>(), kPaperCutSets);
  Sets expected_paths;
  for (int a : {1, 2}) {
    for (int b : {3, 4}) {
      for (int c : {5, 6}) {
        for (int d : {7, 8}) expected_paths.push_back({a, b, c, d});
      }
    }
  }
  EXPECT_EQ(u.at("min_path_sets").get<Sets>(), sorted(expected_paths));
}

// At the rated limit (u_max = 24.33 N, docs/readings.md "The rotor thrust limit") the 4-rotor minimal path sets are
// exactly (38); larger minimal path sets may exist. Cut sets = minimal transversals of the path sets.
TEST(ReportReference, RatedSets) {
  const json& r = reference_report().at("controllability").at("rated");
  const Sets paths = r.at("min_path_sets").get<Sets>();
  Sets quads;
  for (const auto& p : paths) {
    EXPECT_GE(p.size(), 4u) << "a controllable set needs rank 4";
    if (p.size() == 4) quads.push_back(p);
  }
  EXPECT_EQ(quads, sorted(kPaperPathSets));
  EXPECT_EQ(r.at("min_cut_sets").get<Sets>(), test::brute_force_minimal_transversals(paths, 8));
  // Losing one pair of (47) is fatal at the rated limit too (it is already fatal unbounded).
  for (const auto& c : kPaperCutSets) {
    EXPECT_NE(std::find(r.at("min_cut_sets").begin(), r.at("min_cut_sets").end(), json(c)), r.at("min_cut_sets").end())
        << json(c).dump();
  }
}

TEST(ReportReference, RbdPathSetsAndMeshes) {
  const json& rbd = reference_report().at("rbd");
  EXPECT_EQ(rbd.at("source"), "controllable_quadrotors");  // Section 5.1
  EXPECT_EQ(rbd.at("path_sets").get<Sets>(), sorted(kPaperPathSets));
  // Fig. 3 / Algorithm 2: two meshes in series, each a parallel of two series chains.
  EXPECT_EQ(rbd.at("meshes").get<Sets>(), (Sets{{1, 2, 5, 6}, {3, 4, 7, 8}}));
  EXPECT_EQ(rbd.at("mesh_chains").get<std::vector<Sets>>(), (std::vector<Sets>{{{1, 5}, {2, 6}}, {{3, 7}, {4, 8}}}));
  // Cut sets of the RBD: one rotor of each chain of one mesh.
  EXPECT_EQ(rbd.at("min_cut_sets").get<Sets>(), (Sets{{1, 2}, {1, 6}, {2, 5}, {3, 4}, {3, 8}, {4, 7}, {5, 6}, {7, 8}}));
  EXPECT_EQ(rbd.at("min_cut_sets").get<Sets>(), test::brute_force_minimal_transversals(kPaperPathSets, 8));
}

// Eq. (40), term by term as printed.
TEST(ReportReference, StructureFunctionEquation40) {
  std::vector<std::pair<std::vector<int>, long>> eq40 = {
      {{1, 3, 5, 7}, +1},       {{1, 4, 5, 8}, +1},       {{2, 3, 6, 7}, +1},
      {{2, 4, 6, 8}, +1},       {{1, 2, 3, 5, 6, 7}, -1}, {{1, 2, 4, 5, 6, 8}, -1},
      {{1, 3, 4, 5, 7, 8}, -1}, {{2, 3, 4, 6, 7, 8}, -1}, {{1, 2, 3, 4, 5, 6, 7, 8}, +1},
  };
  std::sort(eq40.begin(), eq40.end());
  const json& sf = reference_report().at("rbd").at("structure_function");
  ASSERT_EQ(sf.size(), eq40.size());
  for (std::size_t k = 0; k < eq40.size(); ++k) {
    EXPECT_EQ(sf.at(k).at("rotors").get<std::vector<int>>(), eq40[k].first) << "term " << k;
    EXPECT_EQ(sf.at(k).at("coefficient").get<long>(), eq40[k].second) << "term " << k;
  }
}

TEST(ReportReference, ReportMatchesCompiledData) {
  const CompiledAirframe c = compile_airframe_file(test::airframe_path("octo_ppnnppnn"));
  const json j = codegen::report_json(c);
  EXPECT_EQ(j.at("acai").at("healthy").get<double>(), c.healthy.acai);
  for (int i = 0; i < 8; ++i) {
    EXPECT_EQ(j.at("acai").at("single_failure").at(static_cast<std::size_t>(i)).get<double>(),
              c.single_failure[static_cast<std::size_t>(i)].acai);
  }
  for (int r = 0; r < 4; ++r) {
    for (int i = 0; i < 8; ++i) {
      EXPECT_EQ(j.at("B_str").at(static_cast<std::size_t>(r)).at(static_cast<std::size_t>(i)).get<double>(),
                c.airframe.B_str(r, i));
    }
  }
  EXPECT_DOUBLE_EQ(j.at("hover_thrust").get<double>(), 8.0 * 9.81);
}

// --------------------------------------------------------------- every airframe

void expect_all_finite(const json& j, const std::string& where) {
  switch (j.type()) {
    case json::value_t::null: ADD_FAILURE() << where << " is null (a NaN or inf dumps as null)"; break;
    case json::value_t::number_float:
      EXPECT_TRUE(std::isfinite(j.get<double>())) << where << " = " << j.get<double>();
      break;
    case json::value_t::array:
      for (std::size_t k = 0; k < j.size(); ++k) expect_all_finite(j[k], where + "[" + std::to_string(k) + "]");
      break;
    case json::value_t::object:
      for (const auto& [key, v] : j.items()) expect_all_finite(v, where + "." + key);
      break;
    default: break;
  }
}

class EveryAirframe : public testing::TestWithParam<std::string> {};

TEST_P(EveryAirframe, NoNanOrInfinity) {
  const json j = codegen::report_json(compile_airframe_file(GetParam()));
  expect_all_finite(j, "report");
  // Round trip through text: nothing becomes null.
  expect_all_finite(json::parse(j.dump()), "parsed report");
}

TEST_P(EveryAirframe, SetListsAreOneBasedAscendingLexicographic) {
  const json j = codegen::report_json(compile_airframe_file(GetParam()));
  const int n = j.at("rotor_count").get<int>();
  for (std::size_t i = 0; i < j.at("rotors").size(); ++i) {
    EXPECT_EQ(j.at("rotors").at(i).at("number"), static_cast<int>(i) + 1);
  }
  test::expect_lexicographic_set_list(j.at("controllable_quadrotors"), n, "controllable_quadrotors");
  for (const char* limit : {"rated", "unbounded"}) {
    for (const char* key : {"min_path_sets", "min_cut_sets"}) {
      test::expect_lexicographic_set_list(j.at("controllability").at(limit).at(key), n, std::string(limit) + "." + key);
    }
  }
  const json& rbd = j.at("rbd");
  for (const char* key : {"path_sets", "min_cut_sets", "meshes"}) {
    test::expect_lexicographic_set_list(rbd.at(key), n, std::string("rbd.") + key);
  }
  for (std::size_t m = 0; m < rbd.at("mesh_chains").size(); ++m) {
    test::expect_lexicographic_set_list(rbd.at("mesh_chains").at(m), n, "rbd.mesh_chains[" + std::to_string(m) + "]");
  }
  json term_sets = json::array();
  for (const auto& t : rbd.at("structure_function")) term_sets.push_back(t.at("rotors"));
  test::expect_lexicographic_set_list(term_sets, n, "rbd.structure_function rotors");
  for (const auto& t : rbd.at("structure_function")) EXPECT_NE(t.at("coefficient").get<long>(), 0);
}

// The defining duality of path and cut sets (minimal cut sets = minimal transversals of the
// minimal path sets), checked by brute force on every list of every airframe.
TEST_P(EveryAirframe, CutSetsAreMinimalTransversalsOfPathSets) {
  const json j = codegen::report_json(compile_airframe_file(GetParam()));
  const int n = j.at("rotor_count").get<int>();
  for (const char* limit : {"rated", "unbounded"}) {
    const json& s = j.at("controllability").at(limit);
    const Sets paths = s.at("min_path_sets").get<Sets>();
    if (paths.empty()) continue;  // nothing controllable: the only cut set is {}
    EXPECT_EQ(s.at("min_cut_sets").get<Sets>(), test::brute_force_minimal_transversals(paths, n)) << limit;
  }
  const json& rbd = j.at("rbd");
  if (!rbd.at("path_sets").empty()) {
    EXPECT_EQ(rbd.at("min_cut_sets").get<Sets>(),
              test::brute_force_minimal_transversals(rbd.at("path_sets").get<Sets>(), n));
  }
}

// The boundary flags say what they mean: a listed cut set is flagged iff the rotors left after
// losing it are a boundary decision, a path set iff removing one of its rotors is; the summary
// counts are the numbers of flags; the boundary quadrotors are exactly the 4-rotor sets decided
// on the boundary. Checked against independent assessments under the report's band.
TEST_P(EveryAirframe, BoundaryFlagsAndCounts) {
  const CompiledAirframe c = compile_airframe_file(GetParam());
  const json j = codegen::report_json(c);
  const int n = c.rotor_count();
  const RotorSet all = all_rotors(n);
  const controllability::VerdictBand band{j.at("verdict_rule").at("margin").get<double>(),
                                          j.at("verdict_rule").at("volume_tolerance").get<double>()};
  int total = 0;
  const auto check = [&](const char* limit_name, controllability::ThrustLimit limit) {
    const json& s = j.at("controllability").at(limit_name);
    const Sets paths = s.at("min_path_sets").get<Sets>();
    const Sets cuts = s.at("min_cut_sets").get<Sets>();
    const auto path_flags = s.at("min_path_sets_boundary").get<std::vector<bool>>();
    const auto cut_flags = s.at("min_cut_sets_boundary").get<std::vector<bool>>();
    ASSERT_EQ(path_flags.size(), paths.size()) << limit_name;
    ASSERT_EQ(cut_flags.size(), cuts.size()) << limit_name;
    for (std::size_t k = 0; k < paths.size(); ++k) {
      const RotorSet p = from_numbers(paths[k], n);
      bool b = false;
      for (int i : indices(p))
        b = b || controllability::assess(c.airframe, p & ~(RotorSet{1} << i), limit, band).boundary;
      EXPECT_EQ(path_flags[k], b) << limit_name << " path set " << to_string(p);
      total += b ? 1 : 0;
    }
    for (std::size_t k = 0; k < cuts.size(); ++k) {
      const RotorSet cut = from_numbers(cuts[k], n);
      EXPECT_EQ(cut_flags[k], controllability::assess(c.airframe, all & ~cut, limit, band).boundary)
          << limit_name << " cut set " << to_string(cut);
      total += cut_flags[k] ? 1 : 0;
    }
  };
  check("rated", controllability::ThrustLimit::Rated);
  check("unbounded", controllability::ThrustLimit::Unbounded);
  const auto single = j.at("acai").at("single_failure_boundary").get<std::vector<bool>>();
  ASSERT_EQ(single.size(), static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const auto a =
        controllability::assess(c.airframe, all & ~(RotorSet{1} << i), controllability::ThrustLimit::Rated, band);
    EXPECT_EQ(single[static_cast<std::size_t>(i)], a.boundary) << "rotor " << i + 1;
    // A boundary decision has ACAI exactly 0 and is never controllable.
    if (a.boundary) {
      EXPECT_EQ(j.at("acai").at("single_failure").at(static_cast<std::size_t>(i)).get<double>(), 0.0);
    }
    total += a.boundary ? 1 : 0;
  }
  test::expect_lexicographic_set_list(j.at("boundary_quadrotors"), n, "boundary_quadrotors");
  Sets quads;
  for (RotorSet s = 0; s <= all; ++s) {
    if (set_size(s) == 4 &&
        controllability::assess(c.airframe, s, controllability::ThrustLimit::Rated, band).boundary) {
      quads.push_back(numbers(s));
    }
  }
  std::sort(quads.begin(), quads.end());
  EXPECT_EQ(j.at("boundary_quadrotors").get<Sets>(), quads);
  total += static_cast<int>(quads.size()) + (j.at("acai").at("healthy_boundary").get<bool>() ? 1 : 0);
  EXPECT_EQ(j.at("verdict_rule").at("boundary_decisions").at("total").get<int>(), total);
}

std::vector<std::string> airframe_files() {
  std::vector<std::string> out;
  for (const auto& p : test::all_airframe_files()) out.push_back(p.string());
  return out;
}

INSTANTIATE_TEST_SUITE_P(Airframes, EveryAirframe, testing::ValuesIn(airframe_files()),
                         [](const testing::TestParamInfo<std::string>& info) {
                           return std::filesystem::path(info.param).stem().string();
                         });

}  // namespace
}  // namespace hamr
