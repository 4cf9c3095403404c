// The run plan (hamr::campaign::make_plan): enumeration of fault sets, the
// product order of the runs, the compiler's predictions against the paper's
// minimal cut sets (47), seeded initial reliabilities and the fingerprint.

#include <malloc.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <set>
#include <string>
#include <vector>

#include "campaign_test_support.hpp"
#include "hamr/campaign/results_csv.hpp"
#include "hamr/campaign/campaign_runner.hpp"
#include "hamr/campaign/results.hpp"
#include "hamr/campaign/run_plan.hpp"
#include "hamr/core/input_limits.hpp"
#include "hamr/core/number.hpp"
#include "hamr/controllability/acai.hpp"

namespace hamr::campaign::test {
namespace {

const Campaign& reference_campaign() {
  static const Campaign c = load_campaign(kReferenceCampaign);
  return c;
}

/// Pascal's triangle, independently of binomial().
std::uint64_t pascal(int n, int k) {
  if (k < 0 || k > n) return 0;
  if (k == 0 || k == n) return 1;
  return pascal(n - 1, k - 1) + pascal(n - 1, k);
}

TEST(RunPlan, ReferenceCampaignHas8SinglesAnd28Doubles) {
  const RunPlan& p = reference_campaign().plan;
  ASSERT_EQ(p.fault_sets.size(), 36u);
  EXPECT_EQ(std::count_if(p.fault_sets.begin(), p.fault_sets.end(), [](RotorSet s) { return set_size(s) == 1; }), 8);
  EXPECT_EQ(std::count_if(p.fault_sets.begin(), p.fault_sets.end(), [](RotorSet s) { return set_size(s) == 2; }), 28);
  EXPECT_EQ(std::set<RotorSet>(p.fault_sets.begin(), p.fault_sets.end()).size(), 36u);
  // Singles first, then doubles, each block in the reports' lexicographic order.
  std::vector<RotorSet> singles(p.fault_sets.begin(), p.fault_sets.begin() + 8);
  std::vector<RotorSet> doubles(p.fault_sets.begin() + 8, p.fault_sets.end());
  for (int i = 0; i < 8; ++i) EXPECT_EQ(singles[static_cast<std::size_t>(i)], RotorSet{1} << i);
  std::vector<RotorSet> sorted = doubles;
  sort_lexicographic(sorted);
  EXPECT_EQ(doubles, sorted);
  EXPECT_EQ(doubles.front(), from_numbers({1, 2}, 8));
  EXPECT_EQ(doubles.back(), from_numbers({7, 8}, 8));

  ASSERT_EQ(p.cases.size(), 6u);
  const std::vector<std::string> names = {"Nominal", "A", "A2", "A*2", "B", "B*"};
  for (std::size_t k = 0; k < 6; ++k) EXPECT_EQ(p.cases[k].name, names[k]);
  ASSERT_EQ(p.size(), 216u);  // 36 fault sets x 6 cases
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_EQ(p.runs[i].index, i);
    EXPECT_EQ(p.runs[i].case_index, i % 6);  // the case varies fastest
    EXPECT_EQ(p.runs[i].fault_set, i / 6);
  }
  EXPECT_EQ(p.fault_times, (std::vector<double>{120.0}));
  EXPECT_EQ(p.detection_delays, (std::vector<double>{1.0}));
  ASSERT_EQ(p.initial_reliabilities.size(), 1u);
  EXPECT_EQ(p.initial_reliabilities[0], reference_campaign().model.config.initial_reliability);
}

TEST(RunPlan, SubsetCountsArePascalsTriangle) {
  for (int n = 1; n <= 12; ++n) {
    std::uint64_t all = 0;
    for (int k = 1; k <= n; ++k) {
      const auto sets = subsets_of_size(n, k);
      EXPECT_EQ(sets.size(), pascal(n, k)) << n << " choose " << k;
      EXPECT_EQ(binomial(n, k), pascal(n, k));
      EXPECT_EQ(std::set<RotorSet>(sets.begin(), sets.end()).size(), sets.size());
      for (RotorSet s : sets) {
        EXPECT_EQ(set_size(s), k);
        EXPECT_TRUE(is_subset(s, all_rotors(n)));
      }
      std::vector<RotorSet> sorted = sets;
      sort_lexicographic(sorted);
      EXPECT_EQ(sets, sorted);
      all += sets.size();
    }
    EXPECT_EQ(all, (std::uint64_t{1} << n) - 1);  // every non-empty subset once
  }
  EXPECT_THROW(subsets_of_size(8, 0), std::invalid_argument);
  EXPECT_THROW(subsets_of_size(8, 9), std::invalid_argument);
}

TEST(RunPlan, TriplesOnRequestAndTheProductOrder) {
  TempDir dir("plan");
  const Campaign t =
      load_campaign(write_campaign(dir, "t.yaml", "fault_times: [120]\nfault_sets: {sizes: [3]}\npolicies: [B]\n"));
  EXPECT_EQ(t.plan.fault_sets.size(), 56u);  // C(8, 3)
  EXPECT_EQ(t.plan.size(), 56u);

  const Campaign c = load_campaign(write_campaign(dir, "p.yaml",
                                                  "fault_times: [100, 120]\n"
                                                  "detection_delays: [0.5, 1]\n"
                                                  "fault_sets: [[1], [2, 1]]\n"
                                                  "policies: [Nominal, B]\n"
                                                  "random_initial_reliability: {samples: 3, seed: 4}\n"));
  const RunPlan& p = c.plan;
  ASSERT_EQ(p.size(), 2u * 2u * 2u * 3u * 2u);
  EXPECT_EQ(p.fault_sets, (std::vector<RotorSet>{from_numbers({1}, 8), from_numbers({1, 2}, 8)}));
  // Nested loops: fault set, fault time, delay, sample, case (fastest).
  std::size_t i = 0;
  for (std::size_t f = 0; f < 2; ++f) {
    for (std::size_t tt = 0; tt < 2; ++tt) {
      for (std::size_t d = 0; d < 2; ++d) {
        for (std::size_t s = 0; s < 3; ++s) {
          for (std::size_t k = 0; k < 2; ++k, ++i) {
            const PlannedRun& r = p.runs[i];
            EXPECT_EQ(r.index, i);
            EXPECT_EQ(r.fault_set, f);
            EXPECT_EQ(r.fault_time, tt);
            EXPECT_EQ(r.delay, d);
            EXPECT_EQ(r.sample, s);
            EXPECT_EQ(r.case_index, k);
          }
        }
      }
    }
  }
  // Every case of the mission, in file order, when policies is omitted.
  const Campaign all = load_campaign(write_campaign(dir, "all.yaml", "fault_times: [120]\nfault_sets: [[1]]\n"));
  ASSERT_EQ(all.plan.cases.size(), all.model.config.cases.size());
  for (std::size_t k = 0; k < all.plan.cases.size(); ++k)
    EXPECT_EQ(all.plan.cases[k].name, all.model.config.cases[k].name);
  EXPECT_EQ(all.plan.detection_delays, (std::vector<double>{all.model.config.detection_delay}));
}

TEST(RunPlan, HugeCampaignsAreRejected) {
  TempDir dir("plan");
  std::string times, delays;
  for (int k = 0; k < 100; ++k) {
    if (k) times += ", ";
    times += std::to_string(k);
  }
  delays = times;
  // 255 fault sets x 100 times x 100 delays x 7 cases > limits::kMaxCampaignRuns:
  // the fault sets are the largest factor, so the error names their key.
  const std::string p = write_campaign(dir, "huge.yaml",
                                       "fault_sets: {sizes: [1, 2, 3, 4, 5, 6, 7, 8]}\nfault_times: [" + times +
                                           "]\ndetection_delays: [" + delays + "]\nrun_limit: 10000000\n");
  const InputError e = expect_input_error([&] { load_campaign(p); });
  EXPECT_EQ(e.file(), p);
  EXPECT_EQ(e.element(), "fault_sets.sizes");
  EXPECT_NE(e.problem().find("255 fault sets x 100 fault times x 100 detection delays x 1 R0 samples x 7 cases = "
                             "17850000 runs, more than the limit of 10000000 runs"),
            std::string::npos)
      << e.problem();
}

// Within run_limit but beyond memory: the campaign (run_limit and R0
// samples near their maxima) ended after minutes in std::bad_alloc; it is
// refused before anything is enumerated, naming the key and the estimate.
TEST(RunPlan, CampaignsBeyondTheMemoryBudgetAreRefusedBeforeTheWork) {
  TempDir dir("plan");
  const std::string p =
      write_campaign(dir, "big.yaml",
                     "fault_sets: [[1]]\nfault_times: [120]\npolicies: [Nominal]\nrun_limit: 10000000\n"
                     "random_initial_reliability: {samples: 9999999, seed: 1, min: 0.7, max: 1.0}\n");
  const auto start = std::chrono::steady_clock::now();
  const InputError e = expect_input_error([&] { load_campaign(p); });
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(10));  // nothing enumerated
  EXPECT_EQ(e.file(), p);
  EXPECT_EQ(e.element(), "random_initial_reliability.samples");
  const std::uint64_t bytes = campaign_memory(9999999, 9999999, 8);
  EXPECT_GT(bytes, limits::kMaxCampaignMemory);
  EXPECT_EQ(e.problem().rfind("1 fault sets x 1 fault times x 1 detection delays x 9999999 R0 samples x 1 cases = "
                              "9999999 runs need about 68.6 GB of memory (6.53 kB per run and 0.328 kB per R0 sample "
                              "for 8 rotors: ",
                              0),
            0u)
      << e.problem();
  EXPECT_NE(e.problem().find("more than the limit of 4 GiB; split the campaign"), std::string::npos) << e.problem();
  // Half a million runs fit (the default run_limit is 100 000).
  EXPECT_LT(campaign_memory(500000, 500000, 8), limits::kMaxCampaignMemory);
  EXPECT_EQ(campaign_memory(0, 0, 8), 0u);
  EXPECT_GT(campaign_memory(1, 0, 31), campaign_memory(1, 0, 8));
}

