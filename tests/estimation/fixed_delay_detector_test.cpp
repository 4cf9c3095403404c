// Tests of fault injection (sim/faults.hpp) and the paper's deterministic
// FDD, the fixed-delay detector (Section 7.3: rotor 1 blocked at 120 s,
// detected and estimated 1 s later).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "hamr/estimation/fixed_delay_detector.hpp"
#include "hamr/sim/faults.hpp"

namespace hamr::sim {
namespace {

// Section 7.3 / docs/readings.md "The fault and its diagnosis": rotor 1 (index 0) produces no thrust from t = 120 s.
TEST(Faults, PaperScenarioRotor1BlockedAt120sReportedAt121s) {
  const FaultInjector inj(8, {{0, 120.0, 0.0}});
  const estimation::FixedDelayDetector fdd(inj, 1.0);
  Eigen::VectorXd xi, xi_hat;

  inj.true_effectiveness(119.95, xi);
  ASSERT_EQ(xi.size(), 8);
  EXPECT_EQ(xi, Eigen::VectorXd::Ones(8));
  EXPECT_EQ(inj.faulty(119.95), 0u);

  inj.true_effectiveness(120.0, xi);
  EXPECT_EQ(xi(0), 0.0);
  EXPECT_EQ(xi.tail(7), Eigen::VectorXd::Ones(7));
  EXPECT_EQ(inj.faulty(120.0), RotorSet{1});

  // Between 120 s and 121 s the controller does not know.
  fdd.reported_effectiveness(120.5, xi_hat);
  EXPECT_EQ(xi_hat, Eigen::VectorXd::Ones(8));
  EXPECT_EQ(fdd.detected(120.5), 0u);
  fdd.reported_effectiveness(120.999, xi_hat);
  EXPECT_EQ(xi_hat(0), 1.0);

  fdd.reported_effectiveness(121.0, xi_hat);
  EXPECT_EQ(xi_hat(0), 0.0);
  EXPECT_EQ(xi_hat.tail(7), Eigen::VectorXd::Ones(7));
  EXPECT_EQ(fdd.detected(121.0), RotorSet{1});
  EXPECT_EQ(fdd.detected(684.0), RotorSet{1});
  EXPECT_DOUBLE_EQ(fdd.detection_time(0), 121.0);
  EXPECT_THROW(fdd.detection_time(1), std::out_of_range);
}

TEST(Faults, PartialAndEscalatingFaults) {
  // Given out of time order on purpose.
  const FaultInjector inj(6, {{2, 20.0, 0.0}, {2, 10.0, 0.5}, {5, 15.0, 0.8}});
  Eigen::VectorXd xi;
  inj.true_effectiveness(5.0, xi);
  EXPECT_EQ(xi, Eigen::VectorXd::Ones(6));
  inj.true_effectiveness(12.0, xi);
  EXPECT_EQ(xi(2), 0.5);
  EXPECT_EQ(xi(5), 1.0);
  inj.true_effectiveness(16.0, xi);
  EXPECT_EQ(xi(2), 0.5);
  EXPECT_EQ(xi(5), 0.8);
  inj.true_effectiveness(20.0, xi);
  EXPECT_EQ(xi(2), 0.0);
  EXPECT_EQ(xi(5), 0.8);
  EXPECT_EQ(xi(0), 1.0);
  EXPECT_EQ(inj.faulty(16.0), (RotorSet{1} << 2) | (RotorSet{1} << 5));

  const estimation::FixedDelayDetector fdd(inj, 0.25);
  Eigen::VectorXd xi_hat;
  fdd.reported_effectiveness(20.1, xi_hat);
  EXPECT_EQ(xi_hat(2), 0.5);  // escalation not yet reported
  fdd.reported_effectiveness(20.25, xi_hat);
  EXPECT_EQ(xi_hat(2), 0.0);
  EXPECT_EQ(fdd.detected(10.2), 0u);
  EXPECT_EQ(fdd.detected(10.25), RotorSet{1} << 2);
  const std::vector<double> times = fdd.detection_times();
  ASSERT_EQ(times.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) EXPECT_DOUBLE_EQ(times[k], inj.faults()[k].time + 0.25);
  EXPECT_TRUE(std::is_sorted(times.begin(), times.end()));
}

// The detector interface (rotor_fault_detector.hpp): step() at the samples
// gives the diagnosis the loop reads, final at once, with the time of the
// first declaration; the inputs beyond the time are not read.
TEST(Faults, FixedDelayDetectorThroughTheInterface) {
  const FaultInjector inj(8, {{0, 120.0, 0.0}, {3, 130.0, 0.5}});
  estimation::FixedDelayDetector oracle(inj, 1.0);
  estimation::RotorFaultDetector& fdd = oracle;
  EXPECT_EQ(fdd.rotor_count(), 8);
  estimation::DetectorInputs in;
  for (double t : {0.0, 60.0, 120.95}) {
    in.t = t;
    fdd.step(in);
    EXPECT_EQ(fdd.diagnosis().declared, 0u) << t;
    EXPECT_EQ(fdd.diagnosis().effectiveness, Eigen::VectorXd::Ones(8)) << t;
    EXPECT_FALSE(fdd.diagnosis().first_declaration) << t;
  }
  in.t = 121.0;
  fdd.step(in);
  EXPECT_EQ(fdd.diagnosis().declared, RotorSet{1});
  EXPECT_EQ(fdd.diagnosis().confirmed, RotorSet{1});
  EXPECT_EQ(fdd.diagnosis().effectiveness(0), 0.0);
  ASSERT_TRUE(fdd.diagnosis().first_declaration);
  EXPECT_EQ(*fdd.diagnosis().first_declaration, 121.0);
  in.t = 131.0;
  fdd.step(in);
  EXPECT_EQ(fdd.diagnosis().declared, RotorSet{1} | (RotorSet{1} << 3));
  EXPECT_EQ(fdd.diagnosis().effectiveness(3), 0.5);
  EXPECT_EQ(*fdd.diagnosis().first_declaration, 121.0);  // the first one stays
}

TEST(Faults, ZeroDelayReportsImmediately) {
  const FaultInjector inj(4, {{3, 1.0, 0.3}});
  const estimation::FixedDelayDetector fdd(inj, 0.0);
  Eigen::VectorXd xi, xi_hat;
  for (double t : {0.5, 1.0, 2.0}) {
    inj.true_effectiveness(t, xi);
    fdd.reported_effectiveness(t, xi_hat);
    EXPECT_EQ(xi, xi_hat) << "t = " << t;
  }
}

template <class F>
std::string message_of(F f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no std::invalid_argument)";
}

TEST(Faults, Validation) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_NE(message_of([] { FaultInjector(8, {{8, 1.0, 0.0}}); }).find("rotor index 8"), std::string::npos);
  EXPECT_NE(message_of([] { FaultInjector(8, {{-1, 1.0, 0.0}}); }).find("rotor index -1"), std::string::npos);
  EXPECT_NE(message_of([] { FaultInjector(8, {{0, 1.0, 1.5}}); }).find("effectiveness"), std::string::npos);
  EXPECT_NE(message_of([] { FaultInjector(8, {{0, 1.0, -0.1}}); }).find("effectiveness"), std::string::npos);
  EXPECT_NE(message_of([] { FaultInjector(8, {{0, 1.0, std::nan("")}}); }).find("effectiveness"), std::string::npos);
  EXPECT_NE(message_of([] { FaultInjector(8, {{0, -1.0, 0.0}}); }).find("time"), std::string::npos);
  EXPECT_NE(message_of([inf] { FaultInjector(8, {{0, inf, 0.0}}); }).find("time"), std::string::npos);
  EXPECT_NE(message_of([] { FaultInjector(8, {{1, 5.0, 0.0}, {1, 5.0, 0.5}}); }).find("same time"), std::string::npos);
  EXPECT_THROW(FaultInjector(0), std::invalid_argument);
  EXPECT_THROW(FaultInjector(kMaxRotors + 1), std::invalid_argument);
  const FaultInjector ok(8, {{0, 120.0, 0.0}});
  EXPECT_NE(message_of([&] { estimation::FixedDelayDetector(ok, -1.0); }).find("delay"), std::string::npos);
  EXPECT_NE(message_of([&] { estimation::FixedDelayDetector(ok, std::nan("")); }).find("delay"), std::string::npos);
  EXPECT_NE(message_of([&] { estimation::FixedDelayDetector(ok, inf); }).find("delay"), std::string::npos);
}

}  // namespace
}  // namespace hamr::sim
