#include "hamr/mission/loop_components.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "hamr/allocation/control_allocator.hpp"
#include "hamr/allocation/optimal_allocation.hpp"
#include "hamr/allocation/policies.hpp"
#include "hamr/control/cascade_controller.hpp"
#include "hamr/control/incremental_inversion.hpp"
#include "hamr/core/error.hpp"
#include "hamr/estimation/fixed_delay_detector.hpp"
#include "hamr/estimation/residual_detector.hpp"
#include "hamr/estimation/rpm_detector.hpp"
#include "hamr/estimation/state_estimator.hpp"
#include "hamr/reliability/component_reliability.hpp"
#include "hamr/sim/esc_telemetry.hpp"
#include "hamr/sim/faults.hpp"
#include "hamr/sim/integrator.hpp"
#include "hamr/sim/motor_dynamics.hpp"

namespace hamr::mission {

namespace {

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

void lose_control(LoopSignals& s, double t, std::string why) {
  s.result->lost_control_at = grid_time(t);
  s.result->lost_control_reason = std::move(why);
  s.stop = true;
}

// ---------------------------------------------------------------- plant

/// The motors of the plant as the integrator's thrust profile, scaled by the
/// true effectiveness.
struct MotorThrust final : sim::ThrustProfile {
  const sim::MotorBank* motors = nullptr;
  const Eigen::VectorXd* xi = nullptr;
  void thrust_at(double s, Eigen::VectorXd& u) const override { motors->thrust_at(s, *xi, u); }
};

/// Rigid body (7)-(19), the rotors and the true faults (the injector).
class Plant final : public LoopComponent {
 public:
  const char* role() const override { return "plant"; }
  Plant(const Airframe& af, const sim::FaultInjector& injector, const PlantConfig& p, double h)
      : model_(af),
        injector_(injector),
        h_(h),
        xi_true_(Eigen::VectorXd::Ones(af.rotor_count())),
        speed_factor_(Eigen::VectorXd::Ones(af.rotor_count())),
        k_b_(af.rotor_count()),
        u_max_(af.u_max()) {
    for (int i = 0; i < af.rotor_count(); ++i) k_b_(i) = af.rotors[static_cast<std::size_t>(i)].k_b;
    if (p.motor_dynamics == config::MotorDynamics::FirstOrder) {
      motors_.emplace(af, p.max_rotor_acceleration);
      mean_ = Eigen::VectorXd::Zero(af.rotor_count());
      scratch_ = Eigen::VectorXd::Zero(af.rotor_count());
      profile_.motors = &*motors_;
      profile_.xi = &xi_true_;
    }
  }
  const sim::MultirotorModel& model() const { return model_; }
  const sim::MotorBank* motors() const { return motors_ ? &*motors_ : nullptr; }

  void advance(LoopSignals& s) override {
    injector_.true_effectiveness(s.t, xi_true_);
    injector_.speed_factor(s.t, speed_factor_);
    const Eigen::VectorXd* force_thrust = &s.u_delivered;
    try {
      if (!motors_) {
        model_.delivered_thrust(s.allocation.u_T, xi_true_, s.u_delivered);
        sim::advance(model_, s.x, s.u_delivered, s.dt, h_, s.t);
        for (int i = 0; i < model_.rotor_count(); ++i) {
          s.rotor_speed(i) = speed_factor_(i) * std::sqrt(std::clamp(s.allocation.u_T(i), 0.0, u_max_(i)) / k_b_(i));
        }
      } else {
        motors_->command(s.allocation.u_T);
        sim::advance(model_, s.x, profile_, scratch_, s.dt, h_, s.t);
        motors_->mean_thrust(s.dt, xi_true_, mean_);
        motors_->thrust_at(s.dt, xi_true_, s.u_delivered);
        motors_->finish(s.dt);
        s.rotor_speed = speed_factor_.cwiseProduct(motors_->speeds());
        force_thrust = &mean_;
      }
    } catch (const NumericalError& e) {
      lose_control(s, s.t, std::string("simulation diverged: ") + e.what());
      return;
    }
    s.specific_force = (model_.wrench().topRows<3>() * *force_thrust) / model_.mass();
  }

