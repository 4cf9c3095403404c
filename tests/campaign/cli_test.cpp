// The `hamr campaign` command (frameworks/cli): bad input is exit status 2, one
// line "hamr: error: FILE: KEY: PROBLEM" and no output; a campaign writes
// results.csv and summary.json; --max-runs stops early and a second call
// resumes to the same bytes as an uninterrupted call, also after a SIGKILL;
// the output directory contract (docs/campaigns.md): another campaign's
// results refused without --force and replaced with it, a second campaign
// in a running campaign's directory refused, an edited partial row refused
// with its file and line, no planted symbolic link followed.

#include <signal.h>
#include <sys/wait.h>

#include <algorithm>
#include <optional>
#include <sstream>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "campaign_test_support.hpp"
#include "hamr/campaign/results_csv.hpp"

namespace hamr::campaign::test {
namespace {

using Outcome = hamr::test::CommandResult;
using hamr::test::shell_quote;

/// Runs a shell command, capturing stdout and stderr into files of `dir`.
Outcome run_shell(const TempDir& dir, const std::string& command) { return hamr::test::run_shell(command, dir.path()); }

/// Runs `hamr ARGS`.
Outcome run_hamr(const TempDir& dir, const std::string& args) {
  return run_shell(dir, shell_quote(HAMR_CLI) + " " + args);
}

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
  const std::string file =
      shell_quote(write_campaign(dir, "c.yaml", "fault_sets: [[1]]\nfault_times: [120]\npolicies: [Nominal]\n"));
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"campaign", "hamr: error: campaign is required"},
      {"campaign " + file + " --bogus", "hamr: error: The following argument was not expected: --bogus"},
      {"campaign " + file + " --max-runs -1", "hamr: error: --max-runs: must lie in [0, 10000000], got -1"},
      {"campaign " + file + " -j -2", "hamr: error: --threads: must lie in [0, 1024], got -2"},
      {"campaign " + file + " -j 1e3", "hamr: error: --threads: '1e3' is not a whole number"},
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
  const std::string file =
      write_campaign(dir, "c.yaml", "fault_sets: [[1], [1, 2], [3]]\nfault_times: [120]\npolicies: [Nominal, A, B]\n");
  const fs::path whole = dir.path() / "whole", parts = dir.path() / "parts";

  const Outcome one =
      run_hamr(dir, "campaign " + shell_quote(file) + " -o " + shell_quote(whole.string()) + " --threads 2");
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

  const Outcome a =
      run_hamr(dir, "campaign " + shell_quote(file) + " -o " + shell_quote(parts.string()) + " -q --max-runs 4");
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
  const std::string file =
      write_campaign(dir, "c.yaml", "fault_sets: {sizes: [1, 2]}\nfault_times: [120]\npolicies: [Nominal, A*2]\n");
  const fs::path whole = dir.path() / "whole", killed = dir.path() / "killed";
  ASSERT_EQ(run_hamr(dir, "campaign " + shell_quote(file) + " -o " + shell_quote(whole.string()) + " -q -j 2").status,
            0);
  const Outcome k = run_shell(dir, "timeout -s KILL 0.5 " + shell_quote(HAMR_CLI) + " campaign " + shell_quote(file) +
                                       " -o " + shell_quote(killed.string()) + " -q -j 1");
  EXPECT_TRUE(k.status == 0 || k.status == 137 || k.status == -1) << k.status;  // finished or killed
  const Outcome r = run_hamr(dir, "campaign " + shell_quote(file) + " -o " + shell_quote(killed.string()) + " -q -j 2");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(read_text(killed / "results.csv") == read_text(whole / "results.csv"));
  EXPECT_TRUE(read_text(killed / "summary.json") == read_text(whole / "summary.json"));
  // The kill may leave campaign.lock (no lock: the kernel released it) and a
  // staging directory of an atomic write; the restart leaves neither.
  EXPECT_EQ(hamr::test::listing(killed), (std::vector<std::string>{"index.html", "results.csv", "summary.json"}));
}

