// The `hamr mission` and `hamr calibrate` commands (frameworks/cli): exit
// status 2 and one line "hamr: error: FILE: ELEMENT: PROBLEM" on bad input, no
// output written; a good mission writes runs/*.csv, table2.md and table2.json;
// calibrate prints the residual table and the cost, progress on stderr.

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "hamr/mission/flights.hpp"
#include "hamr/reliability/structure_function.hpp"
#include "mission_test_support.hpp"
#include "ring_urdf.hpp"

namespace hamr::mission::test {
namespace {

using Outcome = hamr::test::CommandResult;
using hamr::test::shell_quote;

/// Bad input: status 2, exactly one stderr line naming the file and the key,
/// nothing on stdout, and no output directory.
void expect_rejected(const TempDir& dir, const std::string& mission, const std::string& key) {
  const fs::path out_dir = dir.path() / "out";
  const Outcome o =
      run_hamr(dir, "mission " + shell_quote(mission) + " -o " + shell_quote(out_dir.string()) + " --no-plots");
  EXPECT_EQ(o.status, 2) << o.err;
  EXPECT_EQ(count_lines(o.err), 1) << o.err;
  EXPECT_EQ(o.err.rfind("hamr: error: " + mission + ": " + key + ": ", 0), 0u) << o.err;
  EXPECT_TRUE(o.out.empty()) << o.out;
  EXPECT_FALSE(fs::exists(out_dir)) << "no output may be written for a bad mission file";
}

TEST(Cli, UnknownKeyExitsWithStatus2) {
  TempDir dir("cli");
  const std::string p = write_variant(dir, "bad.yaml", [](YAML::Node& r) { r["controller"]["Qin"] = 1; });
  expect_rejected(dir, p, "controller.Qin");
}

TEST(Cli, RotorOutsideTheAirframeExitsWithStatus2) {
  // Caught only once the airframe is compiled (validate_for), still before writing.
  TempDir dir("cli");
  const std::string p =
      write_variant(dir, "bad.yaml", [](YAML::Node& r) { r["scenarios"]["faulty"]["faults"][0]["rotor"] = 9; });
  expect_rejected(dir, p, "scenarios.faulty.faults[0].rotor");
}

TEST(Cli, InfeasibleTrajectoryExitsWithStatus2) {
  // The 684 s reference path cannot be flown in 130 s at the 5 m/s speed bound.
  TempDir dir("cli");
  const std::string p = write_variant(dir, "bad.yaml", [](YAML::Node& r) { r["trajectory"]["duration"] = 130; });
  expect_rejected(dir, p, "trajectory");
}

TEST(Cli, MissingMissionFileExitsWithStatus2) {
  TempDir dir("cli");
  expect_rejected(dir, (dir.path() / "nope.yaml").string(), "file");
}

// A run that will be far slower than the reference octorotor's is a warning
// with the factor (not a refusal). The 16-rotor ring's structure function
// (56 833 terms) is evaluated by its decision diagram: no warning, and its
// mission flies without one. A diagram of about 2^16 nodes (OR of x_i x_{i+15},
// i < 15, in the order x_0 .. x_29: every subset of the first half is a
// distinct subfunction) costs about 5e5 term-rotor products per step, 6 times
// the octorotor's step.
TEST(Cli, FarSlowerRunsAreAWarningWithTheFactor) {
  EXPECT_DOUBLE_EQ(relative_run_cost(reference_airframe()), 1.0);
  EXPECT_FALSE(slow_run_warning(reference_airframe()).has_value());
  TempDir dir("cli");
  hamr::test::write_text(dir.path() / "ring16.urdf", hamr::test::ring_urdf(16));
  hamr::test::write_text(dir.path() / "ring12.urdf", hamr::test::ring_urdf(12));
  CompiledAirframe ring12 = compile_airframe_file((dir.path() / "ring12.urdf").string());
  EXPECT_FALSE(slow_run_warning(ring12).has_value());  // 2 817 terms: evaluated by its diagram
  EXPECT_LT(relative_run_cost(ring12), 2.0);
  const CompiledAirframe ring16 = compile_airframe_file((dir.path() / "ring16.urdf").string());
  ASSERT_FALSE(ring16.structure->evaluates_polynomial());
  EXPECT_LT(relative_run_cost(ring16), 2.0);
  const std::string p = write_variant(dir, "ring.yaml", [&](YAML::Node& r) {
    r["airframe"] = (dir.path() / "ring16.urdf").string();
    r["reliability"]["initial"] =
        YAML::Load("[0.9, 0.9, 0.9, 0.9, 0.9, 0.9, 0.9, 0.9, 0.9, 0.9, 0.9, 0.9, 0.9, 0.9, 0.9, 0.9]");
    r["trajectory"]["duration"] = 150;
    r["trajectory"]["field_length"] = 20;
    r["trajectory"]["field_width"] = 10;
    r["scenarios"] = YAML::Load("{s: {faults: [], cases: [Nominal]}}");
  });
  const Outcome o = run_hamr(
      dir, "mission " + shell_quote(p) + " -o " + shell_quote((dir.path() / "out").string()) + " -q --no-plots");
  ASSERT_EQ(o.status, 0) << o.err;
  EXPECT_EQ(o.err, "");
  std::vector<RotorSet> pairs;
  for (int i = 0; i < 15; ++i) pairs.push_back((RotorSet{1} << i) | (RotorSet{1} << (i + 15)));
  ring12.structure = reliability::StructureFunction::from_path_sets(30, pairs);
  const std::size_t nodes = ring12.structure->diagram().decision_nodes();
  ASSERT_GT(nodes, 60000u);
  const double factor = relative_run_cost(ring12);
  EXPECT_NEAR(factor, (1e5 + 8.0 * static_cast<double>(nodes)) / (1e5 + 72.0), 1e-12);
  // 6 times: still no warning (it needs some 112 000 nodes, beyond the 80 800 of a 24-rotor ring of
  // thrust-to-weight 2.5).
  EXPECT_GT(factor, 5.0);
  EXPECT_FALSE(slow_run_warning(ring12).has_value());
}

TEST(Cli, ShortMissionWritesTheReports) {
  TempDir dir("cli");
  const std::string mission = HAMR_MISSION_TEST_DATA "/short_mission.yaml";
  const fs::path out_dir = dir.path() / "out";
  const Outcome o =
      run_hamr(dir, "mission " + shell_quote(mission) + " -o " + shell_quote(out_dir.string()) + " --no-plots -q");
  ASSERT_EQ(o.status, 0) << o.err;
  EXPECT_TRUE(o.err.empty()) << o.err;
  EXPECT_TRUE(o.out.empty()) << "-q prints only errors: " << o.out;

  const MissionConfig m = load_mission(mission);
  int runs = 0;
  for (const ScenarioConfig& s : m.scenarios) {
    for (const std::string& c : s.cases) {
      ++runs;
      std::string stem = s.name + "_";
      for (char ch : c) stem += (ch == '*') ? std::string("star") : std::string(1, ch);
      const fs::path csv = out_dir / "runs" / (stem + ".csv");
      ASSERT_TRUE(fs::exists(csv)) << csv;
      const std::string text = read_text(csv);
      // Header + one row per output sample: t_f / 0.25 s + the t = 0 sample (or fewer on loss of control).
      const int rows = count_lines(text) - 1;
      EXPECT_GT(rows, 1) << csv;
      EXPECT_LE(rows, static_cast<int>(std::lround(m.trajectory.duration / m.output_sample)) + 1) << csv;
      EXPECT_EQ(text.rfind("t,x,y,z,", 0), 0u) << csv;
    }
  }
  EXPECT_EQ(runs, 11);
  EXPECT_EQ(std::distance(fs::directory_iterator(out_dir / "runs"), fs::directory_iterator{}), runs);

  ASSERT_TRUE(fs::exists(out_dir / "table2.md"));
  EXPECT_NE(read_text(out_dir / "table2.md").find("## Scenario faulty"), std::string::npos);
  ASSERT_TRUE(fs::exists(out_dir / "table2.json"));
  const nlohmann::json j = nlohmann::json::parse(read_text(out_dir / "table2.json"));
  EXPECT_EQ(j.at("fault_free").size(), 5u);
  EXPECT_EQ(j.at("faulty").size(), 6u);
  EXPECT_EQ(j.at("faulty").at("B").at("t_m").at(0), "faulty");
  // The fault-free runs last the whole (short) mission.
  EXPECT_DOUBLE_EQ(j.at("fault_free").at("Nominal").at("final_time").get<double>(), m.trajectory.duration);
}

// The exit-status contract (frameworks/cli/main.cpp) on the command line:
// CLI11's parse errors are bad input (2) with the prefix; --help is 0.
TEST(Cli, CommandLineErrorsAreStatus2WithThePrefix) {
  TempDir dir("cli");
  const std::string mission = shell_quote(HAMR_MISSION_TEST_DATA "/short_mission.yaml");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"", "hamr: error: A subcommand is required"},
      {"mission", "hamr: error: mission is required"},
      {"mission " + mission + " --bogus", "hamr: error: The following argument was not expected: --bogus"},
      {"mission " + mission + " -j -1", "hamr: error: --threads: must lie in [0, 1024], got -1"},
      {"mission " + mission + " -j 2.5", "hamr: error: --threads: '2.5' is not a whole number"},
      {"mission " + mission + " -o", "hamr: error: --output: 1 required TEXT missing"},
  };
  for (const auto& [args, message] : cases) {
    SCOPED_TRACE(args);
    const Outcome o = run_hamr(dir, args);
    EXPECT_EQ(o.status, 2);
    EXPECT_EQ(o.err, message + "\n");
    EXPECT_EQ(o.out, "");
  }
  for (const char* help : {"--help", "mission --help", "mission -h"}) {
    const Outcome o = run_hamr(dir, help);
    EXPECT_EQ(o.status, 0) << help;
    EXPECT_NE(o.out.find("Usage: "), std::string::npos) << o.out;
    EXPECT_EQ(o.err, "");
  }
}

