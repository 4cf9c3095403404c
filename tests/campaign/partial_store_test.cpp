// The partial-results store of a campaign directory (PartialStore): runs
// appended one line at a time read back in file order; a cut-off last line
// is dropped and a repeated run counts once; a row edited by hand (outcome,
// R_s) or not of the plan is refused naming the file and the line; the files
// of every rank are merged, each run once, sorted by index; the files of
// another campaign are found (foreign_files) and a partial one is refused on
// reading; completing writes results.csv and summary.json and removes every
// partial file. Flights are the quick stand-in (campaign_test_support.hpp).

#include <sys/stat.h>

#include <algorithm>
#include <string>
#include <vector>

#include "campaign_test_support.hpp"
#include "hamr/campaign/results_csv.hpp"
#include "hamr/campaign/campaign_runner.hpp"
#include "hamr/campaign/partial_store.hpp"
#include "hamr/core/input_limits.hpp"

namespace hamr::campaign::test {
namespace {

const std::string kTwelveRuns =
    "fault_sets: [[1], [2], [3], [1, 2], [3, 4], [5, 6]]\nfault_times: [120]\npolicies: [Nominal, B]\n";

std::vector<RunRecord> quick_runs(const Campaign& c, const std::vector<std::size_t>& indices) {
  std::vector<RunRecord> out;
  for (std::size_t i : indices) out.push_back(fly_run(c, i, quick_flight()));
  return out;
}

std::vector<std::size_t> indices_of(const std::vector<RunRecord>& rs) {
  std::vector<std::size_t> out;
  for (const RunRecord& r : rs) out.push_back(r.index);
  return out;
}

std::vector<std::string> lines_of(const std::vector<RunRecord>& rs) {
  std::vector<std::string> out;
  for (const RunRecord& r : rs) out.push_back(csv_line(r));
  return out;
}

TEST(PartialStore, AppendedRunsReadBackInFileOrder) {
  TempDir dir("store");
  const Campaign c = load_campaign(write_campaign(dir, "c.yaml", kTwelveRuns));
  ASSERT_EQ(c.plan.size(), 12u);
  const PartialStore store(c, dir.path() / "out");
  fs::create_directories(store.dir());
  const fs::path file = store.partial_file(0, 1);
  EXPECT_EQ(file, store.dir() / "results.partial.csv");
  EXPECT_EQ(store.partial_file(2, 3), store.dir() / "results.partial.2.csv");
  EXPECT_TRUE(store.read(file).empty());  // no file yet: nothing finished

  const std::vector<RunRecord> first = quick_runs(c, {7, 2});
  store.rewrite(file, first);
  const std::vector<RunRecord> more = quick_runs(c, {11, 0, 5});
  {
    PartialStore::Appender out(store, file);
    for (const RunRecord& r : more) out.append(r);
  }
  const std::string text = read_text(file);
  EXPECT_EQ(text.substr(0, text.find('\n')), store.tag());
  EXPECT_EQ(store.tag().rfind("# hamr campaign partial results; fingerprint " + c.fingerprint, 0), 0u);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 2 + 5);
  const std::vector<RunRecord> back = store.read(file);
  EXPECT_EQ(indices_of(back), (std::vector<std::size_t>{7, 2, 11, 0, 5}));
  std::vector<RunRecord> all = first;
  all.insert(all.end(), more.begin(), more.end());
  EXPECT_EQ(lines_of(back), lines_of(all));
}

// What a kill leaves (a line cut off in the middle) is dropped; a run found
// twice (a kill between rank 0's rewrite and its removal of the other files)
// counts once.
TEST(PartialStore, CutOffLineIsDroppedAndRepeatsCountOnce) {
  TempDir dir("store");
  const Campaign c = load_campaign(write_campaign(dir, "c.yaml", kTwelveRuns));
  const PartialStore store(c, dir.path());
  const fs::path file = store.partial_file(0, 1);
  store.rewrite(file, quick_runs(c, {3, 4, 3}));
  const std::string cut = csv_line(quick_runs(c, {9})[0]);
  write_text(file, read_text(file) + cut.substr(0, cut.size() - 3));
  EXPECT_EQ(indices_of(store.read(file)), (std::vector<std::size_t>{3, 4}));
  write_text(file, "");
  EXPECT_TRUE(store.read(file).empty());  // created, nothing written yet
}

TEST(PartialStore, MergeGivesEachRunOnceSortedByIndex) {
  TempDir dir("store");
  const Campaign c = load_campaign(write_campaign(dir, "c.yaml", kTwelveRuns));
  const std::vector<RunRecord> merged = PartialStore::merge(quick_runs(c, {5, 1, 9, 1, 0, 5, 11}));
  EXPECT_EQ(indices_of(merged), (std::vector<std::size_t>{0, 1, 5, 9, 11}));
  EXPECT_TRUE(PartialStore::merge({}).empty());
}

// The files of any earlier rank count (and of a single process) are read
// together; names that are not partial files are left alone.
TEST(PartialStore, ReadAllMergesTheFilesOfEveryRank) {
  TempDir dir("store");
  const Campaign c = load_campaign(write_campaign(dir, "c.yaml", kTwelveRuns));
  const PartialStore store(c, dir.path() / "out");
  fs::create_directories(store.dir());
  store.rewrite(store.partial_file(0, 3), quick_runs(c, {0, 4}));
  store.rewrite(store.partial_file(1, 3), quick_runs(c, {1, 3, 4}));
  store.rewrite(store.partial_file(0, 1), quick_runs(c, {10}));
  for (const char* other :
       {"results.partial.x.csv", "results.partial.csv.tmp", "results.partial..csv", "results.csv"}) {
    write_text(store.dir() / other, "not a partial file\n");
  }
  const std::vector<fs::path> files = store.partial_files();
  ASSERT_EQ(files.size(), 3u);
  EXPECT_EQ(files[0].filename(), "results.partial.0.csv");
  EXPECT_EQ(files[1].filename(), "results.partial.1.csv");
  EXPECT_EQ(files[2].filename(), "results.partial.csv");
  EXPECT_EQ(indices_of(store.read_all()), (std::vector<std::size_t>{0, 1, 3, 4, 10}));

  store.remove_partials_except(store.partial_file(1, 3));
  EXPECT_EQ(store.partial_files(), (std::vector<fs::path>{store.partial_file(1, 3)}));
  EXPECT_TRUE(fs::exists(store.dir() / "results.partial.x.csv"));
  EXPECT_TRUE(PartialStore(c, dir.path() / "none").partial_files().empty());  // no directory: no files
}

TEST(PartialStore, FileOfAnotherCampaignIsRefused) {
  TempDir dir("store");
  const Campaign c = load_campaign(write_campaign(dir, "c.yaml", kTwelveRuns));
  const Campaign other = load_campaign(write_campaign(dir, "o.yaml", "fault_sets: [[1]]\nfault_times: [100]\n"));
  const PartialStore store(c, dir.path());
  const fs::path file = store.partial_file(0, 1);
  PartialStore(other, dir.path()).rewrite(file, {});
  InputError e = expect_input_error([&] { store.read(file); });
  EXPECT_EQ(e.file(), file.string());
  EXPECT_EQ(e.element(), "line 1");
  EXPECT_NE(e.problem().find("another campaign"), std::string::npos) << e.problem();
  EXPECT_NE(e.problem().find(other.fingerprint), std::string::npos) << e.problem();
  EXPECT_NE(e.problem().find(c.fingerprint), std::string::npos) << e.problem();
  EXPECT_NE(e.problem().find("--force"), std::string::npos) << e.problem();
  EXPECT_NE(e.problem().find(dir.path().string()), std::string::npos) << e.problem();
  write_text(file, "index,fault_set\n");
  EXPECT_EQ(expect_input_error([&] { store.read(file); }).element(), "line 1");
  write_text(file, store.tag() + "\nindex,fault_set\n");
  EXPECT_EQ(expect_input_error([&] { store.read(file); }).element(), "line 2");
  // An earlier hamr's file (no row checksums): its rows cannot be verified.
  write_text(file, store.tag() + "\n" + csv_header(8) + "\n");
  e = expect_input_error([&] { store.read(file); });
  EXPECT_EQ(e.element(), "line 2");
  EXPECT_NE(e.problem().find("without row checksums"), std::string::npos) << e.problem();
  // A file of an earlier hamr with other columns (before sensor_seed,
  // detection_latency and isolated; the header is part of the fingerprint,
  // so line 1 differs too): refused for its columns, not read.
  std::string old_header = csv_header(8);
  for (const std::string col : {",sensor_seed", ",detection_latency", ",isolated"}) {
    old_header.erase(old_header.find(col), col.size());
  }
  const std::string old_row = quick_runs(c, {0})[0].case_name;  // any content: never read
  write_text(file, "# hamr campaign partial results; fingerprint 0123456789abcdef; runs 12\n" + old_header +
                       ",row_checksum\n" + old_row + "\n");
  e = expect_input_error([&] { store.read(file); });
  EXPECT_EQ(e.element(), "line 2");
  EXPECT_NE(e.problem().find("other results columns than this hamr writes"), std::string::npos) << e.problem();
  EXPECT_NE(e.problem().find("--force"), std::string::npos) << e.problem();
}

/// `line` with the first `from` replaced by `to` (which must be there).
std::string edited(const std::string& line, const std::string& from, const std::string& to) {
  const std::size_t at = line.find(from);
  EXPECT_NE(at, std::string::npos) << from << " in " << line;
  std::string s = line;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

// A row edited by hand, with its outcome turned from lost to kept control or
// its R_s(t_f) raised, still reads as a valid results line of the plan: only
// the row checksum tells, and the row is refused with the file and the line,
// never merged. (The checksum finds edits; it is no signature: whoever
// recomputes it, as the last check does, can write any row.)
TEST(PartialStore, EditedRowIsRefusedNamingTheFileAndTheLine) {
  TempDir dir("store");
  const Campaign c = load_campaign(write_campaign(dir, "c.yaml", kTwelveRuns));
  const PartialStore store(c, dir.path());
  const fs::path file = store.partial_file(0, 1);
  // Runs 0 (rotor 1, Nominal: lost control) and 4 (rotor 3, Nominal: kept).
  const std::vector<RunRecord> runs = quick_runs(c, {4, 0, 6});
  ASSERT_EQ(runs[1].outcome, Outcome::LostControl);
  const std::string head = store.tag() + "\n" + store.row_header() + "\n";
  const std::string row4 = csv_line(runs[0]) + "," + store.row_checksum(csv_line(runs[0]));
  const std::string row6 = csv_line(runs[2]) + "," + store.row_checksum(csv_line(runs[2]));
  const std::string lost = csv_line(runs[1]);
  const std::vector<std::string> forged = {
      edited(lost, ",lost_control,0,", ",kept_control,1,"),  // outcome
      edited(lost, ",120.5,0.5,", ",120.5,0.75,"),           // R_s(t_f): 1 / (1 + 1) -> 0.75
  };
  for (const std::string& csv : forged) {
    SCOPED_TRACE(csv);
    ASSERT_TRUE(parse_csv_line(csv, 8));  // a valid line of the plan ...
    write_text(file, head + row4 + "\n" + csv + "," + store.row_checksum(lost) + "\n" + row6 + "\n");
    const InputError e = expect_input_error([&] { store.read(file); });
    EXPECT_EQ(e.file(), file.string());
    EXPECT_EQ(e.element(), "line 4");
    EXPECT_NE(e.problem().find("checksum"), std::string::npos) << e.problem();
    EXPECT_THROW(store.read_all(), InputError);
    write_text(file, head + row4 + "\n" + csv + "," + store.row_checksum(csv) + "\n");
    EXPECT_EQ(store.read(file).size(), 2u);  // ... recomputing the checksum passes it
  }
  // A damaged checksum, a row without one, garbage, an empty line.
  for (const std::string& bad : {lost + "," + std::string(16, '0'), lost, std::string("not,a,run"), std::string()}) {
    write_text(file, head + row4 + "\n" + bad + "\n");
    EXPECT_EQ(expect_input_error([&] { store.read(file); }).element(), "line 4") << bad;
  }
}

// A row whose checksum is right but which is not this plan's run of its
// index (written for another plan with the same fingerprint, i.e. by
// another hamr), and the same run twice with different rows, are refused.
TEST(PartialStore, RowsNotOfThePlanOrContradictingEachOtherAreRefused) {
  TempDir dir("store");
  const Campaign c = load_campaign(write_campaign(dir, "c.yaml", kTwelveRuns));
  const PartialStore store(c, dir.path());
  const fs::path file = store.partial_file(0, 1);
  const std::string head = store.tag() + "\n" + store.row_header() + "\n";
  RunRecord r = quick_runs(c, {3})[0];
  r.fault_time = 121.0;  // the plan flies run 3 at 120 s
  std::string csv = csv_line(r);
  write_text(file, head + csv + "," + store.row_checksum(csv) + "\n");
  InputError e = expect_input_error([&] { store.read(file); });
  EXPECT_EQ(e.element(), "line 3");
  EXPECT_NE(e.problem().find("not a run of this campaign's plan"), std::string::npos) << e.problem();
  // The sensor seed is part of a run's identity (this plan flies without sensors).
  r = quick_runs(c, {3})[0];
  r.sensor_seed = 5;
  csv = csv_line(r);
  write_text(file, head + csv + "," + store.row_checksum(csv) + "\n");
  e = expect_input_error([&] { store.read(file); });
  EXPECT_NE(e.problem().find("not a run of this campaign's plan"), std::string::npos) << e.problem();

  r = quick_runs(c, {3})[0];
  r.steps = 99;
  csv = csv_line(r);
  const std::vector<RunRecord> right = quick_runs(c, {3});
  store.rewrite(file, right);
  write_text(file, read_text(file) + csv + "," + store.row_checksum(csv) + "\n");
  e = expect_input_error([&] { store.read(file); });
  EXPECT_EQ(e.element(), "line 4");
  EXPECT_NE(e.problem().find("run 3 differs from its row in line 3"), std::string::npos) << e.problem();
  // The same across two files (ranks).
  store.rewrite(file, right);
  store.rewrite(store.partial_file(4, 5), {r});
  e = expect_input_error([&] { store.read_all(); });
  EXPECT_EQ(e.file(), store.partial_file(0, 1).string());
  EXPECT_NE(e.problem().find("differs from its row in " + store.partial_file(4, 5).string() + " line 3"),
            std::string::npos)
      << e.problem();
}

// What another campaign left in a directory: its finished results (by the
// fingerprint in summary.json), results.csv without a summary, files that
// are not hamr's, partial files of another campaign or format.
TEST(PartialStore, ForeignFilesAreFound) {
  TempDir dir("store");
  const Campaign c = load_campaign(write_campaign(dir, "c.yaml", kTwelveRuns));
  const Campaign other = load_campaign(write_campaign(dir, "o.yaml", "fault_sets: [[1]]\nfault_times: [100]\n"));
  const PartialStore store(c, dir.path() / "out");
  EXPECT_TRUE(store.foreign_files().empty());  // no directory yet
  fs::create_directories(store.dir());
  const std::vector<RunRecord> runs = quick_runs(c, {0, 1});
  store.rewrite(store.partial_file(0, 1), runs);
  EXPECT_TRUE(store.foreign_files().empty());  // this campaign's partial file
  store.complete(runs, summarize(runs));
  EXPECT_TRUE(store.foreign_files().empty());  // this campaign's finished results

  PartialStore(other, store.dir()).complete({}, summarize({}));
  std::vector<ForeignFile> f = store.foreign_files();
  ASSERT_EQ(f.size(), 3u);  // its summary.json, results.csv and index.html
  EXPECT_EQ(f[0].file, store.summary_file());
  EXPECT_EQ(f[0].element, "fingerprint");
  EXPECT_NE(f[0].problem.find("another campaign (fingerprint " + other.fingerprint +
                              "; this campaign has fingerprint " + c.fingerprint + ")"),
            std::string::npos)
      << f[0].problem;
  EXPECT_EQ(f[1].file, store.results_file());
  EXPECT_EQ(f[2].file, store.page_file());
  EXPECT_EQ(f[2].problem, "goes with " + store.summary_file().string());
  const InputError e = store.refusal(f[0]);
  EXPECT_EQ(e.file(), store.summary_file().string());
  EXPECT_NE(e.problem().find("--force"), std::string::npos) << e.problem();
  EXPECT_NE(e.problem().find(store.dir().string()), std::string::npos) << e.problem();

  write_text(store.summary_file(), "{\"runs\": 3}\n");
  f = store.foreign_files();
  ASSERT_EQ(f.size(), 3u);
  EXPECT_NE(f[0].problem.find("not the summary of a hamr campaign"), std::string::npos) << f[0].problem;
  fs::remove(store.summary_file());
  f = store.foreign_files();
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].file, store.results_file());
  EXPECT_NE(f[0].problem.find("without a summary.json"), std::string::npos) << f[0].problem;
  fs::remove(store.results_file());