 private:
  sim::MultirotorModel model_;
  sim::FaultInjector injector_;
  double h_;
  Eigen::VectorXd xi_true_, speed_factor_, k_b_, u_max_;
  std::optional<sim::MotorBank> motors_;
  MotorThrust profile_;
  Eigen::VectorXd mean_, scratch_;
};

// ---------------------------------------------------------------- sensors, estimators

class ExactSensors final : public LoopComponent {
 public:
  const char* role() const override { return "sensors"; }
  void sample(LoopSignals& s) override { sim::exact_measurement(s.x, s.specific_force, s.y); }
};

class NoisySensors final : public LoopComponent {
 public:
  const char* role() const override { return "sensors"; }
  NoisySensors(const sim::SensorParameters& p, double dt, std::uint64_t seed) : sensors_(p, dt, seed) {}
  const sim::SensorModel& model() const { return sensors_; }
  sim::SensorModel& model() { return sensors_; }
  void sample(LoopSignals& s) override { sensors_.measure(s.x, s.specific_force, s.y); }

 private:
  sim::SensorModel sensors_;
};

/// ESC speed telemetry (esc_telemetry.hpp): noisy and quantised with the
/// sensors on, the exact rotor speeds with `sensors: none`.
class EscTelemetry final : public LoopComponent {
 public:
  const char* role() const override { return "telemetry"; }
  EscTelemetry(int n, const sim::EscTelemetryParameters& p, std::optional<std::uint64_t> seed) {
    if (seed) esc_.emplace(n, p, *seed);
  }
  void sample(LoopSignals& s) override {
    if (esc_) {
      esc_->measure(s.rotor_speed, s.esc_speed);
    } else {
      s.esc_speed = s.rotor_speed;
    }
  }

 private:
  std::optional<sim::EscTelemetry> esc_;
};

/// `sensors: none`: the controller reads the exact state (the paper's setting).
class ExactState final : public LoopComponent {
 public:
  const char* role() const override { return "estimator"; }
  void sample(LoopSignals& s) override { s.x_hat = s.x; }
};

/// estimator: direct: the raw measurements.
class DirectEstimate final : public LoopComponent {
 public:
  const char* role() const override { return "estimator"; }
  void sample(LoopSignals& s) override {
    s.x_hat.segment<3>(sim::idx::x) = s.y.position;
    s.x_hat.segment<3>(sim::idx::phi) = s.y.attitude;
    s.x_hat.segment<3>(sim::idx::vx) = s.y.velocity;
    s.x_hat.segment<3>(sim::idx::p) = s.y.gyroscope;
  }
};

/// estimator: kalman (state_estimator.hpp), aligned before the flight: for
/// `alignment` seconds the sensors sample the vehicle at rest on the ground
/// (the initial state, specific force g up) and the estimator's stationary
/// alignment averages them (attitude, position, gyroscope and accelerometer
/// biases), as an autopilot's estimator converges before it may arm. The
/// alignment draws from the sensors' noise stream before the flight's first sample.
class KalmanEstimate final : public LoopComponent {
 public:
  const char* role() const override { return "estimator"; }
  KalmanEstimate(const sim::SensorParameters& p, double dt, double gravity, sim::SensorModel& sensors, double alignment)
      : estimator_(p, dt, gravity),
        sensors_(sensors),
        gravity_(gravity),
        alignment_steps_(static_cast<int>(std::lround(alignment / dt))) {}
  void start(LoopSignals& s) override {
    const Eigen::Vector3d at_rest(0.0, 0.0, gravity_);
    for (int k = 0; k < alignment_steps_; ++k) {
      sensors_.measure(s.x, at_rest, s.y);
      estimator_.align(s.y);
    }
  }
  void sample(LoopSignals& s) override { estimator_.update(s.y, s.x_hat); }
  const estimation::StateEstimator& estimator() const { return estimator_; }

 private:
  estimation::StateEstimator estimator_;
  sim::SensorModel& sensors_;
  double gravity_;
  int alignment_steps_;
};

// ---------------------------------------------------------------- controller

/// Cascade LQR (Section 3): outer loop every t_s_o, inner loop every t_s_i;
/// the mission model's design, copied.
class Controller final : public LoopComponent {
 public:
  const char* role() const override { return "controller"; }
  Controller(const control::CascadeController& design, const ControllerConfig& c, const sim::Trajectory& trajectory,
             double dt)
      : controller_(design),
        trajectory_(trajectory),
        outer_every_(static_cast<int>(std::lround(c.outer_sample / dt))) {}

