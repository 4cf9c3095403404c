#pragma once
/// @file work_sharing.hpp
/// How the ranks of an MPI campaign share the runs on demand, so that a rank
/// whose runs end early (loss of control ends a flight) is not left idle
/// while another still has a long list: the runs to fly are one ordered list,
/// known to every rank, with a cursor. At every exchange (ProcessGroup::sum)
/// each rank says how many more runs it wants; hand_out() then gives every
/// rank, in rank order, the next runs from the cursor. Every rank computes
/// the same hand_out() from the same sums, so they agree on who flies what
/// without a coordinator, and every run is handed out exactly once.
///
/// RunQueue is a rank's share so far, from which its flight threads pull
/// (execute() with a RunSource).

#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <mutex>
#include <optional>
#include <vector>

namespace hamr::campaign {

/// The runs `wants[r]` asks for, given in rank order from `cursor` up to
/// `total`: out[r] = min(wants[r], what rank r-1's turn left). Advances
/// `cursor` by their sum (never beyond `total`). Pure and deterministic.
std::vector<std::size_t> hand_out(const std::vector<std::uint64_t>& wants, std::size_t& cursor, std::size_t total);

/// How many more runs a rank asks for at an exchange: enough for its idle
/// flight threads (one each), for the runs it will finish before the next
/// exchange (twice the number it finished since the last one), and one in
/// reserve, minus what it holds queued. Few runs wait in a queue, so the
/// ranks finish close together, and none runs dry between two exchanges.
std::size_t runs_wanted(std::size_t idle_threads, std::size_t queued, std::size_t finished_since_last_exchange);

/// A rank's runs to fly: filled by the exchanging thread (push, close),
/// emptied by the flight threads (pop). Thread-safe.
class RunQueue {
 public:
  void push(const std::vector<std::size_t>& runs);
  /// No run will be pushed any more: pop() returns nullopt once empty.
  void close();
  /// Discards the queued runs and closes (a failure or an interruption).
  void cancel();
  /// The next run; waits while the queue is empty and open.
  std::optional<std::size_t> pop();
  /// Runs queued and not yet popped.
  std::size_t queued() const;
  /// Threads waiting in pop() for a run.
  std::size_t waiting() const;

 private:
  mutable std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<std::size_t> runs_;
  std::size_t waiting_ = 0;
  bool closed_ = false;
};

}  // namespace hamr::campaign
