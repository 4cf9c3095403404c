#include "hamr/campaign/executor.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>

namespace hamr::campaign {

RunRecord fly_run(const Campaign& c, std::size_t index, const Flight& flight) {
  RunRecord r{run_parameters(c.plan, index), {}};
  const mission::CaseConfig& cc = c.plan.cases[c.plan.runs[index].case_index];
  try {
    // The campaign keeps no time series; the run's R0 sample.
    mission::FlyOptions options;
    options.recording = mission::Recording::None;
    options.initial_reliability = r.initial_reliability;
    mission::ScenarioConfig s;
    s.name = "campaign";
    s.cases = {cc.name};
    const FlightSetting& g = c.plan.settings[c.plan.runs[index].setting];
    s.sensors = g.sensors;
    if (r.sensor_seed) s.sensors->seed = *r.sensor_seed;  // the run's own noise (fault-free runs: one seed each)
    s.plant = g.plant;
    s.fdd = g.fdd;
    s.detection_delay = r.detection_delay;
    for (int i : indices(r.fault_set)) s.faults.push_back({i + 1, r.fault_time, r.effectiveness, c.plan.fault_kind});
    const mission::RunResult f = flight ? flight(c.model, s, cc, options) : mission::fly(c.model, s, cc, options);
    r.outcome = f.lost_control_at ? Outcome::LostControl : Outcome::KeptControl;
    r.lost_control_at = f.lost_control_at;
    r.lost_control_reason = f.lost_control_reason;
    r.detection_time = f.detection_time;
    r.recovered_at = f.recovered_at;
    r.final_time = f.final_time;
    r.R_s_tf = f.R_s_tf;
    r.declared_faulty = f.faulty;
    r.t_m = f.t_m;
    r.t_m.resize(r.initial_reliability.size());
    r.rms_position_error = f.rms_position_error;
    r.max_position_error = f.max_position_error;
    r.max_unallocated = f.max_unallocated;
    r.steps = f.steps;
    r.steps_saturated = f.steps_saturated;
    r.steps_singular = f.steps_singular;
    r.steps_redefined = f.steps_redefined;
  } catch (const std::exception& e) {
    r.outcome = Outcome::Error;
    r.error = e.what();
  } catch (...) {
    r.outcome = Outcome::Error;
    r.error = "unknown exception";
  }
  if (r.outcome == Outcome::Error) {
    // Nothing of a failed flight is reported.
    r.lost_control_at.reset();
    r.lost_control_reason.clear();
    r.detection_time.reset();
    r.recovered_at.reset();
    r.t_m.clear();
    r.declared_faulty = 0;
  }
  return r;
}

int worker_threads(const ExecuteOptions& options) {
  const int threads = options.threads > 0 ? options.threads : static_cast<int>(std::thread::hardware_concurrency());
  return std::max(threads, 1);
}

std::size_t execute(const Campaign& c, const std::vector<std::size_t>& indices, const ExecuteOptions& options,
                    const std::function<void(RunRecord&&)>& on_finished) {
  const std::size_t todo = options.max_runs ? std::min(options.max_runs, indices.size()) : indices.size();
  if (todo == 0) return 0;
  for (std::size_t k = 0; k < todo; ++k) {
    if (indices[k] >= c.plan.size())
      throw std::out_of_range("execute: the plan has no run " + std::to_string(indices[k]));
  }
  ExecuteOptions o = options;
  o.threads = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(worker_threads(options)), todo));
  RunQueue queue;
  queue.push(std::vector<std::size_t>(indices.begin(), indices.begin() + static_cast<std::ptrdiff_t>(todo)));
  queue.close();
  return execute(c, queue, o, on_finished);
}

std::size_t execute(const Campaign& c, RunQueue& queue, const ExecuteOptions& options,
                    const std::function<void(RunRecord&&)>& on_finished) {
  const int threads = worker_threads(options);
  std::atomic<bool> stop{false};
  std::mutex mutex;
  std::exception_ptr failure;
  std::size_t handed = 0;
  // The first failure stops the pool; the queue is cancelled so that no
  // worker waits for runs that will not come. fail_locked: `mutex` is held.
  const auto fail_locked = [&](std::exception_ptr e) {
    if (!failure) failure = e;
    stop = true;
    queue.cancel();
  };
  const auto fail = [&](std::exception_ptr e) {
    const std::lock_guard<std::mutex> lock(mutex);
    fail_locked(e);
  };
  auto worker = [&] {
    for (;;) {
      if (stop.load() || (options.cancel && options.cancel->load())) return;
      std::optional<std::size_t> index;
      try {
        index = queue.pop();
      } catch (...) {
        fail(std::current_exception());
        return;
      }
      if (!index) return;
      if (*index >= c.plan.size()) {
        fail(std::make_exception_ptr(std::out_of_range("execute: the plan has no run " + std::to_string(*index))));
        return;
      }
      RunRecord r;
      try {
        r = fly_run(c, *index, options.flight);
      } catch (const std::exception& e) {  // e.g. out of memory outside the flight: still a result
        try {
          r = RunRecord{run_parameters(c.plan, *index), {}};
          r.outcome = Outcome::Error;
          r.error = e.what();
        } catch (...) {
          fail(std::current_exception());
          return;
        }
      }
      const std::lock_guard<std::mutex> lock(mutex);
      if (failure) return;
      try {
        on_finished(std::move(r));
        ++handed;
      } catch (...) {
        fail_locked(std::current_exception());
        return;
      }
    }
  };
  if (threads == 1) {
    worker();
  } else {
    std::vector<std::thread> pool;
    pool.reserve(static_cast<std::size_t>(threads));
    for (int t = 0; t < threads; ++t) pool.emplace_back(worker);
    for (auto& th : pool) th.join();
  }
  if (failure) std::rethrow_exception(failure);
  return handed;
}

}  // namespace hamr::campaign
