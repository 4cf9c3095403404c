// The commands: `hamr mission --ulog` and `hamr assess` of its logs, of the
// public PX4 logs, and of hostile arguments.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "assess_test_support.hpp"
#include "codegen_test_util.hpp"

namespace {

using hamr::test::CommandResult;
using hamr::test::expect_bad_input;
using hamr::test::hamr_cli;
using hamr::test::read_text;
using hamr::test::TempDir;
namespace fs = std::filesystem;
using nlohmann::json;

json read_json(const fs::path& p) { return json::parse(read_text(p)); }

const std::string kInitial = "0.83,0.95,0.89,0.97,0.94,1.0,1.0,0.72";  // the reference mission's R_i^0

TEST(CliAssess, OfTheMissionsOwnLogs) {
  TempDir tmp("assess-cli");
  const std::string mission = hamr::assess::test::write_short_mission(tmp.path());
  const fs::path runs = tmp.path() / "mission";
  const CommandResult flown = hamr_cli({"mission", mission, "-o", runs.string(), "--ulog", "--no-plots", "-q"}, tmp);
  ASSERT_EQ(flown.status, 0) << flown.err;
  const json table = read_json(runs / "table2.json");
  for (const std::string run : {"fault_free_Nominal", "fault_free_Bstar", "faulty_Nominal", "faulty_Bstar"}) {
    SCOPED_TRACE(run);
    ASSERT_TRUE(fs::is_regular_file(runs / "runs" / (run + ".ulg")));
    ASSERT_TRUE(fs::is_regular_file(runs / "runs" / (run + ".csv")));  // the same base name
    const std::string scenario = run.substr(0, run.rfind('_'));
    const std::string c = run.substr(run.rfind('_') + 1) == "Bstar" ? "B*" : "Nominal";
    const double want = table.at(scenario).at(c).at("R_s_tf");
    for (const char* resample : {"", "10"}) {
      const fs::path out = tmp.path() / (run + "_assessed" + resample);
      std::vector<std::string> args = {"assess",    (runs / "runs" / (run + ".ulg")).string(),
                                       "--mission", mission,
                                       "--initial", kInitial,
                                       "-o",        out.string(),
                                       "--no-plots"};
      if (*resample) args.insert(args.end(), {"--resample", resample});
      const CommandResult r = hamr_cli(args, tmp);
      ASSERT_EQ(r.status, 0) << r.err;
      EXPECT_NE(r.out.find("R_S(t_f) = "), std::string::npos);
      EXPECT_NE(r.out.find("wrote " + (out / "assessment.json").string()), std::string::npos);
      const json a = read_json(out / "assessment.json");
      const double got = a.at("R_S_tf");
      EXPECT_LT(std::abs(got - want) / want, *resample ? 0.05 : 0.02) << got << " vs " << want;
      EXPECT_EQ(a.at("rotors"), 8);
      EXPECT_EQ(a.at("airframe").at("source"), "log parameters");
      EXPECT_EQ(a.at("verdicts").at("single_failures_survived").size(), 8u);
      EXPECT_EQ(a.at("t_m").size(), 8u);
      EXPECT_EQ(a.at("samples").at("assessed"), *resample ? 1201 : 2400);
      EXPECT_TRUE(fs::is_regular_file(out / "assessment.csv"));
      EXPECT_TRUE(fs::is_regular_file(out / "plots" / "thrusts.gp"));
    }
  }
}

TEST(CliAssess, TheSitlLogPrintsOnlyWithoutOutput) {
  TempDir tmp("assess-cli");
  const CommandResult r = hamr_cli({"assess", hamr::assess::test::kSitlLog}, tmp);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("4 rotors (from the log's CA_ROTOR* parameters"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("flight: 11.39 s"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("wrote"), std::string::npos);
  EXPECT_EQ(r.out.find("nan"), std::string::npos);
  EXPECT_EQ(hamr::test::listing(tmp.path()), (std::vector<std::string>{"stderr.txt", "stdout.txt"}));
  const CommandResult quiet = hamr_cli({"assess", hamr::assess::test::kSitlLog, "-q"}, tmp);
  EXPECT_EQ(quiet.status, 0);
  EXPECT_EQ(quiet.out, "");
  EXPECT_EQ(quiet.err, "");
}

TEST(CliAssess, BadInputIsOneLineAndWritesNothing) {
  TempDir tmp("assess-cli");
  const fs::path out = tmp.path() / "out";
  const std::string sitl = hamr::assess::test::kSitlLog, vtol = hamr::assess::test::kVtolLog;
  const std::string quad = HAMR_SOURCE_DIR "/airframes/quad_x.urdf";
  struct Case {
    std::vector<std::string> args;
    std::string message;  ///< "" : any one line
  };
  const std::vector<Case> cases = {
      {{"assess", vtol, "-o", out.string()},
       "hamr: error: " + vtol +
           ": CA_ROTOR_COUNT: missing from the log: the airframe comes from the log's CA_ROTOR_COUNT, "
           "CA_ROTORn_PX .. _KM and MPC_THR_HOVER, or from --airframe FILE.urdf\n"},
      {{"assess", vtol, "--airframe", quad, "--motors", "5,6,7,17", "-o", out.string()},
       "hamr: error: " + vtol +
           ": --motors: rotor 4's channel 17 is outside the log's 8 outputs (actuator_outputs.noutputs): 1 to 8\n"},
      {{"assess", sitl, "--motors", "1,2,3,13", "-o", out.string()},
       "hamr: error: " + sitl +
           ": --motors: rotor 4's channel 13 is outside the log's 12 motors (actuator_motors.control): 1 to 12\n"},
      {{"assess", sitl, "--motors", "1,2,3", "-o", out.string()}, ""},
      {{"assess", sitl, "--motors", "1,2,3,-4", "-o", out.string()}, ""},
      {{"assess", sitl, "--resample", "0", "-o", out.string()},
       "hamr: error: --resample: must lie in [0.001, 10000] Hz, got 0\n"},
      {{"assess", sitl, "--resample", "nan", "-o", out.string()}, ""},
      {{"assess", sitl, "--initial", "1,1", "-o", out.string()},
       "hamr: error: " + sitl + ": --initial: has 2 values but the airframe has 4 rotors (one R_i^0 per rotor)\n"},
      {{"assess", sitl, "--initial", "1,1,1,1.5", "-o", out.string()}, ""},
      {{"assess", sitl, "--mission", sitl, "-o", out.string()}, ""},
      {{"assess", (tmp.path() / "missing.ulg").string(), "-o", out.string()}, ""},
      {{"assess", quad, "-o", out.string()}, ""},
      {{"assess", sitl, "--airframe", sitl, "-o", out.string()}, ""},
  };
  for (const Case& k : cases) {
    SCOPED_TRACE(k.args[1] + " " + k.args[2] + " " + k.args[3]);
    expect_bad_input(hamr_cli(k.args, tmp), k.message, out);
  }
}

TEST(CliAssess, TheVtolWithAnAirframeAndItsMotors) {
  TempDir tmp("assess-cli");
  const fs::path out = tmp.path() / "out";
  const CommandResult r =
      hamr_cli({"assess", hamr::assess::test::kVtolLog, "--airframe", HAMR_SOURCE_DIR "/airframes/quad_x.urdf",
                "--motors", "5,6,7,8", "-o", out.string(), "--no-plots", "-q"},
               tmp);
  ASSERT_EQ(r.status, 0) << r.err;
  const json a = read_json(out / "assessment.json");
  EXPECT_EQ(a.at("thrusts").at("topic"), "actuator_outputs");
  EXPECT_EQ(a.at("thrusts").at("channels"), json({5, 6, 7, 8}));
  EXPECT_EQ(a.at("airframe").at("source"), "file");
  EXPECT_GT(a.at("flight_interval").at("duration_s").get<double>(), 1.0);
}

}  // namespace
