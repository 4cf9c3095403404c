#include "hamr/campaign/group_scheduler.hpp"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>

#include "hamr/campaign/executor.hpp"
#include "hamr/campaign/work_sharing.hpp"

namespace hamr::campaign {
namespace {

/// The counters of a round (RankExchange::sum over the ranks): slots of the
/// exchanged vector; kRunsWanted + r is the number of runs rank r asks for.
enum RoundSlot : std::size_t { kRunsFlown, kRanksFinished, kRanksFailed, kRanksInterrupted, kRunsWanted };

/// This rank's flights: a thread that flies the runs pushed to queue() on
/// the pool of execute(), hands every record to the sink and counts it.
/// Never left running: the destructor cancels the queue and joins.
class RankFlights {
 public:
  RankFlights(const Campaign& c, const DriveOptions& options, const RunSink& sink) {
    ExecuteOptions eo;
    eo.threads = options.threads;
    eo.flight = options.flight;
    eo.cancel = &stop_;
    threads_ = worker_threads(eo);
    thread_ = std::thread([this, &c, eo, &sink] {
      std::exception_ptr e;
      try {
        execute(c, queue_, eo, [&](RunRecord&& r) {
          sink(r);
          ++flown_;
        });
      } catch (...) {
        e = std::current_exception();
      }
      const std::lock_guard<std::mutex> lock(mutex_);
      failure_ = e;
      finished_ = true;
      finished_cv_.notify_all();
    });
  }
  ~RankFlights() {
    stop();
    if (thread_.joinable()) thread_.join();
  }
  RankFlights(const RankFlights&) = delete;
  RankFlights& operator=(const RankFlights&) = delete;

  int threads() const { return threads_; }
  RunQueue& queue() { return queue_; }
  std::uint64_t flown() const { return flown_.load(); }
  bool stopped() const { return stop_.load(); }
  /// No further run: the queue is cancelled, the runs in flight finish.
  void stop() {
    stop_ = true;
    queue_.cancel();
  }
  /// Whether the flights have ended, and whether they failed.
  std::pair<bool, bool> state() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return {finished_, finished_ && failure_};
  }
  /// Waits `period`, or less when the flights end and `seen_finished` is false.
  void wait(std::chrono::milliseconds period, bool seen_finished) {
    std::unique_lock<std::mutex> lock(mutex_);
    finished_cv_.wait_for(lock, period, [&] { return finished_ && !seen_finished; });
  }
  /// Waits for the flights to end; what they threw, if anything.
  std::exception_ptr join() {
    thread_.join();
    return failure_;
  }

 private:
  RunQueue queue_;
  std::atomic<bool> stop_{false};
  std::atomic<std::uint64_t> flown_{0};
  int threads_ = 1;
  mutable std::mutex mutex_;
  std::condition_variable finished_cv_;
  bool finished_ = false;
  std::exception_ptr failure_;
  std::thread thread_;
};

}  // namespace

DriveResult fly_group(const Campaign& c, const std::vector<std::size_t>& todo, const RankExchange& group,
                      const DriveOptions& options, const RunSink& on_finished) {
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(clock::now() - t0).count(); };
  const std::size_t to_fly = todo.size(), ranks = static_cast<std::size_t>(group.size);
  const std::size_t rank = static_cast<std::size_t>(group.rank);
  RankFlights flights(c, options, on_finished);
  std::exception_ptr progress_failure;  // the callback's: reported like a failed flight
  std::size_t cursor = 0;               // todo[0, cursor) handed out: the same on every rank
  bool seen_finished = false, first = true;
  std::uint64_t shown = 0, flown_before = 0, flown_all = 0;
  for (;;) {
    const auto [finished, failed] = flights.state();
    const std::uint64_t flown_now = flights.flown();
    std::vector<std::uint64_t> mine(kRunsWanted + ranks, 0);
    mine[kRunsFlown] = flown_now;
    mine[kRanksFinished] = finished ? 1 : 0;
    mine[kRanksFailed] = (failed || progress_failure) ? 1 : 0;
    mine[kRanksInterrupted] = (options.cancel && options.cancel->load()) ? 1 : 0;
    if (cursor < to_fly && !flights.stopped()) {
      const std::size_t idle = first ? static_cast<std::size_t>(flights.threads()) : flights.queue().waiting();
      mine[kRunsWanted + rank] =
          runs_wanted(idle, flights.queue().queued(), static_cast<std::size_t>(flown_now - flown_before));
    }
    flown_before = flown_now;
    first = false;
    const std::vector<std::uint64_t> all = group.sum(mine);
    seen_finished = finished;
    if (all[kRanksFailed] > 0 || all[kRanksInterrupted] > 0) {
      flights.stop();
    } else {
      std::size_t from = cursor;
      const std::vector<std::size_t> given =
          hand_out(std::vector<std::uint64_t>(all.begin() + kRunsWanted, all.end()), cursor, to_fly);
      for (std::size_t q = 0; q < rank; ++q) from += given[q];
      const auto begin = todo.begin() + static_cast<std::ptrdiff_t>(from);
      flights.queue().push(std::vector<std::size_t>(begin, begin + static_cast<std::ptrdiff_t>(given[rank])));
      if (cursor == to_fly) flights.queue().close();
    }
    flown_all = all[kRunsFlown];
    const bool everyone = all[kRanksFinished] == ranks;
    if (rank == 0 && options.progress && !progress_failure && (flown_all != shown || everyone)) {
      shown = flown_all;
      try {
        options.progress(progress_of(options, to_fly, static_cast<std::size_t>(flown_all), elapsed()));
      } catch (...) {
        progress_failure = std::current_exception();
        flights.stop();
      }
    }
    if (everyone) break;
    const auto period = std::chrono::milliseconds(seen_finished ? 2 : cursor < to_fly ? 20 : 100);
    flights.wait(period, seen_finished);
  }
  DriveResult result;
  result.failure = flights.join();
  if (!result.failure) result.failure = progress_failure;
  result.flown = static_cast<std::size_t>(flown_all);
  result.seconds = elapsed();
  return result;
}

}  // namespace hamr::campaign
