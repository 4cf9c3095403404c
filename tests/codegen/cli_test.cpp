/// The `hamr compile` command, run as a process: success prints the summary
/// and writes the outputs; every bad input exits with status 2, one line
/// "hamr: error: FILE: ELEMENT: PROBLEM" on stderr, and leaves the output
/// directory untouched (not even created). An uncontrollable but valid
/// airframe is not an error.

#include <gtest/gtest.h>

#include <cmath>
#include <ostream>
#include <string>
#include <vector>

#include "codegen_test_util.hpp"
#include "hamr/codegen/generated_header.hpp"
#include "hamr/codegen/report.hpp"
#include "hamr/compiler/compiled_airframe.hpp"
#include "test_urdf.hpp"

namespace hamr {
namespace {

namespace fs = std::filesystem;
using test::TempDir;

using test::count_lines;
using test::hamr_cli;
const std::string kAirframeData = std::string(HAMR_SOURCE_DIR) + "/tests/airframe/data/";

TEST(CliCompile, SuccessPrintsSummaryAndWritesFiles) {
  TempDir tmp;
  const std::string urdf = test::airframe_path("octo_ppnnppnn");
  const fs::path out = tmp / "out";
  const auto r = hamr_cli({"compile", urdf, "-o", out.string(), "--no-svg"}, tmp);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const CompiledAirframe c = compile_airframe_file(urdf);
  EXPECT_EQ(r.out.rfind(codegen::summary(c), 0), 0u) << r.out;
  for (const char* f : {"octo_ppnnppnn.json", "octo_ppnnppnn.hpp", "octo_ppnnppnn_rbd.dot"}) {
    EXPECT_NE(r.out.find("wrote " + (out / f).string()), std::string::npos) << f << "\n" << r.out;
  }
  EXPECT_EQ(test::listing(out),
            (std::vector<std::string>{"octo_ppnnppnn.hpp", "octo_ppnnppnn.json", "octo_ppnnppnn_rbd.dot"}));
  // The files are the compiler's outputs for the same file.
  const nlohmann::json j = nlohmann::json::parse(test::read_text(out / "octo_ppnnppnn.json"));
  EXPECT_EQ(j, codegen::report_json(c));
  EXPECT_EQ(test::read_text(out / "octo_ppnnppnn.hpp"), codegen::generate_header(c));
}

TEST(CliCompile, QuietGravityAndSvg) {
  TempDir tmp;
  const auto r =
      hamr_cli({"compile", test::airframe_path("quad_x"), "-o", tmp.path().string(), "-q", "-g", "9.5"}, tmp);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, "");
  const nlohmann::json j = nlohmann::json::parse(test::read_text(tmp / "quad_x.json"));
  EXPECT_EQ(j.at("gravity").get<double>(), 9.5);
  EXPECT_DOUBLE_EQ(j.at("hover_thrust").get<double>(), j.at("mass").get<double>() * 9.5);
  if (std::system("command -v dot >/dev/null 2>&1") == 0) {
    EXPECT_TRUE(fs::is_regular_file(tmp / "quad_x_rbd.svg"));
  }
}

TEST(CliCompile, NonPositiveGravityIsRejectedBeforeWriting) {
  TempDir tmp;
  const fs::path out = tmp / "out";
  const auto r = hamr_cli({"compile", test::airframe_path("quad_x"), "-o", out.string(), "-g", "0"}, tmp);
  EXPECT_NE(r.status, 0);
  EXPECT_FALSE(fs::exists(out));
}

// The option's text in hamr's number syntax and within limits::kGravity,
// named in the message; nothing written.
TEST(CliCompile, GravityOptionIsChecked) {
  TempDir tmp;
  const fs::path out = tmp / "out";
  for (const auto& [value, problem] : std::vector<std::pair<std::string, std::string>>{
           {"nan", "--gravity: 'nan' is not a finite number"},
           {"inf", "--gravity: 'inf' is not a finite number"},
           {"9.81x", "--gravity: '9.81x' is not a number"},
           {"1e6", "--gravity: must lie in [0.01, 1000] m/s^2, got 1e+06"}}) {
    SCOPED_TRACE(value);
    const auto r = hamr_cli({"compile", test::airframe_path("quad_x"), "-o", out.string(), "--gravity", value}, tmp);
    EXPECT_NE(r.status, 0);
    EXPECT_NE(r.err.find(problem), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out));
  }
}

struct BadInput {
  std::string name;     ///< test label and file stem
  std::string xml;      ///< file contents ("" with `path` set: use that file)
  std::string path;     ///< an existing file to compile instead of xml
  std::string problem;  ///< must appear in the message
  /// gtest prints the parameter by name (ctest lists the test names).
  friend void PrintTo(const BadInput& b, std::ostream* os) { *os << b.name; }
};

