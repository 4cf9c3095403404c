#include "hamr/mission/run.hpp"

#include <cmath>
#include <stdexcept>

#include "hamr/allocation/control_allocator.hpp"
#include "hamr/allocation/policies.hpp"
#include "hamr/control/cascade_controller.hpp"
#include "hamr/core/error.hpp"
#include "hamr/mission/lawnmower.hpp"
#include "hamr/reliability/component_reliability.hpp"
#include "hamr/sim/faults.hpp"
#include "hamr/sim/integrator.hpp"

namespace hamr::mission {
namespace {

/// A time of the sample grid t = k dt as reported: k dt rounded to the
/// nanosecond, so that 2467 x 0.05 s reads 123.35 and not
/// 123.35000000000001. Reports only; the simulation uses k dt itself.
double grid_time(double t) { return std::round(t * 1e9) / 1e9; }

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

/// Running RMS and maximum.
struct ErrorStats {
  double sum_sq = 0.0, max = 0.0;
  int count = 0;
  void add(double e) {
    sum_sq += e * e;
    max = std::max(max, e);
    ++count;
  }
  double rms() const { return count ? std::sqrt(sum_sq / count) : 0.0; }
};

}  // namespace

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
  const CompiledAirframe& ca = *ctx.airframe;
  const MissionConfig& m = *ctx.config;
  const Airframe& af = ca.airframe;
  const int n = af.rotor_count();
  const double dt = m.controller.inner_sample;
  const int outer_every = static_cast<int>(std::lround(m.controller.outer_sample / dt));
  const int output_every = std::max(1, static_cast<int>(std::lround(m.output_sample / dt)));
  const double h = integration_step > 0.0 ? integration_step : m.integration_step;
  const double t_f = m.trajectory.duration;
  const int steps = static_cast<int>(std::lround(t_f / dt));
  if (!ca.structure) {
    throw InputError(m.file, "airframe", "airframe '" + af.name + "' has no controllable rotor set; nothing to fly");
  }
  const reliability::StructureFunction& phi = *ca.structure;

  // Model data (does not change) ...
  const sim::MultirotorModel model(af);
  const control::CascadeController controller(af.mass, af.gravity, af.inertia.diagonal(), gains_of(m.controller));
  allocation::ControlAllocator allocator(af.B_str, af.u_max());
  const allocation::Policy policy = allocation::policy_from_string(c.policy);
  allocation::AllocationOptions options = allocation::default_options(policy);
  options.redefine_on_bounds = c.redefine_on_bounds;
  std::vector<sim::RotorFault> faults;
  for (const FaultConfig& f : scenario.faults) faults.push_back({f.rotor - 1, f.time, f.effectiveness});
  const sim::FaultInjector injector(n, faults);
  const sim::FaultDetector fdd(injector, m.detection_delay);

  // ... and state, preallocated once.
  reliability::ComponentReliability health(m.reliability, Eigen::Map<const Eigen::VectorXd>(m.initial_reliability.data(), n),
                                           af.u_max());
  sim::State x = sim::State::Zero();
  Eigen::Vector2d tilt_ref = Eigen::Vector2d::Zero();
  Eigen::VectorXd xi_hat(n), xi_true(n), u_del(n), I_B(n), scratch(n);
  allocation::AllocationWeights weights{Eigen::VectorXd::Ones(n), Eigen::VectorXd::Ones(n), false};
  allocation::AllocationResult alloc = allocator.make_result();

  RunResult r;
  r.scenario = scenario.name;
  r.case_name = c.name;
  r.samples.reserve(static_cast<std::size_t>(steps / output_every + 2));
  ErrorStats pos_err, yaw_err;
  double unallocated_since = -1.0;
  double last_large_error = -1.0;  // last time the position error was >= 1 m
  RotorSet declared = 0;

  auto record = [&](double t, const sim::Reference& ref, double e_pos, double unalloc) {
    Sample s;
    s.t = grid_time(t);
    s.x = x;
    s.position_ref = ref.position;
    s.yaw_ref = ref.yaw;
    s.u = u_del;
    s.R = health.R();
    s.R_S = phi.reliability({health.R().data(), static_cast<std::size_t>(n)});
    s.position_error = e_pos;
    s.unallocated = unalloc;
    r.samples.push_back(std::move(s));
  };
  auto lose_control = [&](double t, std::string why) {
    r.lost_control_at = grid_time(t);
    r.lost_control_reason = std::move(why);
  };

