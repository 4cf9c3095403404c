#pragma once
/// @file loop_components.hpp
/// The components of the closed loop (closed_loop.hpp) and the one place
/// that chooses them from the mission file (build_closed_loop()).
///
/// Sample schedule (at t_k), each reading the signals of those before it:
///   sensors      y_k from the plant's truth: exact (`sensors: none`) or the
///                sensor models of sensors.hpp (`sensors: {type: imu_gnss}`);
///   telemetry    (fdd: rpm only) the ESC speed telemetry of esc_telemetry.hpp
///                from the plant's rotor speeds: noisy and quantised with
///                the sensors on, exact with `sensors: none`;
///   estimator    x_hat_k: the exact state (sensors none), the raw
///                measurements (estimator: direct) or the Kalman filters of
///                state_estimator.hpp (estimator: kalman);
///   controller   the cascade LQR of Section 3 on x_hat: outer loop (23)-(25)
///                every t_s_o, inner loop (20)-(22) -> u_v;
///   fdd          xi_hat and the reported rotors: fixed_delay (the paper's
///                oracle, estimation::FixedDelayDetector, reads the fault injector) or
///                residual (residual_detector.hpp: reads y and the commands
///                of the last interval only) or rpm (rpm_detector.hpp: reads
///                the telemetry and the commands of the last interval only);
///   prognostics  R_i = 0 for newly diagnosed rotors (Section 7.3), R to the
///                allocator;
///   allocator    I_B (41) (Algorithm 2 when the case says so), the policy
///                weights (42)-(46), Algorithm 1 with its fallbacks and the
///                case's saturation handling -> the thrust commands u_T.
/// Advance schedule (over [t_k, t_k + dt]):
///   plant        the faults of the scenario (xi(t), the injector) and the
///                rotors (held thrust xi clamp(u_T, 0, u_max), or the
///                first-order motors of motor_dynamics.hpp), RK4 of (7)-(19);
///   prognostics  (34)-(37) with the delivered thrusts;
///   monitor      tracking errors, the loss-of-control criterion of the
///                mission file, the recorded samples (and, when
///                FlyOptions::record_trace, RunResult::trace).
/// With `sensors: none`, `plant.motor_dynamics: none` and `fdd: {type:
/// fixed_delay}` the loop does exactly the arithmetic of the paper's model
/// (the flight of hamr before the components, bit for bit).

#include "hamr/control/cascade_controller.hpp"
#include "hamr/mission/closed_loop.hpp"
#include "hamr/mission/run.hpp"

namespace hamr::mission {

/// The components of one flight of case `c` in `scenario` of the model
/// (with the scenario's flight settings), wired to s (sized here for the
/// airframe), flown as `options` say.
ClosedLoop build_closed_loop(const MissionModel& model, const ScenarioConfig& scenario, const CaseConfig& c,
                             const FlyOptions& options, LoopSignals& s);

}  // namespace hamr::mission
