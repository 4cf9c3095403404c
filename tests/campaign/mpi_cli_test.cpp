// `hamr campaign` under MPI (mpirun -np N, Open MPI): the same bytes as one
// process, runs split over the ranks, resuming after --max-runs or a killed
// rank with any number of ranks (or none), errors of any rank ending every
// rank with one message, and the output directory contract for a whole job:
// a directory held by another campaign, or holding another campaign's
// results, refused on every rank with one message (--force replaces the
// results). Built and registered only with HAMR_MPI=ON.

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <string>
#include <vector>

#include "campaign_test_support.hpp"

namespace hamr::campaign::test {
namespace {

using Outcome = hamr::test::CommandResult;
using hamr::test::listing;
using hamr::test::shell_quote;

/// Every single and double failure at 120 s of the short mission under Case
/// B (kept control after some faults, lost after others), one random R^0
/// sample: 36 runs.
const std::string kSmallCampaign =
    "fault_sets: {sizes: [1, 2]}\n"
    "fault_times: [120]\n"
    "policies: [B]\n"
    "random_initial_reliability: {samples: 1, seed: 3, min: 0.8, max: 1.0}\n";

class CampaignMpi : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // As the ctest ENVIRONMENT does, so that the program also runs directly:
    // Open MPI's mpirun refuses root (CI) without these.
    if (::geteuid() == 0) {
      ::setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 0);
      ::setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 0);
    }
  }

  CampaignMpi() : file_(write_campaign(dir_, "small.yaml", kSmallCampaign)) {}

  fs::path out(const std::string& name) const { return dir_.path() / name; }

  /// `hamr ARGS` in one process.
  Outcome hamr(const std::string& args) const {
    return hamr::test::run_shell(shell_quote(HAMR_CLI) + " " + args, dir_.path());
  }

  /// `mpirun -np N ... PROGRAM ARGS`; -q: no banners of mpirun's own. In the
  /// sanitizer build the ranks run without LeakSanitizer: Open MPI's plugins
  /// (dlopen'ed and unloaded by MPI_Finalize) keep allocations to the end,
  /// which LSan reports from unknown modules that no suppression can name.
  /// Leaks of hamr's own code are checked by the single-process tests.
  Outcome mpirun(int ranks, const std::string& program_and_args) const {
#ifdef HAMR_SANITIZE
    const std::string env = "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 ";
#else
    const std::string env;
#endif
    return hamr::test::run_shell(
        env + shell_quote(HAMR_MPIEXEC) + " -q --oversubscribe -np " + std::to_string(ranks) + " " + program_and_args,
        dir_.path());
  }

  /// `mpirun -np N hamr campaign small.yaml -o OUT ARGS`.
  Outcome campaign_mpi(int ranks, const fs::path& o, const std::string& args = "") const {
    return mpirun(ranks, shell_quote(HAMR_CLI) + " campaign " + shell_quote(file_) + " -o " + shell_quote(o.string()) +
                             " " + args);
  }

  /// Under mpirun, every rank runs `hamr ARGS` and writes its exit status to
  /// DIR/status.RANK; returns the statuses by rank (-1: none written).
  std::vector<int> statuses_of_each_rank(int ranks, const std::string& args, Outcome* o) const {
    const std::string script = shell_quote(HAMR_CLI) + " \"$@\"; echo $? > " + shell_quote(dir_.path().string()) +
                               "/status.$OMPI_COMM_WORLD_RANK";
    *o = mpirun(ranks, "sh -c " + shell_quote(script) + " sh " + args);
    std::vector<int> st;
    for (int r = 0; r < ranks; ++r) {
      const std::string s = read_text(dir_.path() / ("status." + std::to_string(r)));
      st.push_back(s.empty() ? -1 : std::atoi(s.c_str()));
    }
    return st;
  }

  /// A campaign (default: the small one) flown by one process: the reference bytes.
  void fly_alone(const fs::path& o, const std::string& campaign = "") const {
    const Outcome a =
        hamr("campaign " + shell_quote(campaign.empty() ? file_ : campaign) + " -o " + shell_quote(o.string()) + " -q");
    ASSERT_EQ(a.status, 0) << a.err;
  }

  const std::string& file() const { return file_; }
  std::string campaign_file(const std::string& name, const std::string& body) const {
    return write_campaign(dir_, name, body);
  }

 private:
  TempDir dir_{"mpi"};
  std::string file_;
};

int count(const std::string& s, const std::string& what) {
  int n = 0;
  for (std::size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + what.size())) ++n;
  return n;
}

/// Runs in a partial file: its lines minus the two header lines.
int runs_in(const fs::path& partial) { return count(read_text(partial), "\n") - 2; }