  void sample(LoopSignals& s) override {
    s.ref = trajectory_.at(s.t);
    if (s.k % outer_every_ == 0) {
      tilt_ref_ =
          controller_.outer(s.x_hat, {s.ref.position.x(), s.ref.position.y(), s.ref.velocity.x(), s.ref.velocity.y()});
    }
    s.u_v = controller_.inner(s.x_hat, {s.ref.position.z(), tilt_ref_(0), tilt_ref_(1), s.ref.yaw, s.ref.velocity.z()});
  }

 private:
  control::CascadeController controller_;
  const sim::Trajectory& trajectory_;
  int outer_every_;
  Eigen::Vector2d tilt_ref_ = Eigen::Vector2d::Zero();
};

/// controller.inner: indi (docs/indi.md): the LQR's u_v read as the
/// accelerations of its design model (20), nu = beta_in u_v, and commanded
/// through the incremental inversion (incremental_inversion.hpp) with the
/// allocator's effectiveness B_str Xi_hat of this sample (so it runs after
/// the FDD, just before the allocator). The actuator state u0 is the held
/// commands of the last interval (instant rotors) or their mean through a
/// model of the motors driven by the commands (first-order motors): the
/// controller's own estimate, blind to faults. The angular acceleration and
/// the specific force come from the gyroscope and the accelerometer: exact
/// with `sensors: none` (then unfiltered), otherwise through the filter of
/// controller.indi_cutoff, the accelerometer corrected by the Kalman
/// filter's bias estimate (rotated into the body by the estimated attitude).
/// The thrust row is incremental unless the accelerometer's bias is unknown
/// (estimator: direct): a bias there would be a thrust offset the altitude
/// law, which has no integrator, would keep as an altitude error.
class IndiInnerLoop final : public LoopComponent {
 public:
  const char* role() const override { return "inner_loop"; }
  IndiInnerLoop(const Airframe& af, const ControllerConfig& c, const PlantConfig& p, bool sensors,
                const estimation::StateEstimator* kalman, bool bias_known)
      : indi_({af.mass, af.inertia, c.inner_sample, sensors ? c.indi_cutoff : 0.0,
               bias_known ? control::kThrustAndTorqueRows : control::kTorqueRows},
              af.rotor_count()),
        kalman_(kalman),
        B_str_(af.B_str),
        B_model_(af.B_str),
        beta_in_(1.0 / af.mass, 1.0 / af.inertia(0, 0), 1.0 / af.inertia(1, 1), 1.0 / af.inertia(2, 2)),
        u_mean_(Eigen::VectorXd::Zero(af.rotor_count())),
        ones_(Eigen::VectorXd::Ones(af.rotor_count())) {
    if (p.motor_dynamics == config::MotorDynamics::FirstOrder) motors_.emplace(af, p.max_rotor_acceleration);
  }
  void sample(LoopSignals& s) override {
    if (s.k == 0) {
      indi_.start(s.y.gyroscope);
    } else {
      const Eigen::VectorXd& u_cmd = s.allocation.u_T;  // held over the last interval
      if (motors_) {
        motors_->command(u_cmd);
        motors_->mean_thrust(s.dt, ones_, u_mean_);
        motors_->finish(s.dt);
      } else {
        u_mean_ = u_cmd;
      }
      Eigen::Vector3d f = s.y.accelerometer;
      if (kalman_) {
        // The estimator's bias b_a is inertial (a = R f - g e_z - b_a): in the body R^T b_a.
        f -= sim::rotation_body_to_inertial(s.x_hat(sim::idx::phi), s.x_hat(sim::idx::theta), s.x_hat(sim::idx::psi))
                 .transpose() *
             kalman_->accelerometer_bias();
      }
      indi_.measure(s.y.gyroscope, f, u_mean_);
    }
    for (Eigen::Index i = 0; i < B_str_.cols(); ++i) B_model_.col(i) = B_str_.col(i) * s.xi_hat(i);  // (28)
    s.u_v = indi_.command(beta_in_.cwiseProduct(s.u_v), B_model_);
  }

