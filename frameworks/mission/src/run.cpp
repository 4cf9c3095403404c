#include "hamr/mission/run.hpp"

#include <cmath>
#include <stdexcept>

#include "hamr/core/error.hpp"
#include "hamr/control/cascade_controller.hpp"
#include "hamr/mission/closed_loop.hpp"
#include "hamr/mission/lawnmower.hpp"
#include "hamr/mission/loop_components.hpp"

namespace hamr::mission {

double grid_time(double t) { return std::round(t * 1e9) / 1e9; }

sim::Trajectory make_trajectory(const MissionConfig& m) {
  const TrajectoryConfig& t = m.trajectory;
  LawnmowerSpec spec;
  spec.length = t.field_length;
  spec.width = t.field_width;
  spec.lane_spacing = t.lane_spacing;
  spec.altitude = t.altitude;
  spec.total_duration = t.duration;
  spec.max_accel = t.max_acceleration;
  spec.climb_speed = t.climb_speed;
  spec.yaw_rate = t.yaw_rate;
  spec.hold = t.hold;
  spec.corners = t.corners;
  spec.corner_yaw = t.corner_yaw;
  spec.corner_time = t.corner_time;
  try {
    return lawnmower(spec);
  } catch (const std::invalid_argument& e) {
    throw InputError(m.file, "trajectory", e.what());
  }
}

void check_controller(const MissionConfig& m, const Airframe& af) {
  try {
    const control::CascadeController controller(af.mass, af.gravity, af.inertia.diagonal(), gains_of(m.controller));
  } catch (const std::exception& e) {  // NumericalError, std::invalid_argument
    throw InputError(m.file, "controller",
                     "no cascade LQR for airframe '" + af.name + "' (" + af.source_file + ") with these weights and "
                     "samples: " + e.what());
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
