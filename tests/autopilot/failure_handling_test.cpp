/// The single-failure comparison in the export headers
/// (hamr::autopilot::single_failures, failure_comment): hamr's verdicts are
/// the compiler's; PX4 (the failed motor removed from the effectiveness)
/// survives exactly those; ArduPilot's unchanged mix is checked here again
/// from the exported script (the 4 x 4 system E_-k M_-k v = hover solved
/// independently, every other motor strictly inside (0, 1)); Betaflight
/// survives none. The reference octorotor has no single-rotor cut set
/// (eq. (47) and the rated cut sets are pairs and triples), so every single
/// failure is controllable; a quadrotor has only single-rotor cut sets.

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <regex>
#include <string>
#include <vector>

#include "autopilot_reference.hpp"
#include "codegen_test_util.hpp"
#include "hamr/autopilot/ardupilot_script.hpp"
#include "hamr/autopilot/betaflight_cli.hpp"
#include "hamr/autopilot/failure_handling.hpp"
#include "hamr/autopilot/px4_parameters.hpp"
#include "hamr/compiler/compiled_airframe.hpp"

namespace hamr {
namespace {

/// One row of the header table: rotor, hamr verdict, fixed-mix column (PX4: absent), autopilot.
struct TableRow {
  int rotor = 0;
  bool hamr = false;
  std::string fixed_mix;
  bool survives = false;
};

std::vector<TableRow> header_table(const std::string& text) {
  const std::regex row(
      R"(^(?:#|--)\s+(\d+)\s+(controllable|boundary|uncontrollable) \(ACAI [^)]+\)\s+(hover|no hover)?\s*(survives|lost)$)");
  std::vector<TableRow> rows;
  for (const std::string& line : test::lines_of(text)) {
    std::smatch m;
    if (std::regex_match(line, m, row))
      rows.push_back({std::stoi(m[1]), m[2] == "controllable", m[3], m[4] == "survives"});
  }
  return rows;
}

/// The fixed-mix criterion recomputed from the exported factors: solve
/// E_-k M_-k v = hover by LU, check every other motor command in (0, 1).
bool recomputed_fixed_mix_hover(const Eigen::Matrix<double, 4, Eigen::Dynamic>& E, const test::Mix& M,
                                const Eigen::Vector4d& hover, int lost) {
  Eigen::Matrix4d G = Eigen::Matrix4d::Zero();
  for (Eigen::Index j = 0; j < E.cols(); ++j) {
    if (j != lost) G += E.col(j) * M.row(j);
  }
  const Eigen::FullPivLU<Eigen::Matrix4d> lu(G);
  if (lu.rank() < 4) return false;
  const Eigen::Vector4d v = lu.solve(hover);
  for (Eigen::Index j = 0; j < E.cols(); ++j) {
    if (j == lost) continue;
    const double u = M.row(j).dot(v);
    if (!(u > 1e-6 && u < 1.0 - 1e-6)) return false;
  }
  return true;
}

TEST(FailureHandling, Px4SurvivesExactlyHamrsVerdicts) {
  for (const char* name : {"octo_ppnnppnn", "quad_x", "hexa_ppnnpn", "dodeca_y12"}) {
    SCOPED_TRACE(name);
    const CompiledAirframe c = compile_airframe_file(test::airframe_path(name));
    const auto rows = header_table(autopilot::px4_parameters(c));
    ASSERT_EQ(rows.size(), static_cast<std::size_t>(c.rotor_count()));
    for (const TableRow& r : rows) {
      EXPECT_EQ(r.hamr, c.single_failure[static_cast<std::size_t>(r.rotor - 1)].controllable) << r.rotor;
      EXPECT_EQ(r.survives, r.hamr) << r.rotor;
      EXPECT_EQ(r.fixed_mix, "");
    }
  }
  const auto octo =
      header_table(autopilot::px4_parameters(compile_airframe_file(test::airframe_path("octo_ppnnppnn"))));
  for (const TableRow& r : octo) EXPECT_TRUE(r.survives) << r.rotor;  // no single-rotor cut set
  const auto quad = header_table(autopilot::px4_parameters(compile_airframe_file(test::airframe_path("quad_x"))));
  for (const TableRow& r : quad) EXPECT_FALSE(r.survives) << r.rotor;
}

TEST(FailureHandling, ArduPilotFixedMixRecomputedFromTheScript) {
  for (const test::LiteralAirframe& lit : test::literal_airframes()) {
    SCOPED_TRACE(lit.name);
    const CompiledAirframe c = compile_airframe_file(test::airframe_path(lit.name));
    const std::string script = autopilot::ardupilot_script(c);
    int init_count = 0;
    std::vector<int> order;
    const test::Mix M = test::read_ardupilot(script, init_count, order);
    const Eigen::Matrix<double, 4, Eigen::Dynamic> E = Eigen::Vector4d(1, 1, -1, -1).asDiagonal() * lit.B * lit.u_max;
    const Eigen::Vector4d hover(c.airframe.mass * c.airframe.gravity, 0, 0, 0);
    const auto rows = header_table(script);
    ASSERT_EQ(rows.size(), static_cast<std::size_t>(lit.B.cols()));
    for (const TableRow& r : rows) {
      const bool hover_ok = recomputed_fixed_mix_hover(E, M, hover, r.rotor - 1);
      EXPECT_EQ(r.fixed_mix, hover_ok ? "hover" : "no hover") << r.rotor;
      EXPECT_EQ(r.survives, hover_ok && lit.B.cols() >= 6) << r.rotor;  // check_for_failed_motor: >= 6 motors
    }
  }
}

TEST(FailureHandling, ReferenceOctorotorAndQuadrotorOutcomes) {
  const CompiledAirframe octo = compile_airframe_file(test::airframe_path("octo_ppnnppnn"));
  const auto mix = autopilot::autopilot_mix(octo, autopilot::Autopilot::ArduPilot);
  for (const auto& f : autopilot::single_failures(octo, autopilot::Autopilot::ArduPilot, mix)) {
    EXPECT_TRUE(f.fixed_mix_hover) << f.rotor;
    EXPECT_TRUE(f.autopilot_survives) << f.rotor;
  }
  // A quadrotor without one rotor has rank 3: no mix can hover.
  const CompiledAirframe quad = compile_airframe_file(test::airframe_path("quad_x"));
  const auto qmix = autopilot::autopilot_mix(quad, autopilot::Autopilot::ArduPilot);
  for (const auto& f : autopilot::single_failures(quad, autopilot::Autopilot::ArduPilot, qmix)) {
    EXPECT_FALSE(f.fixed_mix_hover) << f.rotor;
    EXPECT_FALSE(f.autopilot_survives) << f.rotor;
  }
  // Betaflight handles no failure, whatever its mix could do.
  const auto rows = header_table(autopilot::betaflight_cli(octo));
  ASSERT_EQ(rows.size(), 8u);
  for (const TableRow& r : rows) {
    EXPECT_EQ(r.fixed_mix, "hover") << r.rotor;
    EXPECT_FALSE(r.survives) << r.rotor;
  }
}

TEST(FailureHandling, HexarotorOnTheBoundaryIsNoHover) {
  // PNPNPN: after any single failure the hover point lies exactly on the boundary of the
  // attainable set (Du et al. 2015; docs/verdict_rule.md), so no command keeps every motor
  // inside (0, 1); the header names hamr's verdict "boundary" for every rotor.
  const CompiledAirframe c = compile_airframe_file(test::airframe_path("hexa_pnpnpn"));
  const auto mix = autopilot::autopilot_mix(c, autopilot::Autopilot::ArduPilot);
  for (const auto& f : autopilot::single_failures(c, autopilot::Autopilot::ArduPilot, mix)) {
    EXPECT_FALSE(f.hamr.controllable) << f.rotor;
    EXPECT_TRUE(f.hamr.boundary) << f.rotor;
    EXPECT_FALSE(f.fixed_mix_hover) << f.rotor;
  }
  const std::string text = autopilot::ardupilot_script(c);
  for (int k = 1; k <= 6; ++k) {
    const std::regex row("^--\\s+" + std::to_string(k) + "\\s+boundary \\(ACAI 0\\)\\s+no hover\\s+lost$");
    bool found = false;
    for (const std::string& line : test::lines_of(text)) found = found || std::regex_match(line, row);
    EXPECT_TRUE(found) << "rotor " << k << " in\n" << text;
  }
  EXPECT_NE(text.find("hamr: on the boundary after losing one of "), std::string::npos) << text;
}

}  // namespace
}  // namespace hamr
