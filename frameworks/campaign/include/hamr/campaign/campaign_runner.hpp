#pragma once
/// @file campaign_runner.hpp
/// A campaign flown into an output directory, resumable:
///   DIR/results.partial.csv  while running: a header line
///                            "# hamr campaign partial results; fingerprint F; runs N",
///                            the CSV header, then one line per finished run in
///                            completion order, flushed as it finishes;
///   DIR/results.csv          at the end: the CSV header and one line per run,
///                            sorted by run index (written atomically);
///   DIR/summary.json         at the end: the campaign, the plan and
///                            summary_json() (written atomically); then the
///                            partial file is removed.
/// On start, the finished lines of an existing partial file with the same
/// fingerprint are kept (a line is accepted only when it reads back and
/// writes again byte-identically and echoes the plan's parameters of its
/// index; a truncated last line is dropped) and only the other runs are
/// flown. A partial file of another campaign is an InputError.

#include <atomic>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <vector>

#include "hamr/campaign/campaign.hpp"
#include "hamr/campaign/executor.hpp"
#include "hamr/campaign/results.hpp"

namespace hamr::campaign {

/// Reported after every finished run (serialised).
struct Progress {
  std::size_t finished = 0;  ///< runs finished so far, including resumed ones
  std::size_t total = 0;     ///< runs of the plan
  std::size_t resumed = 0;   ///< runs read back from the partial file
  std::size_t to_fly = 0;    ///< runs this call flies (after max_runs)
  std::size_t flown = 0;     ///< runs this call has flown so far
  double elapsed = 0.0;      ///< seconds since this call started flying
  const RunRecord* last = nullptr;
};

struct RunOptions {
  int threads = 0;           ///< 0 = hardware_concurrency()
  std::size_t max_runs = 0;  ///< fly at most this many new runs, then stop (resumable); 0 = all
  Flight flight;             ///< empty = mission::fly
  const std::atomic<bool>* cancel = nullptr;
  std::function<void(const Progress&)> progress;
};

struct CampaignStatus {
  std::size_t total = 0, resumed = 0, flown = 0;
  bool complete = false;            ///< every run finished: results.csv and summary.json written
  double seconds = 0.0;             ///< wall time spent flying in this call
  std::vector<RunRecord> records;   ///< all finished runs, sorted by index
  nlohmann::json summary;           ///< the summary.json document (when complete)
};

/// The partial file's first line for this campaign.
std::string partial_header(const Campaign& c);

/// Reads the finished runs of a partial file (see above); empty when the
/// file does not exist. Throws InputError for a file of another campaign.
std::vector<RunRecord> read_partial(const Campaign& c, const std::filesystem::path& file);

/// The summary.json document of a complete campaign (records sorted by index).
nlohmann::json campaign_summary(const Campaign& c, const std::vector<RunRecord>& records);

/// Flies the campaign into `dir` (created if needed), resuming from
/// DIR/results.partial.csv. I/O failures throw std::runtime_error.
CampaignStatus run_campaign(const Campaign& c, const std::filesystem::path& dir, const RunOptions& options = {});

}  // namespace hamr::campaign
