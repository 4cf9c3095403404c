#pragma once
/// @file parallel.hpp
/// A fixed pool of worker threads over the indices 0..n-1: each index is
/// taken exactly once (an atomic counter), so the work done for an index does
/// not depend on the thread count; results written by index are identical
/// for any thread count.

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace hamr {

/// Worker threads for `tasks` tasks: `requested`, or the hardware concurrency
/// when 0; at least 1 and at most `tasks` (1 when there are none).
inline int worker_count(int requested, std::size_t tasks) {
  const int wanted = requested > 0 ? requested : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return static_cast<int>(std::max<std::size_t>(1, std::min<std::size_t>(static_cast<std::size_t>(wanted), tasks)));
}

/// Calls f(i) for every i in [0, n) on worker_count(threads, n) threads (the
/// calling thread is one of them). The first exception stops the hand-out of
/// further indices and is rethrown once every thread has finished.
template <class F>
void parallel_for(std::size_t n, int threads, F&& f) {
  std::atomic<std::size_t> next{0};
  std::exception_ptr first;
  std::mutex first_mutex;
  auto work = [&] {
    while (true) {
      const std::size_t i = next.fetch_add(1);
      if (i >= n) return;
      try {
        f(i);
      } catch (...) {
        std::lock_guard lock(first_mutex);
        if (!first) first = std::current_exception();
        next.store(n);
      }
    }
  };
  const int count = worker_count(threads, n);
  std::vector<std::thread> pool;
  pool.reserve(static_cast<std::size_t>(count - 1));
  for (int k = 1; k < count; ++k) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  if (first) std::rethrow_exception(first);
}

}  // namespace hamr