std::string without_element(const std::string& xml, const std::string& tag, const std::string& after) {
  const auto b = xml.find("<" + tag + ">", xml.find(after));
  const auto e = xml.find("</" + tag + ">", b) + tag.size() + 3;
  std::string out = xml;
  return out.erase(b, e - b);
}

std::vector<BadInput> bad_inputs() {
  using test::quad_urdf;
  using test::with;
  using test::with_all;
  const std::string q = quad_urdf();
  std::string three_rotors = q;
  {
    const auto b = three_rotors.find("  <gazebo>", three_rotors.find("rotor_3_joint"));
    const auto e = three_rotors.find("</gazebo>\n", b) + 10;
    three_rotors.erase(b, e - b);
  }
  return {
      {"not_xml", "", kAirframeData + "not_xml.urdf", "not well-formed XML"},
      {"not_urdf", "", kAirframeData + "not_urdf.sdf", "not a URDF"},
      {"missing_joint", with(q, "<jointName>rotor_2_joint<", "<jointName>rotor_9_joint<"), "",
       "jointName 'rotor_9_joint' names no joint"},
      {"duplicate_rotor", with(q, "<jointName>rotor_3_joint<", "<jointName>rotor_1_joint<"), "", "duplicate rotor"},
      {"missing_constant", without_element(q, "motorConstant", "motor_1"), "", "missing required <motorConstant>"},
      {"negative_constant", with(q, "<momentConstant>0.016<", "<momentConstant>-0.016<"), "",
       "momentConstant must lie in [1e-12, 1000] m, got -0.016"},
      {"unknown_direction", with(q, "<turningDirection>ccw<", "<turningDirection>clockwise<"), "",
       "unknown turningDirection 'clockwise'"},
      {"nan_constant", with(q, "<motorConstant>1e-5<", "<motorConstant>nan<"), "", "is not a finite number"},
      {"inf_constant", with(q, "<maxRotVelocity>1000<", "<maxRotVelocity>inf<"), "", "is not a finite number"},
      {"three_rotors", three_rotors, "", "at least 4 are needed"},
      {"cannot_hover", with_all(q, "<motorConstant>1e-5<", "<motorConstant>1e-7<"), "", "cannot hover"},
      {"nonexistent", "", kAirframeData + "no_such_airframe.urdf", "cannot be opened"},
      // Hostile inputs (hamr/core/input_file.hpp, input_limits.hpp): not regular files, finite but huge
      // numbers (a joint at 1e200 m crashed the exact arithmetic with SIGFPE).
      {"directory", "", kAirframeData, "file: is a directory, not a regular file"},
      {"dev_zero", "", "/dev/zero", "file: is a character device, not a regular file"},
      {"huge_joint_origin", with(q, "<origin xyz=\"0 -0.2 0\"", "<origin xyz=\"0 1e200 0\""), "",
       "joint 'rotor_1_joint' <origin> (line "},
      {"huge_inertial_origin",
       with(q, "<origin xyz=\"0 0 0\" rpy=\"0 0 0\"/>\n      <mass",
            "<origin xyz=\"1e160 0 0\" rpy=\"0 0 0\"/>\n      <mass"),
       "", "must lie in [-1000, 1000] m, got 1e+160"},
  };
}

class CliBadInput : public testing::TestWithParam<BadInput> {};

