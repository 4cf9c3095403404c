// The `hamr campaign` command (frameworks/cli): bad input is exit status 2, one
// line "hamr: error: FILE: KEY: PROBLEM" and no output; a campaign writes
// results.csv and summary.json; --max-runs stops early and a second call
// resumes to the same bytes as an uninterrupted call.

#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "campaign_test_support.hpp"

namespace hamr::campaign::test {
namespace {

using Outcome = hamr::test::CommandResult;
using hamr::test::shell_quote;

/// Runs a shell command, capturing stdout and stderr into files of `dir`.
Outcome run_shell(const TempDir& dir, const std::string& command) { return hamr::test::run_shell(command, dir.path()); }

/// Runs `hamr ARGS`.
Outcome run_hamr(const TempDir& dir, const std::string& args) { return run_shell(dir, shell_quote(HAMR_CLI) + " " + args); }

int count_lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

TEST(CampaignCli, BadCampaignExitsWithStatus2AndWritesNothing) {
  TempDir dir("cli");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"fault_times: [120]\npolicies: [Nominal, C]\n", "policies[1]"},
      {"fault_times: [150]\n", "fault_times[0]"},
      {"fault_times: [120]\nfault_sets: {sizes: [9]}\n", "fault_sets.sizes[0]"},
      {"fault_times: [120]\nfault_sets: [[1, 9]]\n", "fault_sets[0][1]"},
      {"fault_times: [120]\ncases: [A]\n", "cases"},
  };
  int k = 0;
  for (const auto& [body, key] : cases) {
    SCOPED_TRACE(body);
    const std::string file = write_campaign(dir, "bad" + std::to_string(k++) + ".yaml", body);
    const fs::path out_dir = dir.path() / "out";
    const Outcome o = run_hamr(dir, "campaign " + shell_quote(file) + " -o " + shell_quote(out_dir.string()));
    EXPECT_EQ(o.status, 2) << o.err;
    EXPECT_EQ(count_lines(o.err), 1) << o.err;
    EXPECT_EQ(o.err.rfind("hamr: error: " + file + ": " + key + ": ", 0), 0u) << o.err;
    EXPECT_TRUE(o.out.empty()) << o.out;
    EXPECT_FALSE(fs::exists(out_dir));
  }
}

// The exit-status contract (frameworks/cli/main.cpp) on the command line:
// CLI11's parse errors are bad input (2) with the prefix, counts are whole
// numbers (no "-1 = all"), --help is 0.
TEST(CampaignCli, CommandLineErrorsAreStatus2WithThePrefix) {
  TempDir dir("cli");
  const std::string file = shell_quote(write_campaign(dir, "c.yaml", "fault_sets: [[1]]\nfault_times: [120]\npolicies: [Nominal]\n"));
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"campaign", "hamr: error: campaign is required"},
      {"campaign " + file + " --bogus", "hamr: error: The following argument was not expected: --bogus"},
      {"campaign " + file + " --max-runs -1", "hamr: error: --max-runs: must be a whole number from 0 to 1000000000000, not '-1'"},
      {"campaign " + file + " -j -2", "hamr: error: --threads: must be a whole number from 0 to 1024, not '-2'"},
      {"campaign " + file + " -j 1e3", "hamr: error: --threads: must be a whole number from 0 to 1024, not '1e3'"},
  };
  for (const auto& [args, message] : cases) {
    SCOPED_TRACE(args);
    const Outcome o = run_hamr(dir, args + " -o " + shell_quote((dir.path() / "out").string()));
    EXPECT_EQ(o.status, 2);
    EXPECT_EQ(o.err, message + "\n");
    EXPECT_EQ(o.out, "");
    EXPECT_FALSE(fs::exists(dir.path() / "out"));
  }
  const Outcome help = run_hamr(dir, "campaign --help");
  EXPECT_EQ(help.status, 0);
  EXPECT_NE(help.out.find("Usage: "), std::string::npos) << help.out;
}

