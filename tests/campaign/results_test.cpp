// Campaign results (hamr::campaign results.hpp, results_csv.hpp, campaign_summary.hpp): the CSV line of a run reads
// back byte-identically, malformed lines are rejected, the column order is
// fixed, and the summary's confusion matrix and disagreement list count the
// records.

#include <string>
#include <vector>

#include "campaign_test_support.hpp"
#include "hamr/campaign/campaign_summary.hpp"
#include "hamr/campaign/results.hpp"
#include "hamr/campaign/results_csv.hpp"

namespace hamr::campaign::test {
namespace {

RunRecord flown_record() {
  RunRecord r;
  r.index = 17;
  r.fault_set = from_numbers({1, 3}, 3);
  r.fault_time = 120.0;
  r.detection_delay = 0.1 + 0.2;  // not a short decimal: must survive exactly
  r.effectiveness = 0.0;
  r.case_name = "A*2";
  r.policy = allocation::Policy::AStar;
  r.algorithm2 = true;
  r.sample = 2;
  r.setting = 1;
  r.sensors = false;
  r.motor_dynamics = config::MotorDynamics::FirstOrder;
  r.fdd = config::FddType::FixedDelay;
  r.initial_reliability = {0.83, 1.0 / 3.0, 0.72};
  r.prediction = {true, 0.54432, 4, true};
  r.outcome = Outcome::LostControl;
  r.lost_control_at = 121.30000000000001;
  r.lost_control_reason = "attitude limit exceeded, \"phi\"";
  r.detection_time = 121.0;
  r.final_time = 121.30000000000001;
  r.R_s_tf = 0.8417;
  r.declared_faulty = from_numbers({1, 3}, 3);
  r.t_m = {std::nullopt, 459.75, std::nullopt};
  r.rms_position_error = 0.13;
  r.max_position_error = 2.5e-3;
  r.max_unallocated = 31.1;
  r.steps = 2426;
  r.steps_saturated = 9;
  r.steps_singular = 1;
  r.steps_redefined = 3;
  return r;
}

TEST(Results, ColumnsAreFixed) {
  const std::vector<std::string> expected = {"index",
                                             "fault_set",
                                             "fault_count",
                                             "fault_time",
                                             "detection_delay",
                                             "effectiveness",
                                             "case",
                                             "policy",
                                             "algorithm2",
                                             "sample",
                                             "setting",
                                             "sensors",
                                             "motor_dynamics",
                                             "fdd",
                                             "sensor_seed",
                                             "R0_1",
                                             "R0_2",
                                             "predicted",
                                             "acai",
                                             "rank",
                                             "exact",
                                             "outcome",
                                             "agrees",
                                             "lost_control_at",
                                             "lost_control_reason",
                                             "detection_time",
                                             "detection_latency",
                                             "isolated",
                                             "recovered_at",
                                             "final_time",
                                             "R_s_tf",
                                             "t_m_1",
                                             "t_m_2",
                                             "rms_position_error",
                                             "max_position_error",
                                             "max_unallocated",
                                             "steps",
                                             "steps_saturated",
                                             "steps_singular",
                                             "steps_redefined",
                                             "error"};
  EXPECT_EQ(csv_columns(2), expected);
  std::string joined;
  for (const auto& c : expected) joined += (joined.empty() ? std::string() : std::string(",")) + c;
  EXPECT_EQ(csv_header(2), joined);
}

// A residual detector reports on the inner-sample grid: 120.1 - 120 in
// doubles is 0.09999999999999432; the latency is reported, like every time,
// on the nanosecond grid, and reads 0.1.
TEST(Results, DetectionLatencyIsOnTheReportedGrid) {
  RunRecord r = flown_record();
  r.fault_time = 120.0;
  r.detection_time = 120.1;
  ASSERT_NE(*r.detection_time - r.fault_time, 0.1);
  ASSERT_TRUE(r.detection_latency());
  EXPECT_EQ(*r.detection_latency(), 0.1);
  EXPECT_NE(csv_line(r).find(",120.1,0.1,"), std::string::npos) << csv_line(r);
}

TEST(Results, LineReadsBackExactly) {
  const RunRecord r = flown_record();
  const std::string line = csv_line(r);
  EXPECT_EQ(line.find('\n'), std::string::npos);
  const auto back = parse_csv_line(line, 3);
  ASSERT_TRUE(back) << line;
  EXPECT_EQ(csv_line(*back), line);
  EXPECT_EQ(back->index, r.index);
  EXPECT_EQ(back->fault_set, r.fault_set);
  EXPECT_EQ(back->detection_delay, r.detection_delay);  // bit-exact
  EXPECT_EQ(back->initial_reliability, r.initial_reliability);
  EXPECT_EQ(back->prediction.acai, r.prediction.acai);
  EXPECT_EQ(back->lost_control_at, r.lost_control_at);
  EXPECT_EQ(back->lost_control_reason, r.lost_control_reason);
  EXPECT_EQ(back->t_m, r.t_m);
  EXPECT_EQ(back->declared_faulty, r.declared_faulty);
  EXPECT_EQ(back->steps_redefined, r.steps_redefined);
  EXPECT_FALSE(back->recovered_at);
  // The quoted reason: commas and doubled quotes.
  EXPECT_NE(line.find("\"attitude limit exceeded, \"\"phi\"\"\""), std::string::npos) << line;
  EXPECT_NE(line.find(",1+3,2,120,"), std::string::npos) << line;
  EXPECT_NE(line.find(",F,459.75,F,"), std::string::npos) << line;  // t_m: rotors 1 and 3 declared faulty
  EXPECT_NE(line.find(",121,1,1+3,,"), std::string::npos) << line;  // detection_time, latency, isolated, recovered_at
  EXPECT_NE(line.find(",A*,1,2,1,none,first_order,fixed_delay,,0.83,"), std::string::npos)
      << line;  // the setting; no sensors: blank sensor_seed
}

// The record is the run's identity plus its flight, each compared as one
// value: every member of both halves survives the line (a member left out
// of the columns would make these differ), and changing one parameter makes
// a different run.
TEST(Results, IdentityAndFlightReadBackAsValues) {
  const RunRecord r = flown_record();
  const auto back = parse_csv_line(csv_line(r), 3);
  ASSERT_TRUE(back);
  EXPECT_TRUE(back->parameters() == r.parameters());
  EXPECT_TRUE(back->flight() == r.flight());
  RunRecord other = r;
  other.sensor_seed = 7;
  EXPECT_FALSE(other.parameters() == r.parameters());
  EXPECT_TRUE(other.flight() == r.flight());
  other = r;
  other.prediction.exact = false;
  EXPECT_FALSE(other.parameters() == r.parameters());
}

// The detection columns: a seed, an empty fault set with nothing declared
// (blank latency and isolated set), a fault-free false alarm (declared, but
// no latency: there is no fault), a wrong rotor; each line reads back
// byte-identically, and the isolated set must agree with the t_m "F" marks.
TEST(Results, DetectionColumnsReadBack) {
  RunRecord r = flown_record();
  r.sensor_seed = 4000000000ull;  // beyond 32 bits
  r.fault_set = 0;
  r.declared_faulty = 0;
  r.detection_time.reset();
  r.outcome = Outcome::KeptControl;
  r.lost_control_at.reset();
  r.lost_control_reason.clear();
  std::string line = csv_line(r);
  EXPECT_EQ(line.rfind("17,,0,120,", 0), 0u) << line;  // the empty fault set: blank, 0 rotors
  EXPECT_NE(line.find(",fixed_delay,4000000000,0.83,"), std::string::npos) << line;
  // Nothing lost, declared, isolated or recovered: six blank fields.
  EXPECT_NE(line.find(",kept_control,1,,,,,,,121.30000000000001,"), std::string::npos) << line;
  auto back = parse_csv_line(line, 3);
  ASSERT_TRUE(back) << line;
  EXPECT_EQ(csv_line(*back), line);
  EXPECT_EQ(back->sensor_seed, r.sensor_seed);
  EXPECT_EQ(back->fault_set, RotorSet{0});
  EXPECT_EQ(back->declared_faulty, RotorSet{0});
  EXPECT_FALSE(back->detection_latency());

  r.detection_time = 30.5;  // fault-free false alarm on rotor 2
  r.declared_faulty = from_numbers({2}, 3);
  line = csv_line(r);
  EXPECT_NE(line.find(",30.5,,2,"), std::string::npos) << line;
  back = parse_csv_line(line, 3);
  ASSERT_TRUE(back) << line;
  EXPECT_EQ(csv_line(*back), line);
  EXPECT_EQ(back->declared_faulty, from_numbers({2}, 3));

  r.fault_set = from_numbers({1}, 3);  // wrong rotor, 0.25 s after the fault
  r.detection_time = 120.25;
  line = csv_line(r);
  EXPECT_NE(line.find(",120.25,0.25,2,"), std::string::npos) << line;
  ASSERT_TRUE(parse_csv_line(line, 3)) << line;
  std::string s = line;
  s.replace(s.find(",0.25,2,"), 8, ",0.25,1+2,");  // isolated disagrees with the t_m marks
  EXPECT_FALSE(parse_csv_line(s, 3));
  s = line;
  s.replace(s.find(",0.25,2,"), 8, ",0.5,2,");  // latency is derived
  EXPECT_FALSE(parse_csv_line(s, 3));
  s = line;
  s.replace(s.find(",4000000000,"), 12, ",4e9,");
  EXPECT_FALSE(parse_csv_line(s, 3));
  EXPECT_EQ(back->setting, 1u);
  EXPECT_EQ(back->motor_dynamics, config::MotorDynamics::FirstOrder);
}

TEST(Results, ErrorRecordsKeepThePlanAndTheMessage) {
  RunRecord r = flown_record();
  r.outcome = Outcome::Error;
  r.error = "boom: line 1\nline 2";
  r.lost_control_at.reset();
  r.lost_control_reason.clear();
  r.detection_time.reset();
  r.t_m.clear();
  r.declared_faulty = 0;
  const std::string line = csv_line(r);
  EXPECT_EQ(line.find('\n'), std::string::npos);
  const auto back = parse_csv_line(line, 3);
  ASSERT_TRUE(back) << line;
  EXPECT_EQ(back->outcome, Outcome::Error);
  EXPECT_EQ(back->error, "boom: line 1 line 2");
  EXPECT_EQ(back->case_name, "A*2");
  EXPECT_EQ(csv_line(*back), line);
  EXPECT_FALSE(back->agrees());
  // Flight columns are blank: R_s_tf is not 0 but empty.
  const auto cols = csv_columns(3);
  const auto at = std::find(cols.begin(), cols.end(), "R_s_tf") - cols.begin();
  std::size_t pos = 0;
  for (std::ptrdiff_t k = 0; k < at; ++k) pos = line.find(',', pos) + 1;
  EXPECT_EQ(line[pos], ',');
}

TEST(Results, MalformedLinesAreRejected) {
  const std::string line = csv_line(flown_record());
  EXPECT_FALSE(parse_csv_line(line, 4));                             // another rotor count
  EXPECT_FALSE(parse_csv_line(line.substr(0, line.rfind(',')), 3));  // a field short
  EXPECT_FALSE(parse_csv_line(line + ",", 3));                       // a field too many
  EXPECT_FALSE(parse_csv_line("", 3));
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string s = line;
    s.replace(s.find(from), from.size(), to);
    return s;
  };
  EXPECT_FALSE(parse_csv_line(replaced(",lost_control,", ",crashed,"), 3));
  EXPECT_FALSE(parse_csv_line(replaced(",1+3,2,", ",1+3,1,"), 3));  // fault_count disagrees
  EXPECT_FALSE(parse_csv_line(replaced(",1+3,2,", ",3+1,2,"), 3));  // not ascending
  EXPECT_FALSE(parse_csv_line(replaced(",1+3,2,", ",1+4,2,"), 3));  // no rotor 4
  EXPECT_FALSE(parse_csv_line(replaced(",120,", ",120.0,"), 3));    // not as written: not accepted
  EXPECT_FALSE(parse_csv_line(replaced(",120,", ",12o,"), 3));
  EXPECT_FALSE(parse_csv_line(replaced(",controllable,", ",maybe,"), 3));
  EXPECT_FALSE(parse_csv_line(line.substr(0, line.size() / 2), 3));     // cut off
  EXPECT_FALSE(parse_csv_line(replaced("\"attitude", "attitude"), 3));  // broken quoting
}

// The columns derived from others (fault_count, agrees) must say what the
// record says, and the flight columns of a run that threw must be blank: the
// one column table of results.cpp drives the header, the writer and the
// reader, so every line has the header's field count.
TEST(Results, DerivedAndBlankColumnsFollowTheRecord) {
  const RunRecord flown = flown_record();
  const std::string line = csv_line(flown);
  ASSERT_NE(line.find(",lost_control,0,"), std::string::npos) << line;  // predicted controllable, lost
  std::string s = line;
  s.replace(s.find(",lost_control,0,"), 16, ",lost_control,1,");
  EXPECT_FALSE(parse_csv_line(s, 3));
  RunRecord failed = flown;
  failed.outcome = Outcome::Error;
  failed.error = "boom";
  const std::string error_line = csv_line(failed);
  ASSERT_NE(error_line.find(",error,,"), std::string::npos) << error_line;
  EXPECT_TRUE(parse_csv_line(error_line, 3));
  s = error_line;
  s.replace(s.find(",error,,"), 8, ",error,0,");  // "agrees" filled for a run that threw
  EXPECT_FALSE(parse_csv_line(s, 3));
  // Any rotor count: a line has the header's field count (parse checks it).
  for (int n : {3, 4, 8, 12}) {
    for (RunRecord r : {flown, failed}) {
      r.initial_reliability.assign(static_cast<std::size_t>(n), 0.9);
      if (r.outcome != Outcome::Error) r.t_m.assign(static_cast<std::size_t>(n), std::nullopt);
      const std::string l = csv_line(r);
      EXPECT_TRUE(parse_csv_line(l, n)) << l;
      EXPECT_FALSE(parse_csv_line(l, n + 1)) << l;
    }
  }
}

RunRecord simple(std::size_t index, int fault_count, const std::string& c, bool controllable, Outcome o) {
  RunRecord r;
  r.index = index;
  r.fault_set = all_rotors(fault_count);
  r.case_name = c;
  r.policy = value_of(allocation::kPolicyNames, c).value_or(allocation::Policy::Nominal);
  r.initial_reliability = {1, 1, 1, 1};
  r.prediction.controllable = controllable;
  r.prediction.acai = controllable ? 1.0 : -1.0;
  r.outcome = o;
  if (o == Outcome::LostControl) {
    r.lost_control_at = 3.0;
    r.lost_control_reason = "attitude limit exceeded";
  }
  if (o == Outcome::Error) r.error = "boom";
  return r;
}

TEST(Results, SummaryCountsPredictionAgainstOutcome) {
  using O = Outcome;
  const std::vector<RunRecord> rs = {
      simple(0, 1, "A", true, O::KeptControl),  simple(1, 1, "B", true, O::LostControl),
      simple(2, 2, "A", false, O::LostControl), simple(3, 2, "B", false, O::KeptControl),
      simple(4, 2, "A", true, O::Error),        simple(5, 1, "A", true, O::KeptControl),
  };
  const nlohmann::json s = summary_json(rs);
  EXPECT_EQ(s["runs"], 6);
  EXPECT_EQ(s["kept_control"], 3);
  EXPECT_EQ(s["lost_control"], 2);
  EXPECT_EQ(s["errors"], 1);
  EXPECT_EQ(s["agreements"], 3);
  EXPECT_EQ(s["disagreements"], 2);
  const auto& m = s["confusion_matrix"];
  EXPECT_EQ(m["controllable"]["kept_control"], 2);
  EXPECT_EQ(m["controllable"]["lost_control"], 1);
  EXPECT_EQ(m["controllable"]["error"], 1);
  EXPECT_EQ(m["uncontrollable"]["kept_control"], 1);
  EXPECT_EQ(m["uncontrollable"]["lost_control"], 1);
  EXPECT_EQ(m["uncontrollable"]["error"], 0);
  ASSERT_EQ(s["disagreeing_runs"].size(), 2u);
  EXPECT_EQ(s["disagreeing_runs"][0]["index"], 1);
  EXPECT_EQ(s["disagreeing_runs"][0]["lost_control_reason"], "attitude limit exceeded");
  EXPECT_EQ(s["disagreeing_runs"][1]["index"], 3);
  EXPECT_EQ(s["disagreeing_runs"][1]["fault_set"], nlohmann::json::array({1, 2}));
  ASSERT_EQ(s["error_runs"].size(), 1u);
  EXPECT_EQ(s["error_runs"][0]["error"], "boom");
  EXPECT_EQ(s["by_case"]["A"]["controllable"]["kept_control"], 2);
  EXPECT_EQ(s["by_case"]["B"]["uncontrollable"]["kept_control"], 1);
  EXPECT_EQ(s["by_fault_count"]["1"]["controllable"]["lost_control"], 1);
  EXPECT_EQ(s["by_fault_count"]["2"]["uncontrollable"]["lost_control"], 1);
  // The typed summary the JSON is written from: the same counts, the records by position.
  const CampaignSummary t = summarize(rs);
  EXPECT_EQ(t.matrix.all.total(), 6u);
  EXPECT_EQ(t.matrix.all.disagreements(), 2u);
  ASSERT_EQ(t.disagreeing.size(), 2u);
  EXPECT_EQ(t.disagreeing[0].record, 1u);
  EXPECT_EQ(t.disagreeing[1].record, 3u);
  EXPECT_EQ(t.error_records, std::vector<std::size_t>{4});
  std::size_t attributed = 0;
  for (const DisagreementCause c : kDisagreementCauses) {
    attributed += t.count(c);
    EXPECT_EQ(s["disagreement_causes"][to_string(c)], t.count(c)) << to_string(c);
  }
  EXPECT_EQ(attributed, 2u);
  for (std::size_t k = 0; k < rs.size(); ++k) {
    EXPECT_EQ(t.explanation_of(k) != nullptr, k == 1 || k == 3) << k;
  }
  EXPECT_EQ(t.case_order, (std::vector<std::string>{"A", "B"}));
  EXPECT_EQ(to_json(t, rs), s);
}

/// A flown record for the detection tally: fault set, the first
/// declaration's time (or none) and the declared set.
RunRecord detected(std::size_t index, const std::string& c, std::vector<int> fault, std::optional<double> at,
                   std::vector<int> declared) {
  RunRecord r = simple(index, 0, c, true, Outcome::KeptControl);
  r.fault_set = from_numbers(fault, 4);
  r.fault_time = 10.0;
  r.detection_time = at;
  r.declared_faulty = from_numbers(declared, 4);
  return r;
}

TEST(Results, DetectionCountsFalseAlarmsMissesWrongRotorsAndTheMedian) {
  const std::vector<RunRecord> rs = {
      detected(0, "A", {}, std::nullopt, {}),   // fault-free, quiet: correct, no latency
      detected(1, "A", {}, 3.0, {2}),           // fault-free, declared: false alarm
      detected(2, "A", {1}, 9.5, {1}),          // declared before the fault: false alarm
      detected(3, "A", {1}, std::nullopt, {}),  // never declared: missed
      detected(4, "A", {1, 2}, 10.25, {1}),     // one of two: wrong rotor
      detected(5, "A", {3}, 10.5, {4}),         // another rotor: wrong rotor
      detected(6, "A", {1}, 10.1, {1}),         // correct, 0.1 s (odd count for A: 0.1, 0.3, 0.2)
      detected(7, "A", {2}, 10.3, {2}),        detected(8, "A", {1, 3}, 10.2, {1, 3}),
      detected(9, "B", {1}, 10.4, {1}),  // even count for B: 0.4, 0.1 -> median 0.25
      detected(10, "B", {4}, 10.1, {4}),       simple(11, 1, "B", true, Outcome::Error),  // not flown: not counted
  };
  EXPECT_EQ(classify_detection(rs[0]), Detection::Correct);
  EXPECT_EQ(classify_detection(rs[1]), Detection::FalseAlarm);
  EXPECT_EQ(classify_detection(rs[2]), Detection::FalseAlarm);
  EXPECT_EQ(classify_detection(rs[3]), Detection::Missed);
  EXPECT_EQ(classify_detection(rs[4]), Detection::WrongRotor);
  EXPECT_EQ(classify_detection(rs[11]), Detection::NotFlown);
  const nlohmann::json d = summary_json(rs)["detection"];
  const nlohmann::json& a = d["by_case"]["A"];
  EXPECT_EQ(a["runs"], 9);
  EXPECT_EQ(a["false_alarms"], 2);
  EXPECT_EQ(a["missed"], 1);
  EXPECT_EQ(a["wrong_rotor"], 2);
  EXPECT_EQ(a["correct"], 4);
  EXPECT_NEAR(a["detection_time"]["min"].get<double>(), 0.1, 1e-12);
  EXPECT_NEAR(a["detection_time"]["median"].get<double>(), 0.2, 1e-12);
  EXPECT_NEAR(a["detection_time"]["max"].get<double>(), 0.3, 1e-12);
  const nlohmann::json& b = d["by_case"]["B"];
  EXPECT_EQ(b["runs"], 2);
  EXPECT_EQ(b["correct"], 2);
  EXPECT_NEAR(b["detection_time"]["median"].get<double>(), 0.25, 1e-12);
  EXPECT_EQ(d["all"]["runs"], 11);
  EXPECT_EQ(d["all"]["false_alarms"], 2);
  EXPECT_NEAR(d["all"]["detection_time"]["median"].get<double>(), 0.2, 1e-12);  // 0.1 0.1 0.2 0.3 0.4
  // By fault-set size: the fault-free runs are size 0, with no detection time.
  const nlohmann::json& n0 = d["by_fault_count"]["0"];
  EXPECT_EQ(n0["runs"], 2);
  EXPECT_EQ(n0["false_alarms"], 1);
  EXPECT_EQ(n0["correct"], 1);
  EXPECT_TRUE(n0["detection_time"]["min"].is_null());
  EXPECT_TRUE(n0["detection_time"]["median"].is_null());
  EXPECT_TRUE(n0["detection_time"]["max"].is_null());
  EXPECT_EQ(d["by_fault_count"]["2"]["wrong_rotor"], 1);
  EXPECT_EQ(d["by_fault_count"]["2"]["correct"], 1);
  EXPECT_EQ(d["by_fault_count"]["1"]["runs"], 7);
  EXPECT_EQ(d["by_fault_count"]["1"]["missed"], 1);
  EXPECT_FALSE(median({}));
  EXPECT_EQ(median({3.0}).value(), 3.0);
  EXPECT_EQ(median({4.0, 1.0, 3.0, 2.0}).value(), 2.5);
}

}  // namespace
}  // namespace hamr::campaign::test
