// The group scheduler (fly_group) without MPI: the ranks are threads of this
// process and RankExchange::sum a barrier between them, so the on-demand
// hand-out, the rounds and the stops are tested alone (the same code under
// mpirun: mpi_cli_test.cpp). Every run is flown by exactly one rank; a
// failure or an interruption on any rank stops every rank and no rank is left
// waiting; only rank 0 reports progress, for the whole group. Quick stand-in
// flights, slowed down so that the hand-out takes several rounds.

#include <algorithm>
#include <atomic>
#include <barrier>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "campaign_test_support.hpp"
#include "hamr/campaign/group_scheduler.hpp"

namespace hamr::campaign::test {
namespace {

/// `size` ranks as threads: sum() is an all-reduce over two barriers (add;
/// read; the second barrier's completion clears the sum for the next round).
class ThreadGroup {
 public:
  explicit ThreadGroup(int size) : size_(size), added_(size), read_(size, Clear{this}) {}

  RankExchange exchange(int rank) {
    return {rank, size_, [this](const std::vector<std::uint64_t>& mine) { return sum(mine); }};
  }

  /// Runs body(rank) on `size` threads and waits for all of them.
  template <class F>
  void run(F body) {
    std::vector<std::thread> ranks;
    for (int r = 0; r < size_; ++r) ranks.emplace_back([&body, r] { body(r); });
    for (auto& t : ranks) t.join();
  }

 private:
  struct Clear {
    ThreadGroup* g;
    void operator()() noexcept { g->total_.clear(); }
  };

  std::vector<std::uint64_t> sum(const std::vector<std::uint64_t>& mine) {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      if (total_.empty()) total_.assign(mine.size(), 0);
      for (std::size_t k = 0; k < mine.size(); ++k) total_[k] += mine[k];
    }
    added_.arrive_and_wait();
    std::vector<std::uint64_t> out;
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      out = total_;
    }
    read_.arrive_and_wait();
    return out;
  }

  int size_;
  std::mutex mutex_;
  std::vector<std::uint64_t> total_;
  std::barrier<> added_;
  std::barrier<Clear> read_;
};

