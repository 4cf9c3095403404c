#pragma once
/// @file mission_config.hpp
/// A mission file (YAML): the airframe, the controller, the reference path,
/// the reliability model, the fault scenarios and the allocation cases.
/// See examples/octorotor_reference/mission.yaml for the reference mission of
/// Salazar et al. 2020, Section 7, and docs/mission.md ("The mission file")
/// for every key.

#include <cstdint>
#include <limits>
#include <optional>
#include <filesystem>
#include <string>
#include <vector>

#include "hamr/allocation/algorithm1.hpp"
#include "hamr/allocation/policies.hpp"
#include "hamr/config/flight_settings.hpp"
#include "hamr/core/enum_names.hpp"
#include "hamr/mission/lawnmower.hpp"
#include "hamr/reliability/component_reliability.hpp"
#include "hamr/sim/faults.hpp"

namespace hamr::mission {

/// The cascade's inner loop (docs/indi.md): lqr, the paper's (the LQR law on
/// the inversion of the design model (20)); indi, the same law through the
/// incremental inversion of incremental_inversion.hpp.
enum class InnerLoop { Lqr, Indi };
inline constexpr EnumNames<InnerLoop, 2> kInnerLoopNames{"inner loop",
                                                         {{{InnerLoop::Lqr, "lqr"}, {InnerLoop::Indi, "indi"}}}};

/// Controller of Section 3 (Table 3).
struct ControllerConfig {
  double inner_sample = 0.05;  ///< t_s_i [s]
  double outer_sample = 0.25;  ///< t_s_o [s]
  std::vector<double> Q_in{100.0, 820.7, 820.7, 131.3, 25.0, 8.2, 8.2, 3.6};
  std::vector<double> R_in{1, 1, 1, 1};
  std::vector<double> Q_o{1, 1, 1, 1};
  std::vector<double> R_o{1, 1};
  double max_tilt = 0.35;            ///< limit of the outer loop's attitude references [rad]
  InnerLoop inner = InnerLoop::Lqr;  ///< `inner`, every case's unless the case says otherwise
  /// `indi_cutoff`: the INDI filter's cutoff with sensors [Hz] (with `sensors: none` the
  /// exact interval means are used unfiltered).
  double indi_cutoff = 5.0;
};

/// The lawnmower (grid) path over the field (hamr/mission/lawnmower.hpp,
/// docs/prognostics.md "The path").
struct TrajectoryConfig {
  double field_length = 60.0;     ///< along x [m]
  double field_width = 50.0;      ///< along y [m]
  double lane_spacing = 10.0;     ///< [m]
  double altitude = 10.0;         ///< [m]
  double duration = 684.0;        ///< t_f [s]
  double max_acceleration = 0.5;  ///< [m/s^2]
  double yaw_rate = 0.3;          ///< yaw turn rate at the corners (not with corner_yaw: step) [rad/s]
  double climb_speed = 1.0;       ///< take-off and landing speed [m/s]
  double hold = 2.0;              ///< hold after the climb, after every turn and before the descent [s]
  LawnmowerCorners corners = LawnmowerCorners::Smooth;  ///< the velocity reference at the corners
  CornerYaw corner_yaw = CornerYaw::Turn;               ///< the yaw at the corners (step / ramp corners only)
  double corner_time = 0.0;                             ///< ramp corners only: duration of each ramp [s]
};

/// An optional allocation criterion: the allocator's unallocated virtual
/// control |u_v - B_CA u_T| above max_norm for duration seconds in a row.
/// It reports the allocator, not the vehicle: a saturated allocation can
/// leave the vehicle on its path (docs/readings.md, "Loss of control").
struct UnallocatedLimit {
  double max_norm = 1.0;  ///< mixed units (N and N m), as u_v
  double duration = 2.0;  ///< [s]
};

/// Stated loss-of-control criterion, on the vehicle's state: any of these
/// ends the run (a non-finite state always does).
struct LossOfControlConfig {
  double max_attitude = 1.0;                    ///< |phi| or |theta| above this [rad]
  double max_position_error = 10.0;             ///< |position - reference| above this [m]
  std::optional<UnallocatedLimit> unallocated;  ///< off unless the mission file gives it
};

struct FaultConfig {
  int rotor = 0;                                ///< 1-based rotor number
  double time = 0.0;                            ///< fault time [s]
  double effectiveness = 0.0;                   ///< remaining effectiveness xi (0 = blocked)
  sim::FaultKind kind = sim::FaultKind::Motor;  ///< what the ESC telemetry sees (`kind: motor | propeller`)
};

/// How one case allocates (paper Section 6, docs/readings.md "Which allocation each case uses").
struct CaseConfig {
  std::string name;  ///< e.g. "A*2"
  allocation::Policy policy =
      allocation::Policy::Nominal;  ///< Nominal | A | A* | B | B* | optimal (allocation::kPolicyNames)
  bool algorithm2 = false;          ///< I_B by Algorithm 2 (relaxed meshes)
  bool redefine_on_bounds = false;  ///< Algorithm 1's weight redefinition when (33) fails
  /// What resolves a violation of (33): paper (default: clamp without the
  /// redefinition, bounded least squares with it) | clamp | least_squares |
  /// prioritized (roll/pitch, then thrust, then yaw; docs/fault_tolerance.md);
  /// allocation::kDesaturationNames.
  allocation::Desaturation saturation = allocation::Desaturation::Paper;
  std::optional<InnerLoop> inner;  ///< `inner: lqr | indi` (kInnerLoopNames); unset: controller.inner
  /// policy optimal (hamr/allocation/optimal_allocation.hpp): the trade-off
  /// weight w in [0, 1] (`weight`), the authority kappa (`authority`) and the
  /// concentration rho (`concentration`).
  double weight = 0.5;
  double authority = 0.0;
  double concentration = 1.0;
};

/// The per-flight settings (hamr/config/flight_settings.hpp), shared with campaign files.
using config::FddConfig;
using config::FddType;
using config::FlightSettings;
using config::PlantConfig;
using config::SensorsConfig;

struct ScenarioConfig {
  std::string name;  ///< "fault_free", "faulty", ...
  std::vector<FaultConfig> faults;
  std::vector<std::string> cases;  ///< names of CaseConfig entries
  /// Per-scenario settings; unset: the mission's.
  std::optional<SensorsConfig> sensors = std::nullopt;
  std::optional<PlantConfig> plant = std::nullopt;
  std::optional<FddConfig> fdd = std::nullopt;
  std::optional<double> detection_delay = std::nullopt;  ///< with fdd of type fixed_delay
  bool plots = true;  ///< draw the scenario's figures (hamr mission); its runs and table rows are written always
};

struct MissionConfig {
  std::string file;      ///< the mission file
  std::string airframe;  ///< airframe URDF path, resolved relative to the mission file
  double gravity = 9.81;
  double integration_step = 0.005;  ///< RK4 step of the plant [s]
  double output_sample = 0.25;      ///< CSV / plot sample [s]
  double detection_delay = 1.0;     ///< FDD delay [s] (fdd.type fixed_delay)
  SensorsConfig sensors;
  PlantConfig plant;
  FddConfig fdd;
  ControllerConfig controller;
  TrajectoryConfig trajectory;
  reliability::ReliabilityParameters reliability;
  std::vector<double> initial_reliability;  ///< R_i^0, one per rotor
  LossOfControlConfig loss_of_control;
  std::vector<CaseConfig> cases;
  std::vector<ScenarioConfig> scenarios;