TEST_F(CampaignMpi, TwoRanksGiveTheBytesOfOneProcess) {
  fly_alone(out("alone"));
  const Outcome m = campaign_mpi(2, out("ranks"), "-j 1");
  ASSERT_EQ(m.status, 0) << m.err;
  EXPECT_EQ(read_text(out("ranks") / "results.csv"), read_text(out("alone") / "results.csv"));
  EXPECT_EQ(read_text(out("ranks") / "summary.json"), read_text(out("alone") / "summary.json"));
  EXPECT_EQ(listing(out("ranks")), (std::vector<std::string>{"index.html", "results.csv", "summary.json"}));
  // Only rank 0 prints; its progress counts the runs of both ranks.
  EXPECT_EQ(count(m.out, "= 36 runs, 2 ranks x 1 threads"), 1) << m.out;
  EXPECT_EQ(count(m.out, "confusion matrix"), 1) << m.out;
  EXPECT_EQ(count(m.err, "[36/36]"), 1) << m.err;
}

// The missing runs are handed out on demand, each rank writes its own file
// (which rank flies which run depends on timing: only the totals are fixed);
// a restart reads every file, whatever the rank count that wrote it.
TEST_F(CampaignMpi, StoppedRunsResumeWithAnyRankCountToTheSameBytes) {
  fly_alone(out("alone"));
  const fs::path o = out("parts");
  Outcome s = campaign_mpi(2, o, "-j 1 -q --max-runs 5");
  ASSERT_EQ(s.status, 0) << s.err;
  EXPECT_EQ(listing(o), (std::vector<std::string>{"results.partial.0.csv", "results.partial.1.csv"}));
  EXPECT_EQ(runs_in(o / "results.partial.0.csv") + runs_in(o / "results.partial.1.csv"), 5);

  s = campaign_mpi(3, o, "-j 1 -q --max-runs 7");  // rank 0 takes over the 5 earlier runs
  ASSERT_EQ(s.status, 0) << s.err;
  EXPECT_EQ(listing(o),
            (std::vector<std::string>{"results.partial.0.csv", "results.partial.1.csv", "results.partial.2.csv"}));
  EXPECT_GE(runs_in(o / "results.partial.0.csv"), 5);
  EXPECT_EQ(runs_in(o / "results.partial.0.csv") + runs_in(o / "results.partial.1.csv") +
                runs_in(o / "results.partial.2.csv"),
            5 + 7);

  s = hamr("campaign " + shell_quote(file()) + " -o " + shell_quote(o.string()) + " -q --max-runs 4");  // no MPI
  ASSERT_EQ(s.status, 0) << s.err;
  EXPECT_EQ(listing(o), (std::vector<std::string>{"results.partial.csv"}));
  EXPECT_EQ(runs_in(o / "results.partial.csv"), 16);

  s = campaign_mpi(2, o, "-j 1");
  ASSERT_EQ(s.status, 0) << s.err;
  EXPECT_NE(s.out.find("flew 20 runs"), std::string::npos) << s.out;
  EXPECT_NE(s.out.find("(16 resumed)"), std::string::npos) << s.out;
  EXPECT_EQ(read_text(o / "results.csv"), read_text(out("alone") / "results.csv"));
  EXPECT_EQ(read_text(o / "summary.json"), read_text(out("alone") / "summary.json"));
  EXPECT_EQ(listing(o), (std::vector<std::string>{"index.html", "results.csv", "summary.json"}));
}

// Rank 1 killed (SIGKILL) at an arbitrary moment, possibly in the middle of a
// line; mpirun then ends rank 0. Restarted with another rank count, or alone,
// the bytes are those of one uninterrupted process whatever the moment. (All
// 7 cases of the mission: 252 runs, about 2 s on 2 ranks, so that the kill
// after 0.6 s usually falls while flying. The sanitizer build flies about 25
// times slower: two cases, 72 runs, are enough there.)
TEST_F(CampaignMpi, KilledRankThenRestartedWithOtherRankCountsEqualsOneProcess) {
#ifdef HAMR_SANITIZE
  const std::string big =
      campaign_file("big.yaml", "fault_sets: {sizes: [1, 2]}\nfault_times: [120]\npolicies: [Nominal, B]\n");
#else
  const std::string big = campaign_file("big.yaml", "fault_sets: {sizes: [1, 2]}\nfault_times: [120]\n");
#endif
  fly_alone(out("alone"), big);
  for (const int restart_ranks : {3, 1}) {
    SCOPED_TRACE(restart_ranks);
    const fs::path o = out("killed" + std::to_string(restart_ranks));
    const std::string args = "campaign " + shell_quote(big) + " -o " + shell_quote(o.string()) + " -q -j 1";
    const std::string script = "if [ \"$OMPI_COMM_WORLD_RANK\" = 1 ]; then exec timeout -s KILL 0.6 " +
                               shell_quote(HAMR_CLI) + " \"$@\"; else exec " + shell_quote(HAMR_CLI) + " \"$@\"; fi";
    const Outcome k = mpirun(2, "sh -c " + shell_quote(script) + " sh " + args);
    (void)k;  // finished or killed: both must resume to the same bytes
    const Outcome r = restart_ranks == 1 ? hamr(args) : mpirun(restart_ranks, shell_quote(HAMR_CLI) + " " + args);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(read_text(o / "results.csv") == read_text(out("alone") / "results.csv"));
    EXPECT_TRUE(read_text(o / "summary.json") == read_text(out("alone") / "summary.json"));
    EXPECT_EQ(listing(o), (std::vector<std::string>{"index.html", "results.csv", "summary.json"}));
  }
}

