// Campaign files (hamr::campaign::load_campaign_config, validate_for,
// load_campaign): defaults, the reference campaign, and every bad input is a
// hamr::InputError naming the campaign file, the key and the problem.

#include <string>
#include <vector>

#include "campaign_test_support.hpp"
#include "hamr/campaign/campaign_config.hpp"
#include "hamr/mission/mission_config.hpp"

namespace hamr::campaign::test {
namespace {

const mission::MissionConfig& short_mission() {
  static const mission::MissionConfig m = mission::load_mission(kShortMission);
  return m;
}

/// Reads and validates a campaign against the short mission and the 8-rotor airframe.
void load_and_validate(const std::string& path) {
  const CampaignConfig c = load_campaign_config(path);
  validate_for(c, short_mission(), 8);
}

TEST(CampaignConfig, ReferenceCampaignFile) {
  const CampaignConfig c = load_campaign_config(kReferenceCampaign);
  EXPECT_EQ(fs::path(c.mission), fs::path(kReferenceMission).lexically_normal());
  EXPECT_EQ(c.fault_set_sizes, (std::vector<int>{1, 2}));
  EXPECT_TRUE(c.fault_sets.empty());
  EXPECT_EQ(c.fault_times, (std::vector<double>{120.0}));
  EXPECT_EQ(c.detection_delays, (std::vector<double>{1.0}));
  EXPECT_EQ(c.effectiveness, 0.0);
  EXPECT_EQ(c.policies, (std::vector<std::string>{"Nominal", "A", "A2", "A*2", "B", "B*"}));
  EXPECT_EQ(c.random_initial_reliability.samples, 0);
  const mission::MissionConfig m = mission::load_mission(c.mission);
  EXPECT_NO_THROW(validate_for(c, m, 8));
}

TEST(CampaignConfig, DefaultsAndExplicitSets) {
  TempDir dir("config");
  const CampaignConfig d = load_campaign_config(write_campaign(dir, "d.yaml", "fault_times: [120]\n"));
  EXPECT_EQ(d.fault_set_sizes, (std::vector<int>{1, 2}));  // every single and double failure
  EXPECT_TRUE(d.detection_delays.empty());                 // the mission's fdd.detection_delay
  EXPECT_TRUE(d.policies.empty());                         // every case of the mission
  EXPECT_EQ(d.random_initial_reliability.samples, 0);      // the mission's R^0

  const CampaignConfig a =
      load_campaign_config(write_campaign(dir, "a.yaml", "fault_times: [120]\nfault_sets: [[2, 1], [3]]\n"));
  EXPECT_TRUE(a.fault_set_sizes.empty());
  EXPECT_EQ(a.fault_sets, (std::vector<std::vector<int>>{{2, 1}, {3}}));
  EXPECT_EQ(a.fault_sets_key, "fault_sets");
  const CampaignConfig b =
      load_campaign_config(write_campaign(dir, "b.yaml", "fault_times: [120]\nfault_sets: {sets: [[4, 5]]}\n"));
  EXPECT_EQ(b.fault_sets, (std::vector<std::vector<int>>{{4, 5}}));
  EXPECT_EQ(b.fault_sets_key, "fault_sets.sets");
  const CampaignConfig r = load_campaign_config(write_campaign(
      dir, "r.yaml", "fault_times: [120]\nrandom_initial_reliability: {samples: 3, seed: 7, min: 0.8, max: 0.9}\n"));
  EXPECT_EQ(r.random_initial_reliability.samples, 3);
  EXPECT_EQ(r.random_initial_reliability.seed, 7u);
  EXPECT_EQ(r.random_initial_reliability.min, 0.8);
  EXPECT_EQ(r.random_initial_reliability.max, 0.9);
}

// The per-flight settings (the mission file's keys sensors, plant, fdd):
// unset they are the mission's; given, they replace them for every run.
TEST(CampaignConfig, SensorsPlantAndFddReplaceTheMissions) {
  TempDir dir("config");
  const CampaignConfig d = load_campaign_config(write_campaign(dir, "d.yaml", "fault_times: [120]\n"));
  EXPECT_TRUE(d.sensors.empty());
  EXPECT_TRUE(d.plant.empty());
  EXPECT_TRUE(d.fdd.empty());
  const std::string p =
      write_campaign(dir, "s.yaml",
                     "fault_times: [120]\nsensors: {type: imu_gnss, seed: 3, position: {sigma: 0.02}}\n"
                     "plant: {motor_dynamics: first_order}\nfdd: {type: residual, min_loss: 0.2}\n");
  const CampaignConfig c = load_campaign_config(p);
  ASSERT_TRUE(c.sensors.size() == 1 && c.plant.size() == 1 && c.fdd.size() == 1);
  EXPECT_TRUE(c.sensors[0].enabled);
  EXPECT_EQ(c.sensors[0].seed, 3u);
  EXPECT_EQ(c.sensors[0].parameters.position.sigma, 0.02);
  EXPECT_EQ(c.sensors[0].parameters.velocity.sigma, sim::SensorParameters{}.velocity.sigma);  // default kept
  EXPECT_EQ(c.plant[0].motor_dynamics, config::MotorDynamics::FirstOrder);
  EXPECT_EQ(c.fdd[0].type, config::FddType::Residual);
  EXPECT_EQ(c.fdd[0].residual.min_loss, 0.2);
  EXPECT_NO_THROW(validate_for(c, short_mission(), 8));
  EXPECT_EQ(c.fault_kind, sim::FaultKind::Motor);  // the default
  const CampaignConfig r = load_campaign_config(write_campaign(
      dir, "r.yaml",
      "fault_times: [120]\nfault_kind: propeller\nfdd: [{type: residual}, {type: rpm, min_speed: 0.2}]\n"));
  EXPECT_EQ(r.fault_kind, sim::FaultKind::Propeller);
  ASSERT_EQ(r.fdd.size(), 2u);
  EXPECT_EQ(r.fdd[1].type, config::FddType::Rpm);
  EXPECT_EQ(r.fdd[1].rpm.min_speed, 0.2);
  EXPECT_NO_THROW(validate_for(r, short_mission(), 8));
  const CampaignConfig n = load_campaign_config(write_campaign(
      dir, "n.yaml", "fault_times: [120]\nsensors: none\nfdd: {type: fixed_delay}\ndetection_delays: [0.5]\n"));
  ASSERT_TRUE(n.sensors.size() == 1 && n.fdd.size() == 1);
  EXPECT_FALSE(n.sensors[0].enabled);
  EXPECT_EQ(n.fdd[0].type, config::FddType::FixedDelay);
  EXPECT_NO_THROW(validate_for(n, short_mission(), 8));
}

// Each of the settings may be a list: one run per combination.
TEST(CampaignConfig, SettingsListsAreDimensions) {
  TempDir dir("config");
  const std::string p = write_campaign(dir, "l.yaml",
                                       "fault_times: [120]\nsensors: [none, {type: imu_gnss, seed: 2}]\n"
                                       "plant: [{motor_dynamics: none}, {motor_dynamics: first_order}]\n"
                                       "fdd: [{type: residual}]\n");
  const CampaignConfig c = load_campaign_config(p);
  ASSERT_EQ(c.sensors.size(), 2u);
  EXPECT_FALSE(c.sensors[0].enabled);
  EXPECT_EQ(c.sensors[1].seed, 2u);
  ASSERT_EQ(c.plant.size(), 2u);
  EXPECT_EQ(c.plant[1].motor_dynamics, config::MotorDynamics::FirstOrder);
  ASSERT_EQ(c.fdd.size(), 1u);
  EXPECT_NO_THROW(validate_for(c, short_mission(), 8));
}

struct BadCase {
  std::string body;          ///< after "mission: ..."
  std::string key;           ///< the element the error must name
  std::string problem_part;  ///< a part of the problem text
};

TEST(CampaignConfig, BadFilesNameFileKeyAndProblem) {
  const std::string t = "fault_times: [120]\n";
  const std::vector<BadCase> cases = {
      // unknown keys
      {t + "fault_time: [120]\n", "fault_time", "unknown key"},
      {t + "fault_sets: {sizes: [1], size: 2}\n", "fault_sets.size", "unknown key"},
      {t + "random_initial_reliability: {samples: 1, sed: 3}\n", "random_initial_reliability.sed", "unknown key"},
      // wrong types
      {"fault_times: 120\n", "fault_times", "list of numbers"},
      {"fault_times: [abc]\n", "fault_times[0]", "number"},
      {t + "policies: Nominal\n", "policies", "list of strings"},
      {t + "fault_sets: 3\n", "fault_sets", "map"},
      {t + "fault_sets: [[1, x]]\n", "fault_sets[0][1]", "'x' is not a number"},
      {t + "fault_sets: [1, 2]\n", "fault_sets[0]", "list of rotor numbers"},
      {t + "fault_sets: {sizes: [1.5]}\n", "fault_sets.sizes[0]", "whole number"},
      {t + "effectiveness: [0]\n", "effectiveness", "number"},
      {t + "random_initial_reliability: 3\n", "random_initial_reliability", "map"},
      {t + "random_initial_reliability: {samples: 2.5}\n", "random_initial_reliability.samples", "whole number"},
      // missing or empty
      {"fault_sets: {sizes: [1]}\n", "fault_times", "is missing"},
      {"fault_times: []\n", "fault_times", "must not be empty"},
      {t + "policies: []\n", "policies", "must not be empty"},
      {t + "fault_sets: []\n", "fault_sets", "at least one"},
      {t + "fault_sets: {sets: [[], [1], []]}\n", "fault_sets.sets[2]", "repeats the rotor set of fault_sets.sets[0]"},
      {t + "fault_sets: [{}]\n", "fault_sets[0]", "or [] for no fault"},
      // fault-free runs: the key, its range, the seeds' range, sensors
      {t + "fault_free: 50\n", "fault_free", "map"},
      {t + "fault_free: {}\n", "fault_free.runs", "is missing"},
      {t + "fault_free: {runs: 0}\n", "fault_free.runs", "must lie in [1, 100000], got 0"},
      {t + "fault_free: {runs: 100001}\n", "fault_free.runs", "must lie in [1, 100000], got 100001"},
      {t + "fault_free: {runs: 2.5}\n", "fault_free.runs", "whole number"},
      {t + "fault_free: {runs: 2, first_seed: -1}\n", "fault_free.first_seed", "must lie in [0, 1000000000]"},
      {t + "fault_free: {runs: 3, first_seed: 999999999}\n", "fault_free.first_seed",
       "the seeds 999999999 .. 1000000001 of the fault-free runs must not exceed 1000000000"},
      {t + "fault_free: {runs: 2, seed: 1}\n", "fault_free.seed", "unknown key"},
      {t + "fault_free: {runs: 2}\n", "fault_free.runs", "needs sensors"},
      {t + "sensors: none\nfault_free: {runs: 2}\n", "fault_free.runs", "needs sensors"},
      {t + "fault_sets: {}\n", "fault_sets", "sizes"},
      {t + "fault_sets: {sizes: [1], sets: [[1]]}\n", "fault_sets", "not both"},
      // ranges (file only)
      {"fault_times: [-1]\n", "fault_times[0]", "must lie in [0, 86400] s, got -1"},
      {t + "detection_delays: [1, -0.5]\n", "detection_delays[1]", "must lie in [0, 86400] s, got -0.5"},
      {t + "effectiveness: 1.0\n", "effectiveness", "[0, 1)"},
      {t + "effectiveness: -0.1\n", "effectiveness", "[0, 1)"},
      {t + "fault_sets: {sizes: [0]}\n", "fault_sets.sizes[0]", "must lie in [1, 31], got 0"},
      {t + "fault_sets: [[0]]\n", "fault_sets[0][0]", "must lie in [1, 31], got 0"},
      {t + "random_initial_reliability: {samples: -1}\n", "random_initial_reliability.samples",
       "must lie in [0, 10000000], got -1"},
      {t + "random_initial_reliability: {seed: -1}\n", "random_initial_reliability.seed",
       "must lie in [0, 1000000000]"},
      {t + "run_limit: 0\n", "run_limit", "must lie in [1, 10000000], got 0"},
      {t + "run_limit: 20000000\n", "run_limit", "must lie in [1, 10000000], got 20000000"},
      {t + "run_limit: 1e6\n", "run_limit", "'1e6' is not a whole number"},
      {t + "fault_sets: [[" +
           std::string("1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, "
                       "23, 24, 25, 26, 27, 28, 29, 30, 31, 32") +
           "]]\n",
       "fault_sets[0]", "names 32 rotors, more than 31"},
      // hostile values (the rules of yaml_reader.hpp)
      {"fault_times: [\"120\"]\n", "fault_times[0]", "must be a number, got the quoted string '120'"},
      {"fault_times: [0x78]\n", "fault_times[0]", "'0x78' is not a number"},
      {"fault_times: [1e999]\n", "fault_times[0]", "'1e999' is not a finite number"},
      {"fault_times: [1" + std::string(308, '0') + "]\n", "fault_times[0]", "must lie in [0, 86400] s, got 1e+308"},
      {t + "effectiveness: '0.5'\n", "effectiveness", "quoted string '0.5'"},
      {t + "fault_times: [130]\n", "fault_times", "is given twice, on lines 2 and 3"},
      {t + "random_initial_reliability: {samples: 1, samples: 2}\n", "random_initial_reliability.samples",
       "is given twice"},
      {"base: &t [120]\nfault_times: *t\n", "fault_times", "aliases (*name) are not supported"},
      {t + "random_initial_reliability: {min: 0.9, max: 0.8}\n", "random_initial_reliability.min", "max"},
      {t + "random_initial_reliability: {max: 1.2}\n", "random_initial_reliability.max", "[0, 1]"},
      // repeats
      {"fault_times: [120, 120]\n", "fault_times[1]", "repeats"},
      {t + "fault_sets: {sizes: [1, 1]}\n", "fault_sets.sizes[1]", "repeats"},
      {t + "fault_sets: {sets: [[1, 2], [2, 1]]}\n", "fault_sets.sets[1]",
       "repeats the rotor set of fault_sets.sets[0]"},
      {t + "fault_sets: [[3, 3]]\n", "fault_sets[0][1]", "repeats rotor 3"},
      {t + "policies: [A, A]\n", "policies[1]", "repeats"},
      {t + "detection_delays: [1, 1]\n", "detection_delays[1]", "repeats"},
      // against the mission (t_f = 150 s) and the airframe (8 rotors)
      {"fault_times: [10, 150]\n", "fault_times[1]", "inside the mission [0, 150)"},
      {t + "fault_sets: {sizes: [1, 9]}\n", "fault_sets.sizes[1]", "rotor count 8"},
      {t + "fault_sets: {sets: [[1], [2, 9]]}\n", "fault_sets.sets[1][1]", "rotor 9 does not exist"},
      {t + "fault_sets: [[9]]\n", "fault_sets[0][0]", "rotor 9 does not exist"},
      {t + "policies: [Nominal, C]\n", "policies[1]", "no case named 'C'"},
      {t + "policies: [a]\n", "policies[0]", "no case named 'a'"},  // names are case-sensitive
      // per-flight settings (the mission file's readers), and against the mission
      {t + "sensors: perfect\n", "sensors", "'none' or a map"},
      {t + "sensors: {type: lidar}\n", "sensors.type", "unknown sensors type"},
      {t + "plant: {motor_dynamics: second_order}\n", "plant.motor_dynamics", "unknown"},
      {t + "fdd: {type: oracle}\n", "fdd.type", "unknown fdd type"},
      {t + "fdd: {type: fixed_delay, detection_delay: 0.5}\n", "fdd.detection_delay", "detection_delays"},
      {t + "fdd: {type: residual}\ndetection_delays: [1]\n", "detection_delays", "fixed_delay only"},
      {t + "fdd: {type: residual, false_alarm_rate: 1e9}\n", "fdd", "false_alarm_rate"},
      {t + "fdd: {type: rpm, min_speed: 0}\n", "fdd.min_speed", "(0, 1)"},
      {t + "fdd: {type: rpm, false_alarm_rate: 1e9}\n", "fdd", "false_alarm_rate"},
      {t + "fault_kind: blade\n", "fault_kind", "unknown fault kind 'blade' (known: motor, propeller)"},
      {t + "fault_kind: [motor]\n", "fault_kind", "string"},
      // settings as lists: every item checked by the same readers, named by its index
      {t + "sensors: []\n", "sensors", "must not be an empty list of settings"},
      {t + "sensors: [none, {type: lidar}]\n", "sensors[1].type", "unknown sensors type"},
      {t + "sensors: [{type: imu_gnss}, {type: imu_gnss, seed: 1}]\n", "sensors[1]",
       "repeats the setting of sensors[0]"},
      {t + "plant: [{motor_dynamics: first_order}, {motor_dynamics: second_order}]\n", "plant[1].motor_dynamics",
       "unknown"},
      {t + "plant: [3]\n", "plant[0]", "map"},
      {t + "fdd: [{type: fixed_delay, detection_delay: 0.5}]\n", "fdd[0].detection_delay", "detection_delays"},
      {t + "fdd: [{type: residual}, {type: residual, false_alarm_rate: 1e9}]\n", "fdd[1]", "false_alarm_rate"},
      {t + "fdd: [{type: fixed_delay}, {type: residual}]\ndetection_delays: [1]\n", "detection_delays",
       "fixed_delay only"},
      {t + "sensors: [{type: imu_gnss}, none]\nfault_free: {runs: 2}\n", "fault_free.runs", "sensors[1] has none"},
      // a setting whose Kalman filter cannot be designed (the estimator's DARE), before any flight
      {t + "sensors: {type: imu_gnss, gyroscope: {noise_density: 1e-12, random_walk: 0}}\n", "sensors",
       "no steady-state Kalman filter for these sensor noises (solve_dare: "},
      {t + "sensors: [none, {type: imu_gnss, accelerometer: {noise_density: 1e-12, random_walk: 0}}]\n", "sensors[1]",
       "no steady-state Kalman filter"},
  };
  TempDir dir("config");
  int k = 0;
  for (const BadCase& bc : cases) {
    SCOPED_TRACE(bc.body);
    const std::string path = write_campaign(dir, "bad" + std::to_string(k++) + ".yaml", bc.body);
    const InputError e = expect_input_error([&] { load_and_validate(path); });
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.element(), bc.key);
    EXPECT_NE(e.problem().find(bc.problem_part), std::string::npos) << e.problem();
  }
}

// A campaign of millions of runs starts only when its file asks for it
// (run_limit, limits::kDefaultCampaignRuns = 100 000 by default); the error
// names the key of the largest factor, here the R0 samples.
TEST(CampaignConfig, RunLimitBlamesTheLargestFactor) {
  TempDir dir("config");
  // 8 + 28 fault sets x 1 time x 1 delay x 5000 samples x 7 cases = 1 260 000 runs.
  const std::string body = "fault_times: [120]\nrandom_initial_reliability: {samples: 5000}\n";
  const std::string p = write_campaign(dir, "big.yaml", body);
  const InputError e = expect_input_error([&] { load_and_validate(p); });
  EXPECT_EQ(e.file(), p);
  EXPECT_EQ(e.element(), "random_initial_reliability.samples");
  EXPECT_EQ(e.problem(),
            "36 fault sets x 1 fault times x 1 detection delays x 5000 R0 samples x 7 cases = 1260000 runs, "
            "more than run_limit 100000 (set run_limit: N, at most 10000000, to fly a campaign this large)");
  // Asked for: accepted, within the memory budget (504 000 runs, about 3.4 GB) ...
  const std::string ok = write_campaign(
      dir, "ok.yaml", "fault_times: [120]\nrandom_initial_reliability: {samples: 2000}\nrun_limit: 2000000\n");
  EXPECT_NO_THROW(load_and_validate(ok));
  EXPECT_EQ(load_campaign_config(ok).run_limit, 2'000'000u);
  // ... and beyond it refused, naming the largest factor's key (1 260 000 runs, about 8.5 GB).
  const std::string more = write_campaign(dir, "more.yaml", body + "run_limit: 2000000\n");
  const InputError em = expect_input_error([&] { load_and_validate(more); });
  EXPECT_EQ(em.element(), "random_initial_reliability.samples");
  EXPECT_EQ(em.problem().rfind("36 fault sets x 1 fault times x 1 detection delays x 5000 R0 samples x 7 cases = "
                               "1260000 runs need about 8.23 GB of memory",
                               0),
            0u)
      << em.problem();
  // The fault times as the largest factor.
  std::string times;
  for (int k = 0; k < 3000; ++k) times += (k ? ", " : "") + std::to_string(k * 0.05);
  const std::string t = write_campaign(dir, "t.yaml", "fault_times: [" + times + "]\n");
  EXPECT_EQ(expect_input_error([&] { load_and_validate(t); }).element(), "fault_times");
  // The fault-free runs count too, and can be the largest factor.
  const std::string f = write_campaign(
      dir, "f.yaml", "fault_times: [120]\nsensors: {type: imu_gnss}\nfault_free: {runs: 20000}\nrun_limit: 1000\n");
  const InputError ef = expect_input_error([&] { load_and_validate(f); });
  EXPECT_EQ(ef.element(), "fault_free.runs");
  EXPECT_EQ(ef.problem(),
            "36 fault sets x 1 fault times x 1 detection delays x 1 R0 samples x 7 cases + 20000 "
            "fault-free runs x 1 R0 samples x 7 cases = 140252 runs, more than run_limit 1000 (set "
            "run_limit: N, at most 10000000, to fly a campaign this large)");
}

// The empty fault set is a set like any other, alone or beside others; the
// fault-free runs are read with their seeds.
TEST(CampaignConfig, EmptyFaultSetAndFaultFreeRuns) {
  TempDir dir("config");
  const CampaignConfig a =
      load_campaign_config(write_campaign(dir, "a.yaml", "fault_times: [120]\nfault_sets: {sets: [[]]}\n"));
  EXPECT_EQ(a.fault_sets, (std::vector<std::vector<int>>{{}}));
  const CampaignConfig b =
      load_campaign_config(write_campaign(dir, "b.yaml", "fault_times: [120]\nfault_sets: [[1], [], [2, 3]]\n"));
  EXPECT_EQ(b.fault_sets, (std::vector<std::vector<int>>{{1}, {}, {2, 3}}));
  EXPECT_EQ(b.fault_free.runs, 0);
  const std::string cp = write_campaign(dir, "c.yaml",
                                        "fault_times: [120]\nsensors: {type: imu_gnss}\n"
                                        "fault_free: {runs: 50, first_seed: 7}\n");
  const CampaignConfig c = load_campaign_config(cp);
  EXPECT_EQ(c.fault_free.runs, 50);
  EXPECT_EQ(c.fault_free.first_seed, 7u);
  EXPECT_NO_THROW(load_and_validate(cp));
  // One fault-free run needs no sensors (the detector on the exact state).
  EXPECT_NO_THROW(load_and_validate(write_campaign(dir, "d.yaml", "fault_times: [120]\nfault_free: {runs: 1}\n")));
}

TEST(CampaignConfig, SyntaxErrorNamesTheLine) {
  TempDir dir("config");
  const std::string path = write_campaign(dir, "syntax.yaml", "fault_times: [120\npolicies: [A]\n");
  const InputError e = expect_input_error([&] { load_campaign_config(path); });
  EXPECT_EQ(e.file(), path);
  EXPECT_EQ(e.element().rfind("line ", 0), 0u) << e.element();
}

TEST(CampaignConfig, MissionMustBeAString) {
  TempDir dir("config");
  const fs::path p = dir.path() / "m.yaml";
  write_text(p, "mission: [a]\nfault_times: [120]\n");
  const InputError e = expect_input_error([&] { load_campaign_config(p.string()); });
  EXPECT_EQ(e.file(), p.string());
  EXPECT_EQ(e.element(), "mission");
  write_text(p, "fault_times: [120]\n");
  EXPECT_EQ(expect_input_error([&] { load_campaign_config(p.string()); }).element(), "mission");
}

TEST(CampaignConfig, TopLevelMustBeAMap) {
  TempDir dir("config");
  const fs::path p = dir.path() / "list.yaml";
  write_text(p, "- mission: x\n");
  const InputError e = expect_input_error([&] { load_campaign_config(p.string()); });
  EXPECT_EQ(e.file(), p.string());
}

// The whole loader: a missing mission file is named as such, and an error in
// the mission file names the mission file and its key.
TEST(CampaignConfig, LoadCampaignReportsMissionErrors) {
  TempDir dir("config");
  const std::string missing = (dir.path() / "nope.yaml").string();
  const std::string p1 = write_campaign(dir, "c1.yaml", "fault_times: [120]\n", missing);
  const InputError e1 = expect_input_error([&] { load_campaign(p1); });
  EXPECT_EQ(e1.file(), missing);

  const fs::path bad_mission = dir.path() / "mission.yaml";
  std::string text = read_text(kShortMission);
  text.replace(text.find("airframe: ../../../airframes/"), 29, "airframe: " HAMR_SOURCE_DIR "/airframes/");
  text.replace(text.find("max_tilt: 0.35"), 14, "max_tilt: 2.0");
  write_text(bad_mission, text);
  const std::string p2 = write_campaign(dir, "c2.yaml", "fault_times: [120]\n", bad_mission.string());
  const InputError e2 = expect_input_error([&] { load_campaign(p2); });
  EXPECT_EQ(e2.file(), bad_mission.string());
  EXPECT_EQ(e2.element(), "controller.max_tilt");

  // Semantic errors surface through load_campaign too (the airframe is compiled there).
  const std::string p3 = write_campaign(dir, "c3.yaml", "fault_times: [120]\nfault_sets: [[1, 9]]\n");
  const InputError e3 = expect_input_error([&] { load_campaign(p3); });
  EXPECT_EQ(e3.file(), p3);
  EXPECT_EQ(e3.element(), "fault_sets[0][1]");
}

}  // namespace
}  // namespace hamr::campaign::test