  const CaseConfig& case_named(const std::string& name) const;
};

/// The settings a scenario flies with: its own where it gives them, the mission's otherwise.
FlightSettings flight_settings(const MissionConfig& m, const ScenarioConfig& s);

/// Reads and validates a mission file. Rotor-count checks (initial
/// reliabilities, fault rotors) need the airframe: call validate_for().
/// Throws hamr::InputError naming the file, the key and the problem.
MissionConfig load_mission(const std::string& path);

/// load_mission of a mission file's text that is in no file (hamr.fly's
/// mission given as a dict): the same checks and limits (the text at most
/// limits::kYamlFile bytes); `path` names it in messages and a relative
/// airframe path is relative to `base_dir`.
MissionConfig load_mission_text(const std::string& text, const std::string& path,
                                const std::filesystem::path& base_dir);

/// The rules of simulation.integration_step for a plant step h [s] of this
/// mission (the file's own, or one a caller flies instead: Python's
/// hamr.fly(integration_step=...)): within limits::kTimeStep, at most
/// controller.inner_sample, at most limits::kMaxPlantSteps steps over
/// trajectory.duration. Throws InputError(file, key, ...).
void check_plant_step(const MissionConfig& m, double h, const std::string& file, const std::string& key);

/// Checks the parts that depend on the airframe's rotor count, and the
/// memory the recorded time series of every run need together
/// (time_series_memory(), at most limits::kMaxMissionMemory).
void validate_for(const MissionConfig& m, int rotor_count);

/// Bytes one recorded sample of a run of `rotor_count` rotors holds: the
/// Sample with its thrust and reliability vectors, and one copy of its
/// numbers (the run's CSV text while it is written, or the arrays of a
/// Python hamr.Run).
std::uint64_t sample_memory(int rotor_count);

}  // namespace hamr::mission
