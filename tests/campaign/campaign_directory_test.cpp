// The output directory contract of run_campaign (docs/campaigns.md): another
// campaign's finished results (results.csv, summary.json) or partial files
// are refused, untouched, unless RunOptions::force, which replaces them; this
// campaign's finished results survive an interrupted re-run; the directory
// lock (DirectoryLock) keeps a second campaign out and is gone at the end; a
// row edited by hand stops the resume before anything is merged. Quick
// stand-in flights (campaign_test_support.hpp).

#include <fcntl.h>
#include <sys/file.h>

#include <algorithm>
#include <cerrno>
#include <optional>
#include <string>
#include <vector>

#include "campaign_test_support.hpp"
#include "hamr/core/atomic_output.hpp"
#include "hamr/campaign/campaign_runner.hpp"
#include "hamr/campaign/directory_lock.hpp"
#include "hamr/campaign/partial_store.hpp"

namespace hamr::campaign::test {
namespace {

using hamr::test::listing;

RunOptions quick(std::size_t max_runs = 0) {
  RunOptions o;
  o.threads = 2;
  o.flight = quick_flight();
  o.max_runs = max_runs;
  return o;
}

struct Campaigns {
  TempDir dir{"directory"};
  Campaign a = load_campaign(
      write_campaign(dir, "a.yaml", "fault_sets: {sizes: [1]}\nfault_times: [120]\npolicies: [Nominal, B]\n"));
  Campaign b =
      load_campaign(write_campaign(dir, "b.yaml", "fault_sets: {sizes: [1]}\nfault_times: [110]\npolicies: [B]\n"));
  fs::path out(const std::string& name) const { return dir.path() / name; }
};

struct Finished {
  std::string results, summary;
  explicit Finished(const fs::path& d)
      : results(read_text(d / "results.csv")), summary(read_text(d / "summary.json")) {}
  bool operator==(const Finished&) const = default;
};

TEST(CampaignDirectory, FinishedResultsOfAnotherCampaignAreRefusedUnlessForced) {
  const Campaigns k;
  ASSERT_TRUE(run_campaign(k.a, k.out("d"), quick()).complete);
  ASSERT_TRUE(run_campaign(k.b, k.out("fresh"), quick()).complete);
  const Finished a(k.out("d"));
  const InputError e = expect_input_error([&] { run_campaign(k.b, k.out("d"), quick()); });
  EXPECT_EQ(e.file(), (k.out("d") / "summary.json").string());
  EXPECT_EQ(e.element(), "fingerprint");
  EXPECT_NE(e.problem().find("finished results of another campaign (fingerprint " + k.a.fingerprint +
                             "; this campaign has fingerprint " + k.b.fingerprint + ")"),
            std::string::npos)
      << e.problem();
  EXPECT_NE(e.problem().find("--force"), std::string::npos) << e.problem();
  EXPECT_NE(e.problem().find(k.out("d").string()), std::string::npos) << e.problem();
  EXPECT_TRUE(Finished(k.out("d")) == a);  // untouched, nothing added
  EXPECT_EQ(listing(k.out("d")), (std::vector<std::string>{"index.html", "results.csv", "summary.json"}));

  RunOptions force = quick();
  force.force = true;
  ASSERT_TRUE(run_campaign(k.b, k.out("d"), force).complete);
  EXPECT_TRUE(Finished(k.out("d")) == Finished(k.out("fresh")));
  EXPECT_EQ(listing(k.out("d")), (std::vector<std::string>{"index.html", "results.csv", "summary.json"}));
}

// Finished results that cannot be attributed (no summary.json, or one that
// is not a campaign's) are refused as well; --force replaces them.
TEST(CampaignDirectory, UnattributedResultsAreRefusedUnlessForced) {
  const Campaigns k;
  fs::create_directories(k.out("d"));
  write_text(k.out("d") / "results.csv", "my own table\n");
  InputError e = expect_input_error([&] { run_campaign(k.a, k.out("d"), quick()); });
  EXPECT_EQ(e.file(), (k.out("d") / "results.csv").string());
  EXPECT_NE(e.problem().find("without a summary.json"), std::string::npos) << e.problem();
  write_text(k.out("d") / "summary.json", "[1, 2]\n");
  e = expect_input_error([&] { run_campaign(k.a, k.out("d"), quick()); });
  EXPECT_EQ(e.file(), (k.out("d") / "summary.json").string());
  EXPECT_EQ(read_text(k.out("d") / "results.csv"), "my own table\n");
  RunOptions force = quick();
  force.force = true;
  EXPECT_TRUE(run_campaign(k.a, k.out("d"), force).complete);
}

TEST(CampaignDirectory, PartialFilesOfAnotherCampaignAreRefusedUnlessForced) {
  const Campaigns k;
  ASSERT_FALSE(run_campaign(k.a, k.out("d"), quick(3)).complete);
  ASSERT_TRUE(run_campaign(k.b, k.out("fresh"), quick()).complete);
  const fs::path partial = k.out("d") / "results.partial.csv";
  const std::string before = read_text(partial);
  const InputError e = expect_input_error([&] { run_campaign(k.b, k.out("d"), quick()); });
  EXPECT_EQ(e.file(), partial.string());
  EXPECT_EQ(e.element(), "line 1");
  EXPECT_NE(e.problem().find("another campaign (fingerprint " + k.a.fingerprint), std::string::npos) << e.problem();
  EXPECT_NE(e.problem().find(k.b.fingerprint), std::string::npos) << e.problem();
  EXPECT_EQ(read_text(partial), before);
  RunOptions force = quick();
  force.force = true;
  const CampaignStatus st = run_campaign(k.b, k.out("d"), force);
  EXPECT_TRUE(st.complete);
  EXPECT_EQ(st.resumed, 0u);
  EXPECT_TRUE(Finished(k.out("d")) == Finished(k.out("fresh")));
}

// Re-running a finished campaign flies it again; interrupted, it leaves the
// finished results in place (they are replaced only by complete ones).
TEST(CampaignDirectory, FinishedResultsOfThisCampaignSurviveAnInterruptedRerun) {
  const Campaigns k;
  ASSERT_TRUE(run_campaign(k.a, k.out("d"), quick()).complete);
  const Finished a(k.out("d"));
  const CampaignStatus st = run_campaign(k.a, k.out("d"), quick(5));
  EXPECT_FALSE(st.complete);
  EXPECT_EQ(st.flown, 5u);
  EXPECT_TRUE(Finished(k.out("d")) == a);
  EXPECT_EQ(listing(k.out("d")),
            (std::vector<std::string>{"index.html", "results.csv", "results.partial.csv", "summary.json"}));
  EXPECT_TRUE(run_campaign(k.a, k.out("d"), quick()).complete);
  EXPECT_TRUE(Finished(k.out("d")) == a);
  EXPECT_EQ(listing(k.out("d")), (std::vector<std::string>{"index.html", "results.csv", "summary.json"}));
}

TEST(CampaignDirectory, ALockedDirectoryIsRefused) {
  const Campaigns k;
  fs::create_directories(k.out("d"));
  {
    const DirectoryLock held(k.out("d"));
    ASSERT_TRUE(held.held()) << held.why_not_held();
    EXPECT_TRUE(fs::exists(DirectoryLock::file_of(k.out("d"))));
    // Another open file description (as another process has): refused.
    try {
      run_campaign(k.a, k.out("d"), quick());
      ADD_FAILURE() << "ran in a locked directory";
    } catch (const InputError& e) {
      ADD_FAILURE() << e.what();
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()), k.out("d").string() +
                                           ": another hamr campaign is running in this directory "
                                           "(it holds " +
                                           DirectoryLock::file_of(k.out("d")).string() +
                                           "); wait for it to end, or choose another output directory");
    }
    EXPECT_THROW(DirectoryLock{k.out("d")}, std::runtime_error);
    EXPECT_TRUE(listing(k.out("d")) == std::vector<std::string>{"campaign.lock"});  // nothing written
  }
  EXPECT_TRUE(listing(k.out("d")).empty());  // released: the file is gone
  // A lock file left behind (a SIGKILL'ed holder) is no lock.
  write_text(DirectoryLock::file_of(k.out("d")), "");
  ASSERT_TRUE(run_campaign(k.a, k.out("d"), quick()).complete);
  EXPECT_EQ(listing(k.out("d")), (std::vector<std::string>{"index.html", "results.csv", "summary.json"}));
  // While a campaign runs, the lock is held (seen from its progress callback).
  RunOptions o = quick();
  o.force = true;
  bool checked = false;
  o.progress = [&](const Progress&) {
    if (checked) return;
    checked = true;
    const int fd = ::open(DirectoryLock::file_of(k.out("d")).c_str(), O_RDONLY | O_CLOEXEC);
    ASSERT_GE(fd, 0);
    EXPECT_NE(::flock(fd, LOCK_EX | LOCK_NB), 0);
    EXPECT_EQ(errno, EWOULDBLOCK);
    ::close(fd);
  };
  EXPECT_TRUE(run_campaign(k.a, k.out("d"), o).complete);
  EXPECT_TRUE(checked);
}

