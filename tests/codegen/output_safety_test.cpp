/// `hamr compile` against hostile robot names and output directories
/// (docs/output_safety.md): the file names come from file_name_part, the RBD
/// label through dot_string into `dot` (a separate process fed on standard
/// input), the namespace from identifier() and always compiles, two robots
/// sharing file names in one -o are bad input naming both, a failing dot is
/// an error, a missing dot a warning.

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "codegen_test_util.hpp"
#include "hamr/codegen/generated_header.hpp"
#include "hamr/core/escape.hpp"
#include "hamr/core/file_names.hpp"
#include "hamr/core/names.hpp"
#include "hamr/core/process.hpp"
#include "hostile_names.hpp"
#include "test_urdf.hpp"

namespace hamr {
namespace {

namespace fs = std::filesystem;
using test::TempDir;

using test::count_lines;
using test::hamr_cli;

/// `name` as an XML attribute value.
std::string xml_attribute(const std::string& name) {
  std::string out;
  for (char c : name) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\n': out += "&#10;"; break;
      case '\r': out += "&#13;"; break;
      default: out += c;
    }
  }
  return out;
}

/// The test quadrotor under another robot name, written as dir/file.
std::string robot_urdf(const TempDir& dir, const std::string& file, const std::string& name) {
  const fs::path p = dir / file;
  test::write_text(
      p, test::with(test::quad_urdf(), "<robot name=\"test_quad\">", "<robot name=\"" + xml_attribute(name) + "\">"));
  return p.string();
}

/// A translation unit's includes: every C compatibility header and the
/// common C++ headers of the standard library.
const std::string kStandardHeaders = [] {
  std::string tu;
  for (const char* h : {"cassert",    "cctype",  "cerrno",     "cfenv",    "cfloat",  "cinttypes", "climits",
                        "clocale",    "cmath",   "csetjmp",    "csignal",  "cstdarg", "cstddef",   "cstdint",
                        "cstdio",     "cstdlib", "cstring",    "ctime",    "cuchar",  "cwchar",    "cwctype",
                        "algorithm",  "array",   "atomic",     "bit",      "chrono",  "complex",   "condition_variable",
                        "filesystem", "fstream", "functional", "iostream", "limits",  "map",       "memory",
                        "mutex",      "numeric", "optional",   "random",   "regex",   "set",       "sstream",
                        "string",     "thread",  "vector"}) {
    tu += std::string("#include <") + h + ">\n";
  }
  return tu;
}();

class CompileHostileName : public testing::TestWithParam<test::HostileName> {};