/// Bytes the process's heap has in use (glibc's mallinfo2; 0 where it does
/// not count, under AddressSanitizer).
std::size_t heap_in_use() {
  const struct mallinfo2 m = mallinfo2();
  return m.uordblks + m.hblkhd;  // the small blocks and the mmap()ed large ones
}

// campaign_memory() is an upper estimate of what a campaign holds: measured
// here for 3000 R0 samples x 8 fault sets = 24000 runs whose flights all
// fail (so that every run is listed in summary.json, the worst case): the
// plan, the flown and the merged records, results.csv's and a partial file's
// text, the summary and its text, all alive at once as at the end of a
// resumed campaign.
TEST(RunPlan, MemoryEstimateBoundsWhatACampaignHolds) {
  if (heap_in_use() == 0) GTEST_SKIP() << "mallinfo2 does not count under this allocator";
  TempDir dir("plan");
  const std::string p = write_campaign(dir, "c.yaml",
                                       "fault_sets: {sizes: [1]}\nfault_times: [120]\npolicies: [B*]\n"
                                       "random_initial_reliability: {samples: 3000, seed: 1, min: 0.7, max: 1.0}\n");
  const std::size_t before = heap_in_use();
  const Campaign c = load_campaign(p);
  ASSERT_EQ(c.plan.size(), 24000u);
  const Flight failing = [](const mission::MissionModel&, const mission::ScenarioConfig&, const mission::CaseConfig&,
                            const mission::FlyOptions&) -> mission::RunResult {
    throw std::runtime_error("the flight failed: a numerical error of the kind that stops a run");
  };
  std::vector<RunRecord> flown;
  for (std::size_t i = 0; i < c.plan.size(); ++i) flown.push_back(fly_run(c, i, failing));
  std::vector<RunRecord> merged = flown;
  std::string results, partial;
  for (const RunRecord& r : merged) {
    results += csv_line(r) + "\n";
    partial += csv_line(r) + ",0123456789abcdef\n";
  }
  const nlohmann::json summary = summary_document(c, summarize(merged), merged);
  ASSERT_EQ(summary["error_runs"].size(), 24000u);
  const std::string summary_text = summary.dump(2);
  const std::size_t held = heap_in_use() - before;
  const std::uint64_t estimate = campaign_memory(c.plan.size(), 3000, 8);
  EXPECT_GE(estimate, held) << "estimate " << estimate << " bytes, held " << held << " bytes";
  EXPECT_LT(estimate, 4 * held) << "an estimate far above the need refuses campaigns that fit";
}

