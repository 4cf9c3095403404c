// Attribution of disagreements between prediction and flight
// (hamr::campaign disagreement.hpp): each rule of the header on a small set of
// hand-made records, and independence from the order of the records.

#include "hamr/campaign/disagreement.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "campaign_test_support.hpp"

namespace hamr::campaign::test {
namespace {

/// A run of fault set {1} at 120 s; lost at `lost` (kept when < 0).
RunRecord run(std::size_t index, const std::string& case_name, double delay, double lost, bool controllable = true) {
  RunRecord r;
  r.index = index;
  r.fault_set = from_numbers({1}, 8);
  r.fault_time = 120.0;
  r.detection_delay = delay;
  r.case_name = case_name;
  r.prediction = {controllable, controllable ? 0.54 : -0.77, 4, false};
  r.outcome = lost < 0.0 ? Outcome::KeptControl : Outcome::LostControl;
  if (lost >= 0.0) {
    r.lost_control_at = lost;
    r.lost_control_reason = "attitude limit exceeded";
  }
  r.final_time = lost < 0.0 ? 684.0 : lost;
  if (lost < 0.0 || lost >= 120.0 + delay) r.detection_time = 120.0 + delay;
  r.steps_saturated = 7;
  return r;
}

TEST(Disagreement, EachRuleOfTheHeader) {
  std::vector<RunRecord> records = {
      run(0, "Nominal", 0.0, -1.0),   // agrees
      run(1, "Nominal", 1.0, 121.5),  // lost after the report, kept with delay 0 -> detection delay
      run(2, "A", 0.0, 120.4),        // lost after the report; B and Nominal kept with 0 s -> policy
      run(3, "B", 0.0, -1.0),         // agrees
      run(4, "A", 1.0, 120.6),        // lost before the report at 121 s -> blind interval
      run(5, "B", 1.0, 122.0),        // lost after the report, kept with 0 s -> detection delay
      run(6, "C", 1.0, 123.0),        // C never kept; B, Nominal kept with 0 s only -> policy (+ delay)
  };
  RunRecord unc = run(7, "Nominal", 1.0, -1.0, false);  // predicted uncontrollable, kept
  unc.fault_set = from_numbers({1, 2}, 8);
  records.push_back(unc);
  RunRecord alone = run(8, "E", 0.0, 120.3);  // fault set {2}: no sibling kept control -> failed recovery
  alone.fault_set = from_numbers({2}, 8);
  records.push_back(alone);

  const auto e = explain_disagreements(records);
  ASSERT_EQ(e.size(), 7u);
  EXPECT_FALSE(e.count(0));
  EXPECT_FALSE(e.count(3));
  EXPECT_EQ(e.at(1).cause, DisagreementCause::DetectionDelay);
  EXPECT_NE(e.at(1).detail.find("detection delay of 0 s"), std::string::npos) << e.at(1).detail;
  EXPECT_EQ(e.at(2).cause, DisagreementCause::AllocationPolicy);
  EXPECT_NE(e.at(2).detail.find("while B, Nominal kept control with a delay of 0 s"), std::string::npos)
      << e.at(2).detail;  // sorted names
  EXPECT_EQ(e.at(4).cause, DisagreementCause::BlindInterval);
  EXPECT_NE(e.at(4).detail.find("0.4 s before the FDD report"), std::string::npos) << e.at(4).detail;
  EXPECT_EQ(e.at(5).cause, DisagreementCause::DetectionDelay);
  EXPECT_EQ(e.at(6).cause, DisagreementCause::AllocationPolicy);
  EXPECT_NE(e.at(6).detail.find("with a delay of 0 s"), std::string::npos) << e.at(6).detail;
  EXPECT_EQ(e.at(7).cause, DisagreementCause::KeptWhenUncontrollable);
  EXPECT_EQ(e.at(8).cause, DisagreementCause::FailedRecovery);
  EXPECT_NE(e.at(8).detail.find("after the FDD report"), std::string::npos) << e.at(8).detail;
  EXPECT_NE(e.at(8).detail.find("the recovery after the blind interval failed"), std::string::npos) << e.at(8).detail;

  // The same attribution whatever the order of the records.
  std::reverse(records.begin(), records.end());
  const auto r = explain_disagreements(records);
  ASSERT_EQ(r.size(), e.size());
  for (const auto& [index, x] : e) {
    EXPECT_EQ(r.at(index).cause, x.cause) << index;
    EXPECT_EQ(r.at(index).detail, x.detail) << index;
  }
}

// Runs of another fault set, fault time or R0 sample are not siblings.
TEST(Disagreement, SiblingsShareFaultSetTimeAndSample) {
  RunRecord kept_other_set = run(0, "Nominal", 0.0, -1.0);
  kept_other_set.fault_set = from_numbers({2}, 8);
  RunRecord kept_other_sample = run(1, "Nominal", 0.0, -1.0);
  kept_other_sample.sample = 1;
  RunRecord kept_other_time = run(2, "B", 1.0, -1.0);
  kept_other_time.fault_time = 200.0;
  const std::vector<RunRecord> records = {kept_other_set, kept_other_sample, kept_other_time,
                                          run(3, "Nominal", 1.0, 121.5)};
  const auto e = explain_disagreements(records);
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e.at(3).cause, DisagreementCause::FailedRecovery);
}

// A fault-free run (the empty set) that loses control has no fault to blame
// and no blind interval, whatever the other fault-free runs did.
TEST(Disagreement, FaultFreeLossIsUnexplained) {
  RunRecord lost = run(0, "B", 1.0, 300.0);
  lost.fault_set = 0;
  lost.detection_time.reset();
  lost.sensor_seed = 1;
  RunRecord other_seed = run(1, "A", 1.0, -1.0);  // kept under another case (and seed)
  other_seed.fault_set = 0;
  other_seed.detection_time.reset();
  other_seed.sensor_seed = 2;
  const auto e = explain_disagreements({lost, other_seed});
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e.at(0).cause, DisagreementCause::Unexplained);
  EXPECT_NE(e.at(0).detail.find("without a fault"), std::string::npos) << e.at(0).detail;
}

}  // namespace
}  // namespace hamr::campaign::test