  u_del.setZero();
  record(0.0, ctx.trajectory.at(0.0), 0.0, 0.0);
  double t = 0.0;
  for (int k = 0; k < steps; ++k) {
    t = k * dt;
    const sim::Reference ref = ctx.trajectory.at(t);

    // Cascade LQR (Section 3): outer loop every t_s_o, inner loop every t_s_i.
    if (k % outer_every == 0) {
      tilt_ref = controller.outer(x, {ref.position.x(), ref.position.y(), ref.velocity.x(), ref.velocity.y()});
    }
    const Eigen::Vector4d u_v =
        controller.inner(x, {ref.position.z(), tilt_ref(0), tilt_ref(1), ref.yaw, ref.velocity.z()});

    // FDD: a reported fault enters Xi (28) and sets R_i = 0 (Section 7.3).
    const RotorSet detected = fdd.detected(t);
    for (int i = 0; i < n; ++i) {
      if (contains(detected, i) && !contains(declared, i)) {
        health.set_faulty(i);
        if (!r.detection_time) r.detection_time = grid_time(t);
      }
    }
    declared = detected;
    fdd.reported_effectiveness(t, xi_hat);

    // Health-aware weights (Section 6): I_B (41), relaxed by Algorithm 2 with Ms (48).
    const Eigen::VectorXd& R = health.R();
    const std::span<const double> R_span(R.data(), static_cast<std::size_t>(n));
    if (c.algorithm2) {
      RotorSet down = detected;
      for (int i = 0; i < n; ++i) {
        if (R(i) <= m.reliability.R_th) down |= RotorSet{1} << i;
      }
      reliability::relaxed_importance(phi, ca.meshes, R_span, down, {scratch.data(), static_cast<std::size_t>(n)},
                                      {I_B.data(), static_cast<std::size_t>(n)});
    } else {
      phi.birnbaum(R_span, {I_B.data(), static_cast<std::size_t>(n)});
    }
    allocation::policy_weights(policy, I_B, R, weights);
    allocator.allocate(u_v, xi_hat, weights, options, alloc);
    ++r.steps;
    switch (alloc.status) {
      case allocation::AllocationStatus::Exact: break;
      case allocation::AllocationStatus::RedefinedWeights: ++r.steps_redefined; break;
      case allocation::AllocationStatus::Saturated: ++r.steps_saturated; break;
      case allocation::AllocationStatus::Singular: ++r.steps_singular; break;
    }
    const double unalloc = alloc.unallocated.norm();
    r.max_unallocated = std::max(r.max_unallocated, unalloc);

    // Plant (7)-(19) with the true effectiveness of the rotors.
    injector.true_effectiveness(t, xi_true);
    model.delivered_thrust(alloc.u_T, xi_true, u_del);
    try {
      sim::advance(model, x, u_del, dt, h, t);
    } catch (const NumericalError& e) {
      lose_control(t, std::string("simulation diverged: ") + e.what());
      break;
    }
    health.step(dt, u_del);
    t = (k + 1) * dt;

    // Tracking and the loss-of-control criterion.
    const sim::Reference now = ctx.trajectory.at(t);
    const double e_pos = (x.head<3>() - now.position).norm();
    const double e_yaw = std::abs(control::wrap_to_pi(now.yaw - x(sim::idx::psi)));
    pos_err.add(e_pos);
    yaw_err.add(e_yaw);
    if (e_pos >= 1.0) last_large_error = t;
    if (unalloc > m.loss_of_control.max_unallocated) {
      if (unallocated_since < 0.0) unallocated_since = t;
    } else {
      unallocated_since = -1.0;
    }
    if ((k + 1) % output_every == 0) record(t, now, e_pos, unalloc);
    if (!x.allFinite()) {
      lose_control(t, "non-finite state");
    } else if (std::max(std::abs(x(sim::idx::phi)), std::abs(x(sim::idx::theta))) > m.loss_of_control.max_attitude) {
      lose_control(t, "attitude limit exceeded");
    } else if (e_pos > m.loss_of_control.max_position_error) {
      lose_control(t, "position error limit exceeded");
    } else if (unallocated_since >= 0.0 && t - unallocated_since >= m.loss_of_control.unallocated_duration) {
      lose_control(t, "allocation infeasible");
    }
    if (r.lost_control_at) {
      if ((k + 1) % output_every != 0) record(t, now, e_pos, unalloc);
      break;
    }
  }

  r.final_time = r.lost_control_at ? *r.lost_control_at : t_f;
  r.R_s_tf = phi.reliability({health.R().data(), static_cast<std::size_t>(n)});
  r.faulty = declared;
  r.t_m.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double tm = health.maintenance_time(i);
    if (tm >= 0.0) r.t_m[static_cast<std::size_t>(i)] = tm;
  }
  r.rms_position_error = pos_err.rms();
  r.max_position_error = pos_err.max;
  r.rms_yaw_error = yaw_err.rms();
  r.max_yaw_error = yaw_err.max;
  if (r.detection_time && !r.lost_control_at) {
    r.recovered_at = std::max(*r.detection_time, grid_time(last_large_error));
  }
  return r;
}

}  // namespace hamr::mission
