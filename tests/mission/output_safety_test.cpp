// `hamr mission` against hostile names and hostile output directories
// (docs/output_safety.md): names reach file names through file_name_part and
// gnuplot through gnuplot_string, no command runs (the canary file is never
// created), two names sharing a file are bad input naming both, outputs
// appear all at once inside -o and never through a symbolic link, a failing
// gnuplot is an error, a missing one a warning, and the files do not depend
// on the thread count.

#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hamr/core/escape.hpp"
#include "hamr/core/file_names.hpp"
#include "hamr/core/names.hpp"
#include "hostile_names.hpp"
#include "mission_test_support.hpp"

namespace hamr::mission::test {
namespace {

using hamr::test::CommandResult;
using hamr::test::listing;
using hamr::test::shell_quote;

const std::string kShortMission = HAMR_MISSION_TEST_DATA "/short_mission.yaml";

/// The short mission (120 s) with the airframe as an absolute path, its cases
/// and scenarios replaced by `cases` ({name: policy}) and `scenarios`
/// ({name: [case names]}, no faults), written as dir/name.
std::string write_short_mission(const TempDir& dir, const std::string& name,
                                const std::vector<std::pair<std::string, std::string>>& cases,
                                const std::vector<std::pair<std::string, std::vector<std::string>>>& scenarios) {
  YAML::Node root = YAML::LoadFile(kShortMission);
  root["airframe"] = kReferenceAirframe;
  YAML::Node c(YAML::NodeType::Map), s(YAML::NodeType::Map);
  for (const auto& [case_name, policy] : cases) c[case_name]["policy"] = policy;
  for (const auto& [scenario, list] : scenarios) {
    s[scenario]["faults"] = YAML::Node(YAML::NodeType::Sequence);
    for (const auto& n : list) s[scenario]["cases"].push_back(n);
  }
  root["cases"] = c;
  root["scenarios"] = s;
  const fs::path p = dir.path() / name;
  write_text(p, emit(root));
  return p.string();
}

/// Every byte of console text is printable or a line end.
void expect_printable_lines(const std::string& text) {
  for (char c : text) {
    const auto u = static_cast<unsigned char>(c);
    EXPECT_TRUE(u == '\n' || (u >= 0x20 && u != 0x7F)) << "byte " << int(u) << " in: " << printable(text);
  }
  EXPECT_EQ(valid_utf8(text), text);
}

class MissionHostileName : public testing::TestWithParam<hamr::test::HostileName> {};

// The name is a scenario and a case at once; the figures are rendered.
TEST_P(MissionHostileName, NamesReachNoCommandAndEveryFileIsInsideTheOutput) {
  TempDir dir("hostile");
  const std::string canary = (dir.path() / "CANARY").string();
  std::string name;
  for (const auto& h : hamr::test::hostile_names(canary)) {
    if (h.label == GetParam().label) name = h.text;
  }
  const std::string mission =
      write_short_mission(dir, "m.yaml", {{name, "Nominal"}, {"B", "B"}}, {{name, {name, "B"}}});
  const fs::path out = dir.path() / "out";
  const CommandResult r = run_hamr(dir, "mission " + shell_quote(mission) + " -o " + shell_quote(out.string()));
  expect_printable_lines(r.out);
  expect_printable_lines(r.err);
  EXPECT_FALSE(fs::exists(canary)) << "a name ran a command";
  if (!valid_name(name)) {  // the one name rule refuses it at load: one line naming the file, nothing flown or written
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(count_lines(r.err), 1) << r.err;
    EXPECT_EQ(r.err.rfind("hamr: error: " + mission + ": cases: the name '", 0), 0u) << r.err;
    EXPECT_EQ(r.out, "");
    EXPECT_FALSE(fs::exists(out));
    return;
  }
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const std::string part = file_name_part(name, "", "");
  const std::vector<std::string> figures = {"altitude", "component_reliability", "system_reliability",
                                            "thrusts",  "tracking_errors",       "trajectory"};
  std::vector<std::string> expected = {"index.html", "runs/" + part + "_" + part + ".csv", "runs/" + part + "_B.csv",
                                       "table2.json", "table2.md"};
  for (const std::string& f : figures) {
    for (const char* ext : {".gp", ".png", ".svg"}) expected.push_back("plots/" + f + "_" + part + ext);
  }
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(files_under(out), expected);
  EXPECT_EQ(listing(dir.path()), (std::vector<std::string>{"m.yaml", "out", "stderr.txt", "stdout.txt"}));
  // table2.json holds the names (as valid UTF-8), table2.md one line per run.
  const nlohmann::json j = nlohmann::json::parse(read_text(out / "table2.json"));
  ASSERT_TRUE(j.contains(valid_utf8(name))) << j.dump();
  EXPECT_EQ(j.at(valid_utf8(name)).size(), 2u);
  const std::string md = read_text(out / "table2.md");
  expect_printable_lines(md);
  int rows = 0;
  std::istringstream lines(md);
  for (std::string l; std::getline(lines, l);) rows += l.rfind("| ", 0) == 0 ? 1 : 0;
  EXPECT_EQ(rows, 3) << "the header and one row per run:\n" << md;
  // index.html holds the name only through html_text: no markup of its own.
  const std::string page = read_text(out / "index.html");
  EXPECT_NE(page.find("<td class=\"name\">" + html_text(name) + "</td>"), std::string::npos);
  if (name.find_first_of("<>&\"'") != std::string::npos) {
    EXPECT_EQ(page.find(name), std::string::npos);
  }
}

INSTANTIATE_TEST_SUITE_P(Names, MissionHostileName, testing::ValuesIn(hamr::test::hostile_names("/nonexistent/CANARY")),
                         [](const testing::TestParamInfo<hamr::test::HostileName>& info) { return info.param.label; });

/// Bad input: status 2, one line starting with `prefix` and holding `needle`, no output.
void expect_collision(const TempDir& dir, const std::string& mission, const std::string& prefix,
                      const std::string& needle) {
  const fs::path out = dir.path() / "out";
  const CommandResult r = run_hamr(dir, "mission " + shell_quote(mission) + " -o " + shell_quote(out.string()));
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  EXPECT_EQ(r.err.rfind("hamr: error: " + mission + ": " + prefix, 0), 0u) << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "") << "nothing is flown";
  EXPECT_FALSE(fs::exists(out));
}

TEST(MissionFileNames, CasesAStarAndAstarCollide) {
  TempDir dir("names");
  const std::string m = write_short_mission(dir, "m.yaml", {{"A*", "A*"}, {"Astar", "A"}}, {{"s", {"A*", "Astar"}}});
  expect_collision(
      dir, m, "scenarios.s.cases[1]: ",
      "scenario 's', case 'Astar' and scenario 's', case 'A*' map to the same output file runs/s_Astar.csv");
}

TEST(MissionFileNames, ScenariosABAndADotBCollide) {
  TempDir dir("names");
  for (const char* other : {"a.b", "a/b", "A B"}) {
    SCOPED_TRACE(other);
    const std::string m = write_short_mission(dir, "m.yaml", {{"N", "Nominal"}}, {{"a b", {"N"}}, {other, {"N"}}});
    expect_collision(dir, m, "scenarios.", "and scenario 'a b' map to the same output file plots/*_");
  }
}

TEST(MissionFileNames, NamesEqualUpToCaseCollide) {
  TempDir dir("names");
  const std::string m = write_short_mission(dir, "m.yaml", {{"A", "A"}, {"a", "A"}}, {{"s", {"A", "a"}}});
  expect_collision(dir, m, "scenarios.s.cases[1]: ", "on a case-insensitive file system");
}

TEST(MissionFileNames, ScenarioAndCaseJoinsCollide) {
  TempDir dir("names");
  const std::string m =
      write_short_mission(dir, "m.yaml", {{"c", "Nominal"}, {"b_c", "Nominal"}}, {{"a_b", {"c"}}, {"a", {"b_c"}}});
  expect_collision(dir, m, "scenarios.", "runs/a_b_c.csv");
}

TEST(MissionFileNames, ACaseListedTwiceCollides) {
  TempDir dir("names");
  const std::string m = write_short_mission(dir, "m.yaml", {{"A", "A"}}, {{"s", {"A", "A"}}});
  expect_collision(dir, m, "scenarios.s.cases[1]: ", "runs/s_A.csv");
}

TEST(MissionFileNames, OverlongAndEmptyNamesAreBadInput) {
  TempDir dir("names");
  const std::string longest(kMaxFileNamePart, 'n');
  std::string m = write_short_mission(dir, "m.yaml", {{longest + "x", "A"}}, {{"s", {longest + "x"}}});
  expect_collision(dir, m, "scenarios.s.cases[0]: ", "too long for a file name");
  m = write_short_mission(dir, "m.yaml", {{"A", "A"}}, {{"", {"A"}}});
  expect_collision(dir, m, "scenarios: ", "is an empty name");
}

// -o is checked before the first flight: no progress line, the OS reason.
TEST(MissionOutput, UnusableOutputDirectoryFailsBeforeFlying) {
  TempDir dir("output");
  write_text(dir.path() / "a_file", "x");
  for (const auto& [out, reason] : std::vector<std::pair<std::string, std::string>>{
           {(dir.path() / "a_file").string(), "a_file: is not a directory"},
           {(dir.path() / "a_file/sub").string(), "a_file/sub: cannot use as the output directory: Not a directory"}}) {
    const CommandResult r = run_hamr(dir, "mission " + shell_quote(kShortMission) + " -o " + shell_quote(out));
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_EQ(count_lines(r.err), 1) << r.err;
    EXPECT_EQ(r.err.rfind("hamr: error: ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(reason), std::string::npos) << r.err;
    EXPECT_EQ(r.out, "") << "checked before the flights";
  }
}

/// The staging directories in `out`.
std::vector<fs::path> staging_in(const fs::path& out) {
  std::vector<fs::path> found;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(out, ec)) {
    if (e.path().filename().string().rfind(".hamr-staging-", 0) == 0) found.push_back(e.path());
  }
  return found;
}

// Ctrl-C (SIGINT) or SIGTERM during `hamr mission` kills it with its staging
// directory half written; the next command in that -o removes it (it is
// marked and its owner's lock is gone), and only it.
TEST(MissionOutput, AnInterruptedMissionsStagingIsRemovedByTheNextRun) {
  for (const int sig : {SIGINT, SIGTERM}) {
    SCOPED_TRACE(sig);
    TempDir dir("interrupt");
    const fs::path out = dir.path() / "out";
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      const int null = ::open("/dev/null", O_WRONLY);
      ::dup2(null, 1);
      ::dup2(null, 2);
      ::execl(HAMR_CLI, HAMR_CLI, "mission", kReferenceMission.c_str(), "-o", out.c_str(), "-j", "1", "--no-plots",
              static_cast<char*>(nullptr));
      ::_exit(127);
    }
    // Wait until the staging directory is marked (the flights follow), then interrupt.
    bool staged = false;
    for (int k = 0; k < 2000 && !staged; ++k) {
      const auto found = staging_in(out);
      staged = found.size() == 1 && fs::exists(found[0] / ".owner");
      if (!staged) ::usleep(5000);
    }
    ASSERT_TRUE(staged) << "no staging directory appeared";
    ::kill(pid, sig);
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFSIGNALED(status)) << "the mission finished before the signal";
    ASSERT_EQ(staging_in(out).size(), 1u) << "what the issue saw: the staging directory is left behind";
    const CommandResult r =
        run_hamr(dir, "mission " + shell_quote(kShortMission) + " -o " + shell_quote(out.string()) + " --no-plots -q");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(staging_in(out).empty());
    EXPECT_TRUE(fs::exists(out / "table2.md"));
  }
}