// The header, one line per run in plan order (whatever order the two
// threads finish them in) with an ETA until the last, the summary and what
// was written.
TEST(Cli, ProgressLinesNameEveryRunInPlanOrderAndWhatWasWritten) {
  TempDir dir("cli");
  const std::string mission = HAMR_MISSION_TEST_DATA "/short_mission.yaml";
  const fs::path out = dir.path() / "o";
  const Outcome o =
      run_hamr(dir, "mission " + shell_quote(mission) + " -o " + shell_quote(out.string()) + " --no-plots -j 2");
  ASSERT_EQ(o.status, 0) << o.err;
  std::vector<std::string> lines;
  std::istringstream in(o.out);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  ASSERT_EQ(lines.size(), 1u + 11u + 1u + 5u) << o.out;
  const std::vector<std::pair<std::string, std::string>> plan = {
      {"fault_free", "Nominal"}, {"fault_free", "A"},   {"fault_free", "A*"}, {"fault_free", "B"},
      {"fault_free", "B*"},      {"faulty", "Nominal"}, {"faulty", "A"},      {"faulty", "A2"},
      {"faulty", "A*2"},         {"faulty", "B"},       {"faulty", "B*"}};
  for (std::size_t k = 0; k < plan.size(); ++k) {
    char head[32];
    std::snprintf(head, sizeof head, "[%2zu/11] ", k + 1);
    const std::string& l = lines[1 + k];
    EXPECT_EQ(l.rfind(head, 0), 0u) << l;
    std::istringstream words(l.substr(std::string(head).size()));
    std::string scenario, case_name;
    words >> scenario >> case_name;
    EXPECT_EQ(std::make_pair(scenario, case_name), plan[k]) << l;
    // An ETA while runs are still flying: never on the last line, and not on
    // lines printed once every run had finished (their order is the plan's,
    // their timing the threads').
    if (k + 1 == plan.size()) {
      EXPECT_EQ(l.find("  ETA "), std::string::npos) << l;
    }
  }
  EXPECT_EQ(lines[12].rfind("flew 11 runs in ", 0), 0u) << lines[12];
  const std::vector<std::string> wrote = {
      "wrote " + (out / "table2.json").string(), "wrote " + (out / "table2.md").string(),
      "wrote " + (out / "index.html").string(), "wrote 11 files in " + (out / "runs").string() + " (11 .csv)",
      "wrote 13 files in " + (out / "plots").string() + " (13 .gp)"};
  EXPECT_EQ(std::vector<std::string>(lines.begin() + 13, lines.end()), wrote);
}

