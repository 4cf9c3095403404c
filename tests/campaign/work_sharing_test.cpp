// On-demand sharing of a campaign's runs between ranks (hamr::campaign
// work_sharing.hpp): hand_out() gives every run exactly once, in rank order,
// whatever the rounds of requests; RunQueue hands each pushed run to exactly
// one of several consumers and wakes them when closed or cancelled. The MPI
// end-to-end behaviour (byte-identical results on 2 and 3 ranks) is in
// mpi_cli_test.cpp.

#include "hamr/campaign/work_sharing.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <mutex>
#include <random>
#include <thread>
#include <vector>

namespace hamr::campaign::test {
namespace {

TEST(HandOut, RankOrderUpToTheEnd) {
  std::size_t cursor = 3;
  EXPECT_EQ(hand_out({2, 4, 1}, cursor, 10), (std::vector<std::size_t>{2, 4, 1}));
  EXPECT_EQ(cursor, 10u);
  cursor = 7;
  EXPECT_EQ(hand_out({2, 4, 1}, cursor, 10), (std::vector<std::size_t>{2, 1, 0}));
  EXPECT_EQ(cursor, 10u);
  EXPECT_EQ(hand_out({5, 5}, cursor, 10), (std::vector<std::size_t>{0, 0}));
  EXPECT_EQ(cursor, 10u);
}

// Many random rounds of requests, simulated for 1-5 ranks: the runs handed
// out are exactly 0..total-1, each once, and every rank computing hand_out()
// from the same sums gets the same answer (it is a function of its inputs).
TEST(HandOut, EveryRunExactlyOnce) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    const std::size_t ranks = 1 + rng() % 5, total = rng() % 300;
    std::vector<int> times_given(total, 0);
    std::size_t cursor = 0, rounds = 0;
    while (cursor < total) {
      std::vector<std::uint64_t> wants(ranks);
      for (auto& w : wants) w = rng() % 7;  // zero too: a busy rank asks for nothing
      std::size_t again = cursor;
      const std::size_t from = cursor;
      const std::vector<std::size_t> given = hand_out(wants, cursor, total);
      EXPECT_EQ(hand_out(wants, again, total), given);
      EXPECT_EQ(again, cursor);
      std::size_t at = from;
      for (std::size_t r = 0; r < ranks; ++r) {
        ASSERT_LE(given[r], wants[r]);
        for (std::size_t k = 0; k < given[r]; ++k) ++times_given.at(at++);
      }
      ASSERT_EQ(at, cursor);
      ASSERT_LT(++rounds, 100000u);
    }
    EXPECT_TRUE(std::all_of(times_given.begin(), times_given.end(), [](int n) { return n == 1; }))
        << "ranks " << ranks << ", total " << total;
  }
}

TEST(RunsWanted, IdleThreadsRateAndReserve) {
  EXPECT_EQ(runs_wanted(2, 0, 0), 3u);  // the first round of a 2-thread rank: one each + one in reserve
  EXPECT_EQ(runs_wanted(0, 0, 4), 9u);  // finished 4 since the last round: twice that + one
  EXPECT_EQ(runs_wanted(0, 9, 4), 0u);  // holds enough
  EXPECT_EQ(runs_wanted(0, 20, 0), 0u);
  EXPECT_EQ(runs_wanted(1, 1, 1), 3u);
}

TEST(RunQueue, EachRunToExactlyOneConsumer) {
  RunQueue queue;
  std::mutex mutex;
  std::vector<std::size_t> got;
  std::vector<std::thread> consumers;
  for (int t = 0; t < 4; ++t) {
    consumers.emplace_back([&] {
      while (const auto run = queue.pop()) {
        const std::lock_guard<std::mutex> lock(mutex);
        got.push_back(*run);
      }
    });
  }
  std::vector<std::size_t> pushed;
  for (std::size_t k = 0; k < 1000; k += 10) {
    std::vector<std::size_t> batch;
    for (std::size_t i = k; i < k + 10; ++i) batch.push_back(i);
    queue.push(batch);
    pushed.insert(pushed.end(), batch.begin(), batch.end());
    if (k % 100 == 0) std::this_thread::yield();
  }
  queue.close();  // the consumers drain the queue, then pop() returns nullopt
  for (auto& t : consumers) t.join();
  std::sort(got.begin(), got.end());
  EXPECT_EQ(got, pushed);
  EXPECT_EQ(queue.queued(), 0u);
  EXPECT_FALSE(queue.pop().has_value());  // closed and empty: no wait
}

TEST(RunQueue, CancelWakesWaitersAndDropsRuns) {
  RunQueue queue;
  std::atomic<int> woke{0};
  std::vector<std::thread> waiters;
  for (int t = 0; t < 3; ++t) {
    waiters.emplace_back([&] {
      if (!queue.pop()) ++woke;
    });
  }
  while (queue.waiting() < 3) std::this_thread::yield();
  queue.cancel();
  for (auto& t : waiters) t.join();
  EXPECT_EQ(woke.load(), 3);
  EXPECT_EQ(queue.waiting(), 0u);
  RunQueue full;
  full.push({1, 2, 3});
  EXPECT_EQ(full.queued(), 3u);
  full.cancel();
  EXPECT_EQ(full.queued(), 0u);
  EXPECT_FALSE(full.pop().has_value());
}

}  // namespace
}  // namespace hamr::campaign::test
