#pragma once
/// @file closed_loop.hpp
/// The closed loop of one flight as components, in the model/data shape of
/// Pinocchio (Model: what does not change; Data: the workspace of one run) and
/// the sample/update split of Drake's discrete systems:
///  - every component (plant with its motors and faults, sensors, state
///    estimator, controller, fault detection and diagnosis, prognostics,
///    allocator, loss-of-control monitor) holds its own parameters and state;
///  - they exchange signals through one LoopSignals (the run's data), each
///    signal written by one component and read by the later ones;
///  - one loop runs them: at every inner sample t_k = k dt each component of
///    the sample schedule computes its outputs at t_k (sample()), then each
///    component of the advance schedule advances its state over
///    [t_k, t_k + dt] (advance()); a component ends the run by setting
///    LoopSignals::stop.
/// The schedules are built by build_closed_loop() (loop_components.hpp) from
/// the mission file; a new sensor model, estimator or detector is a new
/// component class chosen there: the loop itself does not change.
///
/// The loop is allocation-free per step when its components are.

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "hamr/allocation/algorithm1.hpp"
#include "hamr/core/rotor_set.hpp"
#include "hamr/mission/run.hpp"
#include "hamr/sim/multirotor_model.hpp"
#include "hamr/sim/sensors.hpp"
#include "hamr/sim/trajectory.hpp"

namespace hamr::mission {

/// The signals of one run at the current sample (the loop's data).
struct LoopSignals {
  int k = 0;        ///< sample index
  double t = 0.0;   ///< t_k = k dt [s]
  double dt = 0.0;  ///< inner sample [s]
  // The plant's truth: written by the plant; read only by the sensors and the monitor.
  sim::State x = sim::State::Zero();
  Eigen::Vector3d specific_force = Eigen::Vector3d::Zero();  ///< F_B / m, mean over the last interval
  Eigen::VectorXd u_delivered;                               ///< rotor thrusts at the end of the last interval [N]
  /// Rotor speeds at the end of the last interval [rad/s] (the motor state or
  /// the speed of the held command, times the faults' speed factor).
  Eigen::VectorXd rotor_speed;
  // The flight computer's signals.
  sim::Measurement y;                             ///< sensors at t_k
  Eigen::VectorXd esc_speed;                      ///< ESC speed telemetry at t_k [rad/s] (fdd: rpm only)
  sim::State x_hat = sim::State::Zero();          ///< state estimate at t_k (the controller's input)
  sim::Reference ref;                             ///< trajectory at t_k
  Eigen::Vector4d u_v = Eigen::Vector4d::Zero();  ///< virtual control [T tau_x tau_y tau_z]
  Eigen::VectorXd xi_hat;                         ///< effectiveness the FDD reports (allocator's Xi (28))
  RotorSet declared = 0;                          ///< rotors the FDD reports faulty now
  RotorSet diagnosed = 0;                         ///< rotors whose diagnosis is final (prognostics' R_i = 0)
  const Eigen::VectorXd* R = nullptr;             ///< component reliabilities (34), from prognostics
  /// The allocation of the sample: u_T are the thrust commands held over the
  /// interval; before the allocator's sample() the commands of the last one.
  allocation::AllocationResult allocation;
  bool stop = false;            ///< a component ended the run
  RunResult* result = nullptr;  ///< the run's record, filled by the components
};

/// One component of the loop.
class LoopComponent {
 public:
  virtual ~LoopComponent() = default;
  /// What it is in the loop: "plant", "sensors", "estimator", "controller",
  /// "fdd", "prognostics", "allocator", "monitor" (or a new role).
  virtual const char* role() const = 0;
  /// Before the first sample.
  virtual void start(LoopSignals& /*s*/) {}
  /// Outputs at the sample t_k, from the signals of the components before it.
  virtual void sample(LoopSignals& /*s*/) {}
  /// State over [t_k, t_k + dt].
  virtual void advance(LoopSignals& /*s*/) {}
  /// After the last sample (also after a stop): contribute to the result.
  virtual void finish(LoopSignals& /*s*/) {}
};

/// The components of one run and their order.
struct ClosedLoop {
  std::vector<std::unique_ptr<LoopComponent>> components;  ///< owned; start() and finish() in this order
  std::vector<LoopComponent*> sample_order;                ///< sample() in this order
  std::vector<LoopComponent*> advance_order;               ///< advance() in this order

  /// The component of a role (nullptr when there is none).
  LoopComponent* find(const std::string& role) const;
  /// Puts `replacement` where the component of its role was, in every
  /// schedule (throws std::invalid_argument when the loop has no such role).
  void replace(std::unique_ptr<LoopComponent> replacement);
};

/// Runs `steps` samples of the loop on s (s.dt set, s.result set).
void run_closed_loop(ClosedLoop& loop, LoopSignals& s, int steps);

}  // namespace hamr::mission
