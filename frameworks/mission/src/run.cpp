#include "hamr/mission/run.hpp"

#include <cmath>

#include "hamr/mission/closed_loop.hpp"
#include "hamr/mission/loop_components.hpp"

namespace hamr::mission {

double grid_time(double t) { return std::round(t * 1e9) / 1e9; }

RunResult fly(const MissionModel& model, const ScenarioConfig& scenario, const CaseConfig& c,
              const FlyOptions& options) {
  const MissionConfig& m = model.config;
  RunResult r;
  r.scenario = scenario.name;
  r.case_name = c.name;
  LoopSignals s;
  s.result = &r;
  ClosedLoop loop = build_closed_loop(model, scenario, c, options, s);
  run_closed_loop(loop, s, static_cast<int>(std::lround(m.trajectory.duration / m.controller.inner_sample)));
  r.final_time = r.lost_control_at ? *r.lost_control_at : m.trajectory.duration;
  r.faulty = s.declared;
  r.diagnosed = s.diagnosed;
  return r;
}

}  // namespace hamr::mission