// A campaign killed in the middle of an atomic write leaves its staging
// directory (marked .owner, its lock gone with the process); the next
// campaign in the directory clears it, and only it: the staging directory of
// a live writer (holding its lock) stays.
TEST(CampaignDirectory, StagingLeftByAKilledCampaignIsCleared) {
  const Campaigns k;
  ASSERT_FALSE(run_campaign(k.a, k.out("d"), quick(2)).complete);
  fs::create_directories(k.out("d") / ".hamr-staging-Ab12Cd");
  write_text(k.out("d") / ".hamr-staging-Ab12Cd" / ".owner", "12345\n");
  write_text(k.out("d") / ".hamr-staging-Ab12Cd" / "results.partial.csv", "half");
  std::optional<AtomicOutput> live(std::in_place, k.out("d"));
  const fs::path live_staging = live->staging_dir();
  ASSERT_TRUE(run_campaign(k.a, k.out("d"), quick()).complete);
  EXPECT_TRUE(fs::exists(live_staging / ".owner"));
  live.reset();
  EXPECT_EQ(listing(k.out("d")), (std::vector<std::string>{"index.html", "results.csv", "summary.json"}));
}

// A row edited by hand stops the campaign with its file and line before
// anything is merged: no results.csv, the partial file as it was.
TEST(CampaignDirectory, AnEditedRowStopsTheResumeBeforeAnyMerge) {
  const Campaigns k;
  ASSERT_FALSE(run_campaign(k.a, k.out("d"), quick(4)).complete);
  const fs::path partial = k.out("d") / "results.partial.csv";
  std::string text = read_text(partial);
  const std::size_t at = text.find(",kept_control,1,");
  ASSERT_NE(at, std::string::npos) << text;
  text.replace(at, 16, ",lost_control,0,");
  write_text(partial, text);
  const std::size_t line =
      static_cast<std::size_t>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n')) + 1;
  const InputError e = expect_input_error([&] { run_campaign(k.a, k.out("d"), quick()); });
  EXPECT_EQ(e.file(), partial.string());
  EXPECT_EQ(e.element(), "line " + std::to_string(line));
  EXPECT_EQ(read_text(partial), text);
  EXPECT_EQ(listing(k.out("d")), (std::vector<std::string>{"results.partial.csv"}));
}

}  // namespace
}  // namespace hamr::campaign::test
