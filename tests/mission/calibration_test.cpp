// The calibration of the prognostics reading (calibration.hpp): the replay of
// (34)-(37) on the Nominal flight's thrusts is exactly what fly() computes,
// the residuals and cost follow their definition, the fit recovers a known
// constant, the mission file holds the fitted constant of the given row of
// Table 2, and observation files are read strictly.

#include "hamr/mission/calibration_fit.hpp"
#include "hamr/mission/calibration_report.hpp"

#include <cmath>

#include "mission_test_support.hpp"

namespace hamr::mission::test {
namespace {

/// The reference mission's Nominal flight, recorded every inner sample, once.
const NominalFlight& reference_flight() {
  static const NominalFlight f = nominal_flight(reference_runs().model, table2_nominal_fault_free());
  return f;
}

// The Nominal case (W_inv = I) does not use the reliabilities, so replaying
// (34)-(37) on its thrusts gives bit for bit what fly() computed in flight.
TEST(Calibration, ReplayIsWhatTheFlightComputed) {
  const NominalFlight& f = reference_flight();
  EXPECT_EQ(f.scenario, "fault_free");
  EXPECT_EQ(f.case_name, "Nominal");
  EXPECT_EQ(f.u.cols(), std::lround(684.0 / 0.05));
  const RunResult& flown = reference_runs().get("fault_free", "Nominal");
  const Replay r = replay(reference_airframe(), f, reference_config().reliability);
  EXPECT_EQ(r.R_s_tf, flown.R_s_tf);
  ASSERT_EQ(r.t_m.size(), 8u);
  for (std::size_t i = 0; i < 8; ++i) {
    if (flown.t_m[i]) {
      EXPECT_EQ(r.t_m[i], *flown.t_m[i]) << "rotor " << i + 1;
    } else {
      EXPECT_LT(r.t_m[i], 0.0) << "rotor " << i + 1;
    }
    // Lambda(t_f) by term adds up to -ln(R_i / R_i^0), and the time average lies in [0, 1].
    const double R_i = flown.samples.back().R(static_cast<Eigen::Index>(i));
    EXPECT_NEAR(r.terms[i].total(), std::log(f.R0(static_cast<Eigen::Index>(i)) / R_i), 1e-12);
    EXPECT_NEAR(r.terms[i].baseline, reference_config().reliability.lambda0 * 684.0, 1e-12);
    EXPECT_GT(r.G_u(static_cast<Eigen::Index>(i)), 0.0);
    EXPECT_LT(r.G_u(static_cast<Eigen::Index>(i)), 1.0);
    EXPECT_GE(r.max_G_du(static_cast<Eigen::Index>(i)), r.G_du(static_cast<Eigen::Index>(i)));
    EXPECT_LT(r.max_G_du(static_cast<Eigen::Index>(i)), 1.0);
  }
}

// Residuals: (got - observed) / observed, a t_m after t_f counting t_f, a
// rotor observed after t_f but reaching R_th counting (t_m - t_f) / t_f;
// unobserved rotors are left out; the cost is the sum of squares.
TEST(Calibration, ResidualsFollowTheirDefinition) {
  Replay r;
  r.R_s_tf = 0.3;
  r.t_m = {400.0, 600.0, -1.0, -1.0};
  Observation o;
  o.source = "test";
  o.R_s_tf = 0.25;
  o.t_m = {{true, 500.0}, {true, std::nullopt}, {true, 342.0}, {false, std::nullopt}};
  const std::vector<Residual> rs = residuals(r, o, 684.0);
  ASSERT_EQ(rs.size(), 4u);
  EXPECT_EQ(rs[0].quantity, "R_s(t_f)");
  EXPECT_NEAR(rs[0].relative, (0.3 - 0.25) / 0.25, 1e-15);
  EXPECT_EQ(rs[1].quantity, "t_m r1");
  EXPECT_NEAR(rs[1].relative, (400.0 - 500.0) / 500.0, 1e-15);
  EXPECT_EQ(rs[2].quantity, "t_m r2");
  EXPECT_EQ(rs[2].observed, "-");
  EXPECT_NEAR(rs[2].relative, (600.0 - 684.0) / 684.0, 1e-15);
  EXPECT_EQ(rs[3].quantity, "t_m r3");
  EXPECT_EQ(rs[3].got, "-");
  EXPECT_NEAR(rs[3].relative, (684.0 - 342.0) / 342.0, 1e-15);
  double sum = 0.0;
  for (const Residual& x : rs) sum += x.relative * x.relative;
  EXPECT_DOUBLE_EQ(cost(rs), sum);
  // After t_f both ways: no residual.
  r.t_m[1] = -1.0;
  EXPECT_EQ(residuals(r, o, 684.0)[2].relative, 0.0);
}

// The fit recovers a constant from an observation that the model produced
// with it: R_S(t_f) and every t_m of a replay at c = 3 / s.
TEST(Calibration, FitRecoversAKnownConstant) {
  const NominalFlight& f = reference_flight();
  reliability::ReliabilityParameters truth = reference_config().reliability;
  truth.udot_ref_per_umax = 3.0;
  const Replay r = replay(reference_airframe(), f, truth);
  Observation o;
  o.source = "synthetic";
  o.R_s_tf = r.R_s_tf;
  for (double t : r.t_m) o.t_m.push_back({true, t < 0.0 ? std::optional<double>() : t});
  reliability::ReliabilityParameters start = reference_config().reliability;
  start.udot_ref_per_umax = 100.0;
  int lines = 0;
  const FitResult fitted =
      fit(reference_airframe(), {{o, f}}, start, {FreeConstant::c}, [&](const std::string&) { ++lines; });
  EXPECT_NEAR(fitted.parameters.udot_ref_per_umax, 3.0, 1e-4);
  EXPECT_LT(fitted.cost, 1e-10);
  EXPECT_GT(lines, 0);
  EXPECT_TRUE(fitted.at_bound.empty());
  // Only the fitted constant moved.
  EXPECT_EQ(fitted.parameters.beta, start.beta);
  EXPECT_EQ(fitted.parameters.gamma, start.gamma);
}

// The mission file holds the calibration's result for the given row of
// Table 2 (nominal, fault-free): fitting again from it ends at the same c
// (to the pattern search's resolution) and no lower cost.
TEST(Calibration, MissionFileHoldsTheFittedConstantOfTable2) {
  const NominalFlight& f = reference_flight();
  const Observation row = table2_nominal_fault_free();
  const reliability::ReliabilityParameters& stored = reference_config().reliability;
  const double stored_cost = cost(residuals(replay(reference_airframe(), f, stored), row, f.t_f));
  const FitResult fitted = fit(reference_airframe(), {{row, f}}, stored, {FreeConstant::c});
  EXPECT_NEAR(fitted.parameters.udot_ref_per_umax, stored.udot_ref_per_umax, 1e-4 * stored.udot_ref_per_umax);
  EXPECT_GE(fitted.cost, stored_cost - 1e-9);
  RecordProperty("table2_cost", std::to_string(stored_cost));
}

TEST(Calibration, Table2RowIsTheGivenRow) {
  const Observation o = table2_nominal_fault_free();
  ASSERT_TRUE(o.R_s_tf);
  EXPECT_EQ(*o.R_s_tf, 0.269);
  ASSERT_EQ(o.t_m.size(), 8u);
  const std::vector<std::optional<double>> expected = {448.0, {}, {}, {}, 660.0, {}, {}, 279.0};
  for (std::size_t i = 0; i < 8; ++i) {
    EXPECT_TRUE(o.t_m[i].observed);
    EXPECT_EQ(o.t_m[i].time, expected[i]) << "rotor " << i + 1;
  }
}

TEST(Calibration, FreeConstantsOfEachReading) {
  using reliability::LoadReading;
  EXPECT_EQ(default_free_constants(LoadReading::TimeAverage), std::vector<FreeConstant>{FreeConstant::c});
  EXPECT_EQ(default_free_constants(LoadReading::TimeConstant),
            (std::vector<FreeConstant>{FreeConstant::tau_u, FreeConstant::tau_du}));
  EXPECT_EQ(parse_free_constants("c,beta", LoadReading::TimeAverage),
            (std::vector<FreeConstant>{FreeConstant::c, FreeConstant::beta}));
  EXPECT_EQ(parse_free_constants("tau_du, beta", LoadReading::TimeConstant),
            (std::vector<FreeConstant>{FreeConstant::tau_du, FreeConstant::beta}));
  EXPECT_EQ(default_free_constants(LoadReading::Instantaneous), std::vector<FreeConstant>{FreeConstant::c});
  EXPECT_EQ(parse_free_constants("c,beta", LoadReading::InstantaneousRate),
            (std::vector<FreeConstant>{FreeConstant::c, FreeConstant::beta}));
  EXPECT_THROW(parse_free_constants("tau_du", LoadReading::InstantaneousLoad), std::invalid_argument);
  EXPECT_THROW(parse_free_constants("tau_u", LoadReading::TimeAverage), std::invalid_argument);
  EXPECT_THROW(parse_free_constants("c", LoadReading::TimeConstant), std::invalid_argument);
  EXPECT_THROW(parse_free_constants("c,c", LoadReading::TimeAverage), std::invalid_argument);
  EXPECT_THROW(parse_free_constants("delta", LoadReading::TimeAverage), std::invalid_argument);
  EXPECT_THROW(parse_free_constants("", LoadReading::TimeAverage), std::invalid_argument);
  reliability::ReliabilityParameters p;
  for (FreeConstant k :
       {FreeConstant::c, FreeConstant::beta, FreeConstant::gamma, FreeConstant::tau_u, FreeConstant::tau_du}) {
    set(p, k, 7.5);
    EXPECT_EQ(get(p, k), 7.5) << to_string(k);
  }
}

// ---- Observation files ---------------------------------------------------------

Observation load_text(const TempDir& dir, const std::string& name, const std::string& text) {
  const fs::path p = dir.path() / name;
  write_text(p, text);
  return load_observation(p.string(), 8, 684.0);
}

InputError load_error_text(const TempDir& dir, const std::string& name, const std::string& text) {
  return expect_input_error([&] { (void)load_text(dir, name, text); });
}

TEST(Calibration, ObservationYamlAndCsvReadTheSameRow) {
  TempDir dir("obs");
  const Observation y = load_text(dir, "row.yaml",
                                  "scenario: fault_free\ncase: Nominal\nR_s_tf: 0.269\n"
                                  "t_m: [448, after, '-', after, 660, ~, after, 279]\n");
  const Observation c =
      load_text(dir, "row.csv",
                "# Table 2, nominal fault-free\nquantity,observed\nscenario,fault_free\ncase,Nominal\n"
                "R_s_tf,0.269\nt_m_1,448\nt_m_2,after\nt_m_3,-\nt_m_4,after\nt_m_5,660\nt_m_7,after\n"
                "t_m_8,279\n");
  for (const Observation* o : {&y, &c}) {
    EXPECT_EQ(o->scenario, "fault_free");
    EXPECT_EQ(o->case_name, "Nominal");
    ASSERT_TRUE(o->R_s_tf);
    EXPECT_EQ(*o->R_s_tf, 0.269);
    ASSERT_EQ(o->t_m.size(), 8u);
    EXPECT_EQ(o->t_m[0].time, std::optional<double>(448.0));
    EXPECT_TRUE(o->t_m[1].observed);
    EXPECT_FALSE(o->t_m[1].time);
    EXPECT_TRUE(o->t_m[2].observed);
    EXPECT_FALSE(o->t_m[5].observed);  // null / absent: not observed
    EXPECT_EQ(o->t_m[7].time, std::optional<double>(279.0));
  }
}

TEST(Calibration, BadObservationFilesAreErrorsNamingTheElement) {
  TempDir dir("obs");
  struct Case {
    std::string name, text, element, problem;
  };
  const std::vector<Case> cases = {
      {"a.yaml", "R_s_tf: 1.5\n", "R_s_tf", "(0, 1]"},
      // An observed R_s of 0: the cost divides by it (it was a fit of cost inf).
      {"a0.yaml", "R_s_tf: 0\n", "R_s_tf", "must lie in (0, 1]: the cost divides by it"},
      {"a0.csv", "quantity,observed\nR_s_tf,0.0\n", "line 2", "must lie in (0, 1]: the cost divides by it"},
      {"b.yaml", "t_m: [1, 2]\n", "t_m", "has 2 entries"},
      {"c.yaml", "t_m: [448, soon, 1, 1, 1, 1, 1, 1]\n", "t_m[1]", "'soon'"},
      {"d.yaml", "t_m: [448, 700, 1, 1, 1, 1, 1, 1]\n", "t_m[1]", "[0, t_f"},
      {"e.yaml", "R_s: 0.3\n", "R_s", "unknown key"},
      {"f.yaml", "case: Nominal\n", "document", "observes nothing"},
      {"g.csv", "quantity,observed\nR_s_tf,0.2x\n", "line 2", "must be a number"},
      {"h.csv", "quantity,observed\nt_m_9,100\n", "line 2", "names no rotor"},
      {"i.csv", "quantity,observed\nt_m_1,100\nt_m_1,200\n", "line 3", "repeats"},
      {"j.csv", "R_s_tf,0.2\n", "line 1", "header"},
      {"k.csv", "quantity,observed\nR_s_tf,0.2,3\n", "line 2", "two fields"},
      {"l.csv", "quantity,observed\nwind,3\n", "line 2", "unknown quantity"},
      {"m.csv", "", "document", "is empty"},
      {"n.csv", "quantity,observed\nt_m_1,nan\n", "line 2", "must be a time"},
      {"o.txt", "R_s_tf: 0.2\n", "file", "unknown format"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const InputError e = load_error_text(dir, c.name, c.text);
    EXPECT_EQ(e.file(), (dir.path() / c.name).string());
    EXPECT_EQ(e.element(), c.element);
    EXPECT_NE(e.problem().find(c.problem), std::string::npos) << e.problem();
  }
  const InputError missing =
      expect_input_error([&] { (void)load_observation((dir.path() / "none.csv").string(), 8, 684.0); });
  EXPECT_EQ(missing.element(), "file");
}

// The flight to calibrate on must be fault-free and Nominal.
TEST(Calibration, CalibrationFlightMustBeNominal) {
  Observation o = table2_nominal_fault_free();
  o.scenario = "fault_free";
  o.case_name = "B";
  const InputError b = expect_input_error([&] { (void)nominal_flight(reference_runs().model, o); });
  EXPECT_EQ(b.element(), "cases.B");
  // A case or scenario the observation names and the mission lacks is the observation's problem.
  o.case_name = "C";
  const InputError c = expect_input_error([&] { (void)nominal_flight(reference_runs().model, o); });
  EXPECT_EQ(c.file(), o.source);
  EXPECT_EQ(c.element(), "case");
  o.case_name.clear();
  o.scenario = "nowhere";
  const InputError s = expect_input_error([&] { check_observation(reference_config(), o); });
  EXPECT_EQ(s.file(), o.source);
  EXPECT_EQ(s.element(), "scenario");
  // A row whose faults no scenario has.
  Observation other = table2_nominal_faulty();
  other.faults[0].time = 200.0;
  const InputError none = expect_input_error([&] { (void)nominal_flight(reference_runs().model, other); });
  EXPECT_EQ(none.element(), "scenarios");
}

/// The reference mission's faulty Nominal flight, recorded every inner sample, once.
const NominalFlight& faulty_flight() {
  static const NominalFlight f = nominal_flight(reference_runs().model, table2_nominal_faulty());
  return f;
}

// The faulty row (Table 2, Section 7.3): the nominal case with rotor 1
// failing at 120 s, R_s(t_f) 0.069, t_m r2 443, r5 626, r8 238 s, rotors 3,
// 4, 6, 7 after t_f; rotor 1 is the faulty one, not observed.
TEST(Calibration, Table2FaultyRowIsTheGivenRow) {
  const Observation o = table2_nominal_faulty();
  ASSERT_TRUE(o.R_s_tf);
  EXPECT_EQ(*o.R_s_tf, 0.069);
  ASSERT_EQ(o.faults.size(), 1u);
  EXPECT_EQ(o.faults[0].rotor, 1);
  EXPECT_EQ(o.faults[0].time, 120.0);
  EXPECT_EQ(o.faults[0].effectiveness, 0.0);
  ASSERT_EQ(o.t_m.size(), 8u);
  EXPECT_FALSE(o.t_m[0].observed);
  const std::vector<std::optional<double>> expected = {{}, 443.0, {}, {}, 626.0, {}, {}, 238.0};
  for (std::size_t i = 1; i < 8; ++i) {
    EXPECT_TRUE(o.t_m[i].observed);
    EXPECT_EQ(o.t_m[i].time, expected[i]) << "rotor " << i + 1;
  }
  EXPECT_EQ(table2_observations().size(), 2u);
}

// With a fault, the replay sets the diagnosed rotor faulty at the sample the
// flight did, and gives bit for bit what fly() computed; the terms before
// the fault plus the growth after it are the terms at t_f.
TEST(Calibration, ReplayOfTheFaultyFlightIsWhatTheFlightComputed) {
  const NominalFlight& f = faulty_flight();
  EXPECT_EQ(f.scenario, "faulty");
  EXPECT_EQ(f.case_name, "Nominal");
  // The oracle reports 1 s after the fault: R_1 = 0 before the step at 121 s.
  EXPECT_EQ(f.fault_step(), std::lround(121.0 / 0.05));
  EXPECT_EQ(f.faulty_from[0], f.fault_step());
  for (std::size_t i = 1; i < 8; ++i) EXPECT_LT(f.faulty_from[i], 0);
  const RunResult& flown = reference_runs().get("faulty", "Nominal");
  const Replay r = replay(reference_airframe(), f, reference_config().reliability);
  EXPECT_EQ(r.R_s_tf, flown.R_s_tf);
  for (std::size_t i = 1; i < 8; ++i) {
    if (flown.t_m[i]) {
      EXPECT_EQ(r.t_m[i], *flown.t_m[i]) << "rotor " << i + 1;
    } else {
      EXPECT_LT(r.t_m[i], 0.0) << "rotor " << i + 1;
    }
  }
  EXPECT_DOUBLE_EQ(r.fault_time, 121.0);
  ASSERT_EQ(r.terms_before_fault.size(), 8u);
  // Rotor 1 is frozen at the fault; every other rotor keeps wearing.
  EXPECT_EQ(r.terms_before_fault[0].total(), r.terms[0].total());
  for (std::size_t i = 1; i < 8; ++i) {
    EXPECT_GT(r.terms[i].total(), r.terms_before_fault[i].total());
    EXPECT_NEAR(r.terms_before_fault[i].baseline, reference_config().reliability.lambda0 * 121.0, 1e-12);
  }
  const std::string report = calibration_report(r, table2_nominal_faulty(), f.t_f);
  EXPECT_NE(report.find("Shares of Lambda before the fault (0 .. 121 s)"), std::string::npos);
}

// One set of constants for every point: the total cost is the sum of the
// points' costs, and the fit minimises it.
TEST(Calibration, FitToBothRowsMinimisesTheTotalCost) {
  const std::vector<CalibrationPoint> points{{table2_nominal_fault_free(), reference_flight()},
                                             {table2_nominal_faulty(), faulty_flight()}};
  const reliability::ReliabilityParameters& stored = reference_config().reliability;
  double sum = 0.0;
  for (const CalibrationPoint& pt : points) {
    sum += cost(residuals(replay(reference_airframe(), pt.flight, stored), pt.observation, pt.flight.t_f));
  }
  EXPECT_DOUBLE_EQ(total_cost(reference_airframe(), points, stored), sum);
  const FitResult both = fit(reference_airframe(), points, stored, {FreeConstant::c});
  EXPECT_LE(both.cost, sum + 1e-12);
  EXPECT_NEAR(both.cost, total_cost(reference_airframe(), points, both.parameters), 1e-12);
  EXPECT_THROW((void)fit(reference_airframe(), {}, stored, {FreeConstant::c}), std::invalid_argument);
  RecordProperty("two_row_cost", std::to_string(both.cost));
}

}  // namespace
}  // namespace hamr::mission::test
