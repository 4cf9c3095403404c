// Flying campaigns (hamr::campaign::fly_run, execute, run_campaign): the
// prediction beside the outcome on reference cases of the paper (Section
// 7.3, cut sets (47)), determinism whatever the thread count or the split of
// the run indices, resuming after an interruption, and runs that throw.

#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>
#include <utility>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "campaign_test_support.hpp"
#include "hamr/campaign/results_csv.hpp"
#include "hamr/campaign/campaign_runner.hpp"
#include "hamr/campaign/executor.hpp"
#include "hamr/campaign/partial_store.hpp"
#include "hamr/mission/run.hpp"

namespace hamr::campaign::test {
namespace {

/// Every single and double failure at 120 s of the short mission, Case B (it
/// keeps control after some faults and loses it after others), one random R^0
/// sample: 36 runs of at most 150 s.
const std::string kSmallCampaign =
    "fault_sets: {sizes: [1, 2]}\n"
    "fault_times: [120]\n"
    "detection_delays: [1.0]\n"
    "policies: [B]\n"
    "random_initial_reliability: {samples: 1, seed: 3, min: 0.8, max: 1.0}\n";

/// The small campaign's file, shared by the tests of this program (the
/// summary names the campaign file, so byte comparisons need the same path).
const std::string& small_campaign() {
  static const TempDir dir("small");
  static const std::string path = write_campaign(dir, "small.yaml", kSmallCampaign);
  return path;
}

struct Uninterrupted {
  std::string results, summary;
};

/// The small campaign flown once without interruption on one thread.
const Uninterrupted& uninterrupted() {
  static const Uninterrupted u = [] {
    TempDir dir("uninterrupted");
    const Campaign c = load_campaign(small_campaign());
    RunOptions o;
    o.threads = 1;
    const CampaignStatus st = run_campaign(c, dir.path() / "out", o);
    EXPECT_TRUE(st.complete);
    EXPECT_EQ(st.flown, 36u);
    return Uninterrupted{read_text(dir.path() / "out" / "results.csv"), read_text(dir.path() / "out" / "summary.json")};
  }();
  return u;
}

/// results.csv of the octorotor campaign whose lines, in index order, are `lines`.
std::string results_csv(const std::vector<std::string>& lines) {
  std::string text = csv_header(8) + "\n";
  for (const auto& l : lines) text += l + "\n";
  return text;
}

const RunRecord& find(const std::vector<RunRecord>& rs, RotorSet s, const std::string& c) {
  auto it =
      std::find_if(rs.begin(), rs.end(), [&](const RunRecord& r) { return r.fault_set == s && r.case_name == c; });
  if (it == rs.end()) throw std::runtime_error("no run " + hamr::to_string(s) + " " + c);
  return *it;
}

// Section 7.3 and eq. (47) on the short mission (fault at 120 s, reported at 121 s):
//  - rotor 1 blocked: predicted controllable, and the Nominal allocation keeps control;
//  - rotors {1,2} = C_1 of (47): predicted uncontrollable, and every case loses control;
//  - rotor 1 under Case A: predicted controllable, yet control is lost after the
//    report: weights (42) restrict rotor 2, the partner of rotor 1 in C_1 (the
//    paper's Case A failure). The summary lists it as a disagreement.
TEST(Executor, PredictionBesideOutcomeOnReferenceCases) {
  TempDir dir("reference");
  const Campaign c = load_campaign(
      write_campaign(dir, "ref.yaml", "fault_sets: [[1], [1, 2]]\nfault_times: [120]\npolicies: [Nominal, A, B]\n"));
  std::vector<RunRecord> rs;
  for (std::size_t i = 0; i < c.plan.size(); ++i) rs.push_back(fly_run(c, i));
  const RotorSet one = from_numbers({1}, 8), c1 = from_numbers({1, 2}, 8);

  const RunRecord& nominal = find(rs, one, "Nominal");
  EXPECT_TRUE(nominal.prediction.controllable);
  EXPECT_GT(nominal.prediction.acai, 0.0);
  EXPECT_EQ(nominal.outcome, Outcome::KeptControl) << nominal.lost_control_reason;
  EXPECT_TRUE(nominal.agrees());
  ASSERT_TRUE(nominal.detection_time);
  EXPECT_NEAR(*nominal.detection_time, 121.0, 1e-9);  // fault + detection delay
  EXPECT_EQ(nominal.declared_faulty, one);
  EXPECT_EQ(nominal.final_time, 150.0);
  EXPECT_TRUE(nominal.recovered_at);

  for (const char* name : {"Nominal", "A", "B"}) {
    const RunRecord& r = find(rs, c1, name);
    SCOPED_TRACE(name);
    EXPECT_FALSE(r.prediction.controllable);
    EXPECT_EQ(r.outcome, Outcome::LostControl);
    ASSERT_TRUE(r.lost_control_at);
    EXPECT_GT(*r.lost_control_at, 120.0);
    EXPECT_LT(*r.lost_control_at, 150.0);
    EXPECT_TRUE(r.agrees());
  }

  const RunRecord& a = find(rs, one, "A");
  EXPECT_TRUE(a.prediction.controllable);
  EXPECT_EQ(a.outcome, Outcome::LostControl);
  ASSERT_TRUE(a.lost_control_at);
  EXPECT_GT(*a.lost_control_at, 121.0);  // after the report, when the weights (42) apply
  EXPECT_FALSE(a.agrees());
  const nlohmann::json s = summary_json(rs);
  bool listed = false;
  for (const auto& d : s["disagreeing_runs"]) listed |= d["index"] == a.index;
  EXPECT_TRUE(listed) << s.dump(1);
}

// fly_run is mission::fly on the scenario the plan describes: the same
// flight flown by hand (faults, detection delay, R^0 of the sample) gives the
// same numbers.
TEST(Executor, RunIsTheMissionFlightOfItsScenario) {
  TempDir dir("scenario");
  const Campaign c = load_campaign(write_campaign(
      dir, "s.yaml",
      "fault_sets: [[3, 6]]\nfault_times: [110]\ndetection_delays: [0.5]\neffectiveness: 0.3\npolicies: [B*]\n"
      "random_initial_reliability: {samples: 1, seed: 5}\n"));
  ASSERT_EQ(c.plan.size(), 1u);
  const RunRecord r = fly_run(c, 0);
  ASSERT_EQ(r.outcome, Outcome::KeptControl) << r.lost_control_reason << r.error;
  // By hand: the mission's model with the run's delay in its scenario and its R0 in the options.
  mission::ScenarioConfig s{"by_hand", {{3, 110.0, 0.3}, {6, 110.0, 0.3}}, {"B*"}};
  s.detection_delay = 0.5;
  mission::FlyOptions options;
  options.initial_reliability = initial_reliability_sample(5, 0, 8, 0.7, 1.0);
  const mission::RunResult f = mission::fly(c.model, s, c.model.config.case_named("B*"), options);
  EXPECT_EQ(r.R_s_tf, f.R_s_tf);
  EXPECT_EQ(r.lost_control_at, f.lost_control_at);
  EXPECT_EQ(r.rms_position_error, f.rms_position_error);
  EXPECT_EQ(r.max_unallocated, f.max_unallocated);
  EXPECT_EQ(r.steps_saturated, f.steps_saturated);
  EXPECT_EQ(r.detection_time, f.detection_time);
  EXPECT_EQ(r.initial_reliability, options.initial_reliability);
  EXPECT_EQ(r.effectiveness, 0.3);
}

// The campaign's sensors, plant and fdd replace the mission's in every run:
// the run is the mission flight of a scenario carrying them. With the
// residual detector rotor 1 is found from the measured accelerations well
// before the paper's 1 s (the confirmation rule needs two inner samples).
TEST(Executor, CampaignFlightSettingsReachTheFlight) {
  TempDir dir("settings");
  const Campaign c = load_campaign(
      write_campaign(dir, "s.yaml",
                     "fault_sets: [[1]]\nfault_times: [120]\npolicies: [B*]\nsensors: {type: imu_gnss, seed: 4}\n"
                     "plant: {motor_dynamics: first_order}\nfdd: {type: residual}\n"));
  ASSERT_EQ(c.plan.size(), 1u);
  const RunRecord r = fly_run(c, 0);
  ASSERT_EQ(r.outcome, Outcome::KeptControl) << r.lost_control_reason << r.error;
  ASSERT_TRUE(r.detection_time);
  EXPECT_GT(*r.detection_time, 120.0);
  EXPECT_LT(*r.detection_time, 120.5);
  EXPECT_EQ(r.declared_faulty, from_numbers({1}, 8));

  mission::ScenarioConfig s{"by_hand", {{1, 120.0, 0.0}}, {"B*"}};
  s.sensors = c.config.sensors.at(0);
  s.plant = c.config.plant.at(0);
  s.fdd = c.config.fdd.at(0);
  const mission::RunResult f = mission::fly(c.model, s, c.model.config.case_named("B*"));
  EXPECT_EQ(r.R_s_tf, f.R_s_tf);
  EXPECT_EQ(r.rms_position_error, f.rms_position_error);
  EXPECT_EQ(r.detection_time, f.detection_time);
  // Not the mission's own settings (exact state, instant rotors, 1 s delay).
  const mission::RunResult plain = mission::fly(c.model, mission::ScenarioConfig{"plain", {{1, 120.0, 0.0}}, {"B*"}},
                                                c.model.config.case_named("B*"));
  ASSERT_TRUE(plain.detection_time);
  EXPECT_NEAR(*plain.detection_time, 121.0, 1e-9);
  EXPECT_NE(r.rms_position_error, plain.rms_position_error);
}

// A closed-loop campaign with the empty fault set, fault-free seeded runs,
// sensors and the residual detector: an empty-set run injects nothing, each
// fault-free run flies its own seed (and differs from the others), the
// records are the same flown by hand, the detection block counts them, and
// one or two threads give byte-identical files.
TEST(Executor, EmptySetAndFaultFreeRunsWithTheResidualDetector) {
  TempDir dir("fault_free");
  const Campaign c = load_campaign(write_campaign(
      dir, "f.yaml",
      "fault_sets: {sets: [[], [1]]}\nfault_times: [120]\npolicies: [B*]\nsensors: {type: imu_gnss, seed: 4}\n"
      "fdd: {type: residual}\nfault_free: {runs: 2, first_seed: 20}\n"));
  ASSERT_EQ(c.plan.size(), 4u);                             // [], [1], then the fault-free runs with seeds 20 and 21
  std::vector<std::pair<std::size_t, std::uint64_t>> seen;  // fault count, seed of each flight
  std::mutex m;
  const Flight spy = [&](const mission::MissionModel& model, const mission::ScenarioConfig& s,
                         const mission::CaseConfig& cc, const mission::FlyOptions& options) {
    {
      const std::lock_guard<std::mutex> lock(m);
      seen.emplace_back(s.faults.size(), s.sensors->seed);
    }
    return mission::fly(model, s, cc, options);
  };
  std::vector<RunRecord> rs;
  for (std::size_t i = 0; i < c.plan.size(); ++i) rs.push_back(fly_run(c, i, spy));
  EXPECT_EQ(seen, (std::vector<std::pair<std::size_t, std::uint64_t>>{{0, 4}, {1, 4}, {0, 20}, {0, 21}}));
  for (std::size_t i : {0u, 2u, 3u}) {
    SCOPED_TRACE(i);
    const RunRecord& r = rs[i];
    EXPECT_EQ(r.fault_set, RotorSet{0});
    EXPECT_TRUE(r.prediction.controllable);
    ASSERT_NE(r.outcome, Outcome::Error) << r.error;
    EXPECT_FALSE(r.detection_latency());  // no fault: no latency, whatever was declared
  }
  EXPECT_EQ(rs[2].sensor_seed, std::optional<std::uint64_t>(20));
  EXPECT_EQ(rs[3].sensor_seed, std::optional<std::uint64_t>(21));
  EXPECT_NE(rs[2].rms_position_error, rs[3].rms_position_error);  // other noise, other flight
  // Run 2 is the mission flown by hand with no fault and seed 20.
  mission::ScenarioConfig s{"by_hand", {}, {"B*"}};
  s.sensors = c.config.sensors.at(0);
  s.sensors->seed = 20;
  s.fdd = c.config.fdd.at(0);
  const mission::RunResult f = mission::fly(c.model, s, c.model.config.case_named("B*"));
  EXPECT_EQ(rs[2].rms_position_error, f.rms_position_error);
  EXPECT_EQ(rs[2].declared_faulty, f.faulty);
  EXPECT_EQ(rs[2].detection_time, f.detection_time);
  // The files: one thread and two give the same bytes; the detection block
  // counts every flown run, by fault-set size.
  RunOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const CampaignStatus a = run_campaign(c, dir.path() / "one", one);
  const CampaignStatus b = run_campaign(c, dir.path() / "two", two);
  ASSERT_TRUE(a.complete && b.complete);
  EXPECT_TRUE(read_text(dir.path() / "one" / "results.csv") == read_text(dir.path() / "two" / "results.csv"));
  EXPECT_TRUE(read_text(dir.path() / "one" / "summary.json") == read_text(dir.path() / "two" / "summary.json"));
  const nlohmann::json document = summary_document(c, a.summary, a.records);
  const nlohmann::json& d = document["detection"];
  EXPECT_EQ(d["all"]["runs"], 4);
  EXPECT_EQ(d["by_fault_count"]["0"]["runs"], 3);
  DetectionSummary expected;
  for (const RunRecord& r : rs) expected.add(r);
  EXPECT_EQ(d["all"], expected.to_json());
  EXPECT_EQ(document["plan"]["fault_free"]["runs"], 2);
}

// Each run flies its own combination of the settings lists and records it.
TEST(Executor, EachRunFliesItsSetting) {
  TempDir dir("settings_lists");
  const Campaign c = load_campaign(write_campaign(
      dir, "l.yaml",
      "fault_sets: [[1]]\nfault_times: [120]\npolicies: [B]\nsensors: [none, {type: imu_gnss, seed: 9}]\n"
      "plant: [{motor_dynamics: none}, {motor_dynamics: first_order}]\nfdd: [{type: residual}]\n"));
  ASSERT_EQ(c.plan.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    SCOPED_TRACE(i);
    mission::ScenarioConfig flown;
    const Flight spy = [&](const mission::MissionModel& model, const mission::ScenarioConfig& s,
                           const mission::CaseConfig& cc, const mission::FlyOptions& options) {
      flown = s;
      return quick_flight()(model, s, cc, options);
    };
    const RunRecord r = fly_run(c, i, spy);
    const bool sensors = i >= 2;
    const config::MotorDynamics motors = i % 2 ? config::MotorDynamics::FirstOrder : config::MotorDynamics::None;
    ASSERT_TRUE(flown.sensors && flown.plant && flown.fdd);
    EXPECT_EQ(flown.sensors->enabled, sensors);
    EXPECT_EQ(flown.plant->motor_dynamics, motors);
    EXPECT_EQ(flown.fdd->type, config::FddType::Residual);
    EXPECT_EQ(r.setting, i);
    EXPECT_EQ(r.sensors, sensors);
    EXPECT_EQ(r.motor_dynamics, motors);
    EXPECT_EQ(r.fdd, config::FddType::Residual);
    EXPECT_EQ(r.sensor_seed, sensors ? std::optional<std::uint64_t>(9) : std::nullopt);
    ASSERT_TRUE(parse_csv_line(csv_line(r), 8));
  }
}

TEST(Executor, ResultsAreIdenticalForOneAndTwoThreads) {
  TempDir dir("threads");
  const Campaign c = load_campaign(small_campaign());
  RunOptions o;
  o.threads = 2;
  const CampaignStatus st = run_campaign(c, dir.path() / "two", o);
  ASSERT_TRUE(st.complete);
  EXPECT_EQ(st.flown, 36u);
  EXPECT_TRUE(read_text(dir.path() / "two" / "results.csv") == uninterrupted().results);
  EXPECT_TRUE(read_text(dir.path() / "two" / "summary.json") == uninterrupted().summary);
  EXPECT_FALSE(fs::exists(dir.path() / "two" / "results.partial.csv"));
  // One header line plus one line per run.
  EXPECT_EQ(std::count(uninterrupted().results.begin(), uninterrupted().results.end(), '\n'), 37);
}

// Distributing run indices (over threads now, over processes later) changes
// nothing: two disjoint halves flown separately give the same records.
TEST(Executor, SplitIndicesGiveTheSameRecords) {
  TempDir dir("split");
  const Campaign c = load_campaign(small_campaign());
  std::vector<std::size_t> even, odd, all;
  for (std::size_t i = 0; i < c.plan.size(); ++i) (i % 2 ? odd : even).push_back(i);
  std::vector<std::string> lines(c.plan.size());
  ExecuteOptions eo;
  eo.threads = 2;
  std::size_t n = 0;
  auto keep = [&](RunRecord&& r) {
    lines[r.index] = csv_line(r);
    ++n;
  };
  EXPECT_EQ(execute(c, odd, eo, keep), odd.size());
  eo.threads = 1;
  EXPECT_EQ(execute(c, even, eo, keep), even.size());
  EXPECT_EQ(n, c.plan.size());
  EXPECT_TRUE(results_csv(lines) == uninterrupted().results);
}

// The queue overload (how MPI ranks fly the runs handed out to them on
// demand): runs pushed in batches from another thread while the pool flies,
// then closed, give the same records as the uninterrupted campaign.
TEST(Executor, RunsPushedOnDemandGiveTheSameRecords) {
  const Campaign c = load_campaign(small_campaign());
  RunQueue queue;
  std::vector<std::string> lines(c.plan.size());
  std::thread feeder([&] {
    for (std::size_t k = 0; k < c.plan.size(); k += 5) {
      std::vector<std::size_t> batch;
      for (std::size_t i = k; i < std::min(k + 5, c.plan.size()); ++i) batch.push_back(i);
      queue.push(batch);
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    queue.close();
  });
  ExecuteOptions eo;
  eo.threads = 2;
  const std::size_t n = execute(c, queue, eo, [&](RunRecord&& r) { lines[r.index] = csv_line(r); });
  feeder.join();
  EXPECT_EQ(n, c.plan.size());
  EXPECT_TRUE(results_csv(lines) == uninterrupted().results);
}

// A failure with the queue still open (more runs could come) must not leave
// the other workers waiting for them: execute() returns and rethrows.
TEST(Executor, FailureWithAnOpenQueueDoesNotHang) {
  const Campaign c = load_campaign(small_campaign());
  RunQueue queue;
  queue.push({0, 1, 2});  // never closed
  ExecuteOptions eo;
  eo.threads = 3;
  EXPECT_THROW(execute(c, queue, eo, [](RunRecord&&) { throw std::runtime_error("disk full"); }), std::runtime_error);
  RunQueue bad;
  bad.push({c.plan.size()});
  EXPECT_THROW(execute(c, bad, eo, [](RunRecord&&) {}), std::out_of_range);
}

TEST(Executor, ResumeAfterInterruptionIsByteIdentical) {
  TempDir dir("resume");
  const Campaign c = load_campaign(small_campaign());
  const fs::path out = dir.path() / "out";
  const fs::path partial = out / "results.partial.csv";
  RunOptions first;
  first.threads = 2;
  first.max_runs = 10;  // "interrupted" after 10 runs
  const CampaignStatus a = run_campaign(c, out, first);
  EXPECT_FALSE(a.complete);
  EXPECT_EQ(a.flown, 10u);
  EXPECT_FALSE(fs::exists(out / "results.csv"));
  EXPECT_FALSE(fs::exists(out / "summary.json"));
  std::string text = read_text(partial);
  EXPECT_EQ(text.substr(0, text.find('\n')), PartialStore(c, out).tag());
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 12);  // tag, header, 10 runs

  // A second interrupted session, then what a kill and a restart can leave:
  // a repeated line (a kill between rank 0's rewrite and its removal of the
  // other files) and a line cut off in the middle of writing it. A line that
  // hamr cannot have written is refused, naming the file and the line.
  RunOptions second = first;
  second.max_runs = 7;
  const CampaignStatus b = run_campaign(c, out, second);
  EXPECT_EQ(b.resumed, 10u);
  EXPECT_EQ(b.flown, 7u);
  text = read_text(partial);
  const std::size_t third_line = text.find('\n', text.find('\n') + 1) + 1;
  const std::string a_run_line = text.substr(third_line, text.find('\n', third_line) - third_line + 1);
  write_text(partial, text + a_run_line + "not,a,run\n" + a_run_line.substr(0, a_run_line.size() / 2));
  const InputError garbage = expect_input_error([&] { run_campaign(c, out, second); });
  EXPECT_EQ(garbage.file(), partial.string());
  EXPECT_EQ(garbage.element(), "line 21");  // tag, header, 17 runs, the repeat, then the garbage
  text += a_run_line + a_run_line.substr(0, a_run_line.size() / 2);
  write_text(partial, text);
  EXPECT_EQ(PartialStore(c, out).read(partial).size(), 17u);

  RunOptions rest;
  rest.threads = 2;
  int progress_calls = 0;
  std::size_t last_finished = 0;
  rest.progress = [&](const Progress& p) {
    ++progress_calls;
    EXPECT_EQ(p.total, 36u);
    EXPECT_EQ(p.resumed, 17u);
    EXPECT_EQ(p.finished, p.resumed + p.flown);
    EXPECT_GT(p.finished, last_finished);
    last_finished = p.finished;
  };
  const CampaignStatus st = run_campaign(c, out, rest);
  EXPECT_TRUE(st.complete);
  EXPECT_EQ(st.resumed, 17u);
  EXPECT_EQ(st.flown, 36u - 17u);
  EXPECT_EQ(progress_calls, 19);
  EXPECT_TRUE(read_text(out / "results.csv") == uninterrupted().results);
  EXPECT_TRUE(read_text(out / "summary.json") == uninterrupted().summary);
  EXPECT_FALSE(fs::exists(partial));

  // Running a finished campaign again flies it again, with the same result.
  rest.progress = nullptr;
  EXPECT_EQ(run_campaign(c, out, rest).flown, 36u);
  EXPECT_TRUE(read_text(out / "results.csv") == uninterrupted().results);
}

// The partial files of an MPI job (results.partial.R.csv, one per rank, of
// any rank count) are read back by a single process like its own: here 12
// runs split over "ranks" 0, 1 and 5 with one run in two files. Only the 24
// others are flown, the bytes are those of one uninterrupted call, and every
// partial file is gone at the end.
TEST(Executor, ResumeFromThePartialFilesOfSeveralRanks) {
  TempDir dir("ranks");
  const Campaign c = load_campaign(small_campaign());
  const fs::path out = dir.path() / "out";
  RunOptions first;
  first.threads = 2;
  first.max_runs = 12;
  ASSERT_EQ(run_campaign(c, out, first).flown, 12u);
  const std::string text = read_text(out / "results.partial.csv");
  std::vector<std::string> lines;
  for (std::size_t a = 0, b; (b = text.find('\n', a)) != std::string::npos; a = b + 1)
    lines.push_back(text.substr(a, b - a + 1));
  ASSERT_EQ(lines.size(), 14u);  // tag, header, 12 runs
  const std::string head = lines[0] + lines[1];
  std::string r0 = head, r1 = head, r5 = head;
  for (std::size_t k = 2; k < lines.size(); ++k) (k % 3 == 0 ? r0 : k % 3 == 1 ? r1 : r5) += lines[k];
  r5 += lines[2];  // also in rank 1's file
  fs::remove(out / "results.partial.csv");
  write_text(out / "results.partial.0.csv", r0);
  write_text(out / "results.partial.1.csv", r1);
  write_text(out / "results.partial.5.csv", r5);
  EXPECT_EQ(PartialStore(c, out).partial_files().size(), 3u);
  EXPECT_EQ(PartialStore(c, out).read_all().size(), 12u);

  RunOptions rest;
  rest.threads = 2;
  const CampaignStatus st = run_campaign(c, out, rest);
  EXPECT_TRUE(st.complete);
  EXPECT_EQ(st.resumed, 12u);
  EXPECT_EQ(st.flown, 36u - 12u);
  EXPECT_TRUE(read_text(out / "results.csv") == uninterrupted().results);
  EXPECT_TRUE(read_text(out / "summary.json") == uninterrupted().summary);
  EXPECT_TRUE(PartialStore(c, out).partial_files().empty());
}

TEST(Executor, PartialFileOfAnotherCampaignIsRefused) {
  TempDir dir("other");
  const Campaign c = load_campaign(small_campaign());
  const Campaign other = load_campaign(
      write_campaign(dir, "other.yaml", "fault_sets: [[1], [2], [3]]\nfault_times: [100]\npolicies: [B]\n"));
  const fs::path out = dir.path() / "out";
  RunOptions o;
  o.max_runs = 1;
  run_campaign(other, out, o);
  const InputError e = expect_input_error([&] { run_campaign(c, out, o); });
  EXPECT_EQ(e.file(), (out / "results.partial.csv").string());
  EXPECT_EQ(e.element(), "line 1");
  EXPECT_NE(e.problem().find("another campaign"), std::string::npos) << e.problem();
  write_text(out / "results.partial.csv", "index,fault_set\n");
  EXPECT_EQ(expect_input_error([&] { run_campaign(c, out, o); }).element(), "line 1");
}

TEST(Executor, ARunThatThrowsIsAResult) {
  TempDir dir("throws");
  const Campaign c = load_campaign(
      write_campaign(dir, "t.yaml", "fault_sets: [[1], [2], [3]]\nfault_times: [120]\npolicies: [Nominal, B]\n"));
  RunOptions o;
  o.threads = 2;
  o.flight = [](const mission::MissionModel& model, const mission::ScenarioConfig& s, const mission::CaseConfig& cc,
                const mission::FlyOptions& options) {
    if (s.faults.at(0).rotor == 2) throw std::runtime_error("injected failure, rotor 2");
    if (s.faults.at(0).rotor == 3 && cc.name == "B") throw 42;  // not even a std::exception
    return mission::fly(model, s, cc, options);
  };
  const CampaignStatus st = run_campaign(c, dir.path() / "out", o);
  ASSERT_TRUE(st.complete);
  ASSERT_EQ(st.records.size(), 6u);
  for (const RunRecord& r : st.records) {
    const int rotor = numbers(r.fault_set)[0];
    SCOPED_TRACE(r.index);
    if (rotor == 2) {
      EXPECT_EQ(r.outcome, Outcome::Error);
      EXPECT_EQ(r.error, "injected failure, rotor 2");
    } else if (rotor == 3 && r.case_name == "B") {
      EXPECT_EQ(r.outcome, Outcome::Error);
      EXPECT_EQ(r.error, "unknown exception");
    } else {
      EXPECT_NE(r.outcome, Outcome::Error);
    }
  }
  EXPECT_EQ(st.summary.matrix.all.errors(), 3u);
  EXPECT_EQ(st.summary.error_records.size(), 3u);
  EXPECT_EQ(summary_document(c, st.summary, st.records)["error_runs"].size(), 3u);
  const std::string csv = read_text(dir.path() / "out" / "results.csv");
  EXPECT_NE(csv.find(",\"injected failure, rotor 2\"\n"), std::string::npos) << csv;
  // The error lines read back like any other.
  std::size_t pos = csv.find('\n') + 1, lines = 0;
  while (pos < csv.size()) {
    const std::size_t nl = csv.find('\n', pos);
    EXPECT_TRUE(parse_csv_line(csv.substr(pos, nl - pos), 8));
    pos = nl + 1;
    ++lines;
  }
  EXPECT_EQ(lines, 6u);
}

TEST(Executor, SinkFailureStopsThePoolAndIsRethrown) {
  TempDir dir("sink");
  const Campaign c = load_campaign(
      write_campaign(dir, "s.yaml", "fault_sets: {sizes: [1]}\nfault_times: [120]\npolicies: [Nominal]\n"));
  std::vector<std::size_t> all(c.plan.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  ExecuteOptions eo;
  eo.threads = 2;
  std::size_t calls = 0;
  EXPECT_THROW(execute(c, all, eo,
                       [&](RunRecord&&) {
                         if (++calls == 3) throw std::runtime_error("disk full");
                       }),
               std::runtime_error);
  EXPECT_EQ(calls, 3u);  // nothing is handed over after the failure

  std::atomic<bool> cancel{true};
  eo.cancel = &cancel;
  EXPECT_EQ(execute(c, all, eo, [](RunRecord&&) {}), 0u);
  eo.cancel = nullptr;
  EXPECT_THROW(execute(c, {c.plan.size()}, eo, [](RunRecord&&) {}), std::out_of_range);
  EXPECT_THROW(fly_run(c, c.plan.size()), std::out_of_range);
}

}  // namespace
}  // namespace hamr::campaign::test
