#include "hamr/mission/run.hpp"

#include <cmath>
#include <stdexcept>

#include "hamr/core/error.hpp"
#include "hamr/mission/closed_loop.hpp"
#include "hamr/mission/loop_components.hpp"

namespace hamr::mission {

sim::Trajectory make_trajectory(const MissionConfig& m) {
  const TrajectoryConfig& t = m.trajectory;
  sim::LawnmowerSpec spec;
  spec.length = t.field_length;
  spec.width = t.field_width;
  spec.lane_spacing = t.lane_spacing;
  spec.altitude = t.altitude;
  spec.total_duration = t.duration;
  spec.max_accel = t.max_acceleration;
  spec.climb_speed = t.climb_speed;
  spec.yaw_rate = t.yaw_rate;
  spec.hold = t.hold;
  try {
    return sim::lawnmower(spec);
  } catch (const std::invalid_argument& e) {
    throw InputError(m.file, "trajectory", e.what());
  }
}

RunResult fly(const MissionContext& ctx, const ScenarioConfig& scenario, const CaseConfig& c,
              double integration_step) {
  const MissionConfig& m = *ctx.config;
  RunResult r;
  r.scenario = scenario.name;
  r.case_name = c.name;
  LoopSignals s;
  s.result = &r;
  ClosedLoop loop = build_closed_loop(ctx, scenario, c, integration_step, s);
  run_closed_loop(loop, s, static_cast<int>(std::lround(m.trajectory.duration / m.controller.inner_sample)));
  r.final_time = r.lost_control_at ? *r.lost_control_at : m.trajectory.duration;
  r.faulty = s.declared;
  r.diagnosed = s.diagnosed;
  return r;
}

}  // namespace hamr::mission
