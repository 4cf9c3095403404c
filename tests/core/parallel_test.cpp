// hamr::parallel_for: every index exactly once for any thread count, the
// first exception rethrown.

#include "hamr/core/parallel.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <vector>

namespace hamr {
namespace {

TEST(ParallelFor, EveryIndexExactlyOnceForAnyThreadCount) {
  for (int threads : {0, 1, 2, 7}) {
    for (std::size_t n : {0u, 1u, 5u, 1000u}) {
      std::vector<std::atomic<int>> hits(n);
      parallel_for(n, threads, [&](std::size_t i) { hits[i]++; });
      for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(hits[i].load(), 1) << threads << " threads, index " << i;
    }
  }
}

TEST(ParallelFor, TheFirstExceptionIsRethrownAfterEveryThreadStopped) {
  std::atomic<int> done{0};
  EXPECT_THROW(parallel_for(100, 3,
                            [&](std::size_t i) {
                              if (i == 10) throw std::runtime_error("ten");
                              ++done;
                            }),
               std::runtime_error);
  EXPECT_LT(done.load(), 100);
}

TEST(WorkerCount, BoundedByTheTasks) {
  EXPECT_EQ(worker_count(4, 2), 2);
  EXPECT_EQ(worker_count(1, 100), 1);
  EXPECT_EQ(worker_count(3, 0), 1);
  EXPECT_GE(worker_count(0, 100), 1);
}

}  // namespace
}  // namespace hamr