/// `hamr campaign FILE -o DIR ARGS`.
Outcome campaign(const TempDir& dir, const std::string& file, const fs::path& out, const std::string& args = "") {
  return run_hamr(dir, "campaign " + shell_quote(file) + " -o " + shell_quote(out.string()) + " " + args);
}

/// The short mission with its cases replaced by `cases` (YAML text of the
/// cases map's entries) and one scenario flying them, written as dir/name.
std::string mission_with_cases(const TempDir& dir, const std::string& name, const std::string& cases) {
  std::string m = read_text(kShortMission);
  m = m.substr(0, m.find("\ncases:"));
  const std::string airframe = "airframe: ../../../airframes/octo_ppnnppnn.urdf";
  m.replace(m.find(airframe), airframe.size(), "airframe: " HAMR_SOURCE_DIR "/airframes/octo_ppnnppnn.urdf");
  const fs::path p = dir.path() / name;
  write_text(p, m + "\ncases:\n" + cases + "scenarios:\n  s: {faults: [], cases: [Nominal]}\n");
  return p.string();
}

// Names with commas, quotes, '#', backslashes, '$', backquotes and non-ASCII
// letters are written into the partial file and read back by the resume
// (each row must echo the plan's case name, so a name that did not read back
// would make the directory unresumable): interrupted and resumed, the results
// are those of one uninterrupted call and the case column holds the names.
TEST(CampaignCli, EveryNameItWritesIsReadBackOnResume) {
  TempDir dir("names");
  const std::vector<std::string> names = {"Nominal",     "a,b",       "say \"hi\"",          "x #1",
                                          "back\\slash", "$(id) `x`", "r\xc3\xa9sum\xc3\xa9"};
  std::string cases, policies;
  for (std::size_t k = 0; k < names.size(); ++k) {
    std::string quoted = "\"";  // a YAML double-quoted key
    for (char c : names[k]) quoted += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
    quoted += "\"";
    cases += "  " + quoted + ": {policy: " + (k % 2 ? "B" : "Nominal") + "}\n";
    policies += (k ? ", " : "") + quoted;
  }
  const std::string mission = mission_with_cases(dir, "m.yaml", cases);
  const std::string file = write_campaign(
      dir, "c.yaml", "fault_sets: [[1], [3]]\nfault_times: [120]\npolicies: [" + policies + "]\n", mission);
  const fs::path whole = dir.path() / "whole", parts = dir.path() / "parts";
  ASSERT_EQ(campaign(dir, file, whole, "-q -j 2").status, 0);
  const Outcome a = campaign(dir, file, parts, "-q -j 2 --max-runs 5");
  ASSERT_EQ(a.status, 0) << a.err;
  ASSERT_TRUE(fs::exists(parts / "results.partial.csv"));
  const Outcome b = campaign(dir, file, parts, "-j 2");
  ASSERT_EQ(b.status, 0) << b.err;
  EXPECT_NE(b.out.find("5 resumed"), std::string::npos) << b.out;
  EXPECT_EQ(read_text(parts / "results.csv"), read_text(whole / "results.csv"));
  EXPECT_EQ(read_text(parts / "summary.json"), read_text(whole / "summary.json"));
  const nlohmann::json summary = nlohmann::json::parse(read_text(parts / "summary.json"));
  for (const std::string& n : names) EXPECT_TRUE(summary["by_case"].contains(n)) << n;
  // Every row of results.csv reads back (the campaign's own parser) with its name.
  std::istringstream rows(read_text(parts / "results.csv"));
  std::string line;
  std::getline(rows, line);  // the header
  std::size_t k = 0;
  while (std::getline(rows, line)) {
    const std::optional<RunRecord> r = parse_csv_line(line, 8);
    ASSERT_TRUE(r.has_value()) << line;
    EXPECT_EQ(r->case_name, names[k++ % names.size()]);
  }
  EXPECT_EQ(k, 2 * names.size());
}

