#include "hamr/mission/mission_model.hpp"

#include <stdexcept>

#include "hamr/core/error.hpp"
#include "hamr/mission/lawnmower.hpp"
#include "hamr/mission/reports.hpp"

namespace hamr::mission {
namespace {

/// The lawnmower path of the trajectory keys (throws InputError naming `trajectory` when infeasible).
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

/// The cascade LQR's weights and samples of the controller keys (Table 3).
control::CascadeGains gains_of(const ControllerConfig& c) {
  control::CascadeGains g;
  g.Q_in = Eigen::Map<const Eigen::Matrix<double, 8, 1>>(c.Q_in.data()).asDiagonal();
  g.R_in = Eigen::Map<const Eigen::Vector4d>(c.R_in.data()).asDiagonal();
  g.Q_o = Eigen::Map<const Eigen::Vector4d>(c.Q_o.data()).asDiagonal();
  g.R_o = Eigen::Map<const Eigen::Vector2d>(c.R_o.data()).asDiagonal();
  g.t_s_in = c.inner_sample;
  g.t_s_o = c.outer_sample;
  g.max_tilt = c.max_tilt;
  return g;
}

/// Section 3's design for the airframe: a Riccati equation without a
/// stabilising solution or a non-finite gain (hamr::NumericalError or
/// std::invalid_argument from hamr::control) is bad input naming `controller`.
control::CascadeController design_controller(const MissionConfig& m, const Airframe& af) {
  try {
    return control::CascadeController(af.mass, af.gravity, af.inertia.diagonal(), gains_of(m.controller));
  } catch (const std::exception& e) {  // NumericalError, std::invalid_argument
    throw InputError(m.file, "controller",
                     "no cascade LQR for airframe '" + af.name + "' (" + af.source_file +
                         ") with these weights and "
                         "samples: " +
                         e.what());
  }
}

}  // namespace

MissionModel make_mission_model(MissionConfig config, CompiledAirframe airframe,
                                std::optional<sim::Trajectory> trajectory) {
  if (!airframe.structure) {
    throw InputError(config.file, "airframe",
                     "airframe '" + airframe.airframe.name + "' has no controllable rotor set; nothing to fly");
  }
  validate_for(config, airframe.rotor_count());
  control::CascadeController controller = design_controller(config, airframe.airframe);
  sim::Trajectory path = trajectory ? std::move(*trajectory) : make_trajectory(config);
  std::vector<std::string> run_names = run_file_names(config);
  return MissionModel{std::move(config), std::move(airframe), std::move(path), std::move(controller),
                      std::move(run_names)};
}

MissionModel load_mission_model(const std::string& path) { return load_mission_model(load_mission(path)); }

MissionModel load_mission_model(MissionConfig config) {
  LoadOptions load;
  load.gravity = config.gravity;
  CompiledAirframe airframe = compile_airframe_file(config.airframe, load);
  return make_mission_model(std::move(config), std::move(airframe));
}

}  // namespace hamr::mission