TEST_P(CompileHostileName, FileNamesAreMappedAndNothingRuns) {
  TempDir tmp("hostile");
  const std::string canary = (tmp / "CANARY").string();
  std::string name;
  for (const auto& h : test::hostile_names(canary)) {
    if (h.label == GetParam().label) name = h.text;
  }
  if (name.find('\0') != std::string::npos) GTEST_SKIP() << "XML cannot hold NUL";
  const std::string urdf = robot_urdf(tmp, "robot.urdf", name);
  const fs::path out = tmp / "out";
  const auto r = hamr_cli({"compile", urdf, "-o", out.string()}, tmp);
  EXPECT_FALSE(fs::exists(canary));
  EXPECT_EQ(valid_utf8(r.out), r.out);
  // (Line breaks reach the file as &#10;, &#13;: the parser delivers them as written.)
  if (!valid_name(name)) {  // refused at load by the one name rule, naming the file, nothing written
    test::expect_bad_input(r, "", out);
    EXPECT_EQ(r.err.rfind("hamr: error: " + urdf + ": robot name (line 2): the name '", 0), 0u) << r.err;
    EXPECT_EQ(r.err.find_first_of("\r\x1b"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("\xe2\x80"), std::string::npos) << r.err;
    return;
  }
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const CompiledAirframe c = compile_airframe_file(urdf);
  const std::string base = file_name_part(c.airframe.name, "", "");
  std::vector<std::string> expected = {base + ".hpp", base + ".json", base + "_rbd.dot"};
  if (find_program("dot")) expected.push_back(base + "_rbd.svg");
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(test::listing(out), expected);
  EXPECT_EQ(test::listing(tmp.path()), (std::vector<std::string>{"out", "robot.urdf", "stderr.txt", "stdout.txt"}));
  // The report keeps the name (valid UTF-8), the summary prints it on one line.
  const nlohmann::json j = nlohmann::json::parse(test::read_text(out / (base + ".json")));
  EXPECT_EQ(j.at("name").get<std::string>(), valid_utf8(c.airframe.name));
  EXPECT_EQ(r.out.rfind(printable(c.airframe.name) + ": 4 rotors", 0), 0u) << r.out;
}

INSTANTIATE_TEST_SUITE_P(Names, CompileHostileName, testing::ValuesIn(test::hostile_names("/nonexistent/CANARY")),
                         [](const testing::TestParamInfo<test::HostileName>& info) { return info.param.label; });

// Robot names that are no C++ identifier: the generated headers compile,
// every one in the same translation unit, with the namespace identifier()
// (names whose identifiers coincide, "a b" and "a__b", "int" and "int_", would
// define one namespace twice: one of each here).
TEST(CompileNames, GeneratedHeadersOfKeywordAndMacroNamesCompile) {
  TempDir tmp("identifiers");
  const std::vector<std::string> names = {
      "int",      "class",  "co_await", "and",    "std",    "linux",  "unix",     "INT8_MAX", "SIZE_MAX",
      "UINT64_C", "__x",    "_X",       "3dr",    "a b",    "it's",   "x-y.z",    "$(id)",    "NULL",
      "errno",    "EOF",    "assert",   "stdin",  "stdout", "stderr", "INFINITY", "NAN",      "EXIT_SUCCESS",
      "CHAR_BIT", "NDEBUG", "offsetof", "va_arg", "si_pid", "M_PI",   "SIGINT",   "EDOM"};
  // The standard library's macros are defined before the headers, as in any
  // translation unit that includes its own headers first (NDEBUG as -DNDEBUG).
  std::string tu = kStandardHeaders + "#define NDEBUG\n";
  std::string checks;
  for (std::size_t k = 0; k < names.size(); ++k) {
    SCOPED_TRACE(names[k]);
    const std::string urdf = robot_urdf(tmp, std::string("r") + std::to_string(k) + ".urdf", names[k]);
    const fs::path out = tmp / (std::string("out") + std::to_string(k));
    const auto r = hamr_cli({"compile", urdf, "-o", out.string(), "-q", "--no-svg"}, tmp);
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string id = codegen::identifier(names[k]);
    EXPECT_TRUE(std::regex_match(id, std::regex("[A-Za-z_][A-Za-z0-9_]*"))) << id;
    EXPECT_EQ(id.find("__"), std::string::npos) << id;
    EXPECT_FALSE(id.size() > 1 && id[0] == '_' && std::isupper(static_cast<unsigned char>(id[1]))) << id;
    tu += "#include \"" + (out / (file_name_part(names[k], "", "") + ".hpp")).string() + "\"\n";
    checks += "static_assert(hamr::airframes::" + id + "::kRotorCount == 4);\n";
  }
  EXPECT_EQ(codegen::identifier("int"), "int_");
  EXPECT_EQ(codegen::identifier("std"), "std_");
  EXPECT_EQ(codegen::identifier("linux"), "linux_");
  EXPECT_EQ(codegen::identifier("INT8_MAX"), "INT8_MAX_");
  EXPECT_EQ(codegen::identifier("__x"), "_x");
  EXPECT_EQ(codegen::identifier("_X"), "a_X");
  EXPECT_EQ(codegen::identifier("a__b"), "a_b");
  EXPECT_EQ(codegen::identifier("int_"), "int_");
  EXPECT_EQ(codegen::identifier("octo_ppnnppnn"), "octo_ppnnppnn");
  EXPECT_EQ(codegen::identifier("NULL"), "NULL_");
  EXPECT_EQ(codegen::identifier("errno"), "errno_");
  EXPECT_EQ(codegen::identifier("Octo8"), "Octo8");
  test::write_text(tmp / "all.cpp", tu + checks + "int main() { return 0; }\n");
  // GNU mode (CMake's default, where `linux` and `unix` are macros) and strict mode.
  for (const char* standard : {"-std=gnu++20", "-std=c++20"}) {
    const auto c = test::run_command(
        {HAMR_CXX_COMPILER, standard, "-fsyntax-only", "-Wall", "-Werror", (tmp / "all.cpp").string()}, tmp.path());
    EXPECT_EQ(c.status, 0) << standard << "\n" << c.err;
  }
}

// Every macro the compiler defines once the C++ standard library's headers
// are included (GNU mode, where glibc adds POSIX and GNU macros, and strict
// mode), as printed by -dM: identifier() maps each one's name to a name that
// is no macro, so no header included before the generated one can break it.
TEST(CompileNames, NoMacroOfTheStandardLibraryBecomesANamespace) {
  TempDir tmp("macros");
  test::write_text(tmp / "headers.cpp", kStandardHeaders);
  for (const char* standard : {"-std=gnu++20", "-std=c++20"}) {
    SCOPED_TRACE(standard);
    const auto c =
        test::run_command({HAMR_CXX_COMPILER, standard, "-dM", "-E", (tmp / "headers.cpp").string()}, tmp.path());
    ASSERT_EQ(c.status, 0) << c.err;
    std::set<std::string> macros;
    std::istringstream in(c.out);
    for (std::string line; std::getline(in, line);) {
      std::smatch m;
      if (std::regex_search(line, m, std::regex("^#define ([A-Za-z_][A-Za-z0-9_]*)"))) macros.insert(m[1]);
    }
    ASSERT_GT(macros.size(), 1000u);  // glibc and libstdc++ define thousands
    for (const std::string& macro : macros) {
      const std::string id = codegen::identifier(macro);
      EXPECT_EQ(macros.count(id), 0u) << macro << " -> " << id;
    }
  }
}

// A robot name that leaves no identifier is refused naming its file, before
// anything is written.
TEST(CompileNames, ANameWithoutALetterOrDigitIsRefusedNamingTheFile) {
  TempDir tmp("dots");
  const std::string urdf = robot_urdf(tmp, "dots.urdf", "....");
  const fs::path out = tmp / "out";
  const auto r = hamr_cli({"compile", urdf, "-o", out.string()}, tmp);
  test::expect_bad_input(r,
                         "hamr: error: " + urdf +
                             ": robot name: '....' cannot be turned into a C++ identifier (the "
                             "generated header's namespace): give the robot a name with a letter or a digit\n",
                         out);
}

// "a b", "a.b" and "a/b" share the file names a_b.*: the second robot compiled
// into the same -o is refused, naming both; the same robot again is fine.
TEST(CompileNames, RobotsSharingFileNamesInOneOutputAreRefused) {
  TempDir tmp("collide");
  const fs::path out = tmp / "out";
  ASSERT_EQ(hamr_cli({"compile", robot_urdf(tmp, "first.urdf", "a b"), "-o", out.string(), "-q"}, tmp).status, 0);
  ASSERT_EQ(hamr_cli({"compile", robot_urdf(tmp, "again.urdf", "a b"), "-o", out.string(), "-q"}, tmp).status, 0);
  const std::string before = test::read_text(out / "a_b.json");
  for (const char* other : {"a.b", "a/b"}) {
    SCOPED_TRACE(other);
    const std::string urdf = robot_urdf(tmp, "second.urdf", other);
    const auto r = hamr_cli({"compile", urdf, "-o", out.string(), "-q"}, tmp);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(count_lines(r.err), 1) << r.err;
    EXPECT_EQ(r.err, "hamr: error: " + urdf + ": robot name: robot '" + other + "' and robot 'a b' (in " +
                         (out / "a_b.json").string() +
                         ") map to the same output files a_b.*; rename one of them or "
                         "use another -o\n");
    EXPECT_EQ(test::read_text(out / "a_b.json"), before);
  }
}

// An earlier report is read for its robot name through the input gate: a
// FIFO planted as NAME.json (which a plain stream would wait on forever) or
// a file above the report limit is no report, and is replaced.
TEST(CompileOutput, PlantedFifoAsTheReportIsReplacedWithoutBlocking) {
  TempDir tmp("fifo");
  const fs::path out = tmp / "out";
  fs::create_directories(out);
  ASSERT_EQ(::mkfifo((out / "quad_x.json").c_str(), 0600), 0);
  const auto r =
      hamr_cli({"compile", test::airframe_path("quad_x"), "-o", out.string(), "-q", "--no-svg"}, tmp, "timeout 60 ");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(out / "quad_x.json")));
  EXPECT_EQ(nlohmann::json::parse(test::read_text(out / "quad_x.json")).at("name"), "quad_x");
}

