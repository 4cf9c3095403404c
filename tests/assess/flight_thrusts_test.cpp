// The thrusts of a log's flight and their replay (hamr::assess), on logs
// written by the writer with known content, and on the two public PX4 logs.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>

#include "assess_test_support.hpp"
#include "expect_input_error.hpp"
#include "hamr/assess/assessment.hpp"
#include "hamr/assess/assessment_report.hpp"
#include "hamr/core/input_limits.hpp"
#include "hamr/flightlog/px4_topics.hpp"

namespace hamr::assess {
namespace {

using hamr::test::expect_input_error;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::uint64_t kSecond = 1'000'000;

/// A log written row by row (PX4's layouts), read back.
struct LogBuilder {
  flightlog::UlogWriter w{0};
  std::map<std::string, std::uint16_t> ids;
  LogBuilder() {
    for (const flightlog::Format& f : flightlog::px4::all_formats()) w.add_format(f);
  }
  flightlog::Row row(const std::string& topic, std::uint64_t t) {
    if (!ids.count(topic)) ids[topic] = w.subscribe(topic);
    flightlog::Row r = w.row(ids[topic]);
    r.set_uint(r.field("timestamp"), t);
    return r;
  }
  void motors(std::uint64_t t, const std::vector<double>& control) {
    flightlog::Row r = row("actuator_motors", t);
    for (int i = 0; i < 12; ++i)
      r.set("control[" + std::to_string(i) + "]", i < static_cast<int>(control.size()) ? control[i] : kNaN);
    w.append(r);
  }
  void outputs(std::uint64_t t, const std::vector<double>& pwm) {
    flightlog::Row r = row("actuator_outputs", t);
    r.set("noutputs", static_cast<double>(pwm.size()));
    for (std::size_t i = 0; i < pwm.size(); ++i) r.set("output[" + std::to_string(i) + "]", pwm[i]);
    w.append(r);
  }
  void flag(const std::string& topic, const std::string& field, std::uint64_t t, bool v) {
    w.append(row(topic, t).set(field, v ? 1.0 : 0.0));
  }
  void failure_mask(std::uint64_t t, int mask) {
    w.append(row("failure_detector_status", t).set("motor_failure_mask", mask));
  }
  flightlog::FlightLog read() const { return flightlog::read_ulog(w.bytes(), "synthetic.ulg"); }
};

const Eigen::VectorXd kUmax = Eigen::VectorXd::Constant(4, 10.0);

/// 10 Hz of actuator_motors from `from` to `to` seconds (ends included), every rotor at `c`.
void motors_at_10hz(LogBuilder& b, int from, int to, double c = 0.5) {
  for (int k = 10 * from; k <= 10 * to; ++k) b.motors(static_cast<std::uint64_t>(k) * kSecond / 10, {c, c, c, c});
}

TEST(FlightThrusts, WithoutStatusTopicsTheWholeLogIsTheFlight) {
  LogBuilder b;
  motors_at_10hz(b, 1, 3, 0.25);
  const FlightThrusts f = flight_thrusts(b.read(), kUmax);
  EXPECT_EQ(f.source.topic, "actuator_motors");
  EXPECT_EQ(f.source.channels, (std::vector<int>{1, 2, 3, 4}));
  EXPECT_EQ(f.interval.start_us, kSecond);
  EXPECT_EQ(f.interval.end_us, 3 * kSecond);
  EXPECT_NE(f.interval.rule.find("the whole log"), std::string::npos);
  ASSERT_EQ(f.samples(), 21u);
  EXPECT_DOUBLE_EQ(f.t.front(), 0.0);
  EXPECT_NEAR(f.t.back(), 2.0, 1e-12);
  for (double u : f.u) EXPECT_DOUBLE_EQ(u, 2.5);  // 0.25 x u_max
  EXPECT_NEAR(f.stats.median_period, 0.1, 1e-12);
  EXPECT_NEAR(f.stats.mean_rate, 10.0, 1e-9);
  EXPECT_EQ(f.stats.gaps, 0u);
}

TEST(FlightThrusts, ArmedAndInTheAirFromFirstTakeOffToLastLanding) {
  LogBuilder b;
  b.flag("actuator_armed", "armed", 0, false);
  b.flag("vehicle_land_detected", "landed", 0, true);
  b.flag("actuator_armed", "armed", 1 * kSecond, true);
  b.flag("vehicle_land_detected", "landed", 2 * kSecond, false);
  b.flag("vehicle_land_detected", "landed", 3 * kSecond, true);  // touch and go
  b.flag("vehicle_land_detected", "landed", 4 * kSecond, false);
  b.flag("vehicle_land_detected", "landed", 6 * kSecond, true);
  b.flag("actuator_armed", "armed", 7 * kSecond, false);
  motors_at_10hz(b, 0, 8);
  const FlightThrusts f = flight_thrusts(b.read(), kUmax);
  EXPECT_EQ(f.interval.start_us, 2 * kSecond);
  EXPECT_EQ(f.interval.end_us, 6 * kSecond);
  EXPECT_EQ(f.interval.segments, 2);
  EXPECT_NEAR(f.interval.on_ground, 1.0, 1e-12);
  EXPECT_EQ(f.samples(), 41u);  // 2.0 .. 6.0 s
  EXPECT_EQ(f.stats.topic_rows, 81u);

  // Armed only: the interval is the armed time.
  LogBuilder armed;
  armed.flag("actuator_armed", "armed", 1 * kSecond, true);
  armed.flag("actuator_armed", "armed", 7 * kSecond, false);
  motors_at_10hz(armed, 0, 8);
  const FlightThrusts g = flight_thrusts(armed.read(), kUmax);
  EXPECT_EQ(g.interval.start_us, 1 * kSecond);
  EXPECT_EQ(g.interval.end_us, 7 * kSecond);
  EXPECT_NE(g.interval.rule.find("no vehicle_land_detected"), std::string::npos);
}

TEST(FlightThrusts, ALogWithoutFlightIsRefused) {
  LogBuilder b;
  b.flag("actuator_armed", "armed", 0, true);
  b.flag("vehicle_land_detected", "landed", 0, true);
  motors_at_10hz(b, 0, 2);
  const InputError e = expect_input_error([&] { flight_thrusts(b.read(), kUmax); });
  EXPECT_EQ(e.file(), "synthetic.ulg");
  EXPECT_EQ(e.element(), "vehicle_land_detected");
  EXPECT_NE(e.problem().find("no flight"), std::string::npos);

  LogBuilder none;
  none.flag("actuator_armed", "armed", 0, true);
  EXPECT_EQ(expect_input_error([&] { flight_thrusts(none.read(), kUmax); }).element(), "actuator_motors");

  LogBuilder one;
  one.motors(kSecond, {0.5, 0.5, 0.5, 0.5});
  EXPECT_NE(expect_input_error([&] { flight_thrusts(one.read(), kUmax); }).problem().find("at least 2"),
            std::string::npos);
}

TEST(FlightThrusts, NanIsNoThrustClampedAndRepeatedRowsCounted) {
  LogBuilder b;
  motors_at_10hz(b, 0, 1);
  b.motors(1'100'000, {kNaN, 1.25, -0.5, 0.5});
  b.motors(1'100'000, {0.5, 0.5, 0.5, 0.5});  // the same timestamp again: dropped
  b.motors(1'050'000, {0.5, 0.5, 0.5, 0.5});  // earlier: dropped
  b.motors(1'200'000, {kNaN, 0.5, 0.5, 0.5});
  const FlightThrusts f = flight_thrusts(b.read(), kUmax);
  ASSERT_EQ(f.samples(), 13u);
  EXPECT_EQ(f.stats.non_increasing, 2u);
  EXPECT_EQ(f.stats.nan, (std::vector<std::size_t>{2, 0, 0, 0}));
  EXPECT_EQ(f.stats.clamped, (std::vector<std::size_t>{0, 1, 1, 0}));
  const double* row = f.u.data() + 11 * 4;
  EXPECT_EQ(row[0], 0.0);
  EXPECT_EQ(row[1], 10.0);
  EXPECT_EQ(row[2], 0.0);
  EXPECT_EQ(row[3], 5.0);

  // A rotor read from a channel that is NaN throughout (an unused motor).
  LogBuilder unused;
  for (int k = 0; k < 5; ++k) unused.motors(static_cast<std::uint64_t>(k) * kSecond, {0.5, 0.5, 0.5});
  const InputError e = expect_input_error([&] { flight_thrusts(unused.read(), kUmax); });
  EXPECT_EQ(e.element(), "--motors");
  EXPECT_NE(e.problem().find("control[3]"), std::string::npos);
}

TEST(FlightThrusts, GapsAndDropoutsAreReported) {
  LogBuilder b;
  motors_at_10hz(b, 0, 1);
  b.w.dropout(1500);
  motors_at_10hz(b, 3, 4);
  const FlightThrusts f = flight_thrusts(b.read(), kUmax);
  EXPECT_NEAR(f.stats.gap_limit, 1.0, 1e-12);
  EXPECT_EQ(f.stats.gaps, 1u);
  EXPECT_NEAR(f.stats.longest_gap, 2.0, 1e-12);
  EXPECT_NEAR(f.stats.gap_time, 2.0, 1e-12);
  EXPECT_EQ(f.stats.dropouts, 1u);
  EXPECT_NEAR(f.stats.dropout_time, 1.5, 1e-12);
  EXPECT_NEAR(f.stats.max_period, 2.0, 1e-12);
}

TEST(FlightThrusts, ActuatorOutputsThroughPwmLimitsAndThrustModel) {
  LogBuilder b;
  b.w.add_parameter("PWM_MAIN_MIN1", std::int32_t{1100});  // per output (PX4 v1.13 on)
  b.w.add_parameter("PWM_MAIN_MAX1", std::int32_t{1900});
  b.w.add_parameter("PWM_MAIN_MIN2", std::int32_t{-1});  // "the global one" (PX4 up to v1.12)
  b.w.add_parameter("PWM_MIN", std::int32_t{950});
  b.w.add_parameter("THR_MDL_FAC", 0.5f);
  for (int k = 0; k < 3; ++k) b.outputs(static_cast<std::uint64_t>(k) * kSecond, {1500, 1475, 2000, 900, 1234});
  const FlightThrusts f = flight_thrusts(b.read(), kUmax);
  EXPECT_EQ(f.source.topic, "actuator_outputs");
  EXPECT_EQ(f.source.pwm_min, (std::vector<double>{1100, 950, 950, 950}));
  EXPECT_EQ(f.source.pwm_min_from, (std::vector<std::string>{"PWM_MAIN_MIN1", "PWM_MIN", "PWM_MIN", "PWM_MIN"}));
  EXPECT_EQ(f.source.pwm_max, (std::vector<double>{1900, 2000, 2000, 2000}));
  EXPECT_EQ(f.source.pwm_max_from, (std::vector<std::string>{"PWM_MAIN_MAX1", "default", "default", "default"}));
  EXPECT_DOUBLE_EQ(f.source.thrust_model_factor, 0.5);
  // PX4: rel_thrust = f s^2 + (1 - f) s.
  const auto thrust = [](double s) { return 10.0 * (0.5 * s * s + 0.5 * s); };
  EXPECT_DOUBLE_EQ(f.u[0], thrust(0.5));
  EXPECT_DOUBLE_EQ(f.u[1], thrust(0.5));
  EXPECT_DOUBLE_EQ(f.u[2], thrust(1.0));
  EXPECT_DOUBLE_EQ(f.u[3], 0.0);  // disarmed output: no thrust, not clamped
  EXPECT_EQ(f.stats.clamped, (std::vector<std::size_t>{0, 0, 0, 0}));

  // --motors picks outputs (a VTOL's multicopter motors), within noutputs.
  const FlightThrusts g = flight_thrusts(b.read(), kUmax, {{5, 4, 3, 2}});
  EXPECT_DOUBLE_EQ(g.u[0], thrust((1234 - 950) / 1050.0));
  const InputError e = expect_input_error([&] { flight_thrusts(b.read(), kUmax, {{1, 2, 3, 6}}); });
  EXPECT_EQ(e.element(), "--motors");
  EXPECT_NE(e.problem().find("outside the log's 5 outputs"), std::string::npos);

  LogBuilder bad;
  bad.w.add_parameter("THR_MDL_FAC", 1.5f);
  for (int k = 0; k < 3; ++k) bad.outputs(static_cast<std::uint64_t>(k) * kSecond, {1500, 1500, 1500, 1500});
  EXPECT_EQ(expect_input_error([&] { flight_thrusts(bad.read(), kUmax); }).element(), "THR_MDL_FAC");
  LogBuilder inverted;
  inverted.w.add_parameter("PWM_MAIN_MIN3", std::int32_t{1900});
  inverted.w.add_parameter("PWM_MAIN_MAX3", std::int32_t{1100});
  for (int k = 0; k < 3; ++k) inverted.outputs(static_cast<std::uint64_t>(k) * kSecond, {1500, 1500, 1500, 1500});
  EXPECT_EQ(expect_input_error([&] { flight_thrusts(inverted.read(), kUmax); }).element(), "PWM_MAIN_MAX3");
}

TEST(FlightThrusts, MotorsOptionIsChecked) {
  LogBuilder b;
  motors_at_10hz(b, 0, 1);
  const flightlog::FlightLog log = b.read();
  EXPECT_NE(expect_input_error([&] {
              flight_thrusts(log, kUmax, {{1, 2, 3}});
            })
                .problem()
                .find("has 3 channels"),
            std::string::npos);
  EXPECT_NE(expect_input_error([&] {
              flight_thrusts(log, kUmax, {{1, 2, 2, 4}});
            })
                .problem()
                .find("rotors 2 and 3"),
            std::string::npos);
  EXPECT_NE(expect_input_error([&] {
              flight_thrusts(log, kUmax, {{1, 2, 3, 13}});
            })
                .problem()
                .find("1 to 12"),
            std::string::npos);
  EXPECT_NE(expect_input_error([&] {
              flight_thrusts(log, kUmax, {{0, 1, 2, 3}});
            })
                .problem()
                .find("channel 0"),
            std::string::npos);
  // Thirteen rotors cannot all have a channel of actuator_motors by default.
  EXPECT_EQ(expect_input_error([&] { flight_thrusts(log, Eigen::VectorXd::Constant(13, 1.0)); }).element(),
            "actuator_motors");
}

TEST(FlightThrusts, FailuresFromTheFailureDetectorFollowTheChannels) {
  LogBuilder b;
  b.flag("vehicle_land_detected", "landed", 1 * kSecond, false);
  b.failure_mask(0, 0);
  b.failure_mask(2 * kSecond, 0b0100);  // motor 3
  b.failure_mask(3 * kSecond, 0b0110);  // and motor 2
  b.failure_mask(9 * kSecond, 0b1111);  // after the flight
  b.flag("vehicle_land_detected", "landed", 4 * kSecond, true);
  for (int k = 0; k <= 50; ++k) b.motors(static_cast<std::uint64_t>(k) * kSecond / 10, {0.5, 0.5, 0.5, 0.5, 0.5});
  const FlightThrusts f = flight_thrusts(b.read(), kUmax);
  ASSERT_EQ(f.failures.size(), 2u);
  EXPECT_EQ(f.failures[0].rotor, 2);
  EXPECT_NEAR(f.failures[0].t, 1.0, 1e-12);
  EXPECT_EQ(f.failures[1].rotor, 1);
  EXPECT_NEAR(f.failures[1].t, 2.0, 1e-12);
  // Rotors read from motors 5, 1, 2, 4: no rotor is motor 3, motor 2 is rotor 3 (0-based 2).
  const FlightThrusts g = flight_thrusts(b.read(), kUmax, {{5, 1, 2, 4}});
  ASSERT_EQ(g.failures.size(), 1u);
  EXPECT_EQ(g.failures[0].rotor, 2);
  EXPECT_NEAR(g.failures[0].t, 2.0, 1e-12);
}

}  // namespace
}  // namespace hamr::assess
