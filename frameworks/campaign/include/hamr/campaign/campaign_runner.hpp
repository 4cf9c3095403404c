#pragma once
/// @file campaign_runner.hpp
/// A campaign flown into an output directory, resumable, by one process or by
/// the ranks of an MPI job (RunOptions::group). The files (partial files,
/// results.csv, summary.json) and how they are read back: partial_store.hpp.
/// run_campaign() puts the pieces together, each step a
/// ProcessGroup::run_phase() (an error on any rank, bad file or I/O, ends
/// every rank with the same GroupFailure, never a rank waiting forever):
///  0. rank 0 creates DIR, takes its lock (directory_lock.hpp: a second
///     campaign in DIR, or a second MPI job, is refused at once) and refuses
///     what another campaign left in DIR (its results.csv and summary.json,
///     its partial files; PartialStore::foreign_files) unless
///     RunOptions::force, which removes them;
///  1. every process reads every partial file of DIR (of any earlier rank
///     count, or of a single process; PartialStore::read_all) and the ranks
///     compare a digest of what they read (DIR must be on a file system
///     every rank sees); only the runs not found are flown (in index order;
///     --max-runs keeps the first K);
///  2. rank 0 rewrites everything found into its own partial file and
///     removes the others (so no file is read and written at once);
///  3. the other ranks start their own files; every process appends one
///     flushed line per finished run to its own file;
///  4. alone, fly_alone() (campaign_driver.hpp) flies; in a group of several,
///     fly_group() (group_scheduler.hpp) hands the runs out on demand. One
///     file per rank rather than streaming records to rank 0: a run is on
///     disk the moment its rank finishes it (a kill of any rank, or of the
///     whole job, loses only runs in flight), ranks exchange nothing but a
///     few counters while flying, and a restart needs no rank to have
///     survived;
///  5. a failure of any rank's flights ends every rank;
///  6. rank 0 merges (re-reading the partial files in a group: it checks
///     that it finds every run the others report), writes results.csv and
///     summary.json and removes the partial files.

#include <atomic>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "hamr/campaign/campaign.hpp"
#include "hamr/campaign/campaign_driver.hpp"
#include "hamr/campaign/campaign_summary.hpp"
#include "hamr/campaign/executor.hpp"
#include "hamr/campaign/process_group.hpp"
#include "hamr/campaign/results.hpp"

namespace hamr::campaign {

struct RunOptions {
  int threads = 0;           ///< per process; 0 = hardware_concurrency()
  std::size_t max_runs = 0;  ///< fly at most this many new runs in all, then stop (resumable); 0 = all
  Flight flight;             ///< empty = mission::fly
  const std::atomic<bool>* cancel = nullptr;
  std::function<void(const Progress&)> progress;
  /// Replace what another campaign left in the directory (its finished
  /// results.csv and summary.json, its partial files) instead of refusing.
  bool force = false;
  /// Told (rank 0) what the caller should know but is no error: the
  /// directory could not be locked (DirectoryLock::held() false).
  std::function<void(const std::string&)> warning;
  /// The processes flying together (every one calls run_campaign with the
  /// same campaign and directory); null = this process alone.
  ProcessGroup* group = nullptr;
};

/// The same on every rank, except records and summary (rank 0 only).
struct CampaignStatus {
  std::size_t total = 0, resumed = 0;
  std::size_t flown = 0;           ///< runs flown by this call, on all ranks
  int ranks = 1;                   ///< processes that flew
  bool complete = false;           ///< every run finished: results.csv and summary.json written
  double seconds = 0.0;            ///< wall time spent flying in this call (until every rank was done)
  std::vector<RunRecord> records;  ///< all finished runs, sorted by index (rank 0)
  CampaignSummary
      summary;  ///< of the records, when complete (rank 0); summary.json: summary_document(c, summary, records)
};

/// Flies the campaign into `dir` (created if needed), resuming from its
/// partial files. Alone, I/O failures and a locked directory throw
/// std::runtime_error, bad partial files and another campaign's files
/// hamr::InputError; in a group of several, every rank throws
/// the GroupFailure of the first failing rank. Collective: every rank of
/// options.group must call it (from the thread that created the group).
CampaignStatus run_campaign(const Campaign& c, const std::filesystem::path& dir, const RunOptions& options = {});

}  // namespace hamr::campaign
