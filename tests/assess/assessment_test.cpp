// The replay of (34)-(37) on a flight's thrusts (assess), resampling, the
// verdicts, the reports, and the two public PX4 logs assessed.
#include <gtest/gtest.h>

#include <cmath>

#include "assess_test_support.hpp"
#include "expect_input_error.hpp"
#include "hamr/assess/assessment.hpp"
#include "hamr/assess/assessment_report.hpp"
#include "hamr/assess/log_assessment.hpp"
#include "hamr/core/input_limits.hpp"

namespace hamr::assess {
namespace {

using hamr::test::expect_input_error;

const CompiledAirframe& quad() {
  static const CompiledAirframe c = compile_airframe_file(HAMR_SOURCE_DIR "/airframes/quad_x.urdf");
  return c;
}

/// Thrusts of the quad at uneven sample times, varying.
FlightThrusts uneven_flight() {
  FlightThrusts f;
  f.rotors = 4;
  double t = 0.02;
  for (int k = 0; k < 400; ++k, t += (k % 7 == 0 ? 0.13 : 0.04)) {
    f.t.push_back(t);
    for (int i = 0; i < 4; ++i) f.u.push_back(2.0 + std::sin(0.3 * t + i) + 0.2 * std::sin(5 * t));
  }
  return f;
}

reliability::ReliabilityParameters reference_parameters() {
  return mission::load_mission(test::kReferenceMission).reliability;
}

TEST(Assess, IsComponentReliabilityStepByStep) {
  const FlightThrusts f = uneven_flight();
  AssessOptions o;
  o.parameters = reference_parameters();
  o.initial = {0.9, 0.8, 1.0, 0.7};
  const Assessment a = assess(f, quad(), o, "x.ulg");
  reliability::ComponentReliability h(o.parameters, Eigen::Map<const Eigen::VectorXd>(o.initial.data(), 4),
                                      quad().airframe.u_max());
  double previous = 0.0;
  for (std::size_t j = 0; j < f.samples(); ++j) {
    h.step(f.t[j] - previous, Eigen::Map<const Eigen::VectorXd>(f.u.data() + 4 * j, 4));
    previous = f.t[j];
    for (int i = 0; i < 4; ++i) ASSERT_EQ(a.R(static_cast<Eigen::Index>(j), i), h.R()(i)) << j;
  }
  EXPECT_EQ(a.R_tf, h.R());
  EXPECT_EQ(a.R_S_tf, quad().system_reliability({h.R().data(), 4}));
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(a.terms[static_cast<std::size_t>(i)].total(), h.failure_integral_terms(i).total());
    EXPECT_EQ(a.t_m[static_cast<std::size_t>(i)].has_value(), h.maintenance_time(i) >= 0.0);
  }
  EXPECT_GT(a.R_S_tf, 0.0);
  EXPECT_LT(a.R_S_tf, 1.0);
}

TEST(Assess, AReportedFailureZeroesTheRotorFromThen) {
  FlightThrusts f = uneven_flight();
  f.failures = {{1, 3.0}};
  AssessOptions o;
  o.parameters = reference_parameters();
  const Assessment a = assess(f, quad(), o, "x.ulg");
  EXPECT_EQ(a.faulty, RotorSet{0b10});
  EXPECT_EQ(a.R_tf(1), 0.0);
  EXPECT_EQ(a.R_S_tf, 0.0);  // a quadrotor needs every rotor
  for (std::size_t j = 0; j < f.samples(); ++j) {
    if (f.t[j] < 3.0) {
      EXPECT_GT(a.R(static_cast<Eigen::Index>(j), 1), 0.0);
    }
  }
}

TEST(Assess, InitialReliabilitiesAreChecked) {
  const FlightThrusts f = uneven_flight();
  AssessOptions o;
  o.parameters = reference_parameters();
  o.initial = {1, 1};
  const InputError e = expect_input_error([&] { assess(f, quad(), o, "x.ulg"); });
  EXPECT_EQ(e.file(), "x.ulg");
  EXPECT_EQ(e.element(), "--initial");
  EXPECT_EQ(e.problem(), "has 2 values but the airframe has 4 rotors (one R_i^0 per rotor)");
  o.initial = {1, 1, 1, std::nan("")};
  EXPECT_EQ(expect_input_error([&] { assess(f, quad(), o, "x.ulg"); }).element(), "--initial");
}

TEST(Resample, LinearOntoAUniformGridEndingAtTheLastSample) {
  FlightThrusts f;
  f.rotors = 1;
  f.t = {0.5, 1.0, 3.0};
  f.u = {1.0, 2.0, 6.0};
  const FlightThrusts r = resample(f, 2.0, "x.ulg");
  EXPECT_EQ(r.t, (std::vector<double>{0.5, 1.0, 1.5, 2.0, 2.5, 3.0}));
  EXPECT_EQ(r.u, (std::vector<double>{1.0, 2.0, 3.0, 4.0, 5.0, 6.0}));
  const FlightThrusts s = resample(f, 0.8, "x.ulg");  // 0.5, 1.75, and the last sample 3.0
  ASSERT_EQ(s.t.size(), 3u);
  EXPECT_DOUBLE_EQ(s.u[1], 3.5);
  EXPECT_DOUBLE_EQ(s.t.back(), 3.0);
  for (double hz : {0.0, -1.0, std::nan(""), 1e5}) {
    const InputError e = expect_input_error([&] { resample(f, hz, "x.ulg"); });
    EXPECT_EQ(e.element(), "--resample");
  }
  f.t = {0.0, 1e4};
  f.u = {1.0, 1.0};
  EXPECT_NE(expect_input_error([&] { resample(f, 1e3, "x.ulg"); }).problem().find("more than the limit"),
            std::string::npos);
}

TEST(Verdicts, TheReferenceOctorotorSurvivesEverySingleFailureAndThePairsWithoutACutSet) {
  const CompiledAirframe& c = test::flown_short_mission().airframe;
  const FailureVerdicts v = failure_verdicts(c);
  EXPECT_EQ(v.single_survived.size(), 8u);
  EXPECT_TRUE(v.single_lost.empty());
  EXPECT_EQ(v.double_survived.size() + v.double_lost.size(), 28u);
  for (RotorSet pair : v.double_lost) {
    bool holds_cut = false;
    for (RotorSet cut : c.rated.min_cut_sets) holds_cut = holds_cut || (cut & ~pair) == 0;
    EXPECT_TRUE(holds_cut);
  }
  EXPECT_FALSE(v.double_lost.empty());
  const FailureVerdicts q = failure_verdicts(quad());
  EXPECT_EQ(q.single_lost.size(), 4u);
  EXPECT_EQ(q.double_lost.size(), 6u);
}

LogAssessment assess_file(const std::string& file, const std::optional<std::string>& urdf,
                          const ThrustOptions& thrusts = {}) {
  AssessOptions o;
  return assess_log(
      file, [&](const flightlog::FlightLog& log) { return autopilot::log_airframe(log, urdf); },
      {test::kReferenceMission, reference_parameters()}, thrusts, o);
}

TEST(PublicLogs, TheSitlQuadrotorIsAssessedFromItsOwnParameters) {
  const LogAssessment a = assess_file(test::kSitlLog, std::nullopt);
  EXPECT_TRUE(a.airframe.source.from_log);
  EXPECT_EQ(a.airframe.compiled.rotor_count(), 4);                             // CA_ROTOR_COUNT
  EXPECT_NEAR(a.airframe.compiled.airframe.mass, 0.5 * 4 * 6.5 / 9.81, 1e-5);  // MPC_THR_HOVER 0.5, CT 6.5
  EXPECT_EQ(a.thrusts.source.topic, "actuator_motors");
  // The land detector says in the air from 16.74 s to 28.13 s of the log (pyulog: vehicle_land_detected).
  const FlightInterval& iv = a.thrusts.interval;
  EXPECT_EQ(iv.start_us, 1710773367086000u);
  EXPECT_EQ(iv.end_us, 1710773378478000u);
  EXPECT_EQ(iv.segments, 1);
  EXPECT_GT(a.thrusts.samples(), 100u);
  EXPECT_NEAR(1.0 / a.thrusts.stats.median_period, 10.0, 0.1);
  EXPECT_TRUE(std::isfinite(a.result.R_S_tf));
  EXPECT_GT(a.result.R_S_tf, 0.0);
  EXPECT_LE(a.result.R_S_tf, 1.0);
  EXPECT_EQ(a.airframe.px4.log_failure_mode, 0);
  EXPECT_EQ(a.airframe.px4.survives, (std::vector<bool>(4, false)));  // a quadrotor survives no motor loss
  // The report has no NaN (nlohmann writes NaN as null) where a number belongs.
  const nlohmann::json j = assessment_json(a.report());
  EXPECT_EQ(j.at("rotors"), 4);
  EXPECT_TRUE(j.at("R_S_tf").is_number());
  EXPECT_EQ(j.at("airframe").at("source"), "log parameters");
  EXPECT_TRUE(j.at("rate").at("median_hz").is_number());
  for (const auto& r : j.at("R")) EXPECT_TRUE(r.is_number());
}

TEST(PublicLogs, TheVtolHasNoAirframeParameters) {
  const InputError e = expect_input_error([] { assess_file(test::kVtolLog, std::nullopt); });
  EXPECT_EQ(e.file(), test::kVtolLog);
  EXPECT_EQ(e.element(), "CA_ROTOR_COUNT");
  EXPECT_NE(e.problem().find("--airframe"), std::string::npos);
  // With an airframe and its multicopter motors on MAIN 5-8.
  const LogAssessment a = assess_file(test::kVtolLog, HAMR_SOURCE_DIR "/airframes/quad_x.urdf", {{5, 6, 7, 8}});
  EXPECT_FALSE(a.airframe.source.from_log);
  EXPECT_EQ(a.thrusts.source.topic, "actuator_outputs");
  EXPECT_EQ(a.thrusts.source.pwm_min, (std::vector<double>(4, 950.0)));   // PWM_MIN (PWM_MAIN_MINn = -1)
  EXPECT_EQ(a.thrusts.source.pwm_max, (std::vector<double>(4, 2000.0)));  // PWM_MAX
  EXPECT_GT(a.thrusts.samples(), 5u);
  EXPECT_GT(a.result.R_S_tf, 0.0);
  EXPECT_LE(a.result.R_S_tf, 1.0);
}

TEST(Reports, CsvRowsAndFiguresFollowTheSamples) {
  const LogAssessment a = assess_file(test::kSitlLog, std::nullopt);
  const AssessmentReport r = a.report();
  const std::vector<std::size_t> rows = report_rows(a.result);
  EXPECT_EQ(rows.size(), a.result.samples());  // 10 Hz: every sample
  const std::string csv = assessment_csv(r);
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "t,u1,u2,u3,u4,R1,R2,R3,R4,R_S");
  EXPECT_EQ(static_cast<std::size_t>(std::count(csv.begin(), csv.end(), '\n')), rows.size() + 1);
  EXPECT_EQ(csv.find("nan"), std::string::npos);
  const auto scripts = assessment_plot_scripts(r);
  ASSERT_EQ(scripts.size(), 3u);
  for (const auto& [name, text] : scripts) {
    EXPECT_NE(text.find("set output"), std::string::npos) << name;
    EXPECT_EQ(text.find('`'), std::string::npos) << name;  // no gnuplot command substitution
  }
  const std::string summary = assessment_summary(r);
  EXPECT_NE(summary.find("R_S(t_f) = "), std::string::npos);
  EXPECT_EQ(summary.find("nan"), std::string::npos);
}

}  // namespace
}  // namespace hamr::assess