// Section 5.1: every single failure of the PPNNPPNN octorotor leaves it
// controllable; a double failure is uncontrollable exactly when it is one of
// the minimal cut sets (47) C_1..C_4 = {1,2}, {3,4}, {5,6}, {7,8}.
TEST(RunPlan, PredictionsFollowTheMinimalCutSetsOfEq47) {
  const Campaign& c = reference_campaign();
  const RunPlan& p = c.plan;
  const std::set<RotorSet> eq47 = {from_numbers({1, 2}, 8), from_numbers({3, 4}, 8), from_numbers({5, 6}, 8),
                                   from_numbers({7, 8}, 8)};
  for (std::size_t f = 0; f < p.fault_sets.size(); ++f) {
    const RotorSet s = p.fault_sets[f];
    const Prediction& q = p.predictions[f];
    SCOPED_TRACE(hamr::to_string(s));
    if (set_size(s) == 1) {
      EXPECT_TRUE(q.controllable);
      // The compiler's own single-failure table (report "acai.single_failure").
      const auto& sf = c.model.airframe.single_failure[static_cast<std::size_t>(indices(s)[0])];
      EXPECT_EQ(q.controllable, sf.controllable);
      EXPECT_DOUBLE_EQ(q.acai, sf.acai);
    } else {
      EXPECT_EQ(q.controllable, !eq47.count(s));
    }
    EXPECT_EQ(q.controllable, q.acai > 0.0);
    EXPECT_EQ(q.rank, 4);
  }
  const Prediction one = predict(c.model.airframe, from_numbers({1}, 8), 0.0);
  EXPECT_TRUE(one.controllable);
  EXPECT_GT(one.acai, 0.0);
  const Prediction c1 = predict(c.model.airframe, from_numbers({1, 2}, 8), 0.0);
  EXPECT_FALSE(c1.controllable);  // C_1 of (47): more P than N rotors left, yaw torque cannot balance
  EXPECT_LT(c1.acai, 0.0);
}

