// The closed loop as components (closed_loop.hpp, loop_components.hpp): one
// closed-loop flight per detector type (the paper's fixed delay, the residual
// detector on exact and on noisy sensors, with the first-order motors), the
// sensors' measurement path, and a detector plugged in without touching the
// loop. Short hover flights of the reference octorotor (Table 1) with the
// reference controller (Table 3).

#include <cmath>
#include <string>

#include "hamr/mission/closed_loop.hpp"
#include "hamr/mission/loop_components.hpp"
#include "mission_test_support.hpp"

namespace hamr::mission::test {
namespace {

constexpr double kFaultTime = 15.0;

/// Climb to 10 m, then hold: 25 s in all.
sim::Trajectory hover_flight() {
  sim::Trajectory t(Eigen::Vector3d::Zero(), 0.0);
  t.climb_to(10.0, 1.0, 0.5);
  t.hold(25.0 - t.duration());
  return t;
}

struct Flight {
  MissionConfig m = reference_config();
  sim::Trajectory trajectory = hover_flight();
  ScenarioConfig scenario{"test", {}, {"B*"}};
  Flight() { m.trajectory.duration = trajectory.duration(); }
  Flight& fault(int rotor, double effectiveness = 0.0, sim::FaultKind kind = sim::FaultKind::Motor) {
    scenario.faults.push_back({rotor, kFaultTime, effectiveness, kind});
    return *this;
  }
  Flight& detector(FddType type) {
    FddConfig f;
    f.type = type;
    scenario.fdd = f;
    return *this;
  }
  Flight& residual() { return detector(FddType::Residual); }
  Flight& rpm() { return detector(FddType::Rpm); }
  Flight& sensors(std::uint64_t seed) {
    SensorsConfig s;
    s.enabled = true;
    s.seed = seed;
    scenario.sensors = s;
    return *this;
  }
  Flight& motors() {
    PlantConfig p;
    p.motor_dynamics = config::MotorDynamics::FirstOrder;
    scenario.plant = p;
    return *this;
  }
  RunResult fly(const std::string& case_name = "B*") const {
    return mission::fly(model_of(m, trajectory), scenario, m.case_named(case_name));
  }
};

// The paper's FDD: the blocked rotor is reported exactly the mission's delay
// (1 s) later, and then only.
TEST(ClosedLoop, FixedDelayReportsAfterTheDelay) {
  const RunResult r = Flight().fault(1).fly();
  ASSERT_FALSE(r.lost_control_at) << r.lost_control_reason;
  ASSERT_TRUE(r.detection_time);
  EXPECT_DOUBLE_EQ(*r.detection_time, kFaultTime + 1.0);
  EXPECT_EQ(r.faulty, RotorSet{1});
}

// The residual detector on exact measurements (sensors: none): the blocked
// rotor is isolated two samples after the fault (confirmation rule), alone.
TEST(ClosedLoop, ResidualDetectorOnExactStateIsolatesTheRotor) {
  for (const int rotor : {1, 4, 7}) {
    SCOPED_TRACE("rotor " + std::to_string(rotor));
    const RunResult r = Flight().fault(rotor).residual().fly();
    ASSERT_FALSE(r.lost_control_at) << r.lost_control_reason;
    ASSERT_TRUE(r.detection_time);
    EXPECT_NEAR(*r.detection_time - kFaultTime, 0.10, 1e-9);
    EXPECT_EQ(r.faulty, RotorSet{1} << (rotor - 1));
    EXPECT_EQ(r.diagnosed, r.faulty);
  }
}

// The residual detector on the noisy sensors with the Kalman estimator in the
// loop: a total and a partial loss are found within 0.15 s; without a fault
// nothing is declared over the flight.
TEST(ClosedLoop, ResidualDetectorOnNoisySensors) {
  const RunResult total = Flight().fault(2).residual().sensors(5).fly();
  ASSERT_FALSE(total.lost_control_at) << total.lost_control_reason;
  ASSERT_TRUE(total.detection_time);
  EXPECT_LE(*total.detection_time - kFaultTime, 0.15 + 1e-9);
  EXPECT_EQ(total.faulty, RotorSet{1} << 1);
  const RunResult partial = Flight().fault(6, 0.5).residual().sensors(6).fly();
  ASSERT_FALSE(partial.lost_control_at) << partial.lost_control_reason;
  ASSERT_TRUE(partial.detection_time);
  EXPECT_EQ(partial.faulty, RotorSet{1} << 5);
  for (const std::uint64_t seed : {1u, 2u, 3u}) {
    const RunResult none = Flight().residual().sensors(seed).fly();
    EXPECT_FALSE(none.detection_time) << "seed " << seed;
    EXPECT_EQ(none.faulty, 0u);
  }
}

// First-order motors (RotorS's time constants) in the plant, the detector with
// its own copy of the motor model.
TEST(ClosedLoop, ResidualDetectorWithMotorDynamics) {
  const RunResult r = Flight().fault(3).residual().sensors(8).motors().fly();
  ASSERT_FALSE(r.lost_control_at) << r.lost_control_reason;
  ASSERT_TRUE(r.detection_time);
  EXPECT_LE(*r.detection_time - kFaultTime, 0.15 + 1e-9);
  EXPECT_EQ(r.faulty, RotorSet{1} << 2);
  const RunResult none = Flight().residual().sensors(8).motors().fly();
  EXPECT_FALSE(none.detection_time);
}

// The ESC-telemetry detector: a blocked motor is isolated alone, on the exact
// telemetry (sensors: none) M = 2 samples after the first slow sample, and
// on the noisy, quantised telemetry with first-order motors; nothing is
// declared without a fault.
TEST(ClosedLoop, RpmDetectorIsolatesABlockedRotor) {
  for (const int rotor : {1, 4, 7}) {
    SCOPED_TRACE("rotor " + std::to_string(rotor));
    const RunResult r = Flight().fault(rotor).rpm().fly();
    ASSERT_FALSE(r.lost_control_at) << r.lost_control_reason;
    ASSERT_TRUE(r.detection_time);
    EXPECT_NEAR(*r.detection_time - kFaultTime, 0.10, 1e-9);
    EXPECT_EQ(r.faulty, RotorSet{1} << (rotor - 1));
    EXPECT_EQ(r.diagnosed, r.faulty);
  }
  const RunResult noisy = Flight().fault(3).rpm().sensors(8).motors().fly();
  ASSERT_FALSE(noisy.lost_control_at) << noisy.lost_control_reason;
  ASSERT_TRUE(noisy.detection_time);
  EXPECT_LE(*noisy.detection_time - kFaultTime, 0.15 + 1e-9);
  EXPECT_EQ(noisy.faulty, RotorSet{1} << 2);
  for (const std::uint64_t seed : {1u, 2u, 3u}) {
    const RunResult none = Flight().rpm().sensors(seed).motors().fly();
    EXPECT_FALSE(none.detection_time) << "seed " << seed;
    EXPECT_EQ(none.faulty, 0u);
  }
}

// A lost propeller: the same thrust loss as a blocked motor (the plant flies
// the same), but the motor keeps its speed. The rpm detector is blind to it
// (nothing declared: the oracle-free allocator never learns it); the
// residual detector, which sees the wrench, isolates it.
TEST(ClosedLoop, PropellerLossUndetectedByRpmDetectedByResidual) {
  const RunResult rpm = Flight().fault(2, 0.0, sim::FaultKind::Propeller).rpm().sensors(4).fly();
  EXPECT_FALSE(rpm.detection_time);
  EXPECT_EQ(rpm.faulty, 0u);
  const RunResult residual = Flight().fault(2, 0.0, sim::FaultKind::Propeller).residual().sensors(4).fly();
  ASSERT_TRUE(residual.detection_time);
  EXPECT_EQ(residual.faulty, RotorSet{1} << 1);
  // The kind changes nothing the thrust sees: the residual run of a motor fault is the same flight.
  const RunResult motor = Flight().fault(2, 0.0, sim::FaultKind::Motor).residual().sensors(4).fly();
  EXPECT_EQ(motor.detection_time, residual.detection_time);
  EXPECT_EQ(motor.rms_position_error, residual.rms_position_error);
}

// The controller is fed from the measurements: noisy runs differ from the
// exact one and from each other (by seed), repeat exactly (same seed), and
// still track the path.
TEST(ClosedLoop, SensorsFeedTheController) {
  const RunResult exact = Flight().fly();
  const RunResult a = Flight().sensors(1).fly(), again = Flight().sensors(1).fly(), b = Flight().sensors(2).fly();
  ASSERT_EQ(a.samples.size(), exact.samples.size());
  EXPECT_NE(a.samples.back().x, exact.samples.back().x);
  EXPECT_NE(a.samples.back().x, b.samples.back().x);
  for (std::size_t k = 0; k < a.samples.size(); ++k) {
    EXPECT_EQ(a.samples[k].x, again.samples[k].x);
    EXPECT_EQ(a.samples[k].u, again.samples[k].u);
  }
  EXPECT_LT(a.rms_position_error, exact.rms_position_error + 0.05);
  EXPECT_GT(a.rms_position_error, 0.0);
}

/// A test detector: reports rotor 2 lost from t = 5 s (and nothing else).
class ScriptedDiagnosis final : public LoopComponent {
 public:
  const char* role() const override { return "fdd"; }
  void sample(LoopSignals& s) override {
    if (s.t < 5.0) return;
    if (!s.result->detection_time) s.result->detection_time = grid_time(s.t);
    s.xi_hat.setOnes();
    s.xi_hat(1) = 0.0;
    s.declared = s.diagnosed = RotorSet{1} << 1;
  }
};

struct Unknown final : LoopComponent {
  const char* role() const override { return "wind"; }
};

// A detector is a component: swapping the built FDD for another one in the
// schedule changes what the allocator and prognostics see, with the same loop.
TEST(ClosedLoop, ADetectorPlugsInWithoutTouchingTheLoop) {
  Flight f;
  const MissionModel model = model_of(f.m, f.trajectory);
  RunResult r;
  LoopSignals s;
  s.result = &r;
  ClosedLoop loop = build_closed_loop(model, f.scenario, f.m.case_named("B*"), {}, s);
  loop.replace(std::make_unique<ScriptedDiagnosis>());
  EXPECT_THROW(loop.replace(std::make_unique<Unknown>()), std::invalid_argument);
  run_closed_loop(loop, s, static_cast<int>(std::lround(f.m.trajectory.duration / f.m.controller.inner_sample)));
  ASSERT_TRUE(r.detection_time);
  EXPECT_DOUBLE_EQ(*r.detection_time, 5.0);
  EXPECT_EQ(r.samples.back().R(1), 0.0);  // prognostics: the diagnosed rotor has R = 0
  EXPECT_EQ(r.samples.back().u(1), 0.0);  // the allocator no longer uses it
  EXPECT_FALSE(r.lost_control_at);
}

}  // namespace
}  // namespace hamr::mission::test
