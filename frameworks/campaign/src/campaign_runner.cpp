#include "hamr/campaign/campaign_runner.hpp"

#include <algorithm>
#include <cstdint>
#include <optional>
#include <stdexcept>

#include "hamr/campaign/campaign_driver.hpp"
#include "hamr/core/text.hpp"
#include "hamr/campaign/directory_lock.hpp"
#include "hamr/campaign/group_scheduler.hpp"
#include "hamr/campaign/partial_store.hpp"
#include "hamr/core/atomic_output.hpp"

namespace hamr::campaign {
namespace {

namespace fs = std::filesystem;

/// 64-bit FNV-1a of the run indices (sorted): ranks compare what they read.
std::uint64_t digest(const std::vector<RunRecord>& sorted) {
  std::uint64_t h = kFnv1a64Offset;
  for (const RunRecord& r : sorted) h = fnv1a64(static_cast<std::uint64_t>(r.index), h);
  return h;
}

/// Step 0 (rank 0, before any rank reads or writes in the directory): creates
/// the directory, takes its lock, clears what a killed campaign left of its
/// atomic writes and refuses (options.force: removes) the files of another
/// campaign.
void claim_directory(const PartialStore& store, const RunOptions& options, std::optional<DirectoryLock>& lock) {
  std::error_code ec;
  fs::create_directories(store.dir(), ec);
  if (ec) throw std::runtime_error(store.dir().string() + ": cannot create the output directory: " + ec.message());
  lock.emplace(store.dir());
  if (!lock->held() && options.warning) {
    options.warning(store.dir().string() + ": not locked, " + lock->why_not_held() +
                    ": make sure that no other campaign uses this output directory at the same time");
  }
  // What a killed campaign's atomic writes left (only what no live process owns).
  remove_stale_staging(store.dir());
  const std::vector<ForeignFile> foreign = store.foreign_files();
  if (foreign.empty()) return;
  if (!options.force) throw store.refusal(foreign.front());
  for (const ForeignFile& f : foreign) PartialStore::remove_file(f.file);
}

/// Step 1: every rank reads every partial file; all must have read the same runs.
std::vector<RunRecord> read_finished_runs(ProcessGroup& group, const PartialStore& store) {
  std::vector<RunRecord> earlier;
  group.run_phase([&] { earlier = store.read_all(); });
  const bool same = group.same_everywhere(digest(earlier));
  group.run_phase([&] {
    if (!same) {
      throw std::runtime_error(store.dir().string() +
                               ": the ranks found different finished runs in the partial "
                               "files; the output directory must be on a file system shared by every rank");
    }
  });
  return earlier;
}

/// The runs of the plan not in `finished` (sorted by index), in index order,
/// the first max_runs of them (0 = all).
std::vector<std::size_t> runs_to_fly(std::size_t total, const std::vector<RunRecord>& finished, std::size_t max_runs) {
  std::vector<char> done(total, 0);
  for (const RunRecord& r : finished) done[r.index] = 1;
  std::vector<std::size_t> todo;
  for (std::size_t i = 0; i < total && (max_runs == 0 || todo.size() < max_runs); ++i) {
    if (!done[i]) todo.push_back(i);
  }
  return todo;
}

/// Steps 2 to 5: rank 0 rewrites every accepted line into its own file
/// (dropping a cut-off tail and repeats) and removes the other partial files
/// (finished results of this campaign stay until complete() replaces them);
/// the other ranks start their own files; then every rank flies, appending
/// one flushed line per finished run. A failure of any rank ends every rank.
DriveResult fly_missing(const Campaign& c, const PartialStore& store, ProcessGroup& group,
                        const std::vector<RunRecord>& earlier, const std::vector<std::size_t>& todo,
                        const RunOptions& options) {
  const int rank = group.rank(), size = group.size();
  const fs::path own = store.partial_file(rank, size);
  group.run_phase([&] {
    if (rank != 0) return;
    store.rewrite(own, earlier);
    store.remove_partials_except(own);
  });
  std::optional<PartialStore::Appender> out;
  group.run_phase([&] {
    if (rank != 0) store.rewrite(own, {});
    out.emplace(store, own);
  });
  DriveOptions d;
  d.threads = options.threads;
  d.flight = options.flight;
  d.cancel = options.cancel;
  d.progress = options.progress;
  d.total = c.plan.size();
  d.resumed = earlier.size();
  const RunSink append = [&](const RunRecord& r) { out->append(r); };
  if (size == 1) return fly_alone(c, todo, d, append);
  const RankExchange exchange{rank, size, [&](const std::vector<std::uint64_t>& v) { return group.sum(v); }};
  DriveResult flown = fly_group(c, todo, exchange, d, append);
  group.run_phase([&] {
    if (flown.failure) std::rethrow_exception(flown.failure);
  });
  return flown;
}

}  // namespace

CampaignStatus run_campaign(const Campaign& c, const fs::path& dir, const RunOptions& options) {
  ProcessGroup alone;
  ProcessGroup& group = options.group ? *options.group : alone;
  const PartialStore store(c, dir);
  std::optional<DirectoryLock> lock;  // rank 0's, until every file is written
  group.run_phase([&] {
    if (group.rank() == 0) claim_directory(store, options, lock);
  });
  CampaignStatus st;
  st.total = c.plan.size();
  st.ranks = group.size();

  std::vector<RunRecord> earlier = read_finished_runs(group, store);
  st.resumed = earlier.size();
  const std::vector<std::size_t> todo = runs_to_fly(st.total, earlier, options.max_runs);
  DriveResult flown;
  if (!todo.empty()) {
    flown = fly_missing(c, store, group, earlier, todo, options);
    st.flown = flown.flown;
    st.seconds = flown.seconds;
  }

  // Step 6: rank 0 merges, writes the final files and removes the partial files.
  st.complete = st.resumed + st.flown == st.total;
  group.run_phase([&] {
    if (group.rank() != 0) return;
    if (group.size() == 1) {
      for (RunRecord& r : flown.records) earlier.push_back(std::move(r));
      st.records = PartialStore::merge(std::move(earlier));
    } else {
      st.records = store.read_all();
      if (st.records.size() < st.resumed + st.flown) {
        throw std::runtime_error(dir.string() + ": " + std::to_string(st.resumed + st.flown - st.records.size()) +
                                 " finished runs are missing from the partial files; the output directory must be "
                                 "on a file system shared by every rank");
      }
    }
    if (!st.complete) return;
    st.summary = summarize(st.records);
    store.complete(st.records, st.summary);
  });
  return st;
}

}  // namespace hamr::campaign