// Partial effectiveness: the attainable set shrinks continuously as e goes to
// 0. The ACAI (distance to the boundary) is 1-Lipschitz in the Hausdorff
// distance of the attainable sets, which is at most (1 - e) u_max |b_i| for
// one rotor i scaled by e; and a larger e never lowers the ACAI.
TEST(RunPlan, PartialEffectivenessInterpolatesTheAcai) {
  const CompiledAirframe& ca = reference_campaign().model.airframe;
  const Airframe& af = ca.airframe;
  for (int i = 0; i < 8; ++i) {
    const RotorSet s = RotorSet{1} << i;
    double previous = predict(ca, s, 0.0).acai;
    for (double e : {0.25, 0.5, 0.75, 0.99}) {
      const double a = predict(ca, s, e).acai;
      EXPECT_GE(a, previous - 1e-9) << "rotor " << i + 1 << ", e = " << e;
      previous = a;
      const double bound = (1.0 - e) * af.u_max()(i) * af.B_str.col(i).norm();
      EXPECT_LE(std::abs(a - ca.healthy.acai), bound + 1e-9) << "rotor " << i + 1 << ", e = " << e;
    }
  }
  // C_1 = {1,2} at half effectiveness: a valid question with a definite answer.
  const Prediction half = predict(ca, from_numbers({1, 2}, 8), 0.5);
  EXPECT_EQ(half.controllable, half.acai > 0.0);
  EXPECT_THROW(predict(ca, 1, 1.0), std::invalid_argument);
}

