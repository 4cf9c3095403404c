#pragma once
/// @file faults.hpp
/// Actuator faults: the fault injector of the plant (paper Section 7.3,
/// docs/readings.md "The fault and its diagnosis"). What a detector makes of
/// them: estimation/rotor_fault_detector.hpp.
///
/// A fault is a loss of effectiveness of one rotor from a given time on: the
/// rotor delivers xi_i * u_i instead of u_i (the effectiveness matrix Xi of
/// (28) is diag(xi)); xi_i = 0 is a blocked rotor. Faults are permanent. When
/// several faults hit the same rotor, the most recent one (largest time <= t)
/// sets its effectiveness, so a fault can escalate (0.5 at t1, then 0 at t2).
///
/// The loss has a physical cause (FaultKind), which the thrust does not see
/// (a motor fault and a propeller fault of the same xi deliver the same
/// thrust xi u: the plant's physics is the same for both) but the rotor's
/// speed does: a degraded or stopped motor turns at Omega = sqrt(xi)
/// Omega_cmd (k_b unchanged, so the thrust is xi u), a damaged or lost
/// propeller lets the motor turn at the commanded speed (a real unloaded
/// motor turns faster; modelled as the commanded speed) while producing xi u.
/// What the ESC telemetry reads (esc_telemetry.hpp) is speed_factor().

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "hamr/core/enum_names.hpp"
#include "hamr/core/rotor_set.hpp"

namespace hamr::sim {

/// The physical cause of a loss of effectiveness.
enum class FaultKind {
  Motor,      ///< motor/ESC degraded or stopped: Omega = sqrt(xi) Omega_cmd (the paper's blocked rotor)
  Propeller,  ///< propeller damaged or lost: Omega = Omega_cmd, thrust xi u
};
/// The names in mission and campaign files (`kind:`, `fault_kind:`) and reports.
inline constexpr EnumNames<FaultKind, 2> kFaultKindNames{
    "fault kind", {{{FaultKind::Motor, "motor"}, {FaultKind::Propeller, "propeller"}}}};
/// "motor" | "propeller" (kFaultKindNames).
inline const char* to_string(FaultKind k) { return name_of(kFaultKindNames, k).data(); }

/// One rotor fault.
struct RotorFault {
  int rotor = 0;               ///< rotor index, 0-based (rotor number rotor + 1)
  double time = 0.0;           ///< occurrence time [s], >= 0
  double effectiveness = 0.0;  ///< remaining effectiveness xi in [0, 1]; 0 = blocked
  FaultKind kind = FaultKind::Motor;
};

/// The true faults of a run.
class FaultInjector {
 public:
  /// Throws std::invalid_argument when rotor_count is not in [1, kMaxRotors],
  /// a rotor index is outside [0, rotor_count), a time is negative or not
  /// finite, an effectiveness is outside [0, 1] or not finite, or two faults
  /// hit the same rotor at the same time.
  FaultInjector(int rotor_count, std::vector<RotorFault> faults);
  /// No faults.
  explicit FaultInjector(int rotor_count) : FaultInjector(rotor_count, {}) {}

  int rotor_count() const { return n_; }
  /// Faults sorted by time (stable: equal times keep their input order).
  const std::vector<RotorFault>& faults() const { return faults_; }

  /// xi(t): 1 for healthy rotors, the effectiveness of the most recent fault
  /// with time <= t otherwise. xi is resized to rotor_count() (no allocation
  /// when it already has that size).
  void true_effectiveness(double t, Eigen::VectorXd& xi) const;
  /// Rotor speed over the speed of the command at t: sqrt(xi_i) for a
  /// rotor whose most recent fault is of kind Motor, 1 otherwise. f is
  /// resized to rotor_count() (no allocation when it already has that size).
  void speed_factor(double t, Eigen::VectorXd& f) const;
  /// Rotors with a fault active at t (time <= t).
  RotorSet faulty(double t) const;

 private:
  int n_;
  std::vector<RotorFault> faults_;
};

}  // namespace hamr::sim