TEST(CompileOutput, AFailingDotIsAnErrorAndLeavesNoOutput) {
  TempDir tmp("dot");
  const std::string env = test::fake_program(tmp.path(), "dot", "Error: fake dot: syntax error in line 1", 1);
  const fs::path out = tmp / "out";
  const auto r = hamr_cli({"compile", test::airframe_path("quad_x"), "-o", out.string()}, tmp, env);
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_EQ(r.err, "hamr: error: " + (out / "quad_x_rbd.svg").string() +
                       ": dot failed: exit status 1: Error: fake dot: syntax error in line 1\n");
  EXPECT_EQ(r.out, "");
  EXPECT_FALSE(fs::exists(out));
}

TEST(CompileOutput, AMissingDotIsAWarningAndTheRestIsWritten) {
  TempDir tmp("dot");
  const fs::path out = tmp / "out";
  const auto r =
      hamr_cli({"compile", test::airframe_path("quad_x"), "-o", out.string(), "-q"}, tmp, "env PATH=/nonexistent ");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err.rfind("hamr: warning: Graphviz dot is not on PATH", 0), 0u) << r.err;
  EXPECT_EQ(count_lines(r.err), 1);
  EXPECT_EQ(test::listing(out), (std::vector<std::string>{"quad_x.hpp", "quad_x.json", "quad_x_rbd.dot"}));
}