  PartialStore(other, store.dir()).rewrite(store.partial_file(1, 2), {});
  write_text(store.partial_file(3, 4), store.tag() + "\n" + csv_header(8) + "\n");  // an earlier hamr's
  write_text(store.partial_file(0, 1), "");                                         // empty: nothing to lose
  fs::create_directories(store.dir() / "results.partial.7.csv");                    // not a file: not ours
  f = store.foreign_files();
  ASSERT_EQ(f.size(), 2u);
  EXPECT_EQ(f[0].file, store.partial_file(1, 2));
  EXPECT_EQ(f[0].element, "line 1");
  EXPECT_NE(f[0].problem.find("another campaign"), std::string::npos) << f[0].problem;
  EXPECT_EQ(f[1].file, store.partial_file(3, 4));
  EXPECT_EQ(f[1].element, "line 2");
  for (const ForeignFile& x : f) PartialStore::remove_file(x.file);
  EXPECT_TRUE(store.foreign_files().empty());
  EXPECT_TRUE(fs::is_directory(store.dir() / "results.partial.7.csv"));
}

// The store reads its own files back through the input gate: a partial file
// larger than the memory budget (a sparse file, no disk used) is refused by
// its size before any of it is read, a FIFO put in place of summary.json is
// refused by its kind and never blocks.
TEST(PartialStore, FilesAreReadThroughTheInputGate) {
  TempDir dir("store");
  const Campaign c = load_campaign(write_campaign(dir, "c.yaml", kTwelveRuns));
  const PartialStore store(c, dir.path() / "out");
  fs::create_directories(store.dir());
  store.rewrite(store.partial_file(0, 1), quick_runs(c, {0}));
  fs::resize_file(store.partial_file(0, 1), limits::kCampaignFile.max_bytes + 1);
  const std::string huge = "is larger than the limit of " + std::to_string(limits::kCampaignFile.max_bytes) +
                           " bytes for a campaign results file";
  InputError e = expect_input_error([&] { (void)store.foreign_files(); });
  EXPECT_EQ(e.file(), store.partial_file(0, 1).string());
  EXPECT_EQ(e.problem().rfind(huge, 0), 0u) << e.problem();
  e = expect_input_error([&] { (void)store.read_all(); });
  EXPECT_EQ(e.problem().rfind(huge, 0), 0u) << e.problem();
  fs::remove(store.partial_file(0, 1));
  ASSERT_EQ(::mkfifo(store.summary_file().c_str(), 0600), 0);
  const std::vector<ForeignFile> f = store.foreign_files();  // returns: nothing blocks
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].file, store.summary_file());
  EXPECT_EQ(f[0].problem, "is not a regular file");
}

