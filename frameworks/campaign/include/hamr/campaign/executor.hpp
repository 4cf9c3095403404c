#pragma once
/// @file executor.hpp
/// Flying the runs of a campaign: fly_run() turns one planned run into a
/// scenario for hamr::mission::fly() (every rotor of the fault set fails at
/// the fault time with the campaign's effectiveness, the FDD reports it
/// detection_delay later, R^0 from the plan) and records the outcome beside
/// the prediction. execute() flies any subset of run indices on a pool of
/// std::threads, from a list or from a RunQueue filled while it flies. A run
/// depends only on (campaign, index), so the records are the same whatever
/// the thread count or the split of indices over threads or processes (under
/// MPI each rank flies the runs handed out to it on demand, work_sharing.hpp,
/// and rank 0 merges the records by index: run_campaign() with
/// RunOptions::group).

#include <atomic>
#include <cstddef>
#include <functional>
#include <vector>

#include "hamr/campaign/campaign.hpp"
#include "hamr/campaign/results.hpp"
#include "hamr/campaign/work_sharing.hpp"
#include "hamr/mission/run.hpp"

namespace hamr::campaign {

/// The flight of one run; mission::fly unless replaced (tests inject failures).
using Flight = std::function<mission::RunResult(const mission::MissionModel&, const mission::ScenarioConfig&,
                                                const mission::CaseConfig&, const mission::FlyOptions&)>;

/// Flies run `index` of the plan (std::out_of_range when it has no such run).
/// Anything the flight throws becomes an Outcome::Error record with the
/// message; it never escapes.
RunRecord fly_run(const Campaign& c, std::size_t index, const Flight& flight = {});

struct ExecuteOptions {
  int threads = 0;                            ///< worker threads; 0 = std::thread::hardware_concurrency()
  std::size_t max_runs = 0;                   ///< fly at most this many of the indices (the first ones); 0 = all
  Flight flight;                              ///< empty = mission::fly
  const std::atomic<bool>* cancel = nullptr;  ///< when set to true, no further run is started
};

/// The worker threads execute() starts for `options` (before the list
/// overload caps them at the number of runs): options.threads, or
/// std::thread::hardware_concurrency() when 0; at least 1.
int worker_threads(const ExecuteOptions& options);

/// Flies the runs `indices` (in that order of dispatch) and hands every record
/// to `on_finished`, one at a time (calls are serialised by a mutex), in
/// completion order. Returns the number of records handed over. An exception
/// thrown by on_finished stops the pool (runs in flight finish) and is
/// rethrown here.
std::size_t execute(const Campaign& c, const std::vector<std::size_t>& indices, const ExecuteOptions& options,
                    const std::function<void(RunRecord&&)>& on_finished);

/// The same, pulling the runs from `queue` (RunQueue::pop: waits while it is
/// empty and open) until it is closed and empty, on options.threads threads
/// (max_runs is ignored: whoever fills the queue decides). When execute()
/// stops early (an exception of on_finished, an index the plan does not have:
/// std::out_of_range) it cancels the queue, so no worker is left waiting.
std::size_t execute(const Campaign& c, RunQueue& queue, const ExecuteOptions& options,
                    const std::function<void(RunRecord&&)>& on_finished);

}  // namespace hamr::campaign