 private:
  control::IncrementalInversion indi_;
  const estimation::StateEstimator* kalman_;
  EffectivenessMatrix B_str_, B_model_;
  Eigen::Vector4d beta_in_;
  std::optional<sim::MotorBank> motors_;
  Eigen::VectorXd u_mean_, ones_;
};

// ---------------------------------------------------------------- fault detection and diagnosis

/// The fault detection and diagnosis: one detector of
/// estimation/rotor_fault_detector.hpp (the class of fdd.type), fed the
/// signals of the sample; its diagnosis goes to the loop's signals and the
/// run's detection time.
class FaultDiagnosis final : public LoopComponent {
 public:
  const char* role() const override { return "fdd"; }
  explicit FaultDiagnosis(std::unique_ptr<estimation::RotorFaultDetector> detector) : detector_(std::move(detector)) {}
  void sample(LoopSignals& s) override {
    detector_->step({s.t, &s.y, &s.esc_speed, &s.allocation.u_T});
    const estimation::Diagnosis& d = detector_->diagnosis();
    s.xi_hat = d.effectiveness;
    s.declared = d.declared;
    s.diagnosed = d.confirmed;
    if (d.first_declaration && !s.result->detection_time) s.result->detection_time = grid_time(*d.first_declaration);
  }

 private:
  std::unique_ptr<estimation::RotorFaultDetector> detector_;
};

// ---------------------------------------------------------------- prognostics, allocator

/// (34)-(37) integrated every inner sample; a diagnosed rotor has R_i = 0.
class Prognostics final : public LoopComponent {
 public:
  const char* role() const override { return "prognostics"; }
  Prognostics(const MissionConfig& m, const std::vector<double>& R0, const Airframe& af,
              const reliability::StructureFunction& phi)
      : health_(m.reliability, Eigen::Map<const Eigen::VectorXd>(R0.data(), af.rotor_count()), af.u_max()), phi_(phi) {}
  void start(LoopSignals& s) override { s.R = &health_.R(); }
  void sample(LoopSignals& s) override {
    for (int i = 0; i < static_cast<int>(health_.R().size()); ++i) {
      if (contains(s.diagnosed, i) && !contains(applied_, i)) {
        health_.set_faulty(i);
        applied_ |= RotorSet{1} << i;
      }
    }
    s.R = &health_.R();
  }
  void advance(LoopSignals& s) override { health_.step(s.dt, s.u_delivered); }
  void finish(LoopSignals& s) override {
    const int n = static_cast<int>(health_.R().size());
    s.result->R_s_tf = phi_.reliability({health_.R().data(), static_cast<std::size_t>(n)});
    s.result->t_m.resize(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
      const double tm = health_.maintenance_time(i);
      if (tm >= 0.0) s.result->t_m[static_cast<std::size_t>(i)] = tm;
    }
  }

 private:
  reliability::ComponentReliability health_;
  const reliability::StructureFunction& phi_;
  RotorSet applied_ = 0;
};

/// Health-aware weights (Section 6), I_B (41) or Algorithm 2 with Ms (48),
/// and Algorithm 1.
class Allocator final : public LoopComponent {
 public:
  const char* role() const override { return "allocator"; }
  Allocator(const CompiledAirframe& ca, const CaseConfig& c, const reliability::ReliabilityParameters& rp)
      : ca_(ca),
        allocator_(ca.airframe.B_str, ca.airframe.u_max()),
        policy_(c.policy),
        options_(allocation::default_options(policy_)),
        algorithm2_(c.algorithm2),
        R_th_(rp.R_th),
        weights_{Eigen::VectorXd::Ones(ca.rotor_count()), Eigen::VectorXd::Ones(ca.rotor_count()), false},
        uses_importance_(allocation::uses_importance(policy_)),
        I_B_(Eigen::VectorXd::Zero(ca.rotor_count())),
        scratch_(ca.rotor_count()) {
    options_.redefine_on_bounds = c.redefine_on_bounds;
    options_.desaturation = c.saturation;
    if (c.policy == allocation::Policy::Optimal) {
      optimal_.emplace(ca.airframe.B_str, ca.airframe.u_max());
      optimal_parameters_ = {c.weight, c.authority, rp.R_th, c.concentration};
    }
  }
  allocation::AllocationResult make_result() const { return allocator_.make_result(); }