TEST(RunPlan, InitialReliabilitySamplesDependOnlyOnSeedAndIndex) {
  const auto a = initial_reliability_sample(1, 0, 8, 0.7, 1.0);
  EXPECT_EQ(a, initial_reliability_sample(1, 0, 8, 0.7, 1.0));
  EXPECT_NE(a, initial_reliability_sample(1, 1, 8, 0.7, 1.0));
  EXPECT_NE(a, initial_reliability_sample(2, 0, 8, 0.7, 1.0));
  EXPECT_EQ(initial_reliability_sample(3, 5, 4, 0.9, 0.9), std::vector<double>(4, 0.9));
  // Uniform on [min, max): range and mean (8000 draws, 4 sigma).
  double sum = 0.0;
  int count = 0;
  for (std::uint64_t k = 0; k < 1000; ++k) {
    for (double r : initial_reliability_sample(11, k, 8, 0.7, 1.0)) {
      EXPECT_GE(r, 0.7);
      EXPECT_LT(r, 1.0);
      sum += r;
      ++count;
    }
  }
  const double sigma = 0.3 / std::sqrt(12.0) / std::sqrt(static_cast<double>(count));
  EXPECT_NEAR(sum / count, 0.85, 4.0 * sigma);

  // In a plan, sample k is the same whatever the number of samples.
  TempDir dir("plan");
  const Campaign three = load_campaign(write_campaign(
      dir, "s3.yaml", "fault_times: [120]\nfault_sets: [[1]]\nrandom_initial_reliability: {samples: 3, seed: 9}\n"));
  const Campaign five = load_campaign(write_campaign(
      dir, "s5.yaml", "fault_times: [120]\nfault_sets: [[1]]\nrandom_initial_reliability: {samples: 5, seed: 9}\n"));
  ASSERT_EQ(three.plan.initial_reliabilities.size(), 3u);
  ASSERT_EQ(five.plan.initial_reliabilities.size(), 5u);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(three.plan.initial_reliabilities[k], five.plan.initial_reliabilities[k]);
    EXPECT_EQ(three.plan.initial_reliabilities[k], initial_reliability_sample(9, k, 8, 0.7, 1.0));
  }
  EXPECT_TRUE(three.plan.random_initial_reliability);
}

TEST(RunPlan, FingerprintIdentifiesThePlanAndItsInputs) {
  TempDir dir("plan");
  const std::string body = "fault_times: [120]\nfault_sets: [[1], [1, 2]]\npolicies: [Nominal, B]\n";
  const Campaign a = load_campaign(write_campaign(dir, "a.yaml", body));
  const Campaign b = load_campaign(write_campaign(dir, "b.yaml", body));  // another file, same campaign
  EXPECT_EQ(a.fingerprint, b.fingerprint);
  EXPECT_EQ(a.fingerprint.size(), 16u);
  EXPECT_EQ(canonical_text(a.plan), canonical_text(b.plan));
  const Campaign t = load_campaign(
      write_campaign(dir, "t.yaml", "fault_times: [121]\nfault_sets: [[1], [1, 2]]\npolicies: [Nominal, B]\n"));
  EXPECT_NE(t.fingerprint, a.fingerprint);
  const Campaign p = load_campaign(
      write_campaign(dir, "p.yaml", "fault_times: [120]\nfault_sets: [[1], [1, 2]]\npolicies: [B, Nominal]\n"));
  EXPECT_NE(p.fingerprint, a.fingerprint);
  // A different mission file (one calibration constant changed) is a different campaign.
  std::string text = read_text(kShortMission);
  text.replace(text.find("airframe: ../../../airframes/"), 29, "airframe: " HAMR_SOURCE_DIR "/airframes/");
  const fs::path m2 = dir.path() / "mission2.yaml";
  write_text(m2, text);
  const Campaign same_mission = load_campaign(write_campaign(dir, "m1.yaml", body, m2.string()));
  text.replace(text.find("tau_du: 11.4104"), 15, "tau_du: 11.4105");
  write_text(m2, text);
  const Campaign other_mission = load_campaign(write_campaign(dir, "m2.yaml", body, m2.string()));
  EXPECT_NE(same_mission.fingerprint, other_mission.fingerprint);
  EXPECT_EQ(canonical_text(same_mission.plan), canonical_text(other_mission.plan));
  // The per-flight settings are part of the plan; without the campaign's
  // the plan text has the mission's.
  EXPECT_NE(canonical_text(a.plan).find("\nsetting 0\nsensors none\nplant none inf\nfdd fixed_delay\n"),
            std::string::npos);
  const Campaign sensors = load_campaign(write_campaign(dir, "s.yaml", body + "sensors: {type: imu_gnss}\n"));
  const Campaign seed = load_campaign(write_campaign(dir, "s2.yaml", body + "sensors: {type: imu_gnss, seed: 2}\n"));
  const Campaign residual = load_campaign(write_campaign(dir, "r.yaml", body + "fdd: {type: residual}\n"));
  const Campaign motors =
      load_campaign(write_campaign(dir, "mo.yaml", body + "plant: {motor_dynamics: first_order}\n"));
  const std::set<std::string> prints = {a.fingerprint, sensors.fingerprint, seed.fingerprint, residual.fingerprint,
                                        motors.fingerprint};
  EXPECT_EQ(prints.size(), 5u);
  EXPECT_NE(canonical_text(sensors.plan).find("\nsensors imu_gnss seed 1 estimator kalman alignment 30 gyroscope "),
            std::string::npos);
  EXPECT_NE(canonical_text(residual.plan).find("\nfdd residual "), std::string::npos);
  EXPECT_NE(canonical_text(motors.plan).find("\nplant first_order inf\n"), std::string::npos);
  // A case's desaturation and inner loop are part of its identity (named when not the default).
  RunPlan desaturated = a.plan, incremental = a.plan;
  desaturated.cases[1].saturation = allocation::Desaturation::Prioritized;
  incremental.cases[1].inner = mission::InnerLoop::Indi;
  const std::set<std::string> texts = {canonical_text(a.plan), canonical_text(desaturated),
                                       canonical_text(incremental)};
  EXPECT_EQ(texts.size(), 3u);
  EXPECT_NE(canonical_text(desaturated).find("\ncase B B 0 0 saturation prioritized\n"), std::string::npos)
      << canonical_text(desaturated);
  EXPECT_NE(canonical_text(incremental).find("\ncase B B 0 0 inner indi\n"), std::string::npos);
  EXPECT_EQ(fnv1a64_hex(""), "cbf29ce484222325");   // FNV-1a offset basis
  EXPECT_EQ(fnv1a64_hex("a"), "af63dc4c8601ec8c");  // published FNV-1a 64 test vector
}