// ---- hamr calibrate ------------------------------------------------------------

// --check on the reference mission: the given row of Table 2 against the
// stored constant; the residual table, the cost line and the term shares on
// stdout, progress on stderr only.
TEST(Cli, CalibrateCheckPrintsTheResidualTableAndCost) {
  TempDir dir("cli");
  const Outcome o = run_hamr(dir, "calibrate " + shell_quote(kReferenceMission) + " --check");
  ASSERT_EQ(o.status, 0) << o.err;
  EXPECT_NE(o.out.find("reading time_average"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("| t_m r8 | 279 |"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("| R_s(t_f) | 0.269 |"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("cost (sum of squared relative residuals) = "), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("| rotor | t_m | Lambda(t_f) | baseline |"), std::string::npos) << o.out;
  EXPECT_EQ(o.out.find("fitted"), std::string::npos) << "--check does not fit";
  // Both given rows by default, each with its table, and the total.
  EXPECT_NE(o.out.find("## Table 2 (nominal, fault-free)"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("## Table 2 (nominal, faulty)"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("| t_m r2 | 443 |"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("Shares of Lambda before the fault (0 .. 121 s)"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("total cost over 2 observations = "), std::string::npos) << o.out;
  const Outcome one = run_hamr(dir, "calibrate " + shell_quote(kReferenceMission) + " --check -q --table2 fault_free");
  ASSERT_EQ(one.status, 0) << one.err;
  EXPECT_EQ(one.out.find("(nominal, faulty)"), std::string::npos) << one.out;
  EXPECT_NE(one.out.find("total cost over 1 observation = "), std::string::npos) << one.out;
  EXPECT_EQ(o.err.rfind("hamr calibrate: ", 0), 0u) << o.err;
  const Outcome q = run_hamr(dir, "calibrate " + shell_quote(kReferenceMission) + " --check -q");
  EXPECT_TRUE(q.err.empty()) << q.err;
  EXPECT_EQ(q.out, o.out);
}

// A fit to a user's own observation (CSV), on the short mission: the fitted
// constant and the line to store it, the observation named in the table.
TEST(Cli, CalibrateFitsToAnObservationFile) {
  TempDir dir("cli");
  const fs::path obs = dir.path() / "observed.csv";
  write_text(obs, "quantity,observed\nR_s_tf,0.5\n");
  const Outcome o = run_hamr(dir, "calibrate " + shell_quote(HAMR_MISSION_TEST_DATA "/short_mission.yaml") +
                                      " --observed " + shell_quote(obs.string()) + " --table2 none --fit c,beta");
  ASSERT_EQ(o.status, 0) << o.err;
  EXPECT_NE(o.out.find("fitted (log10 grid, then pattern search; "), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("store in the mission file (reliability): udot_ref_per_umax: "), std::string::npos) << o.out;
  EXPECT_NE(o.out.find(" beta: "), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("| R_s(t_f) | 0.500 | 0.500 |"), std::string::npos) << "one observation, two constants: met\n"
                                                                           << o.out;
  EXPECT_EQ(o.out.find("| t_m r1 |"), std::string::npos) << "unobserved rotors are not in the table";
  EXPECT_NE(o.err.find("grid: "), std::string::npos) << o.err;
}

/// Bad input to calibrate: status 2, one stderr line starting with `prefix`, nothing on stdout.
void expect_calibrate_rejected(const TempDir& dir, const std::string& args, const std::string& prefix) {
  const Outcome o = run_hamr(dir, "calibrate " + args);
  EXPECT_EQ(o.status, 2) << o.err;
  EXPECT_EQ(count_lines(o.err), 1) << o.err;
  EXPECT_EQ(o.err.rfind(prefix, 0), 0u) << o.err;
  EXPECT_TRUE(o.out.empty()) << o.out;
}

TEST(Cli, CalibrateBadInputExitsWithStatus2) {
  TempDir dir("cli");
  const std::string mission = shell_quote(kReferenceMission);
  expect_calibrate_rejected(dir, mission + " --fit tau_u", "hamr: error: command line: --fit: tau_u is not used");
  expect_calibrate_rejected(dir, mission + " --fit c --check", "hamr: error: command line: --check: ");
  expect_calibrate_rejected(dir, mission + " --table2 none", "hamr: error: command line: --table2: none needs");
  // An observation naming a scenario the mission lacks: one line naming the observation file, before any flight.
  const fs::path unknown = dir.path() / "unknown.yaml";
  write_text(unknown, "scenario: nowhere\nR_s_tf: 0.3\n");
  expect_calibrate_rejected(dir, mission + " --observed " + shell_quote(unknown.string()),
                            "hamr: error: " + unknown.string() + ": scenario: the mission ");
  const fs::path obs = dir.path() / "bad.yaml";
  write_text(obs, "R_s_tf: 2\n");
  expect_calibrate_rejected(dir, mission + " --observed " + shell_quote(obs.string()),
                            "hamr: error: " + obs.string() + ": R_s_tf: ");
  const std::string bad =
      write_variant(dir, "bad_mission.yaml", [](YAML::Node& r) { r["reliability"]["tau_u"] = 1.0; });
  expect_calibrate_rejected(dir, shell_quote(bad), "hamr: error: " + bad + ": reliability.tau_u: ");
}

}  // namespace
}  // namespace hamr::mission::test

namespace hamr::mission::test {
namespace {

// `hamr pareto`: the short mission with an optimal case swept at 3 weights in
// both scenarios; pareto.csv has one row per run, the figures' scripts are
// written, and nothing but the output directory appears.
TEST(Cli, ParetoWritesTheFrontAndItsFigures) {
  TempDir dir("cli");
  std::string text = read_text(HAMR_MISSION_TEST_DATA "/short_mission.yaml");
  const std::string rel = "airframe: ../../../airframes/octo_ppnnppnn.urdf";
  ASSERT_NE(text.find(rel), std::string::npos);
  text.replace(text.find(rel), rel.size(),
               "airframe: " + (fs::path(HAMR_MISSION_TEST_DATA) / "../../../airframes/octo_ppnnppnn.urdf").string());
  text.replace(text.find("scenarios:"), 10,
               "  Optimal: {policy: optimal, weight: 0.4, concentration: 20, saturation: prioritized}\nscenarios:");
  text.replace(text.find("cases: [Nominal, A, A*, B, B*]"), 30, "cases: [Nominal, A, A*, B, B*, Optimal]");
  const fs::path mission = dir.path() / "m.yaml";
  write_text(mission, text);
  const fs::path out_dir = dir.path() / "out";
  const Outcome o = run_hamr(
      dir, "pareto " + shell_quote(mission.string()) + " --points 3 --no-plots -q -o " + shell_quote(out_dir.string()));
  ASSERT_EQ(o.status, 0) << o.err;
  const std::string csv = read_text(out_dir / "pareto.csv");
  EXPECT_EQ(count_lines(csv), 1 + 5 + 3);  // header, the 5 cases, the 3 weights (only fault_free lists Optimal)
  EXPECT_NE(csv.find("fault_free,Optimal_w050,1,0.5,"), std::string::npos) << csv;
  EXPECT_TRUE(fs::exists(out_dir / "plots" / "pareto_fault_free.gp"));
  EXPECT_TRUE(fs::exists(out_dir / "pareto.md"));
  // No optimal case: one line naming the file, status 2, no output directory.
  const fs::path bad_out = dir.path() / "bad";
  const Outcome bad = run_hamr(dir, "pareto " + shell_quote(HAMR_MISSION_TEST_DATA "/short_mission.yaml") + " -q -o " +
                                        shell_quote(bad_out.string()));
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("no case with policy: optimal"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(bad_out));
}

}  // namespace
}  // namespace hamr::mission::test