  void sample(LoopSignals& s) override {
    const int n = ca_.rotor_count();
    const Eigen::VectorXd& R = *s.R;
    const std::span<const double> R_span(R.data(), static_cast<std::size_t>(n));
    // Only the weights (42) and (45) of cases A and A* read I_B (41): the
    // other policies skip its passes (their I_B stays 0 and is never read).
    if (uses_importance_ && algorithm2_) {
      RotorSet down = s.declared;
      for (int i = 0; i < n; ++i) {
        if (R(i) <= R_th_) down |= RotorSet{1} << i;
      }
      reliability::relaxed_importance(*ca_.structure, ca_.meshes, R_span, down,
                                      {scratch_.data(), static_cast<std::size_t>(n)},
                                      {I_B_.data(), static_cast<std::size_t>(n)});
    } else if (uses_importance_) {
      ca_.structure->birnbaum(R_span, {I_B_.data(), static_cast<std::size_t>(n)});
    }
    if (optimal_) {
      optimal_->allocate(s.u_v, s.xi_hat, I_B_, R, optimal_parameters_, options_.desaturation, s.allocation);
    } else {
      allocation::policy_weights(policy_, I_B_, R, weights_);
      allocator_.allocate(s.u_v, s.xi_hat, weights_, options_, s.allocation);
    }
    RunResult& r = *s.result;
    ++r.steps;
    switch (s.allocation.status) {
      case allocation::AllocationStatus::Exact: break;
      case allocation::AllocationStatus::RedefinedWeights: ++r.steps_redefined; break;
      case allocation::AllocationStatus::Saturated: ++r.steps_saturated; break;
      case allocation::AllocationStatus::Singular: ++r.steps_singular; break;
    }
    r.max_unallocated = std::max(r.max_unallocated, s.allocation.unallocated.norm());
  }

 private:
  const CompiledAirframe& ca_;
  allocation::ControlAllocator allocator_;
  allocation::Policy policy_;
  allocation::AllocationOptions options_;
  bool algorithm2_;
  double R_th_;
  allocation::AllocationWeights weights_;
  bool uses_importance_;
  Eigen::VectorXd I_B_, scratch_;
  std::optional<allocation::OptimalAllocator> optimal_;  // policy optimal
  allocation::OptimalAllocationParameters optimal_parameters_;
};

// ---------------------------------------------------------------- monitor

/// Tracking, the loss-of-control criterion and the recorded samples.
class Monitor final : public LoopComponent {
 public:
  const char* role() const override { return "monitor"; }
  Monitor(const MissionConfig& m, const sim::Trajectory& trajectory, const reliability::StructureFunction& phi,
          Recording recording, bool record_trace)
      : m_(m),
        trajectory_(trajectory),
        phi_(phi),
        output_every_(recording == Recording::InnerSamples
                          ? 1
                          : std::max(1, static_cast<int>(std::lround(m.output_sample / m.controller.inner_sample)))),
        record_samples_(recording != Recording::None),
        record_trace_(record_trace) {}

  void start(LoopSignals& s) override {
    const int steps = static_cast<int>(std::lround(m_.trajectory.duration / m_.controller.inner_sample));
    if (record_samples_) {
      s.result->samples.reserve(static_cast<std::size_t>(steps / output_every_ + 2));
      record(s, 0.0, trajectory_.at(0.0), 0.0, 0.0);
    }
    if (record_trace_) {
      RunTrace& tr = s.result->trace;
      tr.dt = s.dt;
      tr.rotors = static_cast<int>(s.u_delivered.size());
      tr.u.reserve(static_cast<std::size_t>(steps) * static_cast<std::size_t>(tr.rotors));
      tr.state.reserve(static_cast<std::size_t>(steps) * 12);
    }
  }

  void advance(LoopSignals& s) override {
    if (record_trace_) trace(s);
    const double t = (s.k + 1) * s.dt;
    const sim::Reference now = trajectory_.at(t);
    const double e_pos = (s.x.head<3>() - now.position).norm();
    const double e_yaw = std::abs(control::wrap_to_pi(now.yaw - s.x(sim::idx::psi)));
    const double unalloc = s.allocation.unallocated.norm();
    pos_err_.add(e_pos);
    yaw_err_.add(e_yaw);
    if (e_pos >= 1.0) last_large_error_ = t;
    const std::optional<UnallocatedLimit>& alloc = m_.loss_of_control.unallocated;
    if (alloc && unalloc > alloc->max_norm) {
      if (unallocated_since_ < 0.0) unallocated_since_ = t;
    } else {
      unallocated_since_ = -1.0;
    }
    const bool on_grid = (s.k + 1) % output_every_ == 0;
    if (on_grid && record_samples_) record(s, t, now, e_pos, unalloc);
    const LossOfControlConfig& l = m_.loss_of_control;
    if (!s.x.allFinite()) {
      lose_control(s, t, "non-finite state");
    } else if (std::max(std::abs(s.x(sim::idx::phi)), std::abs(s.x(sim::idx::theta))) > l.max_attitude) {
      lose_control(s, t, "attitude limit exceeded");
    } else if (e_pos > l.max_position_error) {
      lose_control(s, t, "position error limit exceeded");
    } else if (alloc && unallocated_since_ >= 0.0 && t - unallocated_since_ >= alloc->duration) {
      lose_control(s, t, "allocation infeasible");
    }
    if (s.stop && !on_grid && record_samples_) record(s, t, now, e_pos, unalloc);
  }

