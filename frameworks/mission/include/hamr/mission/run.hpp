#pragma once
/// @file run.hpp
/// One closed-loop flight of a compiled airframe: trajectory -> (sensors ->
/// state estimator) -> cascade LQR (Section 3) -> fault detection and
/// diagnosis -> health-aware allocation (Sections 4, 6, Algorithms 1 and 2)
/// -> nonlinear plant (7)-(19) with faults (and motors) -> prognostics
/// (34)-(37), R_S (40). The components and their loop: closed_loop.hpp,
/// loop_components.hpp. The compiled airframe is read-only.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "hamr/compiler/compiled_airframe.hpp"
#include "hamr/mission/mission_config.hpp"
#include "hamr/mission/mission_model.hpp"
#include "hamr/sim/multirotor_model.hpp"
#include "hamr/sim/trajectory.hpp"

namespace hamr::mission {

/// One recorded sample (at MissionConfig::output_sample, or as FlyOptions::recording says).
struct Sample {
  double t = 0.0;
  sim::State x = sim::State::Zero();
  Eigen::Vector3d position_ref = Eigen::Vector3d::Zero();
  double yaw_ref = 0.0;
  Eigen::VectorXd u;            ///< delivered rotor thrusts [N]
  Eigen::VectorXd R;            ///< component reliabilities (34)
  double R_S = 0.0;             ///< system reliability (40)
  double position_error = 0.0;  ///< |position - reference| [m]
  double unallocated = 0.0;     ///< |u_v - B_CA u_T| of the allocator
};

/// The flight at every inner sample, recorded only when asked
/// (FlyOptions::record_trace: `hamr mission --ulog`), in float32 as a
/// ULog holds it: sample k is the end of the k-th control interval, t = (k + 1)
/// dt. Its size is (12 + n) x 4 bytes per inner sample (80 bytes for 8
/// rotors; the reference run, 13 680 samples: 1.1 MB); `hamr mission` writes
/// it out and releases it as each run ends, and limits the samples per run
/// (limits::kMaxTraceSamples).
struct RunTrace {
  struct FddChange {
    double t = 0.0;          ///< the sample at which the FDD's report changed [s]
    RotorSet declared = 0;   ///< rotors the FDD reports faulty from then on
    RotorSet diagnosed = 0;  ///< of those, the ones whose diagnosis is final
  };
  double dt = 0.0;  ///< inner sample [s]
  int rotors = 0;
  std::vector<float> u;        ///< delivered thrusts [N], `rotors` per sample
  std::vector<float> state;    ///< the 12 states of sim::State per sample
  std::vector<FddChange> fdd;  ///< every change of the FDD's report, in time order
  std::size_t samples() const { return state.size() / 12; }
  bool empty() const { return state.empty(); }
};

struct RunResult {
  std::string scenario, case_name;
  std::vector<Sample> samples;
  double final_time = 0.0;                 ///< t_f, or the loss-of-control time
  double R_s_tf = 0.0;                     ///< R_S at the end of the run
  std::vector<std::optional<double>> t_m;  ///< first R_i <= R_th; empty when after the end
  RotorSet faulty = 0;                     ///< rotors declared faulty by the FDD at the end (the isolated rotors)
  RotorSet diagnosed = 0;                  ///< of those, the ones whose diagnosis was final
  std::optional<double> lost_control_at;   ///< loss of control (criterion in reason)
  std::string lost_control_reason;
  double rms_position_error = 0.0, max_position_error = 0.0;  ///< [m], whole run
  double rms_yaw_error = 0.0, max_yaw_error = 0.0;            ///< [rad]
  std::optional<double> detection_time;                       ///< first fault reported by the FDD (first declaration)
  std::optional<double> recovered_at;                         ///< from then on the position error stays < 1 m
  int steps = 0, steps_redefined = 0, steps_saturated = 0, steps_singular = 0;  ///< allocator outcomes
  double max_unallocated = 0.0;
  RunTrace trace;  ///< every inner sample, when FlyOptions::record_trace (else empty)
};

/// A time of the sample grid t = k dt as reported in a RunResult: k dt
/// rounded to the nanosecond, so that 2467 x 0.05 s reads 123.35 and not
/// 123.35000000000001. Reports only; the simulation uses k dt itself.
double grid_time(double t);

/// Which samples a run records in RunResult::samples.
enum class Recording {
  OutputSamples,  ///< t = 0, every simulation.output_sample and the sample that ends a lost run
  InnerSamples,   ///< the same at every inner sample (hamr calibrate's replay)
  None,           ///< no time series (a campaign's runs keep their outcome only)
};

/// How one flight of a mission model is flown and recorded: what may differ
/// between the runs of one model (the run's data, not the model's).
struct FlyOptions {
  /// The plant's RK4 step [s] when > 0 (else simulation.integration_step).
  double integration_step = 0.0;
  Recording recording = Recording::OutputSamples;
  /// Record RunResult::trace (every inner sample: thrusts, state, FDD changes).
  bool record_trace = false;
  /// R_i^0 of this run, one per rotor, each in [0, 1] (a campaign's R0
  /// samples); empty: the mission's reliability.initial.
  std::vector<double> initial_reliability;
};

/// Flies one case of one scenario of the model. Never throws for a flight
/// that goes wrong: divergence and loss of control are results (lost_control_at).
RunResult fly(const MissionModel& model, const ScenarioConfig& scenario, const CaseConfig& c,
              const FlyOptions& options = {});

}  // namespace hamr::mission