TEST(CampaignCli, MaxRunsThenResumeEqualsOneCall) {
  TempDir dir("cli");
  const std::string file = write_campaign(dir, "c.yaml", "fault_sets: [[1], [1, 2], [3]]\nfault_times: [120]\npolicies: [Nominal, A, B]\n");
  const fs::path whole = dir.path() / "whole", parts = dir.path() / "parts";

  const Outcome one = run_hamr(dir, "campaign " + shell_quote(file) + " -o " + shell_quote(whole.string()) + " --threads 2");
  ASSERT_EQ(one.status, 0) << one.err;
  EXPECT_NE(one.out.find("9 runs"), std::string::npos) << one.out;
  EXPECT_NE(one.out.find("confusion matrix"), std::string::npos) << one.out;
  EXPECT_NE(one.err.find("[9/9]"), std::string::npos) << one.err;  // progress on stderr
  const nlohmann::json s = nlohmann::json::parse(read_text(whole / "summary.json"));
  EXPECT_EQ(s["runs"], 9);
  EXPECT_EQ(s["plan"]["runs"], 9);
  EXPECT_EQ(s["airframe"], "octo_ppnnppnn");
  // Every disagreement of the summary is listed on the console with its cause.
  ASSERT_GT(s["disagreeing_runs"].size(), 0u);  // Case A after rotor 1 (Section 7.3)
  for (const auto& d : s["disagreeing_runs"]) {
    const std::string head = "  run " + std::to_string(d["index"].get<int>()) + ": ";
    const std::size_t at = one.out.find(head);
    ASSERT_NE(at, std::string::npos) << one.out;
    const std::string line = one.out.substr(at, one.out.find('\n', at) - at);
    EXPECT_NE(line.find("; cause: " + d["cause"].get<std::string>()), std::string::npos) << line;
  }
  EXPECT_NE(one.out.find("disagreements by cause:"), std::string::npos) << one.out;

  const Outcome a = run_hamr(dir, "campaign " + shell_quote(file) + " -o " + shell_quote(parts.string()) + " -q --max-runs 4");
  ASSERT_EQ(a.status, 0) << a.err;
  EXPECT_TRUE(a.out.empty()) << a.out;
  EXPECT_TRUE(a.err.empty()) << a.err;
  EXPECT_TRUE(fs::exists(parts / "results.partial.csv"));
  EXPECT_FALSE(fs::exists(parts / "results.csv"));
  const Outcome b = run_hamr(dir, "campaign " + shell_quote(file) + " -o " + shell_quote(parts.string()) + " -j 1");
  ASSERT_EQ(b.status, 0) << b.err;
  EXPECT_NE(b.out.find("4 resumed"), std::string::npos) << b.out;
  EXPECT_EQ(read_text(parts / "results.csv"), read_text(whole / "results.csv"));
  EXPECT_EQ(read_text(parts / "summary.json"), read_text(whole / "summary.json"));
  EXPECT_FALSE(fs::exists(parts / "results.partial.csv"));
}

// A process killed (SIGKILL) at an arbitrary moment, possibly in the middle
// of a line, then started again, ends with the bytes of an uninterrupted run:
// whatever the moment of the kill (even before the first or after the last
// run) the comparison must hold.
TEST(CampaignCli, KilledThenRestartedEqualsOneCall) {
  TempDir dir("kill");
  const std::string file = write_campaign(dir, "c.yaml",
                                          "fault_sets: {sizes: [1, 2]}\nfault_times: [120]\npolicies: [Nominal, A*2]\n");
  const fs::path whole = dir.path() / "whole", killed = dir.path() / "killed";
  ASSERT_EQ(run_hamr(dir, "campaign " + shell_quote(file) + " -o " + shell_quote(whole.string()) + " -q -j 2").status, 0);
  const Outcome k = run_shell(dir, "timeout -s KILL 0.5 " + shell_quote(HAMR_CLI) + " campaign " + shell_quote(file) + " -o " +
                                       shell_quote(killed.string()) + " -q -j 1");
  EXPECT_TRUE(k.status == 0 || k.status == 137 || k.status == -1) << k.status;  // finished or killed
  const Outcome r = run_hamr(dir, "campaign " + shell_quote(file) + " -o " + shell_quote(killed.string()) + " -q -j 2");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(read_text(killed / "results.csv") == read_text(whole / "results.csv"));
  EXPECT_TRUE(read_text(killed / "summary.json") == read_text(whole / "summary.json"));
}

// Launched as several processes by a launcher that this build's MPI does not
// join (MPICH-style PMI_SIZE; without HAMR_MPI also Open MPI's mpirun), every
// process would fly every run: each refuses, only "rank 0" says why, and
// nothing is written.
TEST(CampaignCli, LaunchedAsSeveralProcessesWithoutMatchingMpiRefusesToRun) {
  TempDir dir("launcher");
  const std::string file = write_campaign(dir, "c.yaml", "fault_sets: [[1]]\nfault_times: [120]\npolicies: [Nominal]\n");
  const fs::path out_dir = dir.path() / "out";
  std::vector<std::string> launchers = {"PMI_SIZE=2 PMI_RANK="};
#if !HAMR_TEST_MPI
  launchers.push_back("OMPI_COMM_WORLD_SIZE=2 OMPI_COMM_WORLD_RANK=");
#endif
  for (const std::string& env : launchers) {
    SCOPED_TRACE(env);
    std::string args = " ";  // (appended: g++ 12 warns falsely on " " + std::string&&)
    args += shell_quote(HAMR_CLI) + " campaign " + shell_quote(file) + " -o " + shell_quote(out_dir.string());
    const Outcome r0 = run_shell(dir, "env " + env + "0" + args);
    EXPECT_EQ(r0.status, 1) << r0.err;
    EXPECT_EQ(count_lines(r0.err), 1) << r0.err;
    EXPECT_EQ(r0.err.rfind("hamr: error: launched as one of 2 processes", 0), 0u) << r0.err;
    EXPECT_NE(r0.err.find("every process would fly every run"), std::string::npos) << r0.err;
#if !HAMR_TEST_MPI
    EXPECT_NE(r0.err.find("built without MPI"), std::string::npos) << r0.err;
#endif
    const Outcome r1 = run_shell(dir, "env " + env + "1" + args);
    EXPECT_EQ(r1.status, 1) << r1.err;
    EXPECT_TRUE(r1.err.empty()) << r1.err;
    EXPECT_FALSE(fs::exists(out_dir));
  }
}

}  // namespace
}  // namespace hamr::campaign::test