  void finish(LoopSignals& s) override {
    RunResult& r = *s.result;
    r.rms_position_error = pos_err_.rms();
    r.max_position_error = pos_err_.max;
    r.rms_yaw_error = yaw_err_.rms();
    r.max_yaw_error = yaw_err_.max;
    if (r.detection_time && !r.lost_control_at)
      r.recovered_at = std::max(*r.detection_time, grid_time(last_large_error_));
  }

 private:
  void record(LoopSignals& s, double t, const sim::Reference& ref, double e_pos, double unalloc) {
    Sample smp;
    smp.t = grid_time(t);
    smp.x = s.x;
    smp.position_ref = ref.position;
    smp.yaw_ref = ref.yaw;
    smp.u = s.u_delivered;
    smp.R = *s.R;
    smp.R_S = phi_.reliability({s.R->data(), static_cast<std::size_t>(s.R->size())});
    smp.position_error = e_pos;
    smp.unallocated = unalloc;
    s.result->samples.push_back(std::move(smp));
  }

  /// The trace of the interval just advanced: the FDD's report of its
  /// sample (when it changed) and the thrusts and state at its end.
  void trace(const LoopSignals& s) {
    RunTrace& tr = s.result->trace;
    if (tr.fdd.empty() ? (s.declared | s.diagnosed) != 0
                       : s.declared != tr.fdd.back().declared || s.diagnosed != tr.fdd.back().diagnosed) {
      tr.fdd.push_back({grid_time(s.t), s.declared, s.diagnosed});
    }
    for (Eigen::Index i = 0; i < s.u_delivered.size(); ++i) tr.u.push_back(static_cast<float>(s.u_delivered(i)));
    for (int k = 0; k < 12; ++k) tr.state.push_back(static_cast<float>(s.x(k)));
  }