TEST_P(CliBadInput, ExitTwoOneLineNoOutput) {
  const BadInput& b = GetParam();
  TempDir tmp;
  std::string file = b.path;
  if (file.empty()) {
    file = (tmp / (b.name + ".urdf")).string();
    test::write_text(file, b.xml);
  }
  // Output directory that does not exist: it must not be created.
  const fs::path missing = tmp / "out_missing";
  auto r = hamr_cli({"compile", file, "-o", missing.string()}, tmp);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  EXPECT_EQ(r.err.back(), '\n');
  EXPECT_EQ(r.err.rfind("hamr: error: " + file + ": ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find(b.problem), std::string::npos) << "'" << b.problem << "' not in: " << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_FALSE(fs::exists(missing));

  // Existing empty output directory: it stays empty.
  const fs::path existing = tmp / "out_existing";
  fs::create_directory(existing);
  r = hamr_cli({"compile", file, "-o", existing.string(), "-q"}, tmp);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  EXPECT_TRUE(test::listing(existing).empty());
}

INSTANTIATE_TEST_SUITE_P(Cases, CliBadInput, testing::ValuesIn(bad_inputs()),
                         [](const testing::TestParamInfo<BadInput>& info) { return info.param.name; });

// The rotors all spin the same way: thrust for hover, no yaw authority. Valid input, no RBD.
TEST(CliCompile, UncontrollableAirframeIsNotAnError) {
  TempDir tmp;
  const fs::path urdf = tmp / "same_spin.urdf";
  test::write_text(urdf, test::with_all(test::quad_urdf(), "<turningDirection>ccw<", "<turningDirection>cw<"));
  const fs::path out = tmp / "out";
  const auto r = hamr_cli({"compile", urdf.string(), "-o", out.string(), "--no-svg"}, tmp);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_NE(r.out.find("NOT controllable"), std::string::npos) << r.out;
  const nlohmann::json j = nlohmann::json::parse(test::read_text(out / "test_quad.json"));
  EXPECT_FALSE(j.at("acai").at("healthy_controllable").get<bool>());
  EXPECT_LE(j.at("acai").at("healthy").get<double>(), 0.0);
  EXPECT_EQ(j.at("rbd").at("source"), "none");
  EXPECT_TRUE(j.at("rbd").at("path_sets").empty());
  EXPECT_TRUE(j.at("controllable_quadrotors").empty());
  EXPECT_TRUE(fs::is_regular_file(out / "test_quad.hpp"));
  EXPECT_TRUE(fs::is_regular_file(out / "test_quad_rbd.dot"));
}

// --margin N sets the verdict margin epsilon (docs/verdict_rule.md): in the report and the summary.
TEST(CliCompile, MarginOption) {
  TempDir tmp;
  const auto r = hamr_cli(
      {"compile", test::airframe_path("hexa_pnpnpn_repr"), "-o", tmp.path().string(), "--no-svg", "--margin", "0.01"},
      tmp);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("verdict margin 0.01 N (--margin)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("boundary decisions: 23"), std::string::npos) << r.out;
  const nlohmann::json j = nlohmann::json::parse(test::read_text(tmp / "hexa_pnpnpn_repr.json"));
  EXPECT_EQ(j.at("verdict_rule").at("margin").get<double>(), 0.01);
  EXPECT_EQ(j.at("verdict_rule").at("margin_source"), "--margin");
  for (const auto& b : j.at("acai").at("single_failure_boundary")) EXPECT_TRUE(b.get<bool>());
  // The default is stated too.
  const auto d =
      hamr_cli({"compile", test::airframe_path("hexa_pnpnpn_repr"), "-o", tmp.path().string(), "--no-svg"}, tmp);
  ASSERT_EQ(d.status, 0) << d.err;
  EXPECT_NE(d.out.find("(default)"), std::string::npos) << d.out;
  // Out of range: a negative margin is an option error, one above F/4 bad input naming the file.
  const fs::path out = tmp / "out";
  const auto neg = hamr_cli({"compile", test::airframe_path("quad_x"), "-o", out.string(), "--margin", "-1"}, tmp);
  EXPECT_NE(neg.status, 0);
  const auto big = hamr_cli({"compile", test::airframe_path("quad_x"), "-o", out.string(), "--margin", "1e6"}, tmp);
  EXPECT_EQ(big.status, 2) << big.err;
  EXPECT_EQ(count_lines(big.err), 1) << big.err;
  EXPECT_NE(big.err.find("--margin"), std::string::npos) << big.err;
  EXPECT_FALSE(fs::exists(out));
}

// A joint origin of 1e160 used to end the process with SIGFPE inside GMP (an infinity reached
// the exact arithmetic); now the process exits normally with one line on stderr and no output.
TEST(CliCompile, HugeNumbersEndInAnErrorNotASignal) {
  TempDir tmp;
  const fs::path urdf = tmp / "far.urdf";
  test::write_text(urdf, test::with(test::quad_urdf(), "<origin xyz=\"0.2 0 0\"", "<origin xyz=\"1e160 0 0\""));
  const fs::path out = tmp / "out";
  const auto r = hamr_cli({"compile", urdf.string(), "-o", out.string()}, tmp);
  EXPECT_TRUE(r.status == 1 || r.status == 2) << "status " << r.status << ": " << r.err;
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  EXPECT_EQ(r.err.rfind("hamr: error: ", 0), 0u) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

// Not bad input (the output cannot be written): a different status, still one line, no stdout.
TEST(CliCompile, UnwritableOutputIsOneLineStatusOne) {
  TempDir tmp;
  test::write_text(tmp / "a_file", "x");
  const auto r = hamr_cli({"compile", test::airframe_path("quad_x"), "-o", (tmp / "a_file/sub").string()}, tmp);
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  EXPECT_EQ(r.err.rfind("hamr: error: ", 0), 0u) << r.err;
  EXPECT_EQ(r.out, "");
}

}  // namespace
}  // namespace hamr
