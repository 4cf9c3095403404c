// Tests of the Pareto front of `hamr pareto` (pareto.hpp): the sweep of the
// reference mission's optimal case, the front and the distances on literal
// points.

#include "hamr/mission/pareto.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "hamr/core/error.hpp"
#include "mission_test_support.hpp"

namespace hamr::mission {
namespace {

using test::reference_config;

// The reference mission's case Optimal is swept as Optimal_w000 .. Optimal_w100
// in both scenarios that list it; only those scenarios fly; rotor 8 (R_0 0.72) is the weakest.
TEST(Pareto, SweepOfTheReferenceMission) {
  const MissionConfig s = pareto_mission(reference_config(), 11);
  ASSERT_EQ(s.scenarios.size(), 2u);
  EXPECT_EQ(s.scenarios[0].name, "fault_free");
  EXPECT_EQ(s.scenarios[0].cases.size(), 5u + 11u);
  EXPECT_EQ(s.scenarios[1].cases.size(), 8u + 11u);
  EXPECT_EQ(s.case_named("Optimal_w030").weight, 0.3);
  EXPECT_EQ(s.case_named("Optimal_w100").weight, 1.0);
  EXPECT_EQ(s.case_named("Optimal_w000").concentration, reference_config().case_named("Optimal").concentration);
  EXPECT_EQ(weakest_rotor(s), 7);
  EXPECT_THROW(pareto_mission(reference_config(), 1), InputError);
}

RunResult run(const std::string& c, double R_S, std::optional<double> t_m8) {
  RunResult r;
  r.scenario = "fault_free";
  r.case_name = c;
  r.R_s_tf = R_S;
  r.t_m.assign(8, std::nullopt);
  r.t_m[7] = t_m8;
  return r;
}

// Front: the swept points no other swept point dominates; d(P) of pareto.hpp.
TEST(Pareto, FrontAndDistances) {
  MissionConfig s = pareto_mission(reference_config(), 3);  // Optimal_w000, _w050, _w100
  const std::vector<RunResult> runs{run("A*", 0.30, 250.0), run("Nominal", 0.20, 300.0),
                                    run("Optimal_w000", 0.25, 260.0), run("Optimal_w050", 0.24, 250.0),
                                    run("Optimal_w100", 0.22, std::nullopt)};
  const std::vector<ParetoPoint> p = pareto_points(runs, s);
  ASSERT_EQ(p.size(), 5u);
  EXPECT_FALSE(p[0].swept);
  EXPECT_TRUE(p[2].on_front);
  EXPECT_FALSE(p[3].on_front);  // dominated by w = 0
  EXPECT_TRUE(p[4].on_front);
  EXPECT_TRUE(p[4].censored);
  EXPECT_EQ(p[4].t_m, s.trajectory.duration);
  // A*: the closest front point is w = 0: max((0.30 - 0.25) / 0.30, (250 - 260) / 250) = 1/6.
  EXPECT_NEAR(p[0].distance, 0.05 / 0.30, 1e-12);
  // Nominal is dominated by w = 1 (0.22 >= 0.20, 684 >= 300): d = max(-0.1, -1.28) = -0.1.
  EXPECT_NEAR(p[1].distance, (0.20 - 0.22) / 0.20, 1e-12);
  const std::string csv = pareto_csv(p);
  EXPECT_NE(csv.find("fault_free,Optimal_w100,1,1,0.22,684,1,0,0,1,"), std::string::npos) << csv;
}

}  // namespace
}  // namespace hamr::mission