  const MissionConfig& m_;
  const sim::Trajectory& trajectory_;
  const reliability::StructureFunction& phi_;
  int output_every_;
  bool record_samples_;
  bool record_trace_;
  ErrorStats pos_err_, yaw_err_;
  double unallocated_since_ = -1.0;
  double last_large_error_ = -1.0;  // last time the position error was >= 1 m
};

}  // namespace

ClosedLoop build_closed_loop(const MissionModel& model, const ScenarioConfig& scenario, const CaseConfig& c,
                             const FlyOptions& options, LoopSignals& s) {
  const CompiledAirframe& ca = model.airframe;
  const MissionConfig& m = model.config;
  const Airframe& af = ca.airframe;
  const int n = af.rotor_count();
  const FlightSettings f = flight_settings(m, scenario);
  const double dt = m.controller.inner_sample;
  const double h = options.integration_step > 0.0 ? options.integration_step : m.integration_step;
  std::vector<sim::RotorFault> faults;
  for (const FaultConfig& fc : scenario.faults) faults.push_back({fc.rotor - 1, fc.time, fc.effectiveness, fc.kind});
  const sim::FaultInjector injector(n, faults);

  s.dt = dt;
  s.x = sim::State::Zero();
  // Before t = 0 the vehicle rests on the ground: its accelerometer reads g up.
  s.specific_force = Eigen::Vector3d(0.0, 0.0, af.gravity);
  s.u_delivered = Eigen::VectorXd::Zero(n);
  s.rotor_speed = Eigen::VectorXd::Zero(n);
  s.esc_speed = Eigen::VectorXd::Zero(n);
  s.xi_hat = Eigen::VectorXd::Ones(n);
  s.declared = s.diagnosed = 0;
  s.stop = false;

  ClosedLoop loop;
  auto plant = std::make_unique<Plant>(af, injector, f.plant, h);
  std::unique_ptr<LoopComponent> sensors;
  NoisySensors* noisy = nullptr;
  if (f.sensors.enabled) {
    auto ns = std::make_unique<NoisySensors>(f.sensors.parameters, dt, f.sensors.seed);
    noisy = ns.get();
    sensors = std::move(ns);
  } else {
    sensors = std::make_unique<ExactSensors>();
  }
  std::unique_ptr<LoopComponent> estimator;
  const estimation::StateEstimator* kalman = nullptr;
  if (!f.sensors.enabled) {
    estimator = std::make_unique<ExactState>();
  } else if (f.sensors.estimator == config::Estimator::Direct) {
    estimator = std::make_unique<DirectEstimate>();
  } else {
    auto ke =
        std::make_unique<KalmanEstimate>(f.sensors.parameters, dt, af.gravity, noisy->model(), f.sensors.alignment);
    kalman = &ke->estimator();
    estimator = std::move(ke);
  }
  auto controller = std::make_unique<Controller>(model.controller, m.controller, model.trajectory, dt);
  std::unique_ptr<estimation::RotorFaultDetector> detector;
  std::unique_ptr<LoopComponent> telemetry;
  switch (f.fdd.type) {
    case config::FddType::FixedDelay:
      detector = std::make_unique<estimation::FixedDelayDetector>(injector, f.detection_delay);
      break;
    case config::FddType::Residual: {
      // Thresholds from the noise of the sensors (of the default sensors when the state is exact).
      const sim::SensorParameters& p = f.sensors.enabled ? f.sensors.parameters : sim::SensorParameters{};
      const estimation::ResidualNoise noise{
          noisy ? noisy->model().accelerometer_sigma() : p.accelerometer.noise_density / std::sqrt(dt),
          noisy ? noisy->model().gyroscope_sigma() : p.gyroscope.noise_density / std::sqrt(dt)};
      detector = std::make_unique<estimation::ResidualDetector>(af, f.fdd.residual, noise, dt, plant->motors());
      break;
    }
    case config::FddType::Rpm: {
      // Thresholds from the telemetry's noise figures (also when the telemetry is exact, sensors: none).
      const sim::EscTelemetryParameters esc;
      telemetry = std::make_unique<EscTelemetry>(
          n, esc, f.sensors.enabled ? std::optional<std::uint64_t>(f.sensors.seed) : std::nullopt);
      detector = std::make_unique<estimation::RpmDetector>(
          af, f.fdd.rpm, estimation::RpmNoise{esc.relative_noise, esc.pole_pairs}, dt, plant->motors());
      break;
    }
  }
  auto fdd = std::make_unique<FaultDiagnosis>(std::move(detector));
  const std::vector<double>& R0 =
      options.initial_reliability.empty() ? m.initial_reliability : options.initial_reliability;
  if (static_cast<int>(R0.size()) != n) {
    throw std::invalid_argument("fly: " + std::to_string(R0.size()) + " initial reliabilities for " +
                                std::to_string(n) + " rotors");
  }
  auto prognostics = std::make_unique<Prognostics>(m, R0, af, *ca.structure);
  std::unique_ptr<LoopComponent> inner;
  if (c.inner.value_or(m.controller.inner) == InnerLoop::Indi) {
    inner = std::make_unique<IndiInnerLoop>(af, m.controller, f.plant, f.sensors.enabled, kalman,
                                            !f.sensors.enabled || kalman);
  }
  auto allocator = std::make_unique<Allocator>(ca, c, m.reliability);
  s.allocation = allocator->make_result();
  auto monitor = std::make_unique<Monitor>(m, model.trajectory, *ca.structure, options.recording, options.record_trace);

  loop.sample_order = {sensors.get(), estimator.get(), controller.get(), fdd.get(), prognostics.get(), allocator.get()};
  if (telemetry) loop.sample_order.insert(loop.sample_order.begin() + 1, telemetry.get());
  if (inner) loop.sample_order.insert(loop.sample_order.end() - 1, inner.get());
  loop.advance_order = {plant.get(), prognostics.get(), monitor.get()};
  // start() and finish(): prognostics before the monitor (its first sample reads R).
  loop.components.push_back(std::move(plant));
  loop.components.push_back(std::move(sensors));
  if (telemetry) loop.components.push_back(std::move(telemetry));
  loop.components.push_back(std::move(estimator));
  loop.components.push_back(std::move(controller));
  loop.components.push_back(std::move(fdd));
  loop.components.push_back(std::move(prognostics));
  if (inner) loop.components.push_back(std::move(inner));
  loop.components.push_back(std::move(allocator));
  loop.components.push_back(std::move(monitor));
  return loop;
}

}  // namespace hamr::mission