// An -o holding shell syntax is a directory name like any other.
TEST(MissionOutput, OutputDirectoryNameIsNeverInterpreted) {
  TempDir dir("output");
  const std::string canary = (dir.path() / "CANARY").string();
  const fs::path out = dir.path() / ("x'$(touch " + canary + ")`touch " + canary + "`");
  const CommandResult r = run_hamr(dir, "mission " + shell_quote(kShortMission) + " -o " + shell_quote(out.string()));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_FALSE(fs::exists(canary));
  EXPECT_TRUE(fs::is_regular_file(out / "plots/trajectory_faulty.png"));
}

// A planted symbolic link at an output is replaced, the file it names untouched;
// a symbolic link as a directory below -o is refused and nothing is written.
TEST(MissionOutput, PlantedSymbolicLinksAreNeverFollowed) {
  TempDir dir("output");
  const fs::path victim = dir.path() / "victim.txt";
  write_text(victim, "precious");
  const fs::path out = dir.path() / "out";
  fs::create_directories(out / "runs");
  fs::create_symlink(victim, out / "runs/faulty_B.csv");
  fs::create_symlink(victim, out / "table2.md");
  CommandResult r =
      run_hamr(dir, "mission " + shell_quote(kShortMission) + " -o " + shell_quote(out.string()) + " --no-plots -q");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(read_text(victim), "precious");
  EXPECT_FALSE(fs::is_symlink(out / "runs/faulty_B.csv"));
  EXPECT_EQ(read_text(out / "runs/faulty_B.csv").rfind("t,x,y,z,", 0), 0u);

  const fs::path out2 = dir.path() / "out2";
  fs::create_directories(out2);
  fs::create_directories(dir.path() / "elsewhere");
  fs::create_directory_symlink(dir.path() / "elsewhere", out2 / "plots");
  r = run_hamr(dir, "mission " + shell_quote(kShortMission) + " -o " + shell_quote(out2.string()) + " -q");
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("plots: is a symbolic link"), std::string::npos) << r.err;
  EXPECT_TRUE(listing(dir.path() / "elsewhere").empty());
  EXPECT_EQ(listing(out2), std::vector<std::string>{"plots"}) << "no half output";
}

