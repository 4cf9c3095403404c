#pragma once
/// @file mission_model.hpp
/// A mission as one constant model, in the model/data shape of Pinocchio:
/// the MissionModel holds everything every run of a mission file shares (the
/// configuration, the compiled airframe, the reference path, the cascade LQR
/// designed for the airframe, the runs' output names) and never changes
/// once built; the state of one run lives in its loop's signals and
/// components (closed_loop.hpp). Every entry point (hamr mission, hamr
/// calibrate, hamr campaign, the Python binding) builds its model through
/// make_mission_model(), which does every check a mission needs before its
/// first flight, in this order:
///  1. the airframe has an RBD (a controllable rotor set: something to fly);
///  2. validate_for(): the rotor-count dependent keys and the memory of the
///     recorded time series;
///  3. the cascade LQR of Section 3 is designed (a failing design is bad
///     input naming `controller`, not an error of every flight);
///  4. the trajectory is built (an infeasible path is bad input naming
///     `trajectory`);
///  5. the run names (run_file_names: one rule, no two runs on one file).
/// Each failure is one hamr::InputError naming the file, the key and the
/// problem.

#include <optional>
#include <string>
#include <vector>

#include "hamr/airframe/urdf_loader.hpp"
#include "hamr/compiler/compiled_airframe.hpp"
#include "hamr/control/cascade_controller.hpp"
#include "hamr/mission/mission_config.hpp"
#include "hamr/sim/trajectory.hpp"

namespace hamr::mission {

struct MissionModel {
  MissionConfig config;
  CompiledAirframe airframe;
  sim::Trajectory trajectory;
  /// The cascade LQR designed once for the airframe's mass and inertia and
  /// the controller keys (Table 3); each run flies a copy.
  control::CascadeController controller;
  /// Output name of every run (runs/SCENARIO_CASE.csv), in mission_runs() order.
  std::vector<std::string> run_names;
};

/// The model of a mission file already read, for its compiled airframe;
/// `trajectory` replaces the mission's path when given (tests fly other
/// paths). Throws hamr::InputError (see the file comment).
MissionModel make_mission_model(MissionConfig config, CompiledAirframe airframe,
                                std::optional<sim::Trajectory> trajectory = std::nullopt);

/// load_mission(path), its airframe compiled at the mission's gravity, and
/// make_mission_model(). Throws hamr::InputError naming the mission or the
/// airframe file.
MissionModel load_mission_model(const std::string& path);

/// The same for a mission already read (load_mission_text: hamr.fly's dict).
MissionModel load_mission_model(MissionConfig config);

}  // namespace hamr::mission
