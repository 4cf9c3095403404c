// Mission file validation (load_mission / validate_for): the reference file of
// the paper's Section 7 loads with the Table 3 values; every malformed variant
// is rejected with a hamr::InputError naming the file, the key path and the
// problem.

#include <cmath>
#include <functional>
#include <vector>
#include <string>

#include "mission_test_support.hpp"

namespace hamr::mission::test {
namespace {

/// The error names the file, the key path (exactly) and the problem (a
/// fragment), and its one-line message is "FILE: KEY: PROBLEM".
void expect_names(const InputError& e, const std::string& file, const std::string& key,
                  const std::string& problem) {
  EXPECT_EQ(e.file(), file);
  EXPECT_EQ(e.element(), key);
  EXPECT_NE(e.problem().find(problem), std::string::npos) << "problem: " << e.problem();
  const std::string what = e.what();
  EXPECT_EQ(what, file + ": " + key + ": " + e.problem());
  EXPECT_EQ(what.find('\n'), std::string::npos) << "message must be one line: " << what;
}

InputError load_error(const std::string& path) {
  return expect_input_error([&] { (void)load_mission(path); });
}

// ---- The reference file (Section 7, Table 3, NOTES.md) -------------------

TEST(MissionConfig, ReferenceFileHasTable3Values) {
  const MissionConfig m = load_mission(kReferenceMission);
  EXPECT_EQ(m.file, kReferenceMission);
  // The airframe path is resolved relative to the mission file.
  EXPECT_EQ(fs::weakly_canonical(m.airframe), fs::weakly_canonical(kReferenceAirframe));
  EXPECT_DOUBLE_EQ(m.gravity, 9.81);

  // Table 3: sampling times, mission time, LQR weights.
  EXPECT_DOUBLE_EQ(m.controller.inner_sample, 0.05);
  EXPECT_DOUBLE_EQ(m.controller.outer_sample, 0.25);
  EXPECT_DOUBLE_EQ(m.trajectory.duration, 684.0);
  EXPECT_EQ(m.controller.Q_in, (std::vector<double>{100.0, 820.7, 820.7, 131.3, 25.0, 8.2, 8.2, 3.6}));
  EXPECT_EQ(m.controller.R_in, (std::vector<double>{1, 1, 1, 1}));
  EXPECT_EQ(m.controller.Q_o, (std::vector<double>{1, 1, 1, 1}));
  EXPECT_EQ(m.controller.R_o, (std::vector<double>{1, 1}));
  // The plant step is finer than the inner sample (NOTES.md "Table 3").
  EXPECT_LT(m.integration_step, m.controller.inner_sample);

  // Table 3: rotor parameters; initial reliabilities in rotor order 1..8.
  EXPECT_DOUBLE_EQ(m.reliability.beta, 3.0);
  EXPECT_DOUBLE_EQ(m.reliability.gamma, 323.0);
  EXPECT_DOUBLE_EQ(m.reliability.R_th, 0.6);
  EXPECT_DOUBLE_EQ(m.reliability.lambda0, 1.86e-4);
  EXPECT_DOUBLE_EQ(m.reliability.beta_factor, 10.0);  // Section 7.1
  EXPECT_EQ(m.initial_reliability, (std::vector<double>{0.83, 0.95, 0.89, 0.97, 0.94, 1.0, 1.0, 0.72}));
  EXPECT_GT(m.reliability.tau_u, 0.0);
  EXPECT_GT(m.reliability.tau_du, 0.0);

  // Section 7.3: the FDD reports 1 s after the fault; the 3000 m^2 field at 10 m (Section 7.1).
  EXPECT_DOUBLE_EQ(m.detection_delay, 1.0);
  EXPECT_DOUBLE_EQ(m.trajectory.field_length * m.trajectory.field_width, 3000.0);
  EXPECT_DOUBLE_EQ(m.trajectory.altitude, 10.0);

  // Cases of Section 6 / 7.2 (NOTES.md "Which allocation each case uses").
  ASSERT_EQ(m.cases.size(), 8u);
  auto expect_case = [&](const std::string& name, const std::string& policy, bool alg2, bool redefine) {
    const CaseConfig& c = m.case_named(name);
    EXPECT_EQ(c.policy, policy) << name;
    EXPECT_EQ(c.algorithm2, alg2) << name;
    EXPECT_EQ(c.redefine_on_bounds, redefine) << name;
  };
  expect_case("Nominal", "Nominal", false, false);
  expect_case("A", "A", false, false);
  expect_case("A*", "A*", false, true);
  expect_case("B", "B", false, false);
  expect_case("B*", "B*", false, true);
  expect_case("A2", "A", true, false);
  expect_case("A*2", "A*", true, true);

  // Beyond the paper: FT = B*'s weights with prioritised desaturation.
  expect_case("FT", "B*", false, true);
  EXPECT_EQ(m.case_named("FT").saturation, "prioritized");
  for (const char* paper : {"Nominal", "A", "A*", "B", "B*", "A2", "A*2"})
    EXPECT_EQ(m.case_named(paper).saturation, "paper") << paper;  // the paper's allocation, Table 2

  // Scenarios: fault-free, and rotor 1 blocked at 120 s (Section 7.3); the
  // same two with noisy sensors and the residual detector.
  ASSERT_EQ(m.scenarios.size(), 4u);
  const ScenarioConfig& ff = scenario_named(m, "fault_free");
  EXPECT_TRUE(ff.faults.empty());
  EXPECT_EQ(ff.cases, (std::vector<std::string>{"Nominal", "A", "A*", "B", "B*"}));
  const ScenarioConfig& f = scenario_named(m, "faulty");
  ASSERT_EQ(f.faults.size(), 1u);
  EXPECT_EQ(f.faults[0].rotor, 1);
  EXPECT_DOUBLE_EQ(f.faults[0].time, 120.0);
  EXPECT_DOUBLE_EQ(f.faults[0].effectiveness, 0.0);
  EXPECT_EQ(f.cases, (std::vector<std::string>{"Nominal", "A", "A2", "A*2", "B", "B*", "FT"}));
  EXPECT_FALSE(f.fdd);  // the mission's: the fixed 1 s delay
  for (const char* name : {"fault_free_detector", "faulty_detector"}) {
    const ScenarioConfig& d = scenario_named(m, name);
    const FlightSettings fs_d = flight_settings(m, d);
    EXPECT_TRUE(fs_d.sensors.enabled) << name;
    EXPECT_EQ(fs_d.fdd.type, "residual") << name;
    EXPECT_EQ(d.cases, (std::vector<std::string>{"B*", "FT"})) << name;
    EXPECT_FALSE(d.plots) << name;  // the main command draws the paper's figures only
  }
  EXPECT_TRUE(ff.plots);
  EXPECT_TRUE(f.plots);
  EXPECT_EQ(scenario_named(m, "faulty_detector").faults.size(), 1u);

  EXPECT_NO_THROW(validate_for(m, 8));
}

TEST(MissionConfig, UnknownCaseNameLookupThrows) {
  const MissionConfig& m = reference_config();
  const InputError e = expect_input_error([&] { (void)m.case_named("C"); });
  expect_names(e, kReferenceMission, "cases", "'C'");
}

// The variant writer itself: the unmodified reference with an absolute
// airframe path loads to the same configuration (else every variant test
// below would test nothing).
TEST(MissionConfig, UnmodifiedVariantLoads) {
  TempDir dir("cfg");
  const std::string p = write_variant(dir, "same.yaml", [](YAML::Node&) {});
  const MissionConfig m = load_mission(p);
  EXPECT_EQ(m.airframe, kReferenceAirframe);
  EXPECT_EQ(m.initial_reliability, reference_config().initial_reliability);
  EXPECT_EQ(m.scenarios.size(), reference_config().scenarios.size());
  EXPECT_DOUBLE_EQ(m.reliability.tau_u, reference_config().reliability.tau_u);
  EXPECT_NO_THROW(validate_for(m, 8));
}

// A committed data file with a relative airframe path, resolved against the
// file's own directory, not the working directory.
TEST(MissionConfig, RelativeAirframePathResolvesAgainstMissionFile) {
  const std::string p = HAMR_MISSION_TEST_DATA "/short_mission.yaml";
  const MissionConfig m = load_mission(p);
  EXPECT_TRUE(fs::exists(m.airframe)) << m.airframe;
  EXPECT_EQ(fs::weakly_canonical(m.airframe), fs::weakly_canonical(kReferenceAirframe));
}

// ---- Unknown keys ---------------------------------------------------------

TEST(MissionConfig, UnknownTopLevelKey) {
  TempDir dir("cfg");
  const std::string p = write_variant(dir, "m.yaml", [](YAML::Node& r) { r["gravitation"] = 9.81; });
  expect_names(load_error(p), p, "gravitation", "unknown key");
}

TEST(MissionConfig, UnknownNestedKey) {
  TempDir dir("cfg");
  const std::string p = write_variant(dir, "m.yaml", [](YAML::Node& r) {
    r["controller"]["Qin"] = YAML::Load("[1, 2, 3, 4, 5, 6, 7, 8]");
  });
  expect_names(load_error(p), p, "controller.Qin", "unknown key");
}

TEST(MissionConfig, UnknownKeyInFault) {
  TempDir dir("cfg");
  const std::string p = write_variant(dir, "m.yaml", [](YAML::Node& r) { r["scenarios"]["faulty"]["faults"][0]["when"] = 3; });
  expect_names(load_error(p), p, "scenarios.faulty.faults[0].when", "unknown key");
}

// ---- Wrong types ----------------------------------------------------------

TEST(MissionConfig, StringForNumber) {
  TempDir dir("cfg");
  const std::string p = write_variant(dir, "m.yaml", [](YAML::Node& r) { r["controller"]["inner_sample"] = "fast"; });
  expect_names(load_error(p), p, "controller.inner_sample", "must be a number");
}

TEST(MissionConfig, MapForList) {
  TempDir dir("cfg");
  const std::string p = write_variant(dir, "m.yaml", [](YAML::Node& r) { r["controller"]["Q_in"] = YAML::Load("{z: 100}"); });
  expect_names(load_error(p), p, "controller.Q_in", "must be a list");
}

TEST(MissionConfig, MapForListOfCaseNames) {
  TempDir dir("cfg");
  const std::string p = write_variant(dir, "m.yaml", [](YAML::Node& r) { r["scenarios"]["faulty"]["cases"] = YAML::Load("{A: 1}"); });
  expect_names(load_error(p), p, "scenarios.faulty.cases", "must be a list");
}

TEST(MissionConfig, ListForSection) {
  TempDir dir("cfg");
  const std::string p = write_variant(dir, "m.yaml", [](YAML::Node& r) { r["fdd"] = YAML::Load("[1.0]"); });
  expect_names(load_error(p), p, "fdd", "must be a map");
}

TEST(MissionConfig, FractionalRotorNumber) {
  TempDir dir("cfg");
  const std::string p = write_variant(dir, "m.yaml", [](YAML::Node& r) { r["scenarios"]["faulty"]["faults"][0]["rotor"] = 1.5; });
  expect_names(load_error(p), p, "scenarios.faulty.faults[0].rotor", "whole number");
}

// ---- Missing required sections and keys -----------------------------------

TEST(MissionConfig, MissingTauU) {
  TempDir dir("cfg");
  const std::string p = write_variant(dir, "m.yaml", [](YAML::Node& r) { r["reliability"].remove("tau_u"); });
  expect_names(load_error(p), p, "reliability.tau_u", "is missing");
}

TEST(MissionConfig, MissingFddSection) {
  TempDir dir("cfg");
  const std::string p = write_variant(dir, "m.yaml", [](YAML::Node& r) { r.remove("fdd"); });
  expect_names(load_error(p), p, "fdd", "is missing");
}

TEST(MissionConfig, MissingAirframe) {
  TempDir dir("cfg");
  const std::string p = write_variant(dir, "m.yaml", [](YAML::Node& r) { r.remove("airframe"); });
  expect_names(load_error(p), p, "airframe", "is missing");
}

// ---- Non-finite numbers ---------------------------------------------------

TEST(MissionConfig, NaNScalar) {
  TempDir dir("cfg");
  const std::string p = write_variant(dir, "m.yaml", [](YAML::Node& r) { r["gravity"] = ".nan"; });
  expect_names(load_error(p), p, "gravity", "must be finite");
}

TEST(MissionConfig, InfinityInList) {
  TempDir dir("cfg");
  const std::string p = write_variant(dir, "m.yaml", [](YAML::Node& r) { r["controller"]["Q_in"][3] = ".inf"; });
  expect_names(load_error(p), p, "controller.Q_in[3]", "must be finite");
}

TEST(MissionConfig, NegativeInfinityFaultTime) {
  TempDir dir("cfg");
  const std::string p = write_variant(dir, "m.yaml", [](YAML::Node& r) { r["scenarios"]["faulty"]["faults"][0]["time"] = "-.inf"; });
  expect_names(load_error(p), p, "scenarios.faulty.faults[0].time", "must be finite");
}

// ---- List lengths (Table 3: Q_in is 8 x 8 over [z phi theta psi vz p q r]) --

TEST(MissionConfig, QinWithSevenEntries) {
  TempDir dir("cfg");
  const std::string p = write_variant(dir, "m.yaml", [](YAML::Node& r) {
    r["controller"]["Q_in"] = YAML::Load("[100.0, 820.7, 820.7, 131.3, 25.0, 8.2, 8.2]");
  });
  const InputError e = load_error(p);
  expect_names(e, p, "controller.Q_in", "must have 8 entries");
  EXPECT_NE(e.problem().find("has 7"), std::string::npos) << e.problem();
}

TEST(MissionConfig, RoWithThreeEntries) {
  TempDir dir("cfg");
  const std::string p = write_variant(dir, "m.yaml", [](YAML::Node& r) { r["controller"]["R_o"] = YAML::Load("[1, 1, 1]"); });
  expect_names(load_error(p), p, "controller.R_o", "must have 2 entries");
}

// ---- Fault times inside the mission [0, t_f) ------------------------------

TEST(MissionConfig, NegativeFaultTime) {
  TempDir dir("cfg");
  const std::string p = write_variant(dir, "m.yaml", [](YAML::Node& r) { r["scenarios"]["faulty"]["faults"][0]["time"] = -1.0; });
  expect_names(load_error(p), p, "scenarios.faulty.faults[0].time", "inside the mission");
}

TEST(MissionConfig, FaultTimeAtOrAfterMissionEnd) {
  TempDir dir("cfg");
  // t_f = 684 s (Table 3): 684 is outside [0, t_f), 1000 too; 683.5 is inside.
  for (double t : {684.0, 1000.0}) {
    const std::string p = write_variant(dir, "m.yaml", [&](YAML::Node& r) { r["scenarios"]["faulty"]["faults"][0]["time"] = t; });
    expect_names(load_error(p), p, "scenarios.faulty.faults[0].time", "inside the mission");
  }
  const std::string ok = write_variant(dir, "ok.yaml", [](YAML::Node& r) { r["scenarios"]["faulty"]["faults"][0]["time"] = 683.5; });
  EXPECT_DOUBLE_EQ(load_mission(ok).scenarios[1].faults[0].time, 683.5);
}

TEST(MissionConfig, ShorterDurationRejectsTheReferenceFault) {
  TempDir dir("cfg");
  // The fault at 120 s lies outside a 60 s mission.
  const std::string p = write_variant(dir, "m.yaml", [](YAML::Node& r) { r["trajectory"]["duration"] = 60; });
  expect_names(load_error(p), p, "scenarios.faulty.faults[0].time", "inside the mission");
}

// ---- Fault effectiveness xi in [0, 1) (0 = blocked, Section 7.3) -------------

TEST(MissionConfig, FaultEffectivenessOutOfRange) {
  TempDir dir("cfg");
  for (double xi : {-0.1, 1.0, 1.5}) {
    const std::string p =
        write_variant(dir, "m.yaml", [&](YAML::Node& r) { r["scenarios"]["faulty"]["faults"][0]["effectiveness"] = xi; });
    expect_names(load_error(p), p, "scenarios.faulty.faults[0].effectiveness", "[0, 1)");
  }
  const std::string ok =
      write_variant(dir, "ok.yaml", [](YAML::Node& r) { r["scenarios"]["faulty"]["faults"][0]["effectiveness"] = 0.5; });
  EXPECT_DOUBLE_EQ(load_mission(ok).scenarios[1].faults[0].effectiveness, 0.5);
}

// ---- Rotor numbers (1-based; the octorotor has rotors 1..8) ------------------

TEST(MissionConfig, FaultOnRotorNineOfTheOctorotor) {
  TempDir dir("cfg");
  const std::string p = write_variant(dir, "m.yaml", [](YAML::Node& r) { r["scenarios"]["faulty"]["faults"][0]["rotor"] = 9; });
  const MissionConfig m = load_mission(p);  // the rotor count is not known yet
  const InputError e = expect_input_error([&] { validate_for(m, reference_airframe().rotor_count()); });
  expect_names(e, p, "scenarios.faulty.faults[0].rotor", "rotor 9 does not exist");
  EXPECT_NE(e.problem().find("8 rotors"), std::string::npos) << e.problem();
  // Rotor 8 exists.
  const std::string ok = write_variant(dir, "ok.yaml", [](YAML::Node& r) { r["scenarios"]["faulty"]["faults"][0]["rotor"] = 8; });
  EXPECT_NO_THROW(validate_for(load_mission(ok), 8));
}

TEST(MissionConfig, FaultOnRotorZero) {
  TempDir dir("cfg");
  const std::string p = write_variant(dir, "m.yaml", [](YAML::Node& r) { r["scenarios"]["faulty"]["faults"][0]["rotor"] = 0; });
  expect_names(load_error(p), p, "scenarios.faulty.faults[0].rotor", ">= 1");
}

// ---- Cases and policies ------------------------------------------------------

TEST(MissionConfig, ScenarioNamesUnknownCase) {
  TempDir dir("cfg");
  const std::string p = write_variant(dir, "m.yaml", [](YAML::Node& r) { r["scenarios"]["faulty"]["cases"].push_back("C2"); });
  expect_names(load_error(p), p, "scenarios.faulty.cases[7]", "no case named 'C2'");
}

TEST(MissionConfig, UnknownPolicy) {
  TempDir dir("cfg");
  const std::string p = write_variant(dir, "m.yaml", [](YAML::Node& r) { r["cases"]["A"]["policy"] = "C"; });
  const InputError e = load_error(p);
  expect_names(e, p, "cases.A.policy", "unknown policy 'C'");
}

TEST(MissionConfig, NonBooleanAlgorithm2) {
  TempDir dir("cfg");
  const std::string p = write_variant(dir, "m.yaml", [](YAML::Node& r) { r["cases"]["A2"]["algorithm2"] = "sometimes"; });
  expect_names(load_error(p), p, "cases.A2.algorithm2", "true or false");
}

TEST(MissionConfig, NonBooleanPlots) {
  TempDir dir("cfg");
  const std::string p = write_variant(dir, "m.yaml", [](YAML::Node& r) { r["scenarios"]["faulty"]["plots"] = "some"; });
  expect_names(load_error(p), p, "scenarios.faulty.plots", "true or false");
}

// ---- Files ----------------------------------------------------------------

TEST(MissionConfig, MalformedYamlGivesLineAndColumn) {
  TempDir dir("cfg");
  const std::string p = (dir.path() / "bad.yaml").string();
  // Line 3 holds a second ':' at column 5 ("c: d: e"), which YAML forbids.
  write_text(p, "airframe: x.urdf\ngravity: 9.81\nc: d: e\n");
  const InputError e = load_error(p);
  EXPECT_EQ(e.file(), p);
  EXPECT_EQ(e.element(), "line 3, column 5");
  EXPECT_NE(e.problem().find("YAML syntax error"), std::string::npos) << e.problem();
}

TEST(MissionConfig, TopLevelNotAMap) {
  TempDir dir("cfg");
  const std::string p = (dir.path() / "list.yaml").string();
  write_text(p, "- 1\n- 2\n");
  const InputError e = load_error(p);
  EXPECT_EQ(e.file(), p);
  EXPECT_EQ(e.element(), "document");
  EXPECT_NE(e.problem().find("map"), std::string::npos) << e.problem();
}

TEST(MissionConfig, MissingFile) {
  TempDir dir("cfg");
  const std::string p = (dir.path() / "does_not_exist.yaml").string();
  expect_names(load_error(p), p, "file", "cannot be opened");
}

// ---- Initial reliabilities R_i^0 (Table 3): one per rotor, in [0, 1] ---------

TEST(MissionConfig, InitialReliabilitiesOfWrongCount) {
  TempDir dir("cfg");
  const std::string p = write_variant(dir, "m.yaml", [](YAML::Node& r) {
    r["reliability"]["initial"] = YAML::Load("[0.83, 0.95, 0.89, 0.97, 0.94, 1.0, 1.0]");
  });
  const MissionConfig m = load_mission(p);  // the count needs the airframe
  const InputError e = expect_input_error([&] { validate_for(m, 8); });
  expect_names(e, p, "reliability.initial", "has 7 entries");
  EXPECT_NE(e.problem().find("8 rotors"), std::string::npos) << e.problem();
}

TEST(MissionConfig, InitialReliabilityOutsideUnitInterval) {
  TempDir dir("cfg");
  for (const char* bad : {"1.2", "-0.1"}) {
    const std::string p = write_variant(dir, "m.yaml", [&](YAML::Node& r) { r["reliability"]["initial"][4] = bad; });
    expect_names(load_error(p), p, "reliability.initial[4]", "must lie in [0, 1]");
  }
  // The end points are valid reliabilities.
  const std::string ok = write_variant(dir, "ok.yaml", [](YAML::Node& r) {
    r["reliability"]["initial"][4] = 0.0;
    r["reliability"]["initial"][5] = 1.0;
  });
  EXPECT_NO_THROW(validate_for(load_mission(ok), 8));
}

// ---- Sampling (Table 3: t_s_o = 5 t_s_i) ---------------------------------------

TEST(MissionConfig, OuterSampleNotAMultipleOfInnerSample) {
  TempDir dir("cfg");
  for (double t_o : {0.12, 0.27, 0.03}) {
    const std::string p = write_variant(dir, "m.yaml", [&](YAML::Node& r) { r["controller"]["outer_sample"] = t_o; });
    expect_names(load_error(p), p, "controller.outer_sample", "multiple of inner_sample");
  }
  const std::string ok = write_variant(dir, "ok.yaml", [](YAML::Node& r) { r["controller"]["outer_sample"] = 0.15; });
  EXPECT_DOUBLE_EQ(load_mission(ok).controller.outer_sample, 0.15);
}

TEST(MissionConfig, IntegrationStepCoarserThanInnerSample) {
  TempDir dir("cfg");
  const std::string p = write_variant(dir, "m.yaml", [](YAML::Node& r) { r["simulation"]["integration_step"] = 0.1; });
  expect_names(load_error(p), p, "simulation.integration_step", "inner_sample");
}

TEST(MissionConfig, OutputSampleNotAMultipleOfInnerSample) {
  TempDir dir("cfg");
  // fly() records every round(output_sample / t_s_i) inner steps: 0.27 s would
  // silently become 0.25 s, 0.01 s would become 0.05 s.
  for (double t_out : {0.27, 0.01}) {
    const std::string p = write_variant(dir, "m.yaml", [&](YAML::Node& r) { r["simulation"]["output_sample"] = t_out; });
    expect_names(load_error(p), p, "simulation.output_sample", "multiple of controller.inner_sample");
  }
}


TEST(MissionConfig, DurationNotAMultipleOfInnerSample) {
  TempDir dir("cfg");
  // fly() flies round(duration / t_s_i) inner steps: 684.02 s would silently
  // end at 684 s (inner sample 0.05 s).
  const std::string p = write_variant(dir, "m.yaml", [](YAML::Node& r) { r["trajectory"]["duration"] = 684.02; });
  expect_names(load_error(p), p, "trajectory.duration", "multiple of controller.inner_sample");
}
TEST(MissionConfig, NegativeDetectionDelay) {
  TempDir dir("cfg");
  const std::string p = write_variant(dir, "m.yaml", [](YAML::Node& r) { r["fdd"]["detection_delay"] = -0.5; });
  expect_names(load_error(p), p, "fdd.detection_delay", "non-negative");
}


// ---- Sensors, plant, FDD and saturation (docs/fault_tolerance.md) --------

TEST(MissionConfig, ReferenceDefaultsAreThePapers) {
  const MissionConfig m = load_mission(kReferenceMission);
  EXPECT_FALSE(m.sensors.enabled);
  EXPECT_EQ(m.plant.motor_dynamics, "none");
  EXPECT_EQ(m.fdd.type, "fixed_delay");
  EXPECT_EQ(m.case_named("B*").saturation, "paper");
}

TEST(MissionConfig, SensorsPlantResidualFddAndSaturationLoad) {
  TempDir dir("cfg");
  const std::string p = write_variant(dir, "m.yaml", [](YAML::Node& r) {
    r["sensors"] = YAML::Load("{type: imu_gnss, seed: 7, estimator: direct, gyroscope: {noise_density: 1e-4}, "
                              "position: {sigma: 0.02}}");
    r["plant"]["motor_dynamics"] = "first_order";
    r["plant"]["max_rotor_acceleration"] = 20000.0;
    r["fdd"] = YAML::Load("{type: residual, false_alarm_rate: 0.01, confirmation_samples: 3, min_loss: 0.2}");
    r["cases"]["P"] = YAML::Load("{policy: A*, saturation: prioritized}");
    r["scenarios"]["faulty"]["cases"].push_back("P");
    r["scenarios"]["faulty"]["fdd"] = YAML::Load("{type: fixed_delay, detection_delay: 0.5}");
    r["scenarios"]["faulty"]["sensors"] = "none";
  });
  const MissionConfig m = load_mission(p);
  EXPECT_TRUE(m.sensors.enabled);
  EXPECT_EQ(m.sensors.seed, 7u);
  EXPECT_EQ(m.sensors.estimator, "direct");
  EXPECT_EQ(m.sensors.parameters.gyroscope.noise_density, 1e-4);
  EXPECT_EQ(m.sensors.parameters.gyroscope.random_walk, sim::adis16448_gyroscope().random_walk);  // default kept
  EXPECT_EQ(m.sensors.parameters.position.sigma, 0.02);
  EXPECT_EQ(m.plant.motor_dynamics, "first_order");
  EXPECT_EQ(m.plant.max_rotor_acceleration, 20000.0);
  EXPECT_EQ(m.fdd.type, "residual");
  EXPECT_EQ(m.fdd.residual.false_alarm_rate, 0.01);
  EXPECT_EQ(m.fdd.residual.confirmation_samples, 3);
  EXPECT_EQ(m.fdd.residual.min_loss, 0.2);
  EXPECT_EQ(m.case_named("P").saturation, "prioritized");
  EXPECT_TRUE(m.case_named("P").redefine_on_bounds);
  const FlightSettings faulty = flight_settings(m, scenario_named(m, "faulty"));
  EXPECT_EQ(faulty.fdd.type, "fixed_delay");
  EXPECT_EQ(faulty.detection_delay, 0.5);
  EXPECT_FALSE(faulty.sensors.enabled);
  EXPECT_EQ(faulty.plant.motor_dynamics, "first_order");  // the mission's
  const FlightSettings fault_free = flight_settings(m, scenario_named(m, "fault_free"));
  EXPECT_EQ(fault_free.fdd.type, "residual");
  EXPECT_TRUE(fault_free.sensors.enabled);
}

TEST(MissionConfig, BadSensorsPlantFddAndSaturation) {
  TempDir dir("cfg");
  struct Case {
    std::function<void(YAML::Node&)> edit;
    std::string key, problem;
  };
  const std::vector<Case> cases = {
      {[](YAML::Node& r) { r["sensors"] = "perfect"; }, "sensors", "'none' or a map"},
      {[](YAML::Node& r) { r["sensors"] = YAML::Load("{type: lidar}"); }, "sensors.type", "unknown sensors type"},
      {[](YAML::Node& r) { r["sensors"] = YAML::Load("{type: imu_gnss, estimator: ekf}"); }, "sensors.estimator",
       "unknown estimator"},
      {[](YAML::Node& r) { r["sensors"] = YAML::Load("{type: imu_gnss, seed: -1}"); }, "sensors.seed", "whole number"},
      {[](YAML::Node& r) { r["sensors"] = YAML::Load("{type: imu_gnss, gyroscope: {noise_density: -1}}"); },
       "sensors.gyroscope.noise_density", "non-negative"},
      {[](YAML::Node& r) { r["sensors"] = YAML::Load("{type: imu_gnss, accelerometer: {bias_correlation_time: 0}}"); },
       "sensors.accelerometer.bias_correlation_time", "positive"},
      {[](YAML::Node& r) { r["sensors"] = YAML::Load("{type: imu_gnss, tilt: {sigma: -0.1}}"); }, "sensors.tilt.sigma",
       "non-negative"},
      {[](YAML::Node& r) { r["sensors"] = YAML::Load("{type: imu_gnss, magnetometer: {}}"); }, "sensors.magnetometer",
       "unknown key"},
      {[](YAML::Node& r) { r["plant"]["motor_dynamics"] = "second_order"; }, "plant.motor_dynamics", "unknown"},
      {[](YAML::Node& r) { r["plant"]["max_rotor_acceleration"] = 1000.0; }, "plant.max_rotor_acceleration",
       "first_order"},
      {[](YAML::Node& r) { r["fdd"]["type"] = "oracle"; }, "fdd.type", "unknown fdd type"},
      {[](YAML::Node& r) { r["fdd"] = YAML::Load("{type: residual, detection_delay: 1}"); }, "fdd.detection_delay",
       "unknown key"},
      {[](YAML::Node& r) { r["fdd"] = YAML::Load("{type: residual, min_loss: 1.5}"); }, "fdd.min_loss", "(0, 1)"},
      {[](YAML::Node& r) { r["fdd"] = YAML::Load("{type: residual, confirmation_samples: 2.5}"); },
       "fdd.confirmation_samples", "whole number"},
      {[](YAML::Node& r) { r["fdd"] = YAML::Load("{type: residual, false_alarm_rate: 1e9}"); }, "fdd",
       "false_alarm_rate"},
      {[](YAML::Node& r) { r["fdd"] = YAML::Load("{type: fixed_delay}"); }, "fdd.detection_delay", "missing"},
      {[](YAML::Node& r) { r["cases"]["B*"]["saturation"] = "soft"; }, "cases.B*.saturation", "unknown saturation"},
      {[](YAML::Node& r) { r["scenarios"]["faulty"]["fdd"] = YAML::Load("{type: residual, warmup_time: -1}"); },
       "scenarios.faulty.fdd.warmup_time", "non-negative"},
  };
  for (std::size_t k = 0; k < cases.size(); ++k) {
    SCOPED_TRACE(cases[k].key);
    const std::string p = write_variant(dir, "m" + std::to_string(k) + ".yaml", cases[k].edit);
    expect_names(load_error(p), p, cases[k].key, cases[k].problem);
  }
}

}  // namespace
}  // namespace hamr::mission::test
