// A hamr run written as a PX4 ULog (hamr mission --ulog) and assessed again
// (hamr assess): the log holds what the docs say, and the assessment of a
// run's own log gives that run's R_S(t_f), also resampled to PX4's default
// logging rate and with white noise on the logged thrusts.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>

#include "assess_test_support.hpp"
#include "hamr/assess/log_assessment.hpp"
#include "hamr/autopilot/px4_parameters.hpp"
#include "hamr/autopilot/qgc_parameter_file.hpp"

namespace hamr::assess {
namespace {

using test::flown_short_mission;

/// The assessment of a run's log, as `hamr assess LOG --mission M --initial R0` makes it.
LogAssessment assess_run_log(const std::string& bytes, std::optional<double> resample = std::nullopt) {
  const test::FlownMission& f = flown_short_mission();
  const hamr::test::TempDir dir("assess-log");
  const std::filesystem::path file = dir.path() / "run.ulg";
  hamr::test::write_text(file, bytes);
  AssessOptions o;
  o.initial = f.config.initial_reliability;
  o.resample_hz = resample;
  return assess_log(
      file.string(), [](const flightlog::FlightLog& log) { return autopilot::log_airframe(log, std::nullopt); },
      {f.file, f.config.reliability}, {}, o);
}

double relative(double got, double want) { return std::abs(got - want) / want; }

TEST(MissionUlog, HoldsTheRunInPx4Topics) {
  const test::FlownMission& f = flown_short_mission();
  ASSERT_EQ(f.runs.size(), 4u);
  for (std::size_t k = 0; k < f.runs.size(); ++k) {
    const mission::RunResult& r = f.runs[k];
    SCOPED_TRACE(r.scenario + " " + r.case_name);
    const flightlog::FlightLog log = flightlog::read_ulog(f.logs[k], "run.ulg", {.allow_cut_end = false});
    std::set<std::string> topics;
    for (const auto& t : log.topics()) topics.insert(t.name);
    EXPECT_EQ(topics, (std::set<std::string>{"actuator_armed", "vehicle_land_detected", "actuator_motors",
                                             "vehicle_local_position", "vehicle_attitude", "failure_detector_status",
                                             "hamr_fault_status", "hamr_reliability"}));
    // Every inner sample: 120 s / 0.05 s.
    const std::size_t steps = 2400;
    const flightlog::Topic& motors = log.topic("actuator_motors");
    EXPECT_EQ(motors.size(), steps);
    EXPECT_EQ(log.topic("vehicle_local_position").size(), steps);
    EXPECT_EQ(log.topic("vehicle_attitude").size(), steps);
    EXPECT_EQ(log.topic("hamr_reliability").size(), r.samples.size());
    EXPECT_EQ(motors.timestamps().front(), 50'000u);
    EXPECT_EQ(motors.timestamps().back(), 120'000'000u);
    // control[i] = u_i / u_max,i at the inner sample; the recorded samples (every 0.25 s) are among them.
    const std::vector<double> c7 = motors.column("control[7]");
    const mission::Sample& s = r.samples[40];  // t = 10 s = inner sample 200
    ASSERT_DOUBLE_EQ(s.t, 10.0);
    EXPECT_NEAR(c7[199] * f.airframe.airframe.rotors[7].u_max, s.u(7), 1e-5 * s.u(7));
    for (const double v : motors.column("control[8]")) EXPECT_TRUE(std::isnan(v));
    // NED position and FRD attitude of hamr's x, y, z up world at that sample.
    const flightlog::Topic& pos = log.topic("vehicle_local_position");
    EXPECT_NEAR(pos.column("x")[199], s.x(0), 1e-4);
    EXPECT_NEAR(pos.column("y")[199], -s.x(1), 1e-4);
    EXPECT_NEAR(pos.column("z")[199], -s.x(2), 1e-4);
    EXPECT_NEAR(pos.column("vz")[199], -s.x(8), 1e-4);
    const flightlog::Topic& att = log.topic("vehicle_attitude");
    const double w = att.column("q[0]")[199], x = att.column("q[1]")[199], y = att.column("q[2]")[199],
                 z = att.column("q[3]")[199];
    EXPECT_NEAR(w * w + x * x + y * y + z * z, 1.0, 1e-6);
    // PX4's yaw (NED, about down) is -psi; its roll phi; its pitch -theta.
    EXPECT_NEAR(std::atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z)), -s.x(5), 1e-4);
    EXPECT_NEAR(std::atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y)), s.x(3), 1e-4);
    EXPECT_NEAR(std::asin(2 * (w * y - z * x)), -s.x(4), 1e-4);
    // The run's own R_S at its samples.
    EXPECT_NEAR(log.topic("hamr_reliability").column("system_reliability").back(), r.R_s_tf, 1e-6);
    // Info and the fault, logged and as topics.
    EXPECT_EQ(log.info_text("sys_name"), "hamr");
    EXPECT_EQ(log.info_text("sys_airframe"), "octo_ppnnppnn");
    EXPECT_EQ(log.info_text("ver_sw"), "test");
    const flightlog::Topic& fd = log.topic("failure_detector_status");
    if (r.scenario == "faulty") {
      ASSERT_EQ(fd.size(), 2u);
      EXPECT_EQ(fd.timestamps()[1], 61'000'000u);  // rotor 1 blocked at 60 s, reported 1 s later
      EXPECT_EQ(fd.column("motor_failure_mask")[1], 1.0);
      const flightlog::Topic& hf = log.topic("hamr_fault_status");
      EXPECT_EQ(hf.timestamps(), (std::vector<std::uint64_t>{0, 60'000'000, 61'000'000}));
      EXPECT_EQ(hf.column("injected_mask"), (std::vector<double>{0, 1, 1}));
      EXPECT_EQ(hf.column("effectiveness[0]"), (std::vector<double>{1, 0, 0}));
      EXPECT_EQ(hf.column("diagnosed_mask"), (std::vector<double>{0, 0, 1}));
      int warnings = 0;
      for (const auto& m : log.messages) warnings += m.level == static_cast<std::uint8_t>(flightlog::LogLevel::Warning);
      EXPECT_EQ(warnings, 2);
    } else {
      EXPECT_EQ(fd.size(), 1u);
      EXPECT_EQ(log.topic("hamr_fault_status").size(), 1u);
    }
  }
}