// A case name holding a line break (valid YAML) cannot be one CSV line: the
// one name rule refuses it when the mission is read, naming the file.
TEST(CampaignCli, ANameHoldingALineBreakIsRefusedAtLoad) {
  TempDir dir("names");
  const std::string mission =
      mission_with_cases(dir, "m.yaml", "  Nominal: {policy: Nominal}\n  \"a\\nb\": {policy: B}\n");
  const std::string file = write_campaign(dir, "c.yaml", "fault_sets: [[1]]\nfault_times: [120]\n", mission);
  const fs::path out = dir.path() / "out";
  const Outcome r = campaign(dir, file, out);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(r.err, "hamr: error: " + mission +
                       ": cases: the name 'a\\nb' holds a line feed (U+000A) at byte 1: a name is "
                       "one line of printable text\n");
  EXPECT_EQ(r.out, "");
  EXPECT_FALSE(fs::exists(out));
  const std::string listed =
      write_campaign(dir, "p.yaml", "fault_sets: [[1]]\nfault_times: [120]\npolicies: [\"x\\u202ey\"]\n");
  const Outcome p = campaign(dir, listed, out);
  EXPECT_EQ(p.status, 2) << p.err;
  EXPECT_EQ(p.err, "hamr: error: " + listed +
                       ": policies[0]: the name 'x\\u202ey' holds a bidirectional formatting "
                       "character (U+202E) at byte 1: a name is one line of printable text\n");
}

// No std::bad_alloc (or another internal message) reaches the user: a
// campaign within the memory budget on a machine that gives less (ulimit -v)
// ends in one line naming the command, exit status 1, nothing written.
TEST(CampaignCli, OutOfMemoryIsOneLineNamingTheCommand) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer reserves more address space than the limit";
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
  GTEST_SKIP() << "AddressSanitizer reserves more address space than the limit";
#endif
#endif
  TempDir dir("memory");
  const std::string file = write_campaign(dir, "c.yaml",
                                          "fault_sets: [[1]]\nfault_times: [120]\npolicies: [Nominal]\n"
                                          "run_limit: 1000000\nrandom_initial_reliability: {samples: 400000}\n");
  const fs::path out = dir.path() / "out";
  const Outcome r = run_shell(dir, "ulimit -v 200000; " + shell_quote(HAMR_CLI) + " campaign " + shell_quote(file) +
                                       " -o " + shell_quote(out.string()) + " -q");
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_EQ(r.err,
            "hamr: error: campaign: out of memory: the input asks for more memory than this machine gives (the "
            "limits: docs/input_limits.md)\n");
  EXPECT_FALSE(fs::exists(out));
}

TEST(CampaignCli, AnotherCampaignsFinishedResultsAreRefusedWithoutForceAndReplacedWithIt) {
  TempDir dir("force");
  const std::string a =
      write_campaign(dir, "a.yaml", "fault_sets: [[1], [3]]\nfault_times: [120]\npolicies: [Nominal]\n");
  const std::string b = write_campaign(dir, "b.yaml", "fault_sets: [[2]]\nfault_times: [120]\npolicies: [B]\n");
  const fs::path out = dir.path() / "out", fresh = dir.path() / "fresh";
  ASSERT_EQ(campaign(dir, a, out, "-q").status, 0);
  ASSERT_EQ(campaign(dir, b, fresh, "-q").status, 0);
  const std::string results = read_text(out / "results.csv"), summary = read_text(out / "summary.json");
  const std::string fa = nlohmann::json::parse(summary)["fingerprint"],
                    fb = nlohmann::json::parse(read_text(fresh / "summary.json"))["fingerprint"];

  const Outcome refused = campaign(dir, b, out);
  EXPECT_EQ(refused.status, 2) << refused.err;
  EXPECT_EQ(count_lines(refused.err), 1) << refused.err;
  EXPECT_EQ(refused.err.rfind("hamr: error: " + (out / "summary.json").string() + ": fingerprint: ", 0), 0u)
      << refused.err;
  for (const std::string& named : {fa, fb, out.string(), std::string("--force")}) {
    EXPECT_NE(refused.err.find(named), std::string::npos) << named << " in " << refused.err;
  }
  EXPECT_EQ(read_text(out / "results.csv"), results);
  EXPECT_EQ(read_text(out / "summary.json"), summary);
  EXPECT_EQ(hamr::test::listing(out), (std::vector<std::string>{"index.html", "results.csv", "summary.json"}));

  const Outcome forced = campaign(dir, b, out, "-q --force");
  ASSERT_EQ(forced.status, 0) << forced.err;
  EXPECT_EQ(read_text(out / "results.csv"), read_text(fresh / "results.csv"));
  EXPECT_EQ(read_text(out / "summary.json"), read_text(fresh / "summary.json"));
}

