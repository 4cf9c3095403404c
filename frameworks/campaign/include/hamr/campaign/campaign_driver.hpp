#pragma once
/// @file campaign_driver.hpp
/// Flying a campaign's missing runs in this process alone (fly_alone), and
/// what both drivers share with the group scheduler (group_scheduler.hpp):
/// the options, the progress report and the result. A driver only flies and
/// counts: every finished record goes to `on_finished` (run_campaign()
/// appends it to the partial file) before it is counted or reported, so a
/// run reported finished is on disk.

#include <atomic>
#include <cstddef>
#include <exception>
#include <functional>
#include <vector>

#include "hamr/campaign/campaign.hpp"
#include "hamr/campaign/executor.hpp"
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

struct DriveOptions {
  int threads = 0;                            ///< flight threads (per process); 0 = hardware_concurrency()
  Flight flight;                              ///< empty = mission::fly
  const std::atomic<bool>* cancel = nullptr;  ///< true: start no further run (this process)
  std::function<void(const Progress&)> progress;
  std::size_t total = 0, resumed = 0;  ///< for Progress: the plan's runs, the runs finished earlier
};

struct DriveResult {
  std::size_t flown = 0;           ///< runs flown (in a group: by every rank)
  double seconds = 0.0;            ///< wall time from the first flight until every rank was done
  std::vector<RunRecord> records;  ///< fly_alone: the runs flown, in completion order
  std::exception_ptr failure;      ///< fly_group: what stopped this rank (flights, callbacks)
};

/// The records handed over by a driver, one at a time (serialised).
using RunSink = std::function<void(const RunRecord&)>;

/// Flies `todo` (indices of c's plan, in that order of dispatch) on
/// options.threads threads: every record goes to on_finished, is kept in
/// the result and then reported (Progress::last = it). An exception of a
/// flight's bookkeeping, of on_finished or of options.progress stops the
/// pool (runs in flight finish) and propagates; options.cancel stops it
/// after the runs in flight (fewer records, no exception).
DriveResult fly_alone(const Campaign& c, const std::vector<std::size_t>& todo, const DriveOptions& options,
                      const RunSink& on_finished);

/// The Progress of a driver before its last record: `flown` of `to_fly`
/// after `elapsed` seconds.
Progress progress_of(const DriveOptions& options, std::size_t to_fly, std::size_t flown, double elapsed);

}  // namespace hamr::campaign
