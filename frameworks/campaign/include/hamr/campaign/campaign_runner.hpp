#pragma once
/// @file campaign_runner.hpp
/// A campaign flown into an output directory, resumable, by one process or by
/// the ranks of an MPI job (RunOptions::group):
///   DIR/results.partial.csv    while running alone, and
///   DIR/results.partial.R.csv  while running as rank R of several: a header
///                              line "# hamr campaign partial results;
///                              fingerprint F; runs N", the CSV header, then
///                              one line per run this process finished, in
///                              completion order, flushed as it finishes;
///   DIR/results.csv            at the end: the CSV header and one line per
///                              run, sorted by run index (written atomically);
///   DIR/summary.json           at the end: the campaign, the plan and
///                              summary_json() (written atomically); then
///                              every partial file is removed.
/// On start, every process reads every partial file of DIR (of any earlier
/// rank count, or of a single process): the finished lines with the same
/// fingerprint are kept (a line is accepted only when it reads back and
/// writes again byte-identically and echoes the plan's parameters of its
/// index; a truncated last line is dropped; a run found twice counts once)
/// and only the other runs are flown. A partial file of another campaign is
/// an InputError.
///
/// Several ranks: the missing runs (in index order; --max-runs keeps the
/// first K) are handed out on demand (work_sharing.hpp): each rank flies the
/// runs it is given with execute() from a RunQueue and appends to its own
/// partial file. One file per rank rather than streaming records to rank 0:
/// a run is on disk the moment its rank finishes it (a kill of any rank, or
/// of the whole job, loses only runs in flight), ranks exchange nothing but
/// a few counters while flying, and a restart needs no rank to have
/// survived. The price: DIR must be on a file system every rank sees
/// (checked: the ranks compare a digest of what they read, and rank 0 checks
/// that it finds every run the others report). Before flying, rank 0
/// rewrites everything found into its own file and removes the others (so no
/// file is read and written at once); the ranks then exchange (run,
/// finished, failed, interrupted) counts and the number of runs each wants
/// (ProcessGroup::sum) every 20 ms while runs are left to hand out, every
/// 100 ms after; this gives rank 0 the progress of the whole campaign and
/// stops every rank when one fails or is interrupted. Only rank 0 merges
/// (read_partials), writes results.csv and summary.json and removes the
/// partial files. Every step is a
/// ProcessGroup::run_phase(): an error on any rank (bad file, I/O) ends every
/// rank with the same GroupFailure, never a rank waiting forever.

#include <atomic>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <vector>

#include "hamr/campaign/campaign.hpp"
#include "hamr/campaign/executor.hpp"
#include "hamr/campaign/process_group.hpp"
#include "hamr/campaign/results.hpp"

namespace hamr::campaign {

/// Reported after every finished run (serialised); in a group of several, on
/// rank 0 only, for the whole group (last = nullptr), at the exchanges in
/// which the count changed (every 20 ms while runs are handed out, 100 ms
/// after).
struct Progress {
  std::size_t finished = 0;  ///< runs finished so far, including resumed ones
  std::size_t total = 0;     ///< runs of the plan
  std::size_t resumed = 0;   ///< runs read back from the partial files
  std::size_t to_fly = 0;    ///< runs this call flies (after max_runs), on all ranks
  std::size_t flown = 0;     ///< runs this call has flown so far, on all ranks
  double elapsed = 0.0;      ///< seconds since this call started flying
  const RunRecord* last = nullptr;
};

struct RunOptions {
  int threads = 0;           ///< per process; 0 = hardware_concurrency()
  std::size_t max_runs = 0;  ///< fly at most this many new runs in all, then stop (resumable); 0 = all
  Flight flight;             ///< empty = mission::fly
  const std::atomic<bool>* cancel = nullptr;
  std::function<void(const Progress&)> progress;
  /// The processes flying together (every one calls run_campaign with the
  /// same campaign and directory); null = this process alone.
  ProcessGroup* group = nullptr;
};

/// The same on every rank, except records and summary (rank 0 only).
struct CampaignStatus {
  std::size_t total = 0, resumed = 0;
  std::size_t flown = 0;            ///< runs flown by this call, on all ranks
  int ranks = 1;                    ///< processes that flew
  bool complete = false;            ///< every run finished: results.csv and summary.json written
  double seconds = 0.0;             ///< wall time spent flying in this call (until every rank was done)
  std::vector<RunRecord> records;   ///< all finished runs, sorted by index (rank 0)
  nlohmann::json summary;           ///< the summary.json document (when complete; rank 0)
};

/// The partial file's first line for this campaign.
std::string partial_header(const Campaign& c);

/// Reads the finished runs of a partial file (see above); empty when the
/// file does not exist. Throws InputError for a file of another campaign.
std::vector<RunRecord> read_partial(const Campaign& c, const std::filesystem::path& file);

/// The partial file of `rank` of `size` processes in dir (see above).
std::filesystem::path partial_file(const std::filesystem::path& dir, int rank, int size);

/// Every partial file of dir (results.partial.csv, results.partial.R.csv), by name.
std::vector<std::filesystem::path> partial_files(const std::filesystem::path& dir);

/// The finished runs of every partial file of dir (read_partial), each run
/// once, sorted by index. Throws like read_partial.
std::vector<RunRecord> read_partials(const Campaign& c, const std::filesystem::path& dir);

/// The summary.json document of a complete campaign (records sorted by index).
nlohmann::json campaign_summary(const Campaign& c, const std::vector<RunRecord>& records);

/// Flies the campaign into `dir` (created if needed), resuming from its
/// partial files. Alone, I/O failures throw std::runtime_error and bad
/// partial files hamr::InputError; in a group of several, every rank throws
/// the GroupFailure of the first failing rank. Collective: every rank of
/// options.group must call it (from the thread that created the group).
CampaignStatus run_campaign(const Campaign& c, const std::filesystem::path& dir, const RunOptions& options = {});

}  // namespace hamr::campaign
