/// `hamr export`, run as a process: one file per format inside -o, named
/// through the one name -> file-name mapping, equal to the library's text;
/// bad input (unknown format, what the autopilot cannot represent, a bad
/// airframe) exits with status 2, one line "hamr: error: FILE: ELEMENT:
/// PROBLEM" and no output at all. Names and paths from files never break out
/// of the comments.

#include <gtest/gtest.h>

#include <regex>
#include <string>
#include <vector>

#include "autopilot_reference.hpp"
#include "codegen_test_util.hpp"
#include "hamr/autopilot/export.hpp"
#include "hamr/compiler/compiled_airframe.hpp"
#include "test_airframes.hpp"

namespace hamr {
namespace {

namespace fs = std::filesystem;
using test::hamr_cli;
using test::TempDir;

TEST(CliExport, WritesOneFilePerFormat) {
  TempDir tmp;
  const std::string urdf = test::airframe_path("octo_ppnnppnn");
  const CompiledAirframe c = compile_airframe_file(urdf);
  const fs::path out = tmp / "out";
  // The reference octorotor is no stock frame: the stock order is the URDF's, ArduPilot gets the script.
  const struct {
    const char* format;
    std::vector<std::string> files;
    autopilot::Autopilot autopilot;
  } cases[] = {
      {"px4", {"octo_ppnnppnn_px4.params"}, autopilot::Autopilot::PX4},
      {"ardupilot", {"octo_ppnnppnn_ardupilot.parm", "octo_ppnnppnn_ardupilot.lua"}, autopilot::Autopilot::ArduPilot},
      {"betaflight", {"octo_ppnnppnn_betaflight.txt"}, autopilot::Autopilot::Betaflight}};
  for (const auto& k : cases) {
    const auto r = hamr_cli({"export", urdf, "--format", k.format, "-o", out.string()}, tmp);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, "");
    std::string wrote;
    for (const std::string& file : k.files) wrote += "wrote " + (out / file).string() + "\n";
    EXPECT_EQ(r.out, wrote);
    const std::vector<autopilot::ExportedFile> files = autopilot::export_airframe(c, k.autopilot);
    ASSERT_EQ(files.size(), k.files.size());
    for (std::size_t i = 0; i < files.size(); ++i) {
      EXPECT_EQ(files[i].file_name, k.files[i]);
      EXPECT_EQ(test::read_text(out / k.files[i]), files[i].text);
    }
  }
  EXPECT_EQ(test::listing(out), (std::vector<std::string>{"octo_ppnnppnn_ardupilot.lua", "octo_ppnnppnn_ardupilot.parm",
                                                          "octo_ppnnppnn_betaflight.txt", "octo_ppnnppnn_px4.params"}));
  const auto quiet = hamr_cli({"export", urdf, "-f", "px4", "-o", out.string(), "-q"}, tmp);
  EXPECT_EQ(quiet.status, 0);
  EXPECT_EQ(quiet.out, "");
}

TEST(CliExport, BadInputExitsTwoAndWritesNothing) {
  TempDir tmp;
  const fs::path out = tmp / "out";
  const std::string dodeca = test::airframe_path("dodeca_y12");
  struct Case {
    std::vector<std::string> args;
    std::string message;
  };
  const std::vector<Case> cases = {
      {{"export", dodeca, "--format", "betaflight", "-o", out.string()},
       "hamr: error: " + dodeca +
           ": --format betaflight: 12 rotors: Betaflight takes at most 8 (MAX_SUPPORTED_MOTORS)\n"},
      {{"export", dodeca, "--format", "inav", "-o", out.string()},
       "hamr: error: <input>: --format inav: unknown format (px4, ardupilot or betaflight)\n"},
      {{"export", (tmp / "missing.urdf").string(), "--format", "px4", "-o", out.string()}, ""},
  };
  for (const Case& k : cases) {
    SCOPED_TRACE(k.args[3]);
    test::expect_bad_input(hamr_cli(k.args, tmp), k.message, out);
  }
}

TEST(CliExport, HostileNamesStayInsideComments) {
  // A robot name and a file name with line breaks, '#' and Lua/CLI syntax must not become
  // commands: every line is a comment or one of the commands the readers accept.
  Airframe a = test::quadrotor_x();
  a.name = "evil\nmixer QUADX # ]]\r\nMotorsMatrix:init(1)";
  a.source_file = "/tmp/x\nsave\n--[[.urdf";
  const CompiledAirframe c = compile_airframe(a);
  for (autopilot::Autopilot ap :
       {autopilot::Autopilot::PX4, autopilot::Autopilot::ArduPilot, autopilot::Autopilot::Betaflight}) {
    SCOPED_TRACE(autopilot::to_string(ap));
    const std::vector<autopilot::ExportedFile> files = autopilot::export_airframe(c, ap);
    for (const autopilot::ExportedFile& g : files) {
      EXPECT_EQ(g.file_name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_."),
                std::string::npos)
          << g.file_name;
      for (const std::string& line : test::lines_of(g.text)) {
        for (char ch : line) EXPECT_TRUE(ch == '\t' || (ch >= 0x20 && ch <= 0x7e)) << "control character in: " << line;
        if (ap == autopilot::Autopilot::ArduPilot && g.file_name.ends_with(".parm") && !line.starts_with("#")) {
          EXPECT_TRUE(std::regex_match(line, std::regex(R"(^[A-Z0-9_]+ -?\d+$)"))) << "not a parameter: " << line;
        }
      }
    }
    const autopilot::ExportedFile f = files.back();  // the .params, the script, the CLI text
    EXPECT_EQ(f.file_name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_."),
              std::string::npos)
        << f.file_name;
    for (const std::string& line : test::lines_of(f.text)) {
      for (char ch : line) EXPECT_TRUE(ch == '\t' || (ch >= 0x20 && ch <= 0x7e)) << "control character in: " << line;
    }
    if (ap == autopilot::Autopilot::PX4) {
      const test::Px4File p = test::read_px4(f.text);
      EXPECT_EQ(p.value.size(), 5u + 4u + 8u * 4u);
    } else if (ap == autopilot::Autopilot::ArduPilot) {
      int init_count = 0;
      std::vector<int> order;
      EXPECT_EQ(test::read_ardupilot(f.text, init_count, order).rows(), 4);
      EXPECT_EQ(init_count, 4);
      for (const std::string& line : test::lines_of(f.text)) {
        EXPECT_EQ(line.rfind("--[", 0), std::string::npos) << "a Lua long comment: " << line;
      }
    } else {
      EXPECT_EQ(test::read_betaflight(f.text).rows(), 4);
    }
  }
}

}  // namespace
}  // namespace hamr