std::vector<std::size_t> every_run() {
  std::vector<std::size_t> all(quick_campaign().plan.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  return all;
}

DriveOptions slow_options() {
  DriveOptions o;
  o.threads = 1;
  o.flight = quick_flight(std::chrono::milliseconds(3));
  o.total = quick_campaign().plan.size();
  return o;
}

TEST(GroupScheduler, EveryRunIsFlownByExactlyOneRank) {
  const Campaign& c = quick_campaign();
  std::vector<std::size_t> todo;
  for (std::size_t i = 1; i < c.plan.size(); i += 2) todo.push_back(i);  // the odd runs are missing
  for (const int size : {1, 2, 3}) {
    SCOPED_TRACE(size);
    ThreadGroup group(size);
    std::vector<std::vector<std::size_t>> flown_by(static_cast<std::size_t>(size));
    std::vector<DriveResult> results(static_cast<std::size_t>(size));
    std::vector<Progress> reports;
    group.run([&](int rank) {
      DriveOptions o = slow_options();
      o.resumed = c.plan.size() - todo.size();
      o.progress = [&reports, rank](const Progress& p) {
        EXPECT_EQ(rank, 0);
        reports.push_back(p);
      };
      results[static_cast<std::size_t>(rank)] = fly_group(c, todo, group.exchange(rank), o, [&](const RunRecord& r) {
        flown_by[static_cast<std::size_t>(rank)].push_back(r.index);
      });
    });
    std::vector<std::size_t> all;
    for (int rank = 0; rank < size; ++rank) {
      const DriveResult& r = results[static_cast<std::size_t>(rank)];
      EXPECT_FALSE(r.failure) << rank;
      EXPECT_EQ(r.flown, todo.size()) << rank;  // every rank counts the whole group
      EXPECT_TRUE(r.records.empty());
      all.insert(all.end(), flown_by[static_cast<std::size_t>(rank)].begin(),
                 flown_by[static_cast<std::size_t>(rank)].end());
      if (size > 1) {
        EXPECT_FALSE(flown_by[static_cast<std::size_t>(rank)].empty()) << rank;  // on demand: all take part
      }
    }
    std::sort(all.begin(), all.end());
    EXPECT_EQ(all, todo);  // each exactly once
    ASSERT_FALSE(reports.empty());
    EXPECT_EQ(reports.back().flown, todo.size());
    EXPECT_EQ(reports.back().finished, c.plan.size());
    EXPECT_EQ(reports.back().to_fly, todo.size());
    EXPECT_EQ(reports.back().last, nullptr);
    for (std::size_t k = 1; k < reports.size(); ++k) EXPECT_GE(reports[k].flown, reports[k - 1].flown);
  }
}

// Rank 1's sink fails on its first record (its partial file cannot be
// written): every rank stops within a round, only rank 1 reports a failure.
TEST(GroupScheduler, AFailingRankStopsEveryRank) {
  const Campaign& c = quick_campaign();
  const std::vector<std::size_t> todo = every_run();
  ThreadGroup group(3);
  std::vector<DriveResult> results(3);
  std::atomic<std::size_t> sunk{0};
  group.run([&](int rank) {
    results[static_cast<std::size_t>(rank)] =
        fly_group(c, todo, group.exchange(rank), slow_options(), [&](const RunRecord&) {
          if (rank == 1) throw std::runtime_error("cannot append: disk full");
          ++sunk;
        });
  });
  ASSERT_TRUE(results[1].failure);
  EXPECT_THROW(std::rethrow_exception(results[1].failure), std::runtime_error);
  EXPECT_FALSE(results[0].failure);
  EXPECT_FALSE(results[2].failure);
  EXPECT_LT(sunk.load(), todo.size());
  EXPECT_EQ(results[0].flown, results[2].flown);
}

// An interruption (Ctrl-C) seen by one rank stops every rank, without a failure.
TEST(GroupScheduler, AnInterruptionOnOneRankStopsEveryRank) {
  const Campaign& c = quick_campaign();
  const std::vector<std::size_t> todo = every_run();
  ThreadGroup group(2);
  std::vector<DriveResult> results(2);
  std::atomic<bool> interrupted{false};
  std::atomic<std::size_t> sunk{0};
  group.run([&](int rank) {
    DriveOptions o = slow_options();
    if (rank == 1) o.cancel = &interrupted;
    results[static_cast<std::size_t>(rank)] = fly_group(c, todo, group.exchange(rank), o, [&](const RunRecord&) {
      if (++sunk == 6) interrupted = true;
    });
  });
  EXPECT_FALSE(results[0].failure);
  EXPECT_FALSE(results[1].failure);
  EXPECT_GE(sunk.load(), 6u);
  EXPECT_LT(sunk.load(), todo.size());
  EXPECT_EQ(results[0].flown, sunk.load());
  EXPECT_EQ(results[1].flown, sunk.load());
}

// A progress callback that throws on rank 0 is rank 0's failure and stops the group.
TEST(GroupScheduler, AFailingProgressCallbackStopsEveryRank) {
  const Campaign& c = quick_campaign();
  const std::vector<std::size_t> todo = every_run();
  ThreadGroup group(2);
  std::vector<DriveResult> results(2);
  group.run([&](int rank) {
    DriveOptions o = slow_options();
    o.progress = [](const Progress& p) {
      if (p.flown > 0) throw std::runtime_error("console gone");
    };
    results[static_cast<std::size_t>(rank)] = fly_group(c, todo, group.exchange(rank), o, [](const RunRecord&) {});
  });
  EXPECT_TRUE(results[0].failure);
  EXPECT_FALSE(results[1].failure);
  EXPECT_LT(results[0].flown, todo.size());
}

}  // namespace
}  // namespace hamr::campaign::test