// The empty fault set is predicted by the same rule as every other set: the
// healthy airframe's assessment (all rotors, rated thrust, the compiled band).
TEST(RunPlan, EmptyFaultSetIsTheHealthyAirframe) {
  TempDir dir("plan");
  const Campaign c = load_campaign(
      write_campaign(dir, "e.yaml", "fault_times: [120]\nfault_sets: {sets: [[], [1, 2]]}\npolicies: [Nominal, B]\n"));
  const RunPlan& p = c.plan;
  ASSERT_EQ(p.fault_sets.size(), 2u);
  EXPECT_EQ(p.fault_sets[0], RotorSet{0});
  const controllability::Assessment healthy = controllability::assess(
      c.model.airframe.airframe, all_rotors(8), controllability::ThrustLimit::Rated, c.model.airframe.band);
  EXPECT_TRUE(healthy.controllable);
  EXPECT_EQ(p.predictions[0].controllable, healthy.controllable);
  EXPECT_EQ(p.predictions[0].acai, healthy.acai);
  EXPECT_EQ(p.predictions[0].rank, 4);
  EXPECT_GT(p.predictions[0].acai, p.predictions[1].acai);
  EXPECT_FALSE(p.predictions[1].controllable);  // C_1 of (47)
  ASSERT_EQ(p.size(), 4u);
  EXPECT_EQ(p.runs[0].fault_set, 0u);
  EXPECT_EQ(p.runs[1].fault_set, 0u);
  EXPECT_FALSE(p.runs[0].sensor_seed);  // the short mission flies without sensors
}

