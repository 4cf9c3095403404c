// Flight physics of fly() on the reference PPNNPPNN octorotor (paper Sections
// 2, 3, 5-7): hover, set-point steps, convergence in the integration step, the
// faulty scenario of Section 7.3 and the mechanism of Case A's loss of
// control, R_S (40), limits and determinism.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <set>
#include <utility>

#include "hamr/allocation/policies.hpp"
#include "hamr/mission/reports.hpp"
#include "hamr/reliability/rbd.hpp"
#include "mission_test_support.hpp"

namespace hamr::mission::test {
namespace {

using sim::idx::phi;
using sim::idx::psi;
using sim::idx::theta;

std::string sci(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

/// A short flight of the reference airframe and controller along `traj`
/// (mission time = the trajectory's duration), no faults.
RunResult fly_short(const sim::Trajectory& traj, const std::string& case_name = "Nominal",
                    double integration_step = 0.0) {
  MissionConfig m = reference_config();
  m.trajectory.duration = traj.duration();
  const MissionModel model = model_of(m, traj);
  const ScenarioConfig s{"short", {}, {case_name}};
  FlyOptions options;
  options.integration_step = integration_step;
  return fly(model, s, m.case_named(case_name), options);
}

/// Climb from the ground to 10 m at 1 m/s, 0.5 m/s^2 (the reference mission's take-off).
sim::Trajectory climb_to_10m() {
  sim::Trajectory t(Eigen::Vector3d::Zero(), 0.0);
  t.climb_to(10.0, 1.0, 0.5);
  return t;
}

// ---- Hover ---------------------------------------------------------------

// Hover at 10 m: once settled, the position error is below 1 cm, the attitude
// is level, and the Nominal allocation (W_inv = I, generalized inverse (27) of
// B_str (29)) shares the weight equally: u_i = m g / 8, because the roll,
// pitch and yaw rows of (29) are orthogonal to the ones vector.
TEST(Flight, HoverHoldsAtTenMetres) {
  sim::Trajectory traj = climb_to_10m();
  const double t_climbed = traj.duration();
  traj.hold(30.0);
  const RunResult r = fly_short(traj);
  ASSERT_FALSE(r.lost_control_at) << r.lost_control_reason;
  const Airframe& af = reference_airframe().airframe;
  const double u_hover = af.mass * af.gravity / 8.0;
  int checked = 0;
  for (const Sample& s : r.samples) {
    if (s.t < t_climbed + 20.0) continue;  // settled: 20 s after the climb
    ++checked;
    EXPECT_LT(s.position_error, 0.01) << "t = " << s.t;
    EXPECT_NEAR(s.x(sim::idx::z), 10.0, 0.01) << "t = " << s.t;
    EXPECT_LT(std::abs(s.x(phi)), 1e-4) << "t = " << s.t;
    EXPECT_LT(std::abs(s.x(theta)), 1e-4) << "t = " << s.t;
    EXPECT_LT(std::abs(s.x(psi)), 1e-4) << "t = " << s.t;
    EXPECT_LT(s.x.segment<3>(sim::idx::vx).norm(), 1e-3) << "t = " << s.t;
    for (int i = 0; i < 8; ++i) EXPECT_NEAR(s.u(i) / u_hover, 1.0, 1e-3) << "rotor " << i + 1 << ", t = " << s.t;
  }
  EXPECT_GE(checked, 40);  // 10 s at the 0.25 s output sample
}

// ---- Set-point steps -----------------------------------------------------
//
// Overshoot bound: both loops of the cascade (Section 3) are LQR designs on
// double integrators x'' = b u with diagonal Q = diag(q1, q2) and R = r. The
// continuous-time closed loop is s^2 + 2 zeta w s + w^2 with w^2 = b sqrt(q1/r)
// and 2 zeta w = sqrt(b^2 q2 / r + 2 w^2), so zeta = sqrt(b^2 q2/(r w^2) + 2)/2
// >= 1/sqrt(2) for every weight: a step overshoots by at most
// exp(-pi zeta / sqrt(1 - zeta^2)) <= exp(-pi) = 4.3 %. The references here
// are smooth rest-to-rest ramps, milder than a step.
constexpr double kMaxOvershoot = 0.0432;  // exp(-pi)

TEST(Flight, LateralMoveSettlesWithoutOvershoot) {
  sim::Trajectory traj = climb_to_10m();
  traj.hold(10.0);
  const double t_start = traj.duration();
  const double step = 5.0;  // along +y
  traj.move_to({0.0, step, 10.0}, 2.0, 0.5);
  const double t_end = traj.duration();
  traj.hold(15.0);
  const RunResult r = fly_short(traj);
  ASSERT_FALSE(r.lost_control_at) << r.lost_control_reason;
  double y_max = -1e9, x_dev = 0.0;
  int settled = 0;
  for (const Sample& s : r.samples) {
    if (s.t < t_start) continue;
    y_max = std::max(y_max, s.x(sim::idx::y));
    x_dev = std::max(x_dev, std::abs(s.x(sim::idx::x)));
    if (s.t >= t_end + 5.0) {  // a few seconds after the reference stops
      ++settled;
      EXPECT_LT(s.position_error, 0.01) << "t = " << s.t;
    }
  }
  EXPECT_GE(settled, 40);
  EXPECT_GT(y_max, step - 0.01);                  // it got there ...
  EXPECT_LT(y_max - step, kMaxOvershoot * step);  // ... without overshooting
  EXPECT_LT(x_dev, 0.01);                         // and did not drift across
  RecordProperty("lateral_overshoot_m", sci(y_max - step));
  RecordProperty("lateral_cross_track_m", sci(x_dev));
}

TEST(Flight, YawTurnSettlesWithoutOvershoot) {
  sim::Trajectory traj = climb_to_10m();
  traj.hold(5.0);
  const double t_start = traj.duration();
  const double turn = std::numbers::pi / 2.0;
  traj.turn_to(turn, 0.3, 0.3);  // the reference mission's yaw rate limit
  const double t_end = traj.duration();
  traj.hold(10.0);
  const RunResult r = fly_short(traj);
  ASSERT_FALSE(r.lost_control_at) << r.lost_control_reason;
  double psi_max = -1e9;
  int settled = 0;
  for (const Sample& s : r.samples) {
    if (s.t < t_start) continue;
    psi_max = std::max(psi_max, s.x(psi));
    EXPECT_LT(s.position_error, 0.01) << "turning in place, t = " << s.t;
    if (s.t >= t_end + 3.0) {
      ++settled;
      EXPECT_NEAR(s.x(psi), turn, 1e-3) << "t = " << s.t;
    }
  }
  EXPECT_GE(settled, 20);
  EXPECT_GT(psi_max, turn - 1e-3);
  EXPECT_LT(psi_max - turn, kMaxOvershoot * turn);
  RecordProperty("yaw_overshoot_rad", sci(psi_max - turn));
}

// ---- Convergence in the plant's integration step ----------------------------

/// |a - b| / max(|a|, |b|) (0 when both are 0).
double relative_difference(double a, double b) {
  const double scale = std::max(std::abs(a), std::abs(b));
  return scale == 0.0 ? 0.0 : std::abs(a - b) / scale;
}

// The RK4 plant step (docs/readings.md, Sampling: the continuous model (7)-(18) needs a step
// finer than t_s_i) is converged: halving it changes the mission results of
// the reference Nominal (fault-free) and B* (faulty) runs by less than 0.1 %.
TEST(Flight, HalvingTheIntegrationStepChangesResultsByLessThanATenthOfAPercent) {
  const MissionConfig& m = reference_config();
  const MissionModel model = model_of(m);
  const std::vector<std::pair<std::string, std::string>> runs = {{"fault_free", "Nominal"}, {"faulty", "B*"}};
  for (const auto& [scenario, c] : runs) {
    SCOPED_TRACE(scenario + "/" + c);
    const ScenarioConfig& s = scenario_named(m, scenario);
    FlyOptions coarse_step, fine_step;
    coarse_step.integration_step = 0.005;
    fine_step.integration_step = 0.0025;
    const RunResult coarse = fly(model, s, m.case_named(c), coarse_step);
    const RunResult fine = fly(model, s, m.case_named(c), fine_step);
    ASSERT_FALSE(coarse.lost_control_at);
    ASSERT_FALSE(fine.lost_control_at);
    EXPECT_LT(relative_difference(coarse.R_s_tf, fine.R_s_tf), 1e-3) << coarse.R_s_tf << " vs " << fine.R_s_tf;
    EXPECT_LT(relative_difference(coarse.rms_position_error, fine.rms_position_error), 1e-3)
        << coarse.rms_position_error << " vs " << fine.rms_position_error;
    ASSERT_EQ(coarse.t_m.size(), 8u);
    ASSERT_EQ(fine.t_m.size(), 8u);
    for (std::size_t i = 0; i < 8; ++i) {
      ASSERT_EQ(coarse.t_m[i].has_value(), fine.t_m[i].has_value()) << "t_m of rotor " << i + 1;
      if (coarse.t_m[i]) {
        EXPECT_LT(relative_difference(*coarse.t_m[i], *fine.t_m[i]), 1e-3)
            << "t_m of rotor " << i + 1 << ": " << *coarse.t_m[i] << " vs " << *fine.t_m[i];
      }
    }
    double dt_m = 0.0;
    for (std::size_t i = 0; i < 8; ++i) {
      if (coarse.t_m[i] && fine.t_m[i]) dt_m = std::max(dt_m, relative_difference(*coarse.t_m[i], *fine.t_m[i]));
    }
    RecordProperty(scenario + "_" + c + "_dR_s_tf", sci(relative_difference(coarse.R_s_tf, fine.R_s_tf)));
    RecordProperty(scenario + "_" + c + "_drms",
                   sci(relative_difference(coarse.rms_position_error, fine.rms_position_error)));
    RecordProperty(scenario + "_" + c + "_dt_m_max", sci(dt_m));
  }
}

// ---- The faulty scenario (Section 7.3) -------------------------------------

// Rotor 1 blocked at 120 s, reported by the FDD 1 s later: Nominal, A2, A*2, B
// and B* recover ("the controller is able to stabilize the system as soon as
// the fault is detected", Section 7.3; only Case A "becomes uncontrollable"):
// none of them loses control, the position error is back under 1 m within
// 10 s of the detection, and recovered_at says from when on it stays there.
TEST(Flight, FaultyScenarioRecoversExceptCaseA) {
  const ReferenceRuns& rr = reference_runs();
  const FaultConfig& fault = scenario_named(reference_config(), "faulty").faults.at(0);
  for (const char* c : {"Nominal", "A2", "A*2", "B*"}) {
    SCOPED_TRACE(c);
    const RunResult& r = rr.get("faulty", c);
    ASSERT_TRUE(r.detection_time);
    EXPECT_NEAR(*r.detection_time, fault.time + reference_config().detection_delay, 1e-9);
    EXPECT_FALSE(r.lost_control_at) << "lost control at " << *r.lost_control_at << " (" << r.lost_control_reason << ")";
    // The last sample at or above 1 m after the detection.
    double last_large = *r.detection_time;
    for (const Sample& s : r.samples) {
      if (s.t >= *r.detection_time && s.position_error >= 1.0) last_large = s.t;
    }
    EXPECT_LE(last_large - *r.detection_time, 10.0);
    RecordProperty(std::string("recovery_") + c, std::to_string(last_large - *r.detection_time));
    // recovered_at is what it claims: from then on every sample is under 1 m.
    ASSERT_TRUE(r.recovered_at);
    EXPECT_GE(*r.recovered_at, *r.detection_time);
    EXPECT_LE(*r.recovered_at - *r.detection_time, 10.0);
    EXPECT_GE(*r.recovered_at, last_large);
    EXPECT_EQ(r.faulty, RotorSet{1});  // rotor 1 (bit 0) declared faulty
    EXPECT_EQ(r.samples.back().R(0), 0.0);
  }
}

// Case B recovers from the fault as the others do (under 1 m within 10 s of
// the detection), but late in the flight, once at least five of its seven
// healthy rotors are past R_th, its weights (43) lean on the least worn
// rotors and the position error grows again (docs/mission.md, "Results"):
// that excursion is wear-out, not the fault, and it stays within the
// loss-of-control criterion.
TEST(Flight, FaultyCaseBRecoversThenWearsOut) {
  const ReferenceRuns& rr = reference_runs();
  const RunResult& r = rr.get("faulty", "B");
  ASSERT_TRUE(r.detection_time);
  EXPECT_FALSE(r.lost_control_at) << r.lost_control_reason;
  const double td = *r.detection_time;
  double back_under = -1.0, excursion = -1.0;
  for (const Sample& s : r.samples) {
    if (s.t < td) continue;
    if (back_under < 0.0 && s.position_error < 1.0) back_under = s.t;
    if (back_under >= 0.0 && s.position_error >= 1.0 && excursion < 0.0) excursion = s.t;
  }
  ASSERT_GE(back_under, 0.0);
  EXPECT_LE(back_under - td, 10.0);
  if (excursion >= 0.0) {
    int worn = 0;
    for (std::size_t i = 1; i < r.t_m.size(); ++i) worn += r.t_m[i] && *r.t_m[i] <= excursion;
    EXPECT_GE(worn, 5) << "excursion at " << excursion << " s";
    RecordProperty("case_B_wear_out_excursion_at", std::to_string(excursion));
  }
  EXPECT_LT(r.max_position_error, reference_config().loss_of_control.max_position_error);
}

// The optional allocation criterion (loss_of_control.max_unallocated for
// unallocated_duration) judges the allocator, not the vehicle, which is why the
// reference mission leaves it off (docs/readings.md, "Loss of control"): on the
// faulty Case B it ends the run while the vehicle is on its path and level.
TEST(Flight, AllocationCriterionEndsRunsTheVehicleSurvives) {
  MissionConfig m = reference_config();
  ASSERT_FALSE(m.loss_of_control.unallocated);
  m.loss_of_control.unallocated = UnallocatedLimit{1.0, 2.0};
  const MissionModel model = model_of(m);
  const RunResult with = fly(model, scenario_named(m, "faulty"), m.case_named("B"));
  ASSERT_TRUE(with.lost_control_at);
  EXPECT_EQ(with.lost_control_reason, "allocation infeasible");
  const Sample& last = with.samples.back();
  EXPECT_DOUBLE_EQ(last.t, *with.lost_control_at);
  EXPECT_LT(last.position_error, 1.0);
  EXPECT_LT(std::max(std::abs(last.x(phi)), std::abs(last.x(theta))), 0.1);
  EXPECT_GT(last.unallocated, 1.0);
  RecordProperty("case_B_allocation_criterion_at", std::to_string(*with.lost_control_at));
  // Without the criterion the same run flies to t_f (FaultyScenarioRecoversExceptCaseA).
  EXPECT_FALSE(reference_runs().get("faulty", "B").lost_control_at);
}

// Beyond the paper: FT (B*'s weights with prioritised desaturation) keeps
// control with the paper's fixed 1 s delay; with the noisy sensors and the
// residual detector rotor 1 is found 0.1 s after the fault (the confirmation
// rule: two samples) and nothing is declared in the fault-free flight.
TEST(Flight, FaultToleranceCaseAndDetectorScenarios) {
  const ReferenceRuns& rr = reference_runs();
  const RunResult& ft = rr.get("faulty", "FT");
  EXPECT_FALSE(ft.lost_control_at) << ft.lost_control_reason;
  EXPECT_EQ(ft.faulty, RotorSet{1});
  for (const char* c : {"B*", "FT"}) {
    SCOPED_TRACE(c);
    const RunResult& d = rr.get("faulty_detector", c);
    EXPECT_FALSE(d.lost_control_at) << d.lost_control_reason;
    ASSERT_TRUE(d.detection_time);
    EXPECT_NEAR(*d.detection_time, 120.1, 1e-9);
    EXPECT_EQ(d.faulty, RotorSet{1});
    EXPECT_EQ(d.diagnosed, RotorSet{1});
    const RunResult& n = rr.get("fault_free_detector", c);
    EXPECT_FALSE(n.lost_control_at) << n.lost_control_reason;
    EXPECT_FALSE(n.detection_time);
    EXPECT_EQ(n.faulty, 0u);
  }
}

// The mechanism of Case A's loss of control (Section 7.3). With R_1 = 0 the
// paths through rotor 1 are gone and rotor 2 is among the most important, so
// Case A (42) restricts it: W_inv,2 = 1 - I_B,2 -> 0. Rotors 1 and 2 form the
// minimal cut set C_1 of (47): restricting both removes controllability.
// Algorithm 2 relaxes the mesh {1,2,5,6} holding the DOWN rotor 1 (48) to
// R = 1, so I_B,2 = 0 and W_inv,2 = 1 (Case A2).
TEST(Flight, CaseAMechanismRestrictsThePartnerOfTheFaultyRotor) {
  const CompiledAirframe& ca = reference_airframe();
  ASSERT_TRUE(ca.structure);
  const reliability::StructureFunction& phi_s = *ca.structure;
  const RotorSet r1 = RotorSet{1} << 0, r2 = RotorSet{1} << 1;
  const auto& cuts = phi_s.min_cut_sets();
  EXPECT_NE(std::find(cuts.begin(), cuts.end(), r1 | r2), cuts.end()) << "{1,2} is a minimal cut set (47)";
  const RotorSet mesh1256 = 0b00110011;
  EXPECT_TRUE(std::any_of(ca.meshes.begin(), ca.meshes.end(),
                          [&](const reliability::Mesh& m) { return m.rotors == mesh1256; }));

  const ReferenceRuns& rr = reference_runs();
  const RunResult& a = rr.get("faulty", "A");
  ASSERT_TRUE(a.detection_time);
  // fly() records the sample at t = detection_time after the reliability step
  // of that time; the next step first sets R_1 = 0 (FDD, Section 7.3), then
  // computes the weights: these are the reliabilities right after detection.
  auto at_detection = std::find_if(a.samples.begin(), a.samples.end(),
                                   [&](const Sample& s) { return std::abs(s.t - *a.detection_time) < 1e-9; });
  ASSERT_NE(at_detection, a.samples.end());
  ASSERT_NE(std::next(at_detection), a.samples.end());
  EXPECT_EQ(std::next(at_detection)->R(0), 0.0);
  Eigen::VectorXd R = at_detection->R;
  EXPECT_GT(R(0), 0.0);
  R(0) = 0.0;
  const int n = 8;
  const std::span<const double> R_span(R.data(), n);

  // Case A: I_B by (41).
  Eigen::VectorXd I_B_A(n);
  phi_s.birnbaum(R_span, {I_B_A.data(), static_cast<std::size_t>(n)});
  const allocation::AllocationWeights W_A = allocation::policy_weights(allocation::Policy::A, I_B_A, R);
  // Case A2: I_B by Algorithm 2, DOWN set by (48).
  RotorSet down = r1;
  for (int i = 0; i < n; ++i) {
    if (R(i) <= reference_config().reliability.R_th) down |= RotorSet{1} << i;
  }
  Eigen::VectorXd scratch(n), I_B_A2(n);
  reliability::relaxed_importance(phi_s, ca.meshes, R_span, down, {scratch.data(), static_cast<std::size_t>(n)},
                                  {I_B_A2.data(), static_cast<std::size_t>(n)});
  const allocation::AllocationWeights W_A2 = allocation::policy_weights(allocation::Policy::A, I_B_A2, R);

  // Cross-check with the literal (40): I_B,2 = R_S(1_2) - R_S(0_2), and with
  // R_1 = 0, R_S(0_2) = 0 (cut set {1,2}), so W_inv,2 = 1 - R_S(R_1 = 0, R_2 = 1).
  EXPECT_NEAR(I_B_A(1), eq41_birnbaum(R, 1), 1e-12);
  Eigen::VectorXd R_up2 = R;
  R_up2(1) = 1.0;
  EXPECT_NEAR(W_A.W1_inv(1), 1.0 - eq40_system_reliability(R_up2), 1e-12);

  // Restricted in Case A, free in Case A2. With R_1 = 0 every path through
  // rotor 5 is gone ({1,3,5,7}, {1,4,5,8}), so I_B,5 = 0 and Case A leaves
  // rotor 5 free (W = 1) while it restricts rotor 2, its partner in the cut
  // set {1,2}, more than any rotor but 6.
  EXPECT_NEAR(W_A.W1_inv(4), 1.0, 1e-12);
  for (int i : {2, 3, 4, 6, 7}) {
    EXPECT_LT(W_A.W1_inv(1), W_A.W1_inv(i)) << "rotor " << i + 1 << ": " << W_A.W1_inv.transpose();
  }
  EXPECT_NEAR(W_A2.W1_inv(1), 1.0, 1e-12);
  for (int i : {0, 1, 4, 5}) EXPECT_NEAR(I_B_A2(i), 0.0, 1e-12) << "rotor " << i + 1 << " in the relaxed mesh";
  RecordProperty("W_A_rotor2", std::to_string(W_A.W1_inv(1)));
  // "The most important rotors are 2 and 6 because they belong to the active
  // paths" (Section 7.3): the two largest I_B of Case A, so the two most
  // restricted rotors.
  std::vector<int> order{0, 1, 2, 3, 4, 5, 6, 7};
  std::sort(order.begin(), order.end(), [&](int i, int j) { return I_B_A(i) > I_B_A(j); });
  EXPECT_EQ(std::set<int>(order.begin(), order.begin() + 2), (std::set<int>{1, 5})) << I_B_A.transpose();
}

// Whatever Case A does in the faulty scenario, it is reported consistently.
TEST(Flight, FaultyCaseAResultIsConsistent) {
  const ReferenceRuns& rr = reference_runs();
  const RunResult& a = rr.get("faulty", "A");
  const double t_fault = scenario_named(reference_config(), "faulty").faults.at(0).time;
  const nlohmann::json j = table2_json(rr.runs);
  const nlohmann::json& ja = j.at("faulty").at("A");
  if (a.lost_control_at) {
    RecordProperty("case_A_lost_control_at", std::to_string(*a.lost_control_at));
    EXPECT_GT(*a.lost_control_at, t_fault);
    EXPECT_FALSE(a.lost_control_reason.empty());
    EXPECT_DOUBLE_EQ(a.final_time, *a.lost_control_at);
    EXPECT_DOUBLE_EQ(a.samples.back().t, *a.lost_control_at);
    EXPECT_FALSE(a.recovered_at);
    ASSERT_TRUE(ja.at("lost_control_at").is_number());
    EXPECT_DOUBLE_EQ(ja.at("lost_control_at").get<double>(), *a.lost_control_at);
    EXPECT_EQ(ja.at("lost_control_reason").get<std::string>(), a.lost_control_reason);
  } else {
    EXPECT_TRUE(ja.at("lost_control_at").is_null());
    EXPECT_DOUBLE_EQ(a.final_time, reference_config().trajectory.duration);
  }
}

// ---- System reliability (40) -------------------------------------------------

// The first sample's R_S is eq. (40) at the Table 3 initial reliabilities; and
// (40) holds at every recorded sample of every run.
TEST(Flight, SystemReliabilityIsEquation40) {
  const ReferenceRuns& rr = reference_runs();
  const auto& R0 = reference_config().initial_reliability;
  const Eigen::VectorXd R0v = Eigen::Map<const Eigen::VectorXd>(R0.data(), 8);
  for (const RunResult& r : rr.runs) {
    SCOPED_TRACE(r.scenario + "/" + r.case_name);
    ASSERT_FALSE(r.samples.empty());
    const Sample& s0 = r.samples.front();
    EXPECT_EQ(s0.t, 0.0);
    EXPECT_EQ(s0.R, R0v);
    EXPECT_NEAR(s0.R_S, eq40_system_reliability(R0v), 1e-12);
    for (const Sample& s : r.samples) EXPECT_NEAR(s.R_S, eq40_system_reliability(s.R), 1e-12) << "t = " << s.t;
    EXPECT_NEAR(r.R_s_tf, r.samples.back().R_S, 1e-12);
  }
}

// ---- Limits and sanity ---------------------------------------------------------

TEST(Flight, FaultFreeRunsNeverLoseControl) {
  const ReferenceRuns& rr = reference_runs();
  for (const char* c : {"Nominal", "A", "A*", "B", "B*"}) {
    const RunResult& r = rr.get("fault_free", c);
    EXPECT_FALSE(r.lost_control_at) << c << ": " << r.lost_control_reason;
    EXPECT_FALSE(r.detection_time) << c;
    EXPECT_EQ(r.faulty, RotorSet{0}) << c;
    EXPECT_DOUBLE_EQ(r.final_time, reference_config().trajectory.duration) << c;
    EXPECT_NEAR(r.samples.back().t, reference_config().trajectory.duration, 1e-9) << c;
  }
}

TEST(Flight, ThrustsStayWithinLimitsAndNothingIsNaN) {
  const ReferenceRuns& rr = reference_runs();
  const Eigen::VectorXd u_max = reference_airframe().airframe.u_max();
  for (const RunResult& r : rr.runs) {
    SCOPED_TRACE(r.scenario + "/" + r.case_name);
    int bad = 0;
    for (const Sample& s : r.samples) {
      ASSERT_EQ(s.u.size(), 8);
      ASSERT_EQ(s.R.size(), 8);
      const bool finite = std::isfinite(s.t) && s.x.allFinite() && s.position_ref.allFinite() &&
                          std::isfinite(s.yaw_ref) && s.u.allFinite() && s.R.allFinite() && std::isfinite(s.R_S) &&
                          std::isfinite(s.position_error) && std::isfinite(s.unallocated);
      const bool in_limits = (s.u.array() >= 0.0).all() && (s.u.array() <= u_max.array()).all();
      const bool probabilities =
          (s.R.array() >= 0.0).all() && (s.R.array() <= 1.0).all() && s.R_S >= 0.0 && s.R_S <= 1.0;
      if (!(finite && in_limits && probabilities) && bad++ < 5) {
        ADD_FAILURE() << "t = " << s.t << ": finite " << finite << ", thrust in [0, u_max] " << in_limits
                      << ", probabilities " << probabilities << ", u = " << s.u.transpose();
      }
    }
    EXPECT_EQ(bad, 0);
    EXPECT_TRUE(std::isfinite(r.rms_position_error) && std::isfinite(r.R_s_tf));
  }
}

// Thrusts of a blocked rotor (xi = 0, Section 7.3) are zero from the fault on.
TEST(Flight, BlockedRotorDeliversNoThrust) {
  const ReferenceRuns& rr = reference_runs();
  const double t_fault = scenario_named(reference_config(), "faulty").faults.at(0).time;
  for (const char* c : {"Nominal", "A2", "B"}) {
    for (const Sample& s : rr.get("faulty", c).samples) {
      if (s.t > t_fault) {
        EXPECT_EQ(s.u(0), 0.0) << c << ", t = " << s.t;
      } else if (s.t > 10.0) {
        EXPECT_GT(s.u(0), 0.0) << c << ", t = " << s.t;
      }
    }
  }
}

// ---- Determinism ------------------------------------------------------------

TEST(Flight, FlyingTheSameCaseTwiceGivesIdenticalResults) {
  const MissionConfig& m = reference_config();
  const MissionModel model = model_of(m);
  const ScenarioConfig& s = scenario_named(m, "faulty");
  const RunResult a = fly(model, s, m.case_named("A*2"));
  const RunResult b = fly(model, s, m.case_named("A*2"));
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (std::size_t k = 0; k < a.samples.size(); ++k) {
    const Sample &p = a.samples[k], &q = b.samples[k];
    ASSERT_TRUE(p.t == q.t && p.x == q.x && p.position_ref == q.position_ref && p.yaw_ref == q.yaw_ref && p.u == q.u &&
                p.R == q.R && p.R_S == q.R_S && p.position_error == q.position_error && p.unallocated == q.unallocated)
        << "sample " << k << " differs";
  }
  EXPECT_EQ(a.R_s_tf, b.R_s_tf);
  EXPECT_EQ(a.t_m, b.t_m);
  EXPECT_EQ(a.rms_position_error, b.rms_position_error);
  EXPECT_EQ(a.recovered_at, b.recovered_at);
  EXPECT_EQ(a.steps_redefined, b.steps_redefined);
  EXPECT_EQ(a.steps_saturated, b.steps_saturated);
  // And the same as the run of the whole mission (no state shared between runs).
  const RunResult& c = reference_runs().get("faulty", "A*2");
  EXPECT_EQ(a.R_s_tf, c.R_s_tf);
  EXPECT_EQ(a.t_m, c.t_m);
}

// ---- The reading on real signals (docs/prognostics.md, "The load-rate signal") ----

namespace noisy_reading {

/// t_m after t_f counts as t_f (as in the calibration's residuals).
double t_m_or_tf(const std::optional<double>& t) { return t ? *t : 684.0; }

/// Largest relative change of R_S(t_f) and of a healthy rotor's t_m from `b` to `a`.
std::pair<double, double> change(const RunResult& a, const RunResult& b) {
  double d_tm = 0.0;
  for (std::size_t i = 0; i < a.t_m.size(); ++i) {
    if (contains(a.faulty, static_cast<int>(i))) continue;
    d_tm = std::max(d_tm, std::abs(t_m_or_tf(a.t_m[i]) / t_m_or_tf(b.t_m[i]) - 1.0));
  }
  return {a.R_s_tf / b.R_s_tf - 1.0, d_tm};
}

}  // namespace noisy_reading

// With the noisy sensors and the aligned Kalman estimator, the Nominal, B*
// and FT flights of both reference scenarios end within 25 % of the
// exact-state flight's R_S(t_f), every t_m within 10 % (issue criteria; the
// study over seeds 1-20 is examples/octorotor_reference/noise_study.yaml).
// Under the literal reading of the rate term (rate_cutoff = rate_gate = 0)
// the same noisy flight ends below 1 % of it.
TEST(Flight, NoisyFlightsReadAsTheirExactStateFlights) {
  using noisy_reading::change;
  const ReferenceRuns& rr = reference_runs();
  const MissionConfig& m = reference_config();
  ASSERT_GT(m.reliability.rate_cutoff, 0.0);
  ASSERT_GT(m.reliability.rate_gate, 0.0);
  for (const char* name : {"fault_free", "faulty"}) {
    const ScenarioConfig& exact_state = scenario_named(m, name);
    ScenarioConfig s = exact_state;
    for (const char* c : {"Nominal", "B*", "FT"}) {
      const RunResult exact = fly(rr.model, exact_state, m.case_named(c));  // FT is not in the fault-free scenario
      for (std::uint64_t seed : {2u, 3u}) {
        SensorsConfig sensors;
        sensors.enabled = true;
        sensors.seed = seed;
        s.sensors = sensors;
        SCOPED_TRACE(std::string(name) + " seed " + std::to_string(seed) + " " + c);
        const RunResult noisy = fly(rr.model, s, m.case_named(c));
        ASSERT_FALSE(noisy.lost_control_at) << noisy.lost_control_reason;
        const auto [d_rs, d_tm] = change(noisy, exact);
        EXPECT_LT(std::abs(d_rs), 0.25);
        EXPECT_LT(d_tm, 0.10);
      }
    }
  }
  // The literal reading on the same noisy fault-free Nominal flight.
  MissionConfig literal = m;
  literal.reliability.rate_cutoff = 0.0;
  literal.reliability.rate_gate = 0.0;
  literal.reliability.udot_ref_per_umax = 1.75599;  // its fit to the fault-free row
  const MissionModel model = model_of(literal, rr.model.trajectory);
  ScenarioConfig s = scenario_named(literal, "fault_free");
  SensorsConfig sensors;
  sensors.enabled = true;
  s.sensors = sensors;
  const RunResult exact = fly(model, scenario_named(literal, "fault_free"), literal.case_named("Nominal"));
  const RunResult noisy = fly(model, s, literal.case_named("Nominal"));
  EXPECT_LT(noisy.R_s_tf, 0.01 * exact.R_s_tf);
}

// Halving the controller's inner sample leaves the fault-free flights'
// reading within 10 % (exact state and sensors). The LQR is designed for the
// new sample, so this is a different closed loop; the faulty B* and FT
// flights, whose blind second the faster loop flies differently, move by
// 8-10 % already without noise (docs/prognostics.md) and are not checked here.
TEST(Flight, HalvingTheInnerSampleKeepsTheFaultFreeReading) {
  using noisy_reading::change;
  const ReferenceRuns& rr = reference_runs();
  MissionConfig half = reference_config();
  half.controller.inner_sample = 0.025;
  const MissionModel model = model_of(half, rr.model.trajectory);
  ScenarioConfig s = scenario_named(half, "fault_free");
  for (const char* c : {"Nominal", "B*"}) {
    SCOPED_TRACE(c);
    const RunResult exact = fly(model, s, half.case_named(c));
    const auto [d_rs, d_tm] = change(exact, rr.get("fault_free", c));
    EXPECT_LT(std::abs(d_rs), 0.10);
    EXPECT_LT(d_tm, 0.10);
  }
  ScenarioConfig noisy_full = scenario_named(reference_config(), "fault_free");
  SensorsConfig sensors;
  sensors.enabled = true;
  sensors.seed = 4;
  noisy_full.sensors = sensors;
  s.sensors = sensors;
  const RunResult full = fly(rr.model, noisy_full, reference_config().case_named("Nominal"));
  const RunResult halved = fly(model, s, half.case_named("Nominal"));
  const auto [d_rs, d_tm] = change(halved, full);
  EXPECT_LT(std::abs(d_rs), 0.10);
  EXPECT_LT(d_tm, 0.10);
}

}  // namespace
}  // namespace hamr::mission::test
