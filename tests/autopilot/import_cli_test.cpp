/// `hamr import`, run as a process: NAME.urdf inside -o, equal to the
/// library's text, accepted by `hamr compile`; bad input (a bad parameter
/// file, a missing mass, an unknown format, a bad option) exits with status
/// 2, one line "hamr: error: FILE: ELEMENT: PROBLEM" and no output at all;
/// names from the command line and the file name stay inside -o.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "autopilot_reference.hpp"
#include "codegen_test_util.hpp"
#include "hamr/autopilot/px4_import.hpp"
#include "hamr/autopilot/px4_parameters.hpp"
#include "hamr/autopilot/qgc_parameter_file.hpp"
#include "hamr/compiler/compiled_airframe.hpp"

namespace hamr {
namespace {

namespace fs = std::filesystem;
using test::hamr_cli;
using test::TempDir;

TEST(CliImport, WritesTheUrdfThatCompileReads) {
  TempDir tmp;
  const fs::path params = tmp / "octo.params";
  const fs::path out = tmp / "out";
  ASSERT_EQ(
      hamr_cli({"export", test::airframe_path("octo_ppnnppnn"), "-f", "px4", "-o", tmp.path().string()}, tmp).status,
      0);
  fs::rename(tmp / "octo_ppnnppnn_px4.params", params);
  const auto r = hamr_cli({"import", "--format", "px4", params.string(), "-o", out.string(), "--mass", "11.8"}, tmp);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(r.out, "wrote " + (out / "octo.urdf").string() + "\n");
  EXPECT_EQ(test::listing(out), std::vector<std::string>{"octo.urdf"});
  autopilot::Px4ImportOptions o;
  o.mass = 11.8;
  const autopilot::ImportedAirframe a =
      autopilot::import_px4_airframe(autopilot::read_qgc_parameter_file(params.string()), params.string(), o);
  EXPECT_EQ(test::read_text(out / "octo.urdf"), a.urdf);
  EXPECT_EQ(a.airframe.mass, 11.8);

  // --name, --inertia, -q; then `hamr compile` takes the file.
  const auto named = hamr_cli({"import", "-f", "px4", params.string(), "-o", out.string(), "--mass", "11.8", "--name",
                               "octo copy", "--inertia", "0.4", "0.4", "0.7", "-q"},
                              tmp);
  ASSERT_EQ(named.status, 0) << named.err;
  EXPECT_EQ(named.out, "");
  const std::string urdf = test::read_text(out / "octo_copy.urdf");
  EXPECT_NE(urdf.find("<robot name=\"octo_copy\">"), std::string::npos);
  EXPECT_NE(urdf.find("ixx=\"0.4\" ixy=\"0\" ixz=\"0\" iyy=\"0.4\" iyz=\"0\" izz=\"0.7\""), std::string::npos);
  const auto compiled =
      hamr_cli({"compile", (out / "octo_copy.urdf").string(), "-o", (tmp / "compiled").string()}, tmp);
  EXPECT_EQ(compiled.status, 0) << compiled.err;
}

TEST(CliImport, MassFromHoverThrust) {
  TempDir tmp;
  const CompiledAirframe c = compile_airframe_file(test::airframe_path("quad_x"));
  // 1.5 kg, 4 x 7.36 N: hover at 1.5 * 9.81 / 29.44 of full thrust.
  test::write_text(tmp / "q.params", autopilot::px4_parameters(c) + "1\t1\tMPC_THR_HOVER\t0.49983016\t9\n");
  const auto r = hamr_cli({"import", "-f", "px4", (tmp / "q.params").string(), "-o", (tmp / "out").string()}, tmp);
  ASSERT_EQ(r.status, 0) << r.err;
  const Airframe a = load_airframe((tmp / "out" / "q.urdf").string());
  EXPECT_NEAR(a.mass, 1.5, 1e-6);
}

TEST(CliImport, BadInputExitsTwoAndWritesNothing) {
  TempDir tmp;
  const fs::path out = tmp / "out";
  const CompiledAirframe c = compile_airframe_file(test::airframe_path("quad_x"));
  const std::string good = autopilot::px4_parameters(c);
  const fs::path bad_line = tmp / "bad_line.params", no_mass = tmp / "no_mass.params", fixed_wing = tmp / "fw.params";
  test::write_text(bad_line, good + "1\t1\tCA_ROTOR0_PX\t0x10\t9\n");
  test::write_text(no_mass, good);
  test::write_text(fixed_wing, "1\t1\tCA_AIRFRAME\t1\t6\n1\t1\tCA_ROTOR_COUNT\t4\t6\n");
  const std::size_t lines = test::lines_of(good).size();
  struct Case {
    std::vector<std::string> args;
    std::string message;  ///< "" : any one line
  };
  const std::vector<Case> cases = {
      {{"import", "-f", "px4", bad_line.string(), "-o", out.string(), "--mass", "1.5"},
       "hamr: error: " + bad_line.string() + ": line " + std::to_string(lines + 1) +
           ": CA_ROTOR0_PX: '0x10' is not a number\n"},
      {{"import", "-f", "px4", no_mass.string(), "-o", out.string()},
       "hamr: error: " + no_mass.string() +
           ": MPC_THR_HOVER: missing: the mass comes from the hover thrust MPC_THR_HOVER or from --mass\n"},
      {{"import", "-f", "px4", fixed_wing.string(), "-o", out.string()},
       "hamr: error: " + fixed_wing.string() +
           ": CA_AIRFRAME: 1 (Fixed-wing) is not a multirotor: hamr imports CA_AIRFRAME 0 (Multirotor, module.yaml)\n"},
      {{"import", "-f", "ardupilot", no_mass.string(), "-o", out.string()},
       "hamr: error: <input>: --format ardupilot: unknown import format (px4)\n"},
      {{"import", "-f", "px4", (tmp / "missing.params").string(), "-o", out.string(), "--mass", "1.5"}, ""},
      {{"import", "-f", "px4", tmp.path().string(), "-o", out.string(), "--mass", "1.5"}, ""},
      {{"import", "-f", "px4", no_mass.string(), "-o", out.string(), "--mass", "nan"}, ""},
      {{"import", "-f", "px4", no_mass.string(), "-o", out.string(), "--mass", "100"}, ""},  // cannot hover
      {{"import", "-f", "px4", no_mass.string(), "-o", out.string(), "--mass", "1.5", "--inertia", "1", "2"}, ""},
      {{"import", "-f", "px4", no_mass.string(), "-o", out.string(), "--mass", "1.5", "--name", ""}, ""},
  };
  for (const Case& k : cases) {
    SCOPED_TRACE(k.args[3] + " " + k.args.back());
    test::expect_bad_input(hamr_cli(k.args, tmp), k.message, out);
  }
}

TEST(CliImport, NamesStayInsideTheOutputDirectory) {
  TempDir tmp;
  const CompiledAirframe c = compile_airframe_file(test::airframe_path("quad_x"));
  // A file name with a line break, quotes and shell syntax; a --name that climbs out of -o.
  const fs::path params = tmp / "q\n$(touch pwned)'\".params";
  test::write_text(params, autopilot::px4_parameters(c));
  const fs::path out = tmp / "out";
  const auto r = hamr_cli({"import", "-f", "px4", params.string(), "-o", out.string(), "--mass", "1.5"}, tmp);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(test::listing(out), std::vector<std::string>{"q___touch_pwned___.urdf"});
  const auto climb = hamr_cli(
      {"import", "-f", "px4", params.string(), "-o", out.string(), "--mass", "1.5", "--name", "../../escaped"}, tmp);
  ASSERT_EQ(climb.status, 0) << climb.err;
  EXPECT_EQ(test::listing(out), (std::vector<std::string>{"______escaped.urdf", "q___touch_pwned___.urdf"}));
  EXPECT_FALSE(fs::exists(tmp / "pwned"));
  EXPECT_FALSE(fs::exists(tmp.path().parent_path() / "escaped.urdf"));
  const std::string urdf = test::read_text(out / "q___touch_pwned___.urdf");
  EXPECT_NE(urdf.find("<robot name=\"q___touch_pwned___\">"), std::string::npos);
  EXPECT_EQ(urdf.find("pwned)"), std::string::npos);
  EXPECT_EQ(urdf.find('"' + std::string("q\n")), std::string::npos);
}

}  // namespace
}  // namespace hamr