TEST(MissionOutput, AFailingGnuplotIsAnErrorAndLeavesNoOutput) {
  TempDir dir("gnuplot");
  const std::string env = hamr::test::fake_program(dir.path(), "gnuplot", "fake gnuplot: cannot render", 3);
  const fs::path out = dir.path() / "out";
  const CommandResult r =
      run_hamr(dir, "mission " + shell_quote(kShortMission) + " -o " + shell_quote(out.string()) + " -q", env);
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  EXPECT_TRUE(
      std::regex_search(r.err, std::regex("^hamr: error: .*/out/plots/[a-z_]+\\.gp: gnuplot failed: exit status 3: "
                                          "fake gnuplot: cannot render\n$")))
      << r.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST(MissionOutput, AMissingGnuplotIsAWarningAndTheRestIsWritten) {
  TempDir dir("gnuplot");
  const fs::path out = dir.path() / "out";
  const CommandResult r =
      run_hamr(dir, "mission " + shell_quote(kShortMission) + " -o " + shell_quote(out.string()) + " -q",
               "env PATH=/nonexistent ");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  EXPECT_EQ(r.err.rfind("hamr: warning: gnuplot is not on PATH: figures not rendered", 0), 0u) << r.err;
  EXPECT_TRUE(fs::is_regular_file(out / "plots/trajectory_faulty.gp"));
  EXPECT_FALSE(fs::exists(out / "plots/trajectory_faulty.png"));
  EXPECT_EQ(listing(out / "runs").size(), 11u);
}

// The flights on 1 and on 2 threads: every file byte for byte the same.
TEST(MissionOutput, FilesAreIdenticalForAnyThreadCount) {
  TempDir dir("threads");
  const fs::path one = dir.path() / "one", two = dir.path() / "two";
  ASSERT_EQ(run_hamr(dir, "mission " + shell_quote(kShortMission) + " -o " + shell_quote(one.string()) +
                              " -q --no-plots -j 1")
                .status,
            0);
  ASSERT_EQ(run_hamr(dir, "mission " + shell_quote(kShortMission) + " -o " + shell_quote(two.string()) +
                              " -q --no-plots -j 2")
                .status,
            0);
  const std::vector<std::string> files = files_under(one);
  ASSERT_EQ(files.size(), 11u + 2u + 13u + 1u);  // runs, table2.md and .json, scripts, index.html
  EXPECT_EQ(files_under(two), files);
  for (const std::string& f : files) EXPECT_TRUE(read_text(one / f) == read_text(two / f)) << f;
}

}  // namespace
}  // namespace hamr::mission::test