// Another campaign's partial file: refused the same way; --force discards it.
TEST(CampaignCli, AnotherCampaignsPartialFileIsRefusedWithoutForce) {
  TempDir dir("force");
  const std::string a =
      write_campaign(dir, "a.yaml", "fault_sets: [[1], [3], [5]]\nfault_times: [120]\npolicies: [Nominal]\n");
  const std::string b = write_campaign(dir, "b.yaml", "fault_sets: [[2]]\nfault_times: [120]\npolicies: [B]\n");
  const fs::path out = dir.path() / "out", fresh = dir.path() / "fresh";
  ASSERT_EQ(campaign(dir, a, out, "-q --max-runs 1").status, 0);
  ASSERT_EQ(campaign(dir, b, fresh, "-q").status, 0);
  const Outcome refused = campaign(dir, b, out);
  EXPECT_EQ(refused.status, 2) << refused.err;
  EXPECT_EQ(count_lines(refused.err), 1) << refused.err;
  EXPECT_EQ(refused.err.rfind("hamr: error: " + (out / "results.partial.csv").string() +
                                  ": line 1: holds partial "
                                  "results of another campaign",
                              0),
            0u)
      << refused.err;
  ASSERT_EQ(campaign(dir, b, out, "-q --force").status, 0);
  EXPECT_EQ(read_text(out / "results.csv"), read_text(fresh / "results.csv"));
  EXPECT_EQ(hamr::test::listing(out), (std::vector<std::string>{"index.html", "results.csv", "summary.json"}));
}

// Two campaigns in one directory at once: the first (stopped with SIGSTOP
// while it flies, so that the overlap does not depend on timing) holds the
// lock; the second is refused at once, exit status 1, one line, nothing
// written; the first, continued, ends with the bytes of an undisturbed run.
TEST(CampaignCli, TwoCampaignsInOneDirectoryAtOnce) {
  TempDir dir("twice");
  const std::string file =
      write_campaign(dir, "c.yaml", "fault_sets: {sizes: [1, 2]}\nfault_times: [120]\npolicies: [Nominal]\n");
  const fs::path out = dir.path() / "out", whole = dir.path() / "whole";
  ASSERT_EQ(campaign(dir, file, whole, "-q -j 1").status, 0);
  Background first(
      shell_quote(HAMR_CLI) + " campaign " + shell_quote(file) + " -o " + shell_quote(out.string()) + " -q -j 1",
      dir.path(), "first");
  ASSERT_TRUE(wait_for_file(out / "results.partial.csv", 120)) << first.err();
  first.signal(SIGSTOP);
  const std::string partial = read_text(out / "results.partial.csv");
  const std::vector<std::string> files = hamr::test::listing(out);  // (maybe a staging directory of the first)
  const Outcome second = campaign(dir, file, out, "-q -j 1");
  EXPECT_EQ(second.status, 1) << second.err;
  EXPECT_EQ(second.err, "hamr: error: " + out.string() +
                            ": another hamr campaign is running in this directory (it "
                            "holds " +
                            (out / "campaign.lock").string() +
                            "); wait for it to end, or choose another "
                            "output directory\n");
  EXPECT_EQ(read_text(out / "results.partial.csv"), partial);
  EXPECT_EQ(hamr::test::listing(out), files);
  // Also with --force: the lock is no file of another campaign.
  EXPECT_EQ(campaign(dir, file, out, "-q --force").status, 1);
  first.signal(SIGCONT);
  EXPECT_EQ(first.wait(), 0) << first.err();
  EXPECT_EQ(read_text(out / "results.csv"), read_text(whole / "results.csv"));
  EXPECT_EQ(read_text(out / "summary.json"), read_text(whole / "summary.json"));
  EXPECT_EQ(hamr::test::listing(out), (std::vector<std::string>{"index.html", "results.csv", "summary.json"}));
}