TEST(PartialStore, CompleteWritesTheFinalFilesAndRemovesThePartialFiles) {
  TempDir dir("store");
  const Campaign c = load_campaign(write_campaign(dir, "c.yaml", kTwelveRuns));
  const PartialStore store(c, dir.path());
  std::vector<std::size_t> all(12);
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  const std::vector<RunRecord> runs = quick_runs(c, all);
  store.rewrite(store.partial_file(0, 2), {runs.begin(), runs.begin() + 6});
  store.rewrite(store.partial_file(1, 2), {runs.begin() + 6, runs.end()});
  const std::vector<RunRecord> merged = store.read_all();
  ASSERT_EQ(merged.size(), 12u);
  const nlohmann::json summary = summary_document(c, summarize(merged), merged);
  store.complete(merged, summarize(merged));
  EXPECT_TRUE(store.partial_files().empty());
  std::string expected = csv_header(8) + "\n";
  for (const RunRecord& r : runs) expected += csv_line(r) + "\n";
  EXPECT_TRUE(read_text(store.results_file()) == expected);
  EXPECT_EQ(nlohmann::json::parse(read_text(store.summary_file())), summary);
  EXPECT_EQ(summary["runs"], 12);
  EXPECT_EQ(summary["fingerprint"], c.fingerprint);
}

}  // namespace
}  // namespace hamr::campaign::test