// Fault-free runs follow the Cartesian product: seeds x R0 samples x cases,
// the empty set added to the tables once (or the listed one reused), run k
// with seed first_seed + k; the other runs carry the settings' own seed.
TEST(RunPlan, FaultFreeRunsHaveOneSeedEach) {
  TempDir dir("plan");
  const std::string head = "fault_times: [120]\npolicies: [Nominal, B]\nsensors: {type: imu_gnss, seed: 4}\n";
  const Campaign c = load_campaign(write_campaign(dir, "f.yaml",
                                                  head + "fault_sets: [[1]]\n"
                                                         "fault_free: {runs: 3, first_seed: 10}\n"
                                                         "random_initial_reliability: {samples: 2}\n"));
  const RunPlan& p = c.plan;
  ASSERT_EQ(p.fault_sets.size(), 2u);
  EXPECT_EQ(p.listed_fault_sets, 1u);
  EXPECT_EQ(p.fault_sets[1], RotorSet{0});
  EXPECT_EQ(p.predictions[1].acai, predict(c.model.airframe, 0, 0.0).acai);
  ASSERT_EQ(p.size(), 2u * 2u + 3u * 2u * 2u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(p.runs[i].fault_set, 0u);
    EXPECT_EQ(p.runs[i].sensor_seed, std::optional<std::uint64_t>(4));
  }
  for (std::size_t i = 4; i < p.size(); ++i) {
    const std::size_t k = (i - 4) / 4;  // 2 samples x 2 cases per seed
    EXPECT_EQ(p.runs[i].index, i);
    EXPECT_EQ(p.runs[i].fault_set, 1u);
    EXPECT_EQ(p.runs[i].sample, ((i - 4) / 2) % 2);
    EXPECT_EQ(p.runs[i].case_index, (i - 4) % 2);
    EXPECT_EQ(p.runs[i].sensor_seed, std::optional<std::uint64_t>(10 + k));
  }
  // A listed empty set is reused; the fault-free runs change the fingerprint.
  const Campaign listed = load_campaign(write_campaign(dir, "l.yaml",
                                                       head + "fault_sets: [[], [1]]\n"
                                                              "fault_free: {runs: 3, first_seed: 10}\n"));
  EXPECT_EQ(listed.plan.fault_sets.size(), 2u);
  EXPECT_EQ(listed.plan.listed_fault_sets, 2u);
  EXPECT_EQ(listed.plan.runs.back().fault_set, 0u);
  const Campaign other = load_campaign(write_campaign(dir, "o.yaml",
                                                      head + "fault_sets: [[], [1]]\n"
                                                             "fault_free: {runs: 3, first_seed: 11}\n"));
  EXPECT_NE(listed.fingerprint, other.fingerprint);
}

// Settings lists are a dimension: sensors x plant x fdd (fdd fastest)
// between the R0 samples and the cases; each run's sensor seed is its
// setting's (unset without sensors).
TEST(RunPlan, SettingsListsMultiplyTheRuns) {
  TempDir dir("plan");
  const Campaign c = load_campaign(
      write_campaign(dir, "s.yaml",
                     "fault_times: [120]\nfault_sets: [[1], [2]]\npolicies: [Nominal, B]\n"
                     "sensors: [none, {type: imu_gnss, seed: 5}]\nfdd: [{type: fixed_delay}, {type: residual}]\n"));
  const RunPlan& p = c.plan;
  ASSERT_EQ(p.settings.size(), 4u);
  EXPECT_FALSE(p.settings[0].sensors.enabled);
  EXPECT_EQ(p.settings[1].fdd.type, config::FddType::Residual);
  EXPECT_TRUE(p.settings[2].sensors.enabled);
  EXPECT_EQ(p.settings[2].fdd.type, config::FddType::FixedDelay);
  EXPECT_EQ(p.settings[3].plant.motor_dynamics, c.model.config.plant.motor_dynamics);  // the mission's plant
  ASSERT_EQ(p.size(), 2u * 4u * 2u);
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_EQ(p.runs[i].fault_set, i / 8);
    EXPECT_EQ(p.runs[i].setting, (i / 2) % 4);
    EXPECT_EQ(p.runs[i].case_index, i % 2);
    EXPECT_EQ(p.runs[i].sensor_seed.has_value(), p.runs[i].setting >= 2);
  }
  EXPECT_EQ(p.runs[4].sensor_seed, std::optional<std::uint64_t>(5));
  // The order of a list is part of the plan.
  const Campaign swapped = load_campaign(
      write_campaign(dir, "w.yaml",
                     "fault_times: [120]\nfault_sets: [[1], [2]]\npolicies: [Nominal, B]\n"
                     "sensors: [{type: imu_gnss, seed: 5}, none]\nfdd: [{type: fixed_delay}, {type: residual}]\n"));
  EXPECT_NE(swapped.fingerprint, c.fingerprint);
}

}  // namespace
}  // namespace hamr::campaign::test
