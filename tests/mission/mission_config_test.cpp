// Mission file validation (load_mission / validate_for): the reference file of
// the paper's Section 7 loads with the Table 3 values; every malformed variant
// is rejected with a hamr::InputError naming the file, the key path and the
// problem.

#include <sys/stat.h>

#include <cmath>
#include <functional>
#include <vector>
#include <string>

#include "mission_test_support.hpp"

namespace hamr::mission::test {
namespace {

/// The error names the file, the key path (exactly) and the problem (a
/// fragment), and its one-line message is "FILE: KEY: PROBLEM".
void expect_names(const InputError& e, const std::string& file, const std::string& key, const std::string& problem) {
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

// ---- The reference file (Section 7, Table 3, docs/readings.md) -------------------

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
  // The plant step is finer than the inner sample (docs/readings.md "Printed ambiguities", Sampling).
  EXPECT_LT(m.integration_step, m.controller.inner_sample);

  // Table 3: rotor parameters; initial reliabilities in rotor order 1..8.
  EXPECT_DOUBLE_EQ(m.reliability.beta, 3.0);
  EXPECT_DOUBLE_EQ(m.reliability.gamma, 323.0);
  EXPECT_DOUBLE_EQ(m.reliability.R_th, 0.6);
  EXPECT_DOUBLE_EQ(m.reliability.lambda0, 1.86e-4);
  EXPECT_DOUBLE_EQ(m.reliability.beta_factor, 10.0);  // Section 7.1
  EXPECT_EQ(m.initial_reliability, (std::vector<double>{0.83, 0.95, 0.89, 0.97, 0.94, 1.0, 1.0, 0.72}));
  // The reading of (36) (docs/prognostics.md) and its one calibrated constant.
  EXPECT_EQ(m.reliability.reading, reliability::LoadReading::TimeAverage);
  EXPECT_GT(m.reliability.udot_ref_per_umax, 0.0);

  // Section 7.3: the FDD reports 1 s after the fault; the 3000 m^2 field at 10 m (Section 7.1).
  EXPECT_DOUBLE_EQ(m.detection_delay, 1.0);
  EXPECT_DOUBLE_EQ(m.trajectory.field_length * m.trajectory.field_width, 3000.0);
  EXPECT_DOUBLE_EQ(m.trajectory.altitude, 10.0);

  // Cases of Section 6 / 7.2 (docs/readings.md "Which allocation each case uses").
  ASSERT_EQ(m.cases.size(), 10u);
  auto expect_case = [&](const std::string& name, const std::string& policy, bool alg2, bool redefine) {
    const CaseConfig& c = m.case_named(name);
    EXPECT_EQ(to_string(c.policy), policy) << name;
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
  EXPECT_EQ(m.case_named("FT").saturation, allocation::Desaturation::Prioritized);
  for (const char* paper : {"Nominal", "A", "A*", "B", "B*", "A2", "A*2"})
    EXPECT_EQ(m.case_named(paper).saturation, allocation::Desaturation::Paper)
        << paper;  // the paper's allocation, Table 2
  // FT-INDI = FT with the incremental inner loop (docs/indi.md); every other case the LQR's.
  expect_case("FT-INDI", "B*", false, true);
  EXPECT_EQ(m.case_named("FT-INDI").saturation, allocation::Desaturation::Prioritized);
  EXPECT_EQ(m.case_named("FT-INDI").inner, InnerLoop::Indi);
  EXPECT_EQ(m.controller.inner, InnerLoop::Lqr);
  for (const char* lqr : {"Nominal", "A", "A*", "B", "B*", "A2", "A*2", "FT"})
    EXPECT_FALSE(m.case_named(lqr).inner) << lqr;

  // Scenarios: fault-free, and rotor 1 blocked at 120 s (Section 7.3); the
  // same two with noisy sensors and the residual detector.
  ASSERT_EQ(m.scenarios.size(), 4u);
  const ScenarioConfig& ff = scenario_named(m, "fault_free");
  EXPECT_TRUE(ff.faults.empty());
  EXPECT_EQ(ff.cases, (std::vector<std::string>{"Nominal", "A", "A*", "B", "B*", "Optimal"}));
  const ScenarioConfig& f = scenario_named(m, "faulty");
  ASSERT_EQ(f.faults.size(), 1u);
  EXPECT_EQ(f.faults[0].rotor, 1);
  EXPECT_DOUBLE_EQ(f.faults[0].time, 120.0);
  EXPECT_DOUBLE_EQ(f.faults[0].effectiveness, 0.0);
  EXPECT_EQ(f.cases, (std::vector<std::string>{"Nominal", "A", "A2", "A*2", "B", "B*", "FT", "FT-INDI", "Optimal"}));
  // Beyond the paper: the optimal allocation (docs/optimal_allocation.md).
  EXPECT_EQ(m.case_named("Optimal").policy, allocation::Policy::Optimal);
  EXPECT_EQ(m.case_named("Optimal").weight, 0.4);
  EXPECT_FALSE(f.fdd);  // the mission's: the fixed 1 s delay
  for (const char* name : {"fault_free_detector", "faulty_detector"}) {
    const ScenarioConfig& d = scenario_named(m, name);
    const FlightSettings fs_d = flight_settings(m, d);
    EXPECT_TRUE(fs_d.sensors.enabled) << name;
    EXPECT_EQ(fs_d.fdd.type, FddType::Residual) << name;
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
  EXPECT_DOUBLE_EQ(m.reliability.udot_ref_per_umax, reference_config().reliability.udot_ref_per_umax);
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
  const std::string p = write_variant(
      dir, "m.yaml", [](YAML::Node& r) { r["controller"]["Qin"] = YAML::Load("[1, 2, 3, 4, 5, 6, 7, 8]"); });
  expect_names(load_error(p), p, "controller.Qin", "unknown key");
}

TEST(MissionConfig, UnknownKeyInFault) {
  TempDir dir("cfg");
  const std::string p =
      write_variant(dir, "m.yaml", [](YAML::Node& r) { r["scenarios"]["faulty"]["faults"][0]["when"] = 3; });
  expect_names(load_error(p), p, "scenarios.faulty.faults[0].when", "unknown key");
}

// ---- Wrong types ----------------------------------------------------------

TEST(MissionConfig, StringForNumber) {
  TempDir dir("cfg");
  const std::string p = write_variant(dir, "m.yaml", [](YAML::Node& r) { r["controller"]["inner_sample"] = "fast"; });
  expect_names(load_error(p), p, "controller.inner_sample", "'fast' is not a number");
}

TEST(MissionConfig, MapForList) {
  TempDir dir("cfg");
  const std::string p =
      write_variant(dir, "m.yaml", [](YAML::Node& r) { r["controller"]["Q_in"] = YAML::Load("{z: 100}"); });
  expect_names(load_error(p), p, "controller.Q_in", "must be a list");
}

TEST(MissionConfig, MapForListOfCaseNames) {
  TempDir dir("cfg");
  const std::string p =
      write_variant(dir, "m.yaml", [](YAML::Node& r) { r["scenarios"]["faulty"]["cases"] = YAML::Load("{A: 1}"); });
  expect_names(load_error(p), p, "scenarios.faulty.cases", "must be a list");
}

TEST(MissionConfig, ListForSection) {
  TempDir dir("cfg");
  const std::string p = write_variant(dir, "m.yaml", [](YAML::Node& r) { r["fdd"] = YAML::Load("[1.0]"); });
  expect_names(load_error(p), p, "fdd", "must be a map");
}

TEST(MissionConfig, FractionalRotorNumber) {
  TempDir dir("cfg");
  const std::string p =
      write_variant(dir, "m.yaml", [](YAML::Node& r) { r["scenarios"]["faulty"]["faults"][0]["rotor"] = 1.5; });
  expect_names(load_error(p), p, "scenarios.faulty.faults[0].rotor", "whole number");
}

// ---- Missing required sections and keys -----------------------------------

TEST(MissionConfig, MissingCalibratedConstant) {
  TempDir dir("cfg");
  const std::string p =
      write_variant(dir, "m.yaml", [](YAML::Node& r) { r["reliability"].remove("udot_ref_per_umax"); });
  expect_names(load_error(p), p, "reliability.udot_ref_per_umax", "is missing");
}

// ---- The reading of (36): keys of the other reading are errors ---------------

TEST(MissionConfig, ReadingDefaultsToTimeAverage) {
  TempDir dir("cfg");
  const std::string p = write_variant(dir, "m.yaml", [](YAML::Node& r) { r["reliability"].remove("reading"); });
  EXPECT_EQ(load_mission(p).reliability.reading, reliability::LoadReading::TimeAverage);
}

TEST(MissionConfig, TimeConstantReadingNeedsItsTimeConstants) {
  TempDir dir("cfg");
  const std::string ok = write_variant(dir, "ok.yaml", [](YAML::Node& r) {
    r["reliability"]["reading"] = "time_constant";
    r["reliability"]["tau_u"] = 25293.2;
    r["reliability"]["tau_du"] = 11.4104;
  });
  const MissionConfig m = load_mission(ok);
  EXPECT_EQ(m.reliability.reading, reliability::LoadReading::TimeConstant);
  EXPECT_DOUBLE_EQ(m.reliability.tau_u, 25293.2);
  EXPECT_DOUBLE_EQ(m.reliability.tau_du, 11.4104);
  const std::string missing = write_variant(dir, "missing.yaml", [](YAML::Node& r) {
    r["reliability"]["reading"] = "time_constant";
    r["reliability"]["tau_u"] = 25293.2;
  });
  expect_names(load_error(missing), missing, "reliability.tau_du", "is missing");
}

TEST(MissionConfig, KeysTheReadingDoesNotUseAreErrorsNamingThem) {
  TempDir dir("cfg");
  for (const char* key : {"tau_u", "tau_du"}) {
    const std::string p =
        write_variant(dir, std::string(key) + ".yaml", [&](YAML::Node& r) { r["reliability"][key] = 10.0; });
    expect_names(load_error(p), p, std::string("reliability.") + key, "not used by reading time_average");
  }
}

// The instantaneous readings (docs/prognostics.md, "Both given rows") have the
// one constant c of time_average; the time constants are errors there too.
TEST(MissionConfig, InstantaneousReadingsTakeTheOneConstant) {
  TempDir dir("cfg");
  const std::pair<const char*, reliability::LoadReading> readings[] = {
      {"instantaneous", reliability::LoadReading::Instantaneous},
      {"instantaneous_load", reliability::LoadReading::InstantaneousLoad},
      {"instantaneous_rate", reliability::LoadReading::InstantaneousRate}};
  for (const auto& entry : readings) {
    const char* name = entry.first;  // not a structured binding: lambdas below capture it
    const reliability::LoadReading reading = entry.second;
    const std::string ok =
        write_variant(dir, std::string(name) + ".yaml", [&](YAML::Node& r) { r["reliability"]["reading"] = name; });
    EXPECT_EQ(load_mission(ok).reliability.reading, reading) << name;
    const std::string bad = write_variant(dir, std::string(name) + "_tau.yaml", [&](YAML::Node& r) {
      r["reliability"]["reading"] = name;
      r["reliability"]["tau_u"] = 10.0;
    });
    expect_names(load_error(bad), bad, "reliability.tau_u", std::string("not used by reading ") + name);
  }
}

TEST(MissionConfig, UnknownReading) {
  TempDir dir("cfg");
  const std::string p = write_variant(dir, "m.yaml", [](YAML::Node& r) { r["reliability"]["reading"] = "cumulative"; });
  expect_names(load_error(p), p, "reliability.reading", "unknown load reading 'cumulative'");
}

// ---- Loss of control: the allocation criterion is opt-in, both keys or neither --

TEST(MissionConfig, AllocationCriterionIsOffUnlessBothKeysAreGiven) {
  TempDir dir("cfg");
  EXPECT_FALSE(reference_config().loss_of_control.unallocated);
  const std::string both = write_variant(dir, "both.yaml", [](YAML::Node& r) {
    r["loss_of_control"]["max_unallocated"] = 1.5;
    r["loss_of_control"]["unallocated_duration"] = 0.5;
  });
  const MissionConfig m = load_mission(both);
  ASSERT_TRUE(m.loss_of_control.unallocated);
  EXPECT_DOUBLE_EQ(m.loss_of_control.unallocated->max_norm, 1.5);
  EXPECT_DOUBLE_EQ(m.loss_of_control.unallocated->duration, 0.5);
  const std::string norm =
      write_variant(dir, "norm.yaml", [](YAML::Node& r) { r["loss_of_control"]["max_unallocated"] = 1.0; });
  expect_names(load_error(norm), norm, "loss_of_control.max_unallocated", "unallocated_duration is missing");
  const std::string dur =
      write_variant(dir, "dur.yaml", [](YAML::Node& r) { r["loss_of_control"]["unallocated_duration"] = 2.0; });
  expect_names(load_error(dur), dur, "loss_of_control.unallocated_duration", "max_unallocated is missing");
  const std::string neg = write_variant(dir, "neg.yaml", [](YAML::Node& r) {
    r["loss_of_control"]["max_unallocated"] = -1.0;
    r["loss_of_control"]["unallocated_duration"] = 2.0;
  });
  expect_names(load_error(neg), neg, "loss_of_control.max_unallocated", "");
}

// ---- The corners of the path: keys the chosen corners do not use are errors --

TEST(MissionConfig, CornersAndTheirKeys) {
  TempDir dir("cfg");
  EXPECT_EQ(reference_config().trajectory.corners, LawnmowerCorners::Smooth);
  const std::string ramp = write_variant(dir, "ramp.yaml", [](YAML::Node& r) {
    r["trajectory"]["corners"] = "ramp";
    r["trajectory"]["corner_time"] = 0.005;
  });
  const MissionConfig m = load_mission(ramp);
  EXPECT_EQ(m.trajectory.corners, LawnmowerCorners::Ramp);
  EXPECT_EQ(m.trajectory.corner_yaw, CornerYaw::Turn);
  EXPECT_DOUBLE_EQ(m.trajectory.corner_time, 0.005);
  const std::string yaw_step = write_variant(dir, "yaw_step.yaml", [](YAML::Node& r) {
    r["trajectory"]["corners"] = "step";
    r["trajectory"]["corner_yaw"] = "step";
    r["trajectory"].remove("yaw_rate");
  });
  EXPECT_EQ(load_mission(yaw_step).trajectory.corner_yaw, CornerYaw::Step);

  const auto expect_error = [&](const std::string& name, const std::function<void(YAML::Node&)>& edit,
                                const std::string& key, const std::string& problem) {
    SCOPED_TRACE(name);
    const std::string p = write_variant(dir, name + ".yaml", edit);
    expect_names(load_error(p), p, key, problem);
  };
  expect_error(
      "unknown", [](YAML::Node& r) { r["trajectory"]["corners"] = "round"; }, "trajectory.corners",
      "unknown corners 'round'");
  expect_error(
      "time_without_ramp", [](YAML::Node& r) { r["trajectory"]["corner_time"] = 0.005; }, "trajectory.corner_time",
      "ramp only");
  expect_error(
      "ramp_without_time", [](YAML::Node& r) { r["trajectory"]["corners"] = "ramp"; }, "trajectory.corner_time",
      "is missing");
  expect_error(
      "ramp_too_long",
      [](YAML::Node& r) {
        r["trajectory"]["corners"] = "ramp";
        r["trajectory"]["corner_time"] = 0.05;
      },
      "trajectory.corner_time", "shorter than controller.inner_sample");
  expect_error(
      "yaw_with_smooth", [](YAML::Node& r) { r["trajectory"]["corner_yaw"] = "turn"; }, "trajectory.corner_yaw",
      "step | ramp only");
  expect_error(
      "yaw_rate_with_yaw_step",
      [](YAML::Node& r) {
        r["trajectory"]["corners"] = "step";
        r["trajectory"]["corner_yaw"] = "step";
      },
      "trajectory.yaw_rate", "not used by corner_yaw: step");
  expect_error(
      "unknown_yaw",
      [](YAML::Node& r) {
        r["trajectory"]["corners"] = "step";
        r["trajectory"]["corner_yaw"] = "spin";
      },
      "trajectory.corner_yaw", "unknown corner_yaw 'spin'");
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
  expect_names(load_error(p), p, "gravity", "'.nan' is not a finite number");
}

TEST(MissionConfig, InfinityInList) {
  TempDir dir("cfg");
  const std::string p = write_variant(dir, "m.yaml", [](YAML::Node& r) { r["controller"]["Q_in"][3] = ".inf"; });
  expect_names(load_error(p), p, "controller.Q_in[3]", "'.inf' is not a finite number");
}

TEST(MissionConfig, NegativeInfinityFaultTime) {
  TempDir dir("cfg");
  const std::string p =
      write_variant(dir, "m.yaml", [](YAML::Node& r) { r["scenarios"]["faulty"]["faults"][0]["time"] = "-.inf"; });
  expect_names(load_error(p), p, "scenarios.faulty.faults[0].time", "'-.inf' is not a finite number");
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
  const std::string p =
      write_variant(dir, "m.yaml", [](YAML::Node& r) { r["controller"]["R_o"] = YAML::Load("[1, 1, 1]"); });
  expect_names(load_error(p), p, "controller.R_o", "must have 2 entries");
}

// ---- Fault times inside the mission [0, t_f) ------------------------------

TEST(MissionConfig, NegativeFaultTime) {
  TempDir dir("cfg");
  const std::string p =
      write_variant(dir, "m.yaml", [](YAML::Node& r) { r["scenarios"]["faulty"]["faults"][0]["time"] = -1.0; });
  expect_names(load_error(p), p, "scenarios.faulty.faults[0].time", "inside the mission");
}

TEST(MissionConfig, FaultTimeAtOrAfterMissionEnd) {
  TempDir dir("cfg");
  // t_f = 684 s (Table 3): 684 is outside [0, t_f), 1000 too; 683.5 is inside.
  for (double t : {684.0, 1000.0}) {
    const std::string p =
        write_variant(dir, "m.yaml", [&](YAML::Node& r) { r["scenarios"]["faulty"]["faults"][0]["time"] = t; });
    expect_names(load_error(p), p, "scenarios.faulty.faults[0].time", "inside the mission");
  }
  const std::string ok =
      write_variant(dir, "ok.yaml", [](YAML::Node& r) { r["scenarios"]["faulty"]["faults"][0]["time"] = 683.5; });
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
    const std::string p = write_variant(
        dir, "m.yaml", [&](YAML::Node& r) { r["scenarios"]["faulty"]["faults"][0]["effectiveness"] = xi; });
    expect_names(load_error(p), p, "scenarios.faulty.faults[0].effectiveness", "[0, 1)");
  }
  const std::string ok = write_variant(
      dir, "ok.yaml", [](YAML::Node& r) { r["scenarios"]["faulty"]["faults"][0]["effectiveness"] = 0.5; });
  EXPECT_DOUBLE_EQ(load_mission(ok).scenarios[1].faults[0].effectiveness, 0.5);
}

// ---- Rotor numbers (1-based; the octorotor has rotors 1..8) ------------------

TEST(MissionConfig, FaultOnRotorNineOfTheOctorotor) {
  TempDir dir("cfg");
  const std::string p =
      write_variant(dir, "m.yaml", [](YAML::Node& r) { r["scenarios"]["faulty"]["faults"][0]["rotor"] = 9; });
  const MissionConfig m = load_mission(p);  // the rotor count is not known yet
  const InputError e = expect_input_error([&] { validate_for(m, reference_airframe().rotor_count()); });
  expect_names(e, p, "scenarios.faulty.faults[0].rotor", "rotor 9 does not exist");
  EXPECT_NE(e.problem().find("8 rotors"), std::string::npos) << e.problem();
  // Rotor 8 exists.
  const std::string ok =
      write_variant(dir, "ok.yaml", [](YAML::Node& r) { r["scenarios"]["faulty"]["faults"][0]["rotor"] = 8; });
  EXPECT_NO_THROW(validate_for(load_mission(ok), 8));
}

TEST(MissionConfig, FaultOnRotorZero) {
  TempDir dir("cfg");
  const std::string p =
      write_variant(dir, "m.yaml", [](YAML::Node& r) { r["scenarios"]["faulty"]["faults"][0]["rotor"] = 0; });
  expect_names(load_error(p), p, "scenarios.faulty.faults[0].rotor", "must lie in [1, 31], got 0");
}

// ---- Cases and policies ------------------------------------------------------

TEST(MissionConfig, ScenarioNamesUnknownCase) {
  TempDir dir("cfg");
  const std::string p =
      write_variant(dir, "m.yaml", [](YAML::Node& r) { r["scenarios"]["faulty"]["cases"].push_back("C2"); });
  expect_names(load_error(p), p, "scenarios.faulty.cases[9]", "no case named 'C2'");
}

TEST(MissionConfig, UnknownInnerLoop) {
  TempDir dir("cfg");
  const std::string p = write_variant(dir, "m.yaml", [](YAML::Node& r) { r["cases"]["FT-INDI"]["inner"] = "pid"; });
  expect_names(load_error(p), p, "cases.FT-INDI.inner", "'pid'");
  const std::string q = write_variant(dir, "n.yaml", [](YAML::Node& r) { r["controller"]["inner"] = "ndi"; });
  expect_names(load_error(q), q, "controller.inner", "'ndi'");
}

// The INDI filter's cutoff lies below the inner sample's Nyquist frequency (10 Hz at 0.05 s).
TEST(MissionConfig, IndiCutoffBelowNyquist) {
  TempDir dir("cfg");
  const std::string p = write_variant(dir, "m.yaml", [](YAML::Node& r) { r["controller"]["indi_cutoff"] = 10.0; });
  expect_names(load_error(p), p, "controller.indi_cutoff", "Nyquist");
  const std::string q = write_variant(dir, "n.yaml", [](YAML::Node& r) { r["controller"]["indi_cutoff"] = 0.0; });
  expect_names(load_error(q), q, "controller.indi_cutoff", "must lie in");
  const std::string ok = write_variant(dir, "o.yaml", [](YAML::Node& r) {
    r["controller"]["indi_cutoff"] = 9.5;
    r["controller"]["inner"] = "indi";
  });
  const MissionConfig m = load_mission(ok);
  EXPECT_DOUBLE_EQ(m.controller.indi_cutoff, 9.5);
  EXPECT_EQ(m.controller.inner, InnerLoop::Indi);
}

TEST(MissionConfig, UnknownPolicy) {
  TempDir dir("cfg");
  const std::string p = write_variant(dir, "m.yaml", [](YAML::Node& r) { r["cases"]["A"]["policy"] = "C"; });
  const InputError e = load_error(p);
  expect_names(e, p, "cases.A.policy", "unknown policy 'C'");
}

TEST(MissionConfig, NonBooleanAlgorithm2) {
  TempDir dir("cfg");
  const std::string p =
      write_variant(dir, "m.yaml", [](YAML::Node& r) { r["cases"]["A2"]["algorithm2"] = "sometimes"; });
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
    const std::string p =
        write_variant(dir, "m.yaml", [&](YAML::Node& r) { r["simulation"]["output_sample"] = t_out; });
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
  expect_names(load_error(p), p, "fdd.detection_delay", "must lie in [0, 86400] s, got -0.5");
}

// ---- Hostile inputs: the YAML rules of yaml_reader.hpp ------------------------

/// The reference mission file's text with the airframe path made absolute,
/// edited by replacing `from` (which must occur) with `to`, written as dir/name.
std::string write_text_variant(const TempDir& dir, const std::string& name, const std::string& from,
                               const std::string& to) {
  std::string text = read_text(kReferenceMission);
  text.replace(text.find("../../airframes/"), 16, HAMR_SOURCE_DIR "/airframes/");
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  const std::string p = (dir.path() / name).string();
  write_text(p, text);
  return p;
}

// `gravity: "9.81"` is a string: yaml-cpp would convert it silently.
TEST(MissionConfig, QuotedNumberIsAString) {
  TempDir dir("cfg");
  const std::string p = write_text_variant(dir, "m.yaml", "gravity: 9.81", "gravity: \"9.81\"");
  expect_names(load_error(p), p, "gravity", "must be a number, got the quoted string '9.81'");
  const std::string q = write_text_variant(dir, "q.yaml", "inner_sample: 0.05", "inner_sample: '0.05'");
  expect_names(load_error(q), q, "controller.inner_sample", "must be a number, got the quoted string '0.05'");
  const std::string t = write_text_variant(dir, "t.yaml", "gravity: 9.81", "gravity: !!str 9.81");
  expect_names(load_error(t), t, "gravity", "must be a number, got a value tagged");
}

// Numbers in the strict syntax of hamr/core/number.hpp, not yaml-cpp's.
TEST(MissionConfig, NumbersInTheStrictSyntax) {
  TempDir dir("cfg");
  const std::pair<std::string, std::string> cases[] = {{"0x10", "'0x10' is not a number"},
                                                       {"9.81abc", "'9.81abc' is not a number"},
                                                       {"1_000", "'1_000' is not a number"},
                                                       {"1e999", "'1e999' is not a finite number"},
                                                       {"1e-400", "'1e-400' is too small"}};
  for (const auto& [text, problem] : cases) {
    SCOPED_TRACE(text);
    const std::string p = write_text_variant(dir, "m.yaml", "gravity: 9.81", "gravity: " + text);
    expect_names(load_error(p), p, "gravity", problem);
  }
  // A 309-digit literal is abbreviated, and out of range.
  const std::string big = write_text_variant(dir, "big.yaml", "gravity: 9.81", "gravity: 1" + std::string(308, '0'));
  const InputError e = load_error(big);
  expect_names(e, big, "gravity", "must lie in [0.01, 1000] m/s^2, got 1e+308");
  EXPECT_LT(std::string(e.what()).size(), 200u) << e.what();
}

// yaml-cpp keeps the first of two equal keys silently; hamr names both lines.
TEST(MissionConfig, DuplicateKeysNameBothLines) {
  TempDir dir("cfg");
  const std::string p = write_text_variant(dir, "m.yaml", "gravity: 9.81", "gravity: 9.81\ngravity: 1.62");
  expect_names(load_error(p), p, "gravity", "is given twice, on lines 7 and 8");
  const std::string q =
      write_text_variant(dir, "q.yaml", "  R_in: [1, 1, 1, 1]\n", "  R_in: [1, 1, 1, 1]\n  R_in: [2, 2, 2, 2]\n");
  expect_names(load_error(q), q, "controller.R_in", "is given twice, on lines 17 and 18");
  const std::string f = write_text_variant(dir, "f.yaml", "{rotor: 1, time: 120", "{rotor: 1, rotor: 2, time: 120");
  expect_names(load_error(f), f, "scenarios.faulty.faults[0].rotor", "is given twice");
}

TEST(MissionConfig, AliasesAreRefused) {
  TempDir dir("cfg");
  const std::string p =
      write_text_variant(dir, "m.yaml", "  R_in: [1, 1, 1, 1]", "  R_in: &w [1, 1, 1, 1]\n  R_o_: *w");
  expect_names(load_error(p), p, "controller.R_o_", "aliases (*name) are not supported");
}

TEST(MissionConfig, OneDocumentOnly) {
  TempDir dir("cfg");
  const std::string p = write_text_variant(dir, "m.yaml", "gravity: 9.81", "gravity: 9.81\n---\ngravity: 1.62");
  const InputError e = load_error(p);
  EXPECT_EQ(e.element(), "line 8");
  EXPECT_NE(e.problem().find("a second YAML document"), std::string::npos) << e.problem();
}

TEST(MissionConfig, NestingAndKeyLengthAreBounded) {
  TempDir dir("cfg");
  const std::string deep = write_text_variant(dir, "d.yaml", "gravity: 9.81",
                                              "gravity: 9.81\nx: " + std::string(40, '[') + std::string(40, ']'));
  const InputError e = load_error(deep);
  EXPECT_EQ(e.element().rfind("x", 0), 0u) << e.element();
  EXPECT_NE(e.problem().find("deeper than 32 levels"), std::string::npos) << e.problem();
  const std::string key =
      write_text_variant(dir, "k.yaml", "gravity: 9.81", "gravity: 9.81\n" + std::string(300, 'k') + ": 1");
  const InputError k = load_error(key);
  EXPECT_EQ(k.element(), "line 8");
  EXPECT_NE(k.problem().find("(300 characters) on line 8 is longer than 200 characters"), std::string::npos)
      << k.problem();
}

TEST(MissionConfig, BooleansAreTrueOrFalse) {
  TempDir dir("cfg");
  for (const char* v : {"yes", "on", "1", "\"true\""}) {
    SCOPED_TRACE(v);
    const std::string p = write_text_variant(dir, "m.yaml", "algorithm2: true}", std::string("algorithm2: ") + v + "}");
    expect_names(load_error(p), p, "cases.A2.algorithm2", "must be true or false");
  }
}

// The loader reads the file through hamr::read_input_file: regular files only.
TEST(MissionConfig, NotARegularFile) {
  TempDir dir("cfg");
  expect_names(load_error(dir.path().string()), dir.path().string(), "file", "is a directory, not a regular file");
  expect_names(load_error("/dev/zero"), "/dev/zero", "file", "is a character device, not a regular file");
  const std::string fifo = (dir.path() / "fifo.yaml").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  expect_names(load_error(fifo), fifo, "file", "is a FIFO (named pipe), not a regular file");
  const std::string big = (dir.path() / "big.yaml").string();
  write_text(big, "gravity: 9.81\n# " + std::string(1 << 20, 'x') + "\n");
  expect_names(load_error(big), big, "file", "is larger than the limit of 1048576 bytes for a YAML file");
}

// ---- Hostile inputs: plausibility limits and work limits (input_limits.hpp) ----

// Finite but huge: rejected at load naming the key, never reaching the
// Riccati equation (Q_in 1e308 gave "solve_dare: ... non-finite").
TEST(MissionConfig, HugeWeightsAndTimesAreRejected) {
  TempDir dir("cfg");
  struct Case {
    std::function<void(YAML::Node&)> edit;
    std::string key, problem;
  };
  const std::vector<Case> cases = {
      {[](YAML::Node& r) { r["controller"]["Q_in"][0] = 1e308; }, "controller.Q_in[0]",
       "must lie in [0, 1e+09], got 1e+308"},
      {[](YAML::Node& r) { r["controller"]["R_in"][1] = 0.0; }, "controller.R_in[1]",
       "must lie in [1e-09, 1e+09], got 0"},
      {[](YAML::Node& r) { r["trajectory"]["duration"] = 1e7; }, "trajectory.duration",
       "must lie in [0.001, 86400] s, got 1e+07"},
      {[](YAML::Node& r) { r["trajectory"]["altitude"] = 1e200; }, "trajectory.altitude",
       "must lie in [0.001, 1e+06] m"},
      {[](YAML::Node& r) {
         r["reliability"]["reading"] = "time_constant";
         r["reliability"]["tau_u"] = 1e-300;
         r["reliability"]["tau_du"] = 10.0;
       },
       "reliability.tau_u", "must lie in [1e-09, 1e+09]"},
      {[](YAML::Node& r) { r["reliability"]["udot_ref_per_umax"] = 1e-300; }, "reliability.udot_ref_per_umax",
       "must lie in [1e-09, 1e+09]"},
      {[](YAML::Node& r) { r["gravity"] = 1e6; }, "gravity", "must lie in [0.01, 1000] m/s^2, got 1e+06"},
      {[](YAML::Node& r) { r["simulation"]["integration_step"] = 1e-9; }, "simulation.integration_step",
       "must lie in [1e-06, 3600] s, got 1e-09"},
  };
  int k = 0;
  for (const Case& c : cases) {
    SCOPED_TRACE(c.key);
    const std::string p = write_variant(dir, std::string("m") + std::to_string(k++) + ".yaml", c.edit);
    expect_names(load_error(p), p, c.key, c.problem);
  }
}

// limits::kMaxPlantSteps: 684 s at a 2e-6 s step would be 3.4e8 RK4 steps per run.
TEST(MissionConfig, TooManyPlantStepsNameBothKeys) {
  TempDir dir("cfg");
  const std::string p = write_variant(dir, "m.yaml", [](YAML::Node& r) { r["simulation"]["integration_step"] = 2e-6; });
  expect_names(load_error(p), p, "simulation.integration_step",
               "trajectory.duration 684 s / integration_step 2e-06 s = 342000000 plant steps per run, more than the "
               "limit 1e+08");
  // 1e-5 s gives 6.84e7 steps: within the limit.
  const std::string ok =
      write_variant(dir, "ok.yaml", [](YAML::Node& r) { r["simulation"]["integration_step"] = 1e-5; });
  EXPECT_EQ(load_mission(ok).integration_step, 1e-5);
}

// limits::kMaxRecordedSamples, over all runs of `hamr mission`: a day at a
// 0.05 s output sample is 1.7e6 samples per run, the reference's 19 runs 3.3e7.
TEST(MissionConfig, TooManyRecordedSamples) {
  TempDir dir("cfg");
  const std::string p = write_variant(dir, "m.yaml", [](YAML::Node& r) {
    r["trajectory"]["duration"] = 86400;
    r["simulation"]["output_sample"] = 0.05;
  });
  expect_names(load_error(p), p, "simulation.output_sample",
               "19 runs record 32832019 samples together, more than the limit 4e+06");
}

// limits::kMaxMissionRuns: 1000 runs of `hamr mission`.
TEST(MissionConfig, TooManyRuns) {
  TempDir dir("cfg");
  const std::string p = write_variant(dir, "m.yaml", [](YAML::Node& r) {
    for (int k = 0; k < 200; ++k) {
      std::string name = "s";
      name += std::to_string(k);
      r["scenarios"][name]["cases"] = YAML::Load("[Nominal, A, B, A*, B*]");
    }
  });
  expect_names(load_error(p), p, "scenarios",
               "name 1019 runs (cases of all scenarios together), more than the limit 1000");
}

// A controller design that fails (within the weights' limits, Q/R = 1e18 makes
// the Riccati residual check fail) is bad input naming the mission file and
// `controller`, before any flight.
TEST(MissionConfig, ControllerSynthesisFailureNamesTheController) {
  TempDir dir("cfg");
  const std::string p = write_variant(dir, "m.yaml", [](YAML::Node& r) {
    r["controller"]["Q_in"] = YAML::Load("[1e9, 1e9, 1e9, 1e9, 1e9, 1e9, 1e9, 1e9]");
    r["controller"]["R_in"] = YAML::Load("[1e-9, 1e-9, 1e-9, 1e-9]");
  });
  const MissionConfig m = load_mission(p);
  const InputError e = expect_input_error([&] { (void)make_mission_model(m, reference_airframe()); });
  expect_names(e, p, "controller", "no cascade LQR for airframe 'octo_ppnnppnn'");
  EXPECT_NE(e.problem().find("CascadeController inner loop: solve_dare:"), std::string::npos) << e.problem();
  EXPECT_NO_THROW((void)make_mission_model(reference_config(), reference_airframe()));
}

// The time series of all runs are held in memory until the reports are
// written: within the sample limits, a day's mission sampled every 50 ms
// (2 runs, 3.5 million samples) fits for 8 rotors (688 bytes a sample) and
// is refused for 31 (1.4 kB a sample), naming simulation.output_sample.
TEST(MissionConfig, TimeSeriesBeyondTheMemoryBudgetAreRefused) {
  TempDir dir("cfg");
  const auto day = [&](int rotors) {
    return write_variant(dir, "day" + std::to_string(rotors) + ".yaml", [&](YAML::Node& r) {
      r["trajectory"]["duration"] = 86400;
      r["simulation"]["output_sample"] = 0.05;
      r["reliability"]["initial"] = std::vector<double>(static_cast<std::size_t>(rotors), 0.9);
      r["scenarios"] = YAML::Load("{s: {faults: [], cases: [Nominal, B]}}");
    });
  };
  EXPECT_NO_THROW(validate_for(load_mission(day(8)), 8));
  const std::string p = day(31);
  const MissionConfig m = load_mission(p);
  const InputError e = expect_input_error([&] { validate_for(m, 31); });
  expect_names(e, p, "simulation.output_sample",
               "2 runs record 3456002 samples of 31 rotors, about 4.92 GB of memory (" +
                   std::to_string(sample_memory(31)) + " bytes per sample), more than the limit of 4 GiB");
  EXPECT_EQ(sample_memory(31), 1424u) << "the documented figure";
}

// A sensor channel with a near-zero noise and no random walk leaves the
// estimator's Riccati equation undetectable: bad input naming the mission
// file and the sensors key (top level or scenario), when the file is read.
TEST(MissionConfig, SensorNoisesWithoutAKalmanFilterNameTheSensorsKey) {
  TempDir dir("cfg");
  for (const char* noisy : {"{type: imu_gnss, gyroscope: {noise_density: 1e-12, random_walk: 0}}",
                            "{type: imu_gnss, accelerometer: {noise_density: 1e-12, random_walk: 0}}"}) {
    SCOPED_TRACE(noisy);
    const std::string top = write_variant(dir, "m.yaml", [&](YAML::Node& r) { r["sensors"] = YAML::Load(noisy); });
    InputError e = expect_input_error([&] { (void)load_mission(top); });
    expect_names(e, top, "sensors", "no steady-state Kalman filter for these sensor noises (solve_dare: ");
    EXPECT_NE(e.problem().find("or use estimator: direct"), std::string::npos) << e.problem();
    const std::string scenario = write_variant(
        dir, "s.yaml", [&](YAML::Node& r) { r["scenarios"]["fault_free"]["sensors"] = YAML::Load(noisy); });
    e = expect_input_error([&] { (void)load_mission(scenario); });
    expect_names(e, scenario, "scenarios.fault_free.sensors", "no steady-state Kalman filter");
  }
  // The direct estimator has no filter to design; tiny but designable noises load.
  const std::string direct = write_variant(dir, "d.yaml", [](YAML::Node& r) {
    r["sensors"] = YAML::Load("{type: imu_gnss, estimator: direct, gyroscope: {noise_density: 1e-12, random_walk: 0}}");
  });
  EXPECT_NO_THROW((void)load_mission(direct));
  const std::string tiny = write_variant(dir, "t.yaml", [](YAML::Node& r) {
    r["sensors"] = YAML::Load("{type: imu_gnss, gyroscope: {noise_density: 1e-12}, position: {sigma: 1e-12}}");
  });
  EXPECT_NO_THROW((void)load_mission(tiny));
}

// ---- Sensors, plant, FDD and saturation (docs/fault_tolerance.md) --------

TEST(MissionConfig, ReferenceDefaultsAreThePapers) {
  const MissionConfig m = load_mission(kReferenceMission);
  EXPECT_FALSE(m.sensors.enabled);
  EXPECT_EQ(m.plant.motor_dynamics, config::MotorDynamics::None);
  EXPECT_EQ(m.fdd.type, FddType::FixedDelay);
  EXPECT_EQ(m.case_named("B*").saturation, allocation::Desaturation::Paper);
}

TEST(MissionConfig, SensorsPlantResidualFddAndSaturationLoad) {
  TempDir dir("cfg");
  const std::string p = write_variant(dir, "m.yaml", [](YAML::Node& r) {
    r["sensors"] = YAML::Load(
        "{type: imu_gnss, seed: 7, estimator: direct, gyroscope: {noise_density: 1e-4}, "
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
  EXPECT_EQ(m.sensors.estimator, config::Estimator::Direct);
  EXPECT_EQ(m.sensors.parameters.gyroscope.noise_density, 1e-4);
  EXPECT_EQ(m.sensors.parameters.gyroscope.random_walk, sim::adis16448_gyroscope().random_walk);  // default kept
  EXPECT_EQ(m.sensors.parameters.position.sigma, 0.02);
  EXPECT_EQ(m.plant.motor_dynamics, config::MotorDynamics::FirstOrder);
  EXPECT_EQ(m.plant.max_rotor_acceleration, 20000.0);
  EXPECT_EQ(m.fdd.type, config::FddType::Residual);
  EXPECT_EQ(m.fdd.residual.false_alarm_rate, 0.01);
  EXPECT_EQ(m.fdd.residual.confirmation_samples, 3);
  EXPECT_EQ(m.fdd.residual.min_loss, 0.2);
  EXPECT_EQ(m.case_named("P").saturation, allocation::Desaturation::Prioritized);
  EXPECT_TRUE(m.case_named("P").redefine_on_bounds);
  const FlightSettings faulty = flight_settings(m, scenario_named(m, "faulty"));
  EXPECT_EQ(faulty.fdd.type, config::FddType::FixedDelay);
  EXPECT_EQ(faulty.detection_delay, 0.5);
  EXPECT_FALSE(faulty.sensors.enabled);
  EXPECT_EQ(faulty.plant.motor_dynamics, config::MotorDynamics::FirstOrder);  // the mission's
  const FlightSettings fault_free = flight_settings(m, scenario_named(m, "fault_free"));
  EXPECT_EQ(fault_free.fdd.type, config::FddType::Residual);
  EXPECT_TRUE(fault_free.sensors.enabled);
}

TEST(MissionConfig, RpmFddAndFaultKindLoad) {
  TempDir dir("cfg");
  const std::string p = write_variant(dir, "m.yaml", [](YAML::Node& r) {
    r["fdd"] =
        YAML::Load("{type: rpm, false_alarm_rate: 0.01, confirmation_samples: 3, revision_time: 0.2, min_speed: 0.2}");
    r["scenarios"]["faulty"]["faults"][0]["kind"] = "propeller";
  });
  const MissionConfig m = load_mission(p);
  EXPECT_EQ(m.fdd.type, FddType::Rpm);
  EXPECT_EQ(m.fdd.rpm.false_alarm_rate, 0.01);
  EXPECT_EQ(m.fdd.rpm.confirmation_samples, 3);
  EXPECT_EQ(m.fdd.rpm.revision_time, 0.2);
  EXPECT_EQ(m.fdd.rpm.min_speed, 0.2);
  const ScenarioConfig& faulty = scenario_named(m, "faulty");
  ASSERT_FALSE(faulty.faults.empty());
  EXPECT_EQ(faulty.faults[0].kind, sim::FaultKind::Propeller);
  for (std::size_t k = 1; k < faulty.faults.size(); ++k) EXPECT_EQ(faulty.faults[k].kind, sim::FaultKind::Motor);
  const MissionConfig reference = load_mission(write_variant(dir, "r.yaml", [](YAML::Node&) {}));
  for (const FaultConfig& f : scenario_named(reference, "faulty").faults) EXPECT_EQ(f.kind, sim::FaultKind::Motor);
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
      {[](YAML::Node& r) { r["sensors"] = YAML::Load("{type: imu_gnss, seed: -1}"); }, "sensors.seed",
       "must lie in [0, 1000000000]"},
      {[](YAML::Node& r) { r["sensors"] = YAML::Load("{type: imu_gnss, gyroscope: {noise_density: -1}}"); },
       "sensors.gyroscope.noise_density", "non-negative"},
      {[](YAML::Node& r) { r["sensors"] = YAML::Load("{type: imu_gnss, accelerometer: {bias_correlation_time: 0}}"); },
       "sensors.accelerometer.bias_correlation_time", "must lie in [1e-09, 1e+09]"},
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
      {[](YAML::Node& r) { r["fdd"] = YAML::Load("{type: rpm, min_speed: 1.5}"); }, "fdd.min_speed", "(0, 1)"},
      {[](YAML::Node& r) { r["fdd"] = YAML::Load("{type: rpm, confirmation_samples: 0}"); }, "fdd.confirmation_samples",
       "[1, 100]"},
      {[](YAML::Node& r) { r["fdd"] = YAML::Load("{type: rpm, min_loss: 0.1}"); }, "fdd.min_loss", "unknown key"},
      {[](YAML::Node& r) { r["fdd"] = YAML::Load("{type: rpm, false_alarm_rate: 1e9}"); }, "fdd", "false_alarm_rate"},
      {[](YAML::Node& r) { r["scenarios"]["faulty"]["faults"][0]["kind"] = "blade"; },
       "scenarios.faulty.faults[0].kind", "unknown fault kind 'blade' (known: motor, propeller)"},
      {[](YAML::Node& r) { r["cases"]["B*"]["saturation"] = "soft"; }, "cases.B*.saturation", "unknown saturation"},
      {[](YAML::Node& r) { r["scenarios"]["faulty"]["fdd"] = YAML::Load("{type: residual, warmup_time: -1}"); },
       "scenarios.faulty.fdd.warmup_time", "non-negative"},
  };
  for (std::size_t k = 0; k < cases.size(); ++k) {
    SCOPED_TRACE(cases[k].key);
    const std::string p = write_variant(dir, std::string("m") + std::to_string(k) + ".yaml", cases[k].edit);
    expect_names(load_error(p), p, cases[k].key, cases[k].problem);
  }
}

}  // namespace
}  // namespace hamr::mission::test
