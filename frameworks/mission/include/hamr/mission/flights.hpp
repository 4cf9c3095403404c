#pragma once
/// @file flights.hpp
/// Every run of a mission file (each case of each scenario, in file order),
/// flown on a pool of threads. Runs are independent flights of the read-only
/// MissionContext (fly() shares nothing between runs) and each result is
/// stored at its run's index, so the results, and every file written from
/// them, are identical for any thread count.

#include <cstddef>
#include <functional>
#include <vector>

#include "hamr/mission/run.hpp"

namespace hamr::mission {

/// (scenario, case) of every run of the mission file, in file order.
std::vector<std::pair<const ScenarioConfig*, const CaseConfig*>> mission_runs(const MissionConfig& m);

/// Called once per finished run, in the order the runs finish, never by two
/// threads at once: (run index, result, wall seconds of that flight). The
/// callback may take what it needs out of the result (hamr mission --ulog
/// writes RunResult::trace and releases it, so that traces do not pile up).
using FlightDone = std::function<void(std::size_t, RunResult&, double)>;

/// Flies every run of *ctx.config on `threads` threads (0: hardware
/// concurrency; never more than the runs). Results in file order.
std::vector<RunResult> fly_mission(const MissionContext& ctx, int threads = 0, const FlightDone& done = {});

}  // namespace hamr::mission