TEST(CompileOutput, PlantedSymbolicLinkIsReplacedNotFollowed) {
  TempDir tmp("symlink");
  const fs::path victim = tmp / "victim.txt";
  test::write_text(victim, "precious");
  const fs::path out = tmp / "out";
  fs::create_directories(out);
  fs::create_symlink(victim, out / "quad_x.hpp");
  fs::create_symlink(victim, out / "quad_x.json");
  const auto r = hamr_cli({"compile", test::airframe_path("quad_x"), "-o", out.string(), "-q", "--no-svg"}, tmp);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(test::read_text(victim), "precious");
  EXPECT_FALSE(fs::is_symlink(out / "quad_x.hpp"));
  EXPECT_NE(test::read_text(out / "quad_x.hpp").find("namespace hamr::airframes::quad_x"), std::string::npos);
}

// The exit-status contract (frameworks/cli/main.cpp) for the command line.
TEST(CompileCli, CommandLineErrorsAreStatus2WithThePrefix) {
  TempDir tmp;
  const std::string urdf = test::airframe_path("quad_x");
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"compile"}, "hamr: error: urdf is required"},
      {{"compile", urdf, "--bogus"}, "hamr: error: The following argument was not expected: --bogus"},
      {{"compile", urdf, "-g", "nan"}, "hamr: error: --gravity: 'nan' is not a finite number"},
      {{"compile", urdf, "-g", "0"}, "hamr: error: --gravity: must lie in [0.01, 1000] m/s^2, got 0"},
      {{"compile", urdf, "-g", "1e400"}, "hamr: error: --gravity: '1e400' is not a finite number"},
      {{"compile", urdf, "-g", "9.81x"}, "hamr: error: --gravity: '9.81x' is not a number"},
      {{"bogus"},
       "hamr: error: unknown command 'bogus' (the commands: compile, mission, campaign, calibrate, pareto, export, "
       "import, assess)"},
      {{}, "hamr: error: A subcommand is required"},
  };
  for (const auto& [args, message] : cases) {
    SCOPED_TRACE(args.empty() ? "" : args.back());
    const auto r = hamr_cli(args, tmp);
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err, message + "\n");
    EXPECT_EQ(r.out, "");
  }
  for (const char* help : {"--help", "-h"}) {
    const auto r = hamr_cli({"compile", help}, tmp);
    EXPECT_EQ(r.status, 0);
    EXPECT_NE(r.out.find("Usage: "), std::string::npos) << r.out;
  }
}

}  // namespace
}  // namespace hamr