namespace hamr {
namespace {

TEST(CliExport, NameOptionNamesHeaderAndNamespace) {
  // hamr_add_airframe(NAME ...) runs `hamr compile --name NAME`: NAME, not the robot name, names the
  // header and its namespace; a NAME that hamr's name rules would change is refused (nothing written).
  test::TempDir tmp;
  const fs::path out = tmp / "out";
  const std::string urdf = test::airframe_path("quad_x");
  const auto r = test::hamr_cli({"compile", urdf, "--name", "my_quad", "-o", out.string(), "-q", "--no-svg"}, tmp);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string header = test::read_text(out / "my_quad.hpp");
  EXPECT_NE(header.find("namespace hamr::airframes::my_quad {"), std::string::npos);
  EXPECT_NE(header.find("kName[] = \"my_quad\""), std::string::npos);
  EXPECT_FALSE(fs::exists(out / "quad_x.hpp"));
  const struct {
    const char* name;
    const char* message;
  } bad[] = {
      {"my-quad",
       "hamr: error: <input>: --name my-quad: not a C++ namespace name: hamr's name rule makes it 'my_quad'\n"},
      {"my quad", "hamr: error: <input>: --name my quad: not a file name: hamr's name rule makes it 'my_quad'\n"},
      {"int", "hamr: error: <input>: --name int: not a C++ namespace name: hamr's name rule makes it 'int_'\n"}};
  for (const auto& k : bad) {
    SCOPED_TRACE(k.name);
    const fs::path o = tmp / "bad";
    test::expect_bad_input(test::hamr_cli({"compile", urdf, "--name", k.name, "-o", o.string()}, tmp), k.message, o);
  }
  // hamr export --name names the files too.
  const auto e = test::hamr_cli(
      {"export", urdf, "-f", "px4", "--motor-order", "urdf", "--name", "my_quad", "-o", out.string()}, tmp);
  ASSERT_EQ(e.status, 0) << e.err;
  EXPECT_EQ(e.out, "wrote " + (out / "my_quad_px4.params").string() + "\n");
}

}  // namespace
}  // namespace hamr
