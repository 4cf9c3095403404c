// The single-process driver (fly_alone): every run of its list flown once,
// each record handed to the sink before it is counted and reported, the
// progress of the whole campaign (resumed runs included), a stop on
// interruption after the runs in flight, and a failing sink or progress
// callback stopping the pool and propagating. Quick stand-in flights.

#include <algorithm>
#include <atomic>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "campaign_test_support.hpp"
#include "hamr/campaign/results_csv.hpp"
#include "hamr/campaign/campaign_driver.hpp"

namespace hamr::campaign::test {
namespace {

DriveOptions quick_options(int threads) {
  DriveOptions o;
  o.threads = threads;
  o.flight = quick_flight();
  o.total = quick_campaign().plan.size();
  return o;
}

TEST(CampaignDriver, FliesEveryRunOnceSinkBeforeProgress) {
  const Campaign& c = quick_campaign();
  ASSERT_EQ(c.plan.size(), 72u);
  std::vector<std::size_t> todo;
  for (std::size_t i = 0; i < c.plan.size(); i += 3) todo.push_back(i);  // 24 runs "missing"
  for (const int threads : {1, 2, 3}) {
    SCOPED_TRACE(threads);
    DriveOptions o = quick_options(threads);
    o.resumed = 48;
    std::vector<std::size_t> sunk;
    std::size_t calls = 0;
    o.progress = [&](const Progress& p) {
      ++calls;
      ASSERT_NE(p.last, nullptr);
      EXPECT_EQ(p.flown, calls);
      EXPECT_EQ(sunk.size(), p.flown);  // on disk before it is reported
      EXPECT_EQ(sunk.back(), p.last->index);
      EXPECT_EQ(p.finished, 48 + p.flown);
      EXPECT_EQ(p.total, 72u);
      EXPECT_EQ(p.resumed, 48u);
      EXPECT_EQ(p.to_fly, 24u);
      EXPECT_GE(p.elapsed, 0.0);
    };
    const DriveResult r = fly_alone(c, todo, o, [&](const RunRecord& rec) { sunk.push_back(rec.index); });
    EXPECT_EQ(r.flown, todo.size());
    EXPECT_EQ(calls, todo.size());
    EXPECT_FALSE(r.failure);
    ASSERT_EQ(r.records.size(), todo.size());
    std::vector<std::size_t> got;
    for (std::size_t k = 0; k < r.records.size(); ++k) {
      got.push_back(r.records[k].index);
      EXPECT_EQ(r.records[k].index, sunk[k]);  // kept in completion order
      EXPECT_TRUE(csv_line(r.records[k]) == csv_line(fly_run(c, r.records[k].index, quick_flight())));
    }
    std::sort(got.begin(), got.end());
    EXPECT_EQ(got, todo);
  }
}

TEST(CampaignDriver, InterruptionStopsAfterTheRunsInFlight) {
  const Campaign& c = quick_campaign();
  std::vector<std::size_t> todo(c.plan.size());
  for (std::size_t i = 0; i < todo.size(); ++i) todo[i] = i;
  DriveOptions o = quick_options(2);
  o.flight = quick_flight(std::chrono::milliseconds(2));
  std::atomic<bool> cancel{false};
  o.cancel = &cancel;
  o.progress = [&](const Progress& p) {
    if (p.flown == 5) cancel = true;
  };
  std::size_t sunk = 0;
  const DriveResult r = fly_alone(c, todo, o, [&](const RunRecord&) { ++sunk; });
  EXPECT_GE(r.flown, 5u);
  EXPECT_LE(r.flown, 5u + 2u);  // at most the runs in flight on the 2 threads
  EXPECT_EQ(r.records.size(), r.flown);
  EXPECT_EQ(sunk, r.flown);
  cancel = true;
  EXPECT_EQ(fly_alone(c, todo, o, [](const RunRecord&) {}).flown, 0u);
}

TEST(CampaignDriver, FailingSinkOrProgressStopsThePoolAndPropagates) {
  const Campaign& c = quick_campaign();
  std::vector<std::size_t> todo(c.plan.size());
  for (std::size_t i = 0; i < todo.size(); ++i) todo[i] = i;
  DriveOptions o = quick_options(2);
  std::size_t sunk = 0;
  std::size_t reported = 0;
  o.progress = [&](const Progress&) { ++reported; };
  EXPECT_THROW(fly_alone(c, todo, o,
                         [&](const RunRecord&) {
                           if (++sunk == 4) throw std::runtime_error("disk full");
                         }),
               std::runtime_error);
  EXPECT_EQ(sunk, 4u);
  EXPECT_EQ(reported, 3u);  // the failed record is never reported
  o.progress = [&](const Progress& p) {
    if (p.flown == 2) throw std::runtime_error("console gone");
  };
  sunk = 0;
  EXPECT_THROW(fly_alone(c, todo, o, [&](const RunRecord&) { ++sunk; }), std::runtime_error);
  EXPECT_EQ(sunk, 2u);
}

}  // namespace
}  // namespace hamr::campaign::test