TEST(MissionUlog, ParametersAreTheExportsExactly) {
  const test::FlownMission& f = flown_short_mission();
  const flightlog::FlightLog log = flightlog::read_ulog(f.logs[0]);
  // The MAVLink type of each parameter as the export's file gives it (6 INT32, 9 REAL32).
  std::set<std::string> integers;
  const autopilot::Px4ParameterSet exported =
      autopilot::parse_qgc_parameters(autopilot::px4_parameters(f.airframe), "x", &integers);
  EXPECT_TRUE(integers.count("CA_ROTOR_COUNT"));
  for (const auto& [name, value] : exported) {
    SCOPED_TRACE(name);
    ASSERT_EQ(log.parameters.count(name), 1u);
    const flightlog::ParamValue& v = log.parameters.at(name);
    const bool integer = integers.count(name) > 0;
    EXPECT_EQ(std::holds_alternative<std::int32_t>(v), integer);
    // The export writes float32 in shortest round-trip text: the log's float is that float.
    if (integer) {
      EXPECT_EQ(std::get<std::int32_t>(v), value);
    } else {
      EXPECT_EQ(std::get<float>(v), static_cast<float>(value));
    }
  }
  EXPECT_EQ(log.parameters.size(), exported.size() + 1);  // and MPC_THR_HOVER
  // The hover thrust gives back the airframe's mass (the import's rule).
  const double h = flightlog::param_number(log.parameters.at("MPC_THR_HOVER"));
  EXPECT_NEAR(h * 8 * f.airframe.airframe.rotors[0].u_max / 9.81, f.airframe.airframe.mass,
              1e-6 * f.airframe.airframe.mass);
}

TEST(MissionUlog, AssessmentGivesTheRunsSystemReliability) {
  const test::FlownMission& f = flown_short_mission();
  for (std::size_t k = 0; k < f.runs.size(); ++k) {
    const mission::RunResult& r = f.runs[k];
    SCOPED_TRACE(r.scenario + " " + r.case_name);
    const LogAssessment a = assess_run_log(f.logs[k]);
    EXPECT_EQ(a.result.samples(), 2400u);
    EXPECT_LT(relative(a.result.R_S_tf, r.R_s_tf), 0.02) << a.result.R_S_tf << " vs " << r.R_s_tf;
    EXPECT_EQ(a.result.faulty, r.faulty);
    EXPECT_DOUBLE_EQ(a.thrusts.interval.duration(), 120.0);
    for (int i = 0; i < 8; ++i) {
      EXPECT_NEAR(a.result.R_tf(i), r.samples.back().R(i), 0.02 * r.samples.back().R(i) + 1e-12);
    }
  }
}

TEST(MissionUlog, AssessmentResampledAtTenHertz) {
  const test::FlownMission& f = flown_short_mission();
  for (std::size_t k = 0; k < f.runs.size(); ++k) {
    SCOPED_TRACE(f.runs[k].scenario + " " + f.runs[k].case_name);
    const LogAssessment a = assess_run_log(f.logs[k], 10.0);
    EXPECT_EQ(a.result.samples(), 1201u);  // 0.05 s + k 0.1 s up to 119.95 s, and 120 s
    EXPECT_LT(relative(a.result.R_S_tf, f.runs[k].R_s_tf), 0.05) << a.result.R_S_tf << " vs " << f.runs[k].R_s_tf;
  }
}

TEST(MissionUlog, AssessmentWithWhiteNoiseOnTheThrusts) {
  const test::FlownMission& f = flown_short_mission();
  for (std::size_t k = 0; k < f.runs.size(); ++k) {
    SCOPED_TRACE(f.runs[k].scenario + " " + f.runs[k].case_name);
    // Gaussian noise of 1 % of u_max on every logged thrust (control is u / u_max).
    std::mt19937_64 rng(7 + k);
    std::normal_distribution<double> noise(0.0, 0.01);
    std::size_t changed = 0;
    const std::string noisy =
        test::rewrite(flightlog::read_ulog(f.logs[k]),
                      [&](const std::string& topic, const std::vector<flightlog::Column>& cs, std::vector<double>& v) {
                        if (topic != "actuator_motors") return;
                        for (std::size_t c = 0; c < cs.size(); ++c) {
                          if (cs[c].name.rfind("control[", 0) == 0 && !std::isnan(v[c])) {
                            v[c] = std::clamp(v[c] + noise(rng), 0.0, 1.0);
                            ++changed;
                          }
                        }
                      });
    ASSERT_EQ(changed, 2400u * 8);
    const LogAssessment a = assess_run_log(noisy);
    EXPECT_LT(relative(a.result.R_S_tf, f.runs[k].R_s_tf), 0.05) << a.result.R_S_tf << " vs " << f.runs[k].R_s_tf;
  }
}

}  // namespace
}  // namespace hamr::assess