TEST_F(CampaignMpi, BadInputEndsEveryRankWithStatus2AndOneMessage) {
  const std::string bad = campaign_file("bad.yaml", "fault_times: [150]\n");
  Outcome o;
  const std::vector<int> st =
      statuses_of_each_rank(2, "campaign " + shell_quote(bad) + " -o " + shell_quote(out("bad").string()), &o);
  EXPECT_EQ(st, (std::vector<int>{2, 2})) << o.err;
  // (Lines of MPI's own, e.g. warnings of a container, are not counted.)
  EXPECT_EQ(count(o.err, "hamr: error: "), 1) << o.err;
  EXPECT_NE(o.err.find("hamr: error: " + bad + ": fault_times[0]: must lie inside the mission"), std::string::npos)
      << o.err;
  EXPECT_TRUE(o.out.empty()) << o.out;
  EXPECT_FALSE(fs::exists(out("bad")));
}

// An I/O error on rank 1 alone (its partial file cannot be created: a
// directory has its name) ends rank 0 too, with rank 1's message printed
// once, by rank 0.
TEST_F(CampaignMpi, IoErrorOnOneRankEndsEveryRankWithOneMessage) {
  const fs::path o = out("full");
  fs::create_directories(o / "results.partial.1.csv" / "in the way");
  Outcome r;
  const std::vector<int> st =
      statuses_of_each_rank(2, "campaign " + shell_quote(file()) + " -o " + shell_quote(o.string()) + " -q -j 1", &r);
  EXPECT_EQ(st, (std::vector<int>{1, 1})) << r.err;
  EXPECT_EQ(count(r.err, "hamr: error: "), 1) << r.err;
  EXPECT_NE(r.err.find("hamr: error: rank 1: " + (o / "results.partial.1.csv").string() +
                       ": cannot replace it: is a directory\n"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(o / "results.csv"));
}

// Only one campaign may use a directory, whether a process or a whole job: a
// job started while a single process flies into the directory (stopped with
// SIGSTOP, so that the overlap does not depend on timing) is refused on every
// rank, one message, exit status 1; the process, continued, is undisturbed.
TEST_F(CampaignMpi, AJobIntoADirectoryInUseIsRefusedOnEveryRank) {
  const fs::path o = out("busy");
  fly_alone(out("alone"));
  Background first(
      shell_quote(HAMR_CLI) + " campaign " + shell_quote(file()) + " -o " + shell_quote(o.string()) + " -q -j 1",
      out(""), "first");
  ASSERT_TRUE(wait_for_file(o / "results.partial.csv", 120)) << first.err();
  first.signal(SIGSTOP);
  Outcome r;
  const std::vector<int> st =
      statuses_of_each_rank(2, "campaign " + shell_quote(file()) + " -o " + shell_quote(o.string()) + " -q -j 1", &r);
  first.signal(SIGCONT);
  EXPECT_EQ(st, (std::vector<int>{1, 1})) << r.err;
  EXPECT_EQ(count(r.err, "hamr: error: "), 1) << r.err;
  EXPECT_NE(r.err.find("hamr: error: " + o.string() + ": another hamr campaign is running in this directory"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(first.wait(), 0) << first.err();
  EXPECT_EQ(read_text(o / "results.csv"), read_text(out("alone") / "results.csv"));
  EXPECT_EQ(listing(o), (std::vector<std::string>{"index.html", "results.csv", "summary.json"}));
}

TEST_F(CampaignMpi, AnotherCampaignsResultsAreRefusedOnEveryRankAndReplacedWithForce) {
  const fs::path o = out("other");
  fly_alone(out("alone"));
  fly_alone(o, campaign_file("other.yaml", "fault_sets: [[1]]\nfault_times: [100]\npolicies: [B]\n"));
  const std::string before = read_text(o / "summary.json");
  Outcome r;
  const std::vector<int> st =
      statuses_of_each_rank(2, "campaign " + shell_quote(file()) + " -o " + shell_quote(o.string()) + " -q -j 1", &r);
  EXPECT_EQ(st, (std::vector<int>{2, 2})) << r.err;
  EXPECT_EQ(count(r.err, "hamr: error: "), 1) << r.err;
  EXPECT_NE(r.err.find("hamr: error: " + (o / "summary.json").string() + ": fingerprint: "), std::string::npos)
      << r.err;
  EXPECT_EQ(read_text(o / "summary.json"), before);
  const Outcome forced = campaign_mpi(2, o, "-j 1 -q --force");
  ASSERT_EQ(forced.status, 0) << forced.err;
  EXPECT_EQ(read_text(o / "results.csv"), read_text(out("alone") / "results.csv"));
  EXPECT_EQ(read_text(o / "summary.json"), read_text(out("alone") / "summary.json"));
  EXPECT_EQ(listing(o), (std::vector<std::string>{"index.html", "results.csv", "summary.json"}));
}

}  // namespace
}  // namespace hamr::campaign::test
