#pragma once
/// @file flights.hpp
/// Every run of a mission file (each case of each scenario, in file order),
/// flown on a pool of threads. Runs are independent flights of the constant
/// MissionModel (fly() shares nothing between runs) and each result is
/// stored at its run's index, so the results, and every file written from
/// them, are identical for any thread count.

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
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

/// Flies every run of the model on `threads` threads (0: hardware
/// concurrency; never more than the runs), each as `options` say. Results in
/// file order.
std::vector<RunResult> fly_mission(const MissionModel& model, int threads = 0, const FlightDone& done = {},
                                   const FlyOptions& options = {});

/// How many times as long as a run of the reference octorotor (8 rotors, 9
/// terms of the structure function) a run of `airframe` takes, per second of
/// flight, estimated before any flight for the costliest cases (A, A*: the
/// Birnbaum importance (41) at every inner step): the structure function's
/// evaluation, terms x rotors term-rotor products for a polynomial it
/// evaluates (at most reliability::kMaxEvaluatedTerms terms) or about 8 per
/// decision-diagram node (both passes: 13 us for the 4620 nodes of a 20-rotor
/// ring, BM_DiagramBirnbaumRing), beside a fixed cost of the rest of the loop
/// worth 1e5 of them (40 us per inner step, 0.4 ns per term and rotor).
double relative_run_cost(const CompiledAirframe& airframe);

/// The warning (one line, no "hamr: warning: " prefix) for an airframe whose
/// runs take at least 10 times as long as the reference octorotor's, with the
/// factor and its cause; nullopt otherwise. Not a refusal: such airframes fly.
std::optional<std::string> slow_run_warning(const CompiledAirframe& airframe);

}  // namespace hamr::mission