// A partial row edited by hand (its outcome turned from lost to kept control)
// is refused with the file and its line; nothing is merged into results.csv.
TEST(CampaignCli, AnEditedPartialRowIsRefusedWithItsFileAndLine) {
  TempDir dir("edited");
  const std::string file =
      write_campaign(dir, "c.yaml", "fault_sets: [[1, 2], [3, 4]]\nfault_times: [120]\npolicies: [Nominal, B]\n");
  const fs::path out = dir.path() / "out";
  ASSERT_EQ(campaign(dir, file, out, "-q --max-runs 3 -j 1").status, 0);
  const fs::path partial = out / "results.partial.csv";
  std::string text = read_text(partial);
  const std::size_t at = text.find(",lost_control,1,");  // {1,2} = C_1 of (47): predicted and lost
  ASSERT_NE(at, std::string::npos) << text;
  const std::size_t cut = text.find(',', text.find(",lost_control,1,") + 16);  // lost_control_at
  text.replace(at, cut - at, ",kept_control,0,");
  write_text(partial, text);
  const long line = std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n') + 1;
  const Outcome o = campaign(dir, file, out, "-q");
  EXPECT_EQ(o.status, 2) << o.err;
  EXPECT_EQ(count_lines(o.err), 1) << o.err;
  EXPECT_EQ(o.err.rfind("hamr: error: " + partial.string() + ": line " + std::to_string(line) +
                            ": the row's checksum does not match its content",
                        0),
            0u)
      << o.err;
  EXPECT_FALSE(fs::exists(out / "results.csv"));
  EXPECT_EQ(read_text(partial), text);
}

// Symbolic links planted where earlier versions put predictable temporary
// files, and as the partial file itself, are never written through.
TEST(CampaignCli, PlantedSymbolicLinksAreNotFollowed) {
  TempDir dir("links");
  const std::string file =
      write_campaign(dir, "c.yaml", "fault_sets: [[1], [2]]\nfault_times: [120]\npolicies: [Nominal]\n");
  const fs::path out = dir.path() / "out", victim = dir.path() / "victim.txt";
  write_text(victim, "precious\n");
  fs::create_directories(out);
  for (const char* name : {"results.csv.tmp", "summary.json.tmp", "results.partial.csv.tmp", "results.partial.csv"}) {
    fs::create_symlink(victim, out / name);
  }
  const Outcome o = campaign(dir, file, out, "-q");
  ASSERT_EQ(o.status, 0) << o.err;
  EXPECT_EQ(read_text(victim), "precious\n");
  EXPECT_TRUE(fs::exists(out / "results.csv"));
  EXPECT_FALSE(fs::is_symlink(out / "results.csv"));
}

// Launched as several processes by a launcher that this build's MPI does not
// join (MPICH-style PMI_SIZE; without HAMR_MPI also Open MPI's mpirun), every
// process would fly every run: each refuses, only "rank 0" says why, and
// nothing is written.
TEST(CampaignCli, LaunchedAsSeveralProcessesWithoutMatchingMpiRefusesToRun) {
  TempDir dir("launcher");
  const std::string file =
      write_campaign(dir, "c.yaml", "fault_sets: [[1]]\nfault_times: [120]\npolicies: [Nominal]\n");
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
