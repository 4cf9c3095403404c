#include "hamr/mission/mission_config.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include "hamr/mission/yaml_reader.hpp"

namespace hamr::mission {
namespace {

using detail::YamlMap;

const std::set<std::string> kPolicies = {"Nominal", "A", "A*", "B", "B*"};
const std::set<std::string> kSaturations = {"paper", "clamp", "least_squares", "prioritized"};

void check_size(const YamlMap& m, const std::string& key, const std::vector<double>& v, std::size_t n) {
  if (v.size() != n) m.fail(key, "must have " + std::to_string(n) + " entries, has " + std::to_string(v.size()));
}

void check_nonnegative(const YamlMap& m, const std::string& key, const std::vector<double>& v, bool strict) {
  for (std::size_t k = 0; k < v.size(); ++k) {
    if (v[k] < 0.0 || (strict && v[k] == 0.0)) {
      m.fail(key + "[" + std::to_string(k) + "]", strict ? "must be positive" : "must be non-negative");
    }
  }
}

ControllerConfig read_controller(const YamlMap& m) {
  ControllerConfig c;
  c.inner_sample = m.positive("inner_sample", c.inner_sample);
  c.outer_sample = m.positive("outer_sample", c.outer_sample);
  c.Q_in = m.numbers("Q_in", c.Q_in);
  c.R_in = m.numbers("R_in", c.R_in);
  c.Q_o = m.numbers("Q_o", c.Q_o);
  c.R_o = m.numbers("R_o", c.R_o);
  c.max_tilt = m.positive("max_tilt", c.max_tilt);
  m.reject_unknown();
  check_size(m, "Q_in", c.Q_in, 8);
  check_size(m, "R_in", c.R_in, 4);
  check_size(m, "Q_o", c.Q_o, 4);
  check_size(m, "R_o", c.R_o, 2);
  check_nonnegative(m, "Q_in", c.Q_in, false);
  check_nonnegative(m, "Q_o", c.Q_o, false);
  check_nonnegative(m, "R_in", c.R_in, true);
  check_nonnegative(m, "R_o", c.R_o, true);
  const double ratio = c.outer_sample / c.inner_sample;
  if (std::abs(ratio - std::round(ratio)) > 1e-9 || ratio < 1.0) {
    m.fail("outer_sample", "must be a whole multiple of inner_sample");
  }
  if (c.max_tilt >= 1.5) m.fail("max_tilt", "must be below pi/2");
  return c;
}

TrajectoryConfig read_trajectory(const YamlMap& m) {
  TrajectoryConfig t;
  const std::string type = m.string("type", "lawnmower");
  if (type != "lawnmower") m.fail("type", "unknown trajectory type '" + type + "' (known: lawnmower)");
  t.field_length = m.positive("field_length", t.field_length);
  t.field_width = m.positive("field_width", t.field_width);
  t.lane_spacing = m.positive("lane_spacing", t.lane_spacing);
  t.altitude = m.positive("altitude", t.altitude);
  t.duration = m.positive("duration", t.duration);
  t.max_acceleration = m.positive("max_acceleration", t.max_acceleration);
  t.yaw_rate = m.positive("yaw_rate", t.yaw_rate);
  t.climb_speed = m.positive("climb_speed", t.climb_speed);
  t.hold = m.number("hold", t.hold);
  if (t.hold < 0.0) m.fail("hold", "must be non-negative");
  m.reject_unknown();
  return t;
}

reliability::ReliabilityParameters read_reliability(const YamlMap& m, std::vector<double>& R0) {
  reliability::ReliabilityParameters p;
  R0 = m.numbers("initial");
  for (std::size_t k = 0; k < R0.size(); ++k) {
    if (R0[k] < 0.0 || R0[k] > 1.0) m.fail("initial[" + std::to_string(k) + "]", "must lie in [0, 1]");
  }
  p.lambda0 = m.positive("lambda0", p.lambda0);
  p.beta = m.number("beta", p.beta);
  p.gamma = m.number("gamma", p.gamma);
  if (p.beta < 0.0) m.fail("beta", "must be non-negative");
  if (p.gamma < 0.0) m.fail("gamma", "must be non-negative");
  p.R_th = m.number("R_th", p.R_th);
  if (!(p.R_th > 0.0 && p.R_th < 1.0)) m.fail("R_th", "must lie in (0, 1)");
  p.beta_factor = m.positive("beta_factor", p.beta_factor);
  p.tau_u = m.positive("tau_u");
  p.tau_du = m.positive("tau_du");
  p.udot_ref_per_umax = m.positive("udot_ref_per_umax", p.udot_ref_per_umax);
  m.reject_unknown();
  return p;
}

sim::ImuNoise read_imu(const YamlMap& m, sim::ImuNoise n) {
  n.noise_density = m.number("noise_density", n.noise_density);
  n.random_walk = m.number("random_walk", n.random_walk);
  n.bias_correlation_time = m.positive("bias_correlation_time", n.bias_correlation_time);
  n.turn_on_bias_sigma = m.number("turn_on_bias_sigma", n.turn_on_bias_sigma);
  m.reject_unknown();
  if (n.noise_density < 0.0) m.fail("noise_density", "must be non-negative");
  if (n.random_walk < 0.0) m.fail("random_walk", "must be non-negative");
  if (n.turn_on_bias_sigma < 0.0) m.fail("turn_on_bias_sigma", "must be non-negative");
  return n;
}

sim::WhiteNoise read_white(const YamlMap& m, sim::WhiteNoise w) {
  w.sigma = m.number("sigma", w.sigma);
  w.turn_on_bias_sigma = m.number("turn_on_bias_sigma", w.turn_on_bias_sigma);
  m.reject_unknown();
  if (w.sigma < 0.0) m.fail("sigma", "must be non-negative");
  if (w.turn_on_bias_sigma < 0.0) m.fail("turn_on_bias_sigma", "must be non-negative");
  return w;
}

}  // namespace

namespace detail {

SensorsConfig read_sensors(const YamlMap& parent, const std::string& key) {
  SensorsConfig c;
  const YAML::Node v = parent.raw(key);
  if (v.IsScalar()) {
    if (v.Scalar() != "none") parent.fail(key, "must be 'none' or a map with type: imu_gnss");
    return c;
  }
  const YamlMap m = parent.map(key);
  const std::string type = m.string("type");
  if (type == "none") {
    m.reject_unknown();
    return c;
  }
  if (type != "imu_gnss") m.fail("type", "unknown sensors type '" + type + "' (known: none, imu_gnss)");
  c.enabled = true;
  const double seed = m.number("seed", 1.0);
  if (seed < 0.0 || std::floor(seed) != seed || seed > 9007199254740992.0) {
    m.fail("seed", "must be a whole number in [0, 2^53]");
  }
  c.seed = static_cast<std::uint64_t>(seed);
  c.estimator = m.string("estimator", c.estimator);
  if (c.estimator != "kalman" && c.estimator != "direct") {
    m.fail("estimator", "unknown estimator '" + c.estimator + "' (known: kalman, direct)");
  }
  sim::SensorParameters& p = c.parameters;
  if (m.has("gyroscope")) p.gyroscope = read_imu(m.map("gyroscope"), p.gyroscope);
  if (m.has("accelerometer")) p.accelerometer = read_imu(m.map("accelerometer"), p.accelerometer);
  if (m.has("position")) p.position = read_white(m.map("position"), p.position);
  if (m.has("velocity")) p.velocity = read_white(m.map("velocity"), p.velocity);
  if (m.has("tilt")) p.tilt = read_white(m.map("tilt"), p.tilt);
  if (m.has("heading")) p.heading = read_white(m.map("heading"), p.heading);
  m.reject_unknown();
  return c;
}

PlantConfig read_plant(const YamlMap& m) {
  PlantConfig p;
  p.motor_dynamics = m.string("motor_dynamics", p.motor_dynamics);
  if (p.motor_dynamics != "none" && p.motor_dynamics != "first_order") {
    m.fail("motor_dynamics", "unknown motor dynamics '" + p.motor_dynamics + "' (known: none, first_order)");
  }
  if (m.has("max_rotor_acceleration")) {
    if (p.motor_dynamics != "first_order") m.fail("max_rotor_acceleration", "needs motor_dynamics: first_order");
    p.max_rotor_acceleration = m.positive("max_rotor_acceleration");
  }
  m.reject_unknown();
  return p;
}

FddConfig read_fdd(const YamlMap& m, std::optional<double>& delay, bool delay_required) {
  FddConfig f;
  f.type = m.string("type", f.type);
  if (f.type == "fixed_delay") {
    if (delay_required || m.has("detection_delay")) {
      delay = m.number("detection_delay");
      if (*delay < 0.0) m.fail("detection_delay", "must be non-negative");
    }
  } else if (f.type == "residual") {
    estimation::ResidualDetectorParameters& r = f.residual;
    r.false_alarm_rate = m.positive("false_alarm_rate", r.false_alarm_rate);
    const double samples = m.number("confirmation_samples", r.confirmation_samples);
    if (samples < 1.0 || samples > 100.0 || std::floor(samples) != samples) {
      m.fail("confirmation_samples", "must be a whole number in [1, 100]");
    }
    r.confirmation_samples = static_cast<int>(samples);
    r.revision_time = m.number("revision_time", r.revision_time);
    if (r.revision_time < 0.0) m.fail("revision_time", "must be non-negative");
    r.warmup_time = m.number("warmup_time", r.warmup_time);
    if (r.warmup_time < 0.0) m.fail("warmup_time", "must be non-negative");
    r.baseline_time_constant = m.positive("baseline_time_constant", r.baseline_time_constant);
    r.min_loss = m.number("min_loss", r.min_loss);
    if (!(r.min_loss > 0.0 && r.min_loss < 1.0)) m.fail("min_loss", "must lie in (0, 1)");
  } else {
    m.fail("type", "unknown fdd type '" + f.type + "' (known: fixed_delay, residual)");
  }
  m.reject_unknown();
  return f;
}

}  // namespace detail

namespace {

using detail::read_fdd;
using detail::read_plant;
using detail::read_sensors;

LossOfControlConfig read_loss(const YamlMap& m) {
  LossOfControlConfig l;
  l.max_attitude = m.positive("max_attitude", l.max_attitude);
  l.max_position_error = m.positive("max_position_error", l.max_position_error);
  l.max_unallocated = m.positive("max_unallocated", l.max_unallocated);
  l.unallocated_duration = m.positive("unallocated_duration", l.unallocated_duration);
  m.reject_unknown();
  return l;
}

}  // namespace

const CaseConfig& MissionConfig::case_named(const std::string& name) const {
  auto it = std::find_if(cases.begin(), cases.end(), [&](const CaseConfig& c) { return c.name == name; });
  if (it == cases.end()) throw InputError(file, "cases", "no case named '" + name + "'");
  return *it;
}

MissionConfig load_mission(const std::string& path) {
  MissionConfig m;
  m.file = path;
  YamlMap root(detail::load_yaml_file(path), path, "");

  const std::filesystem::path airframe = root.string("airframe");
  m.airframe = airframe.is_absolute() ? airframe.string()
                                      : (std::filesystem::path(path).parent_path() / airframe).lexically_normal().string();
  m.gravity = root.positive("gravity", m.gravity);

  {
    YamlMap sim = root.map("simulation");
    m.integration_step = sim.positive("integration_step", m.integration_step);
    m.output_sample = sim.positive("output_sample", m.output_sample);
    sim.reject_unknown();
  }
  m.controller = read_controller(root.map("controller"));
  if (m.integration_step > m.controller.inner_sample) {
    root.fail("simulation.integration_step", "must not exceed controller.inner_sample");
  }
  {
    // fly() records every output_sample / inner_sample inner steps.
    const double ratio = m.output_sample / m.controller.inner_sample;
    if (std::abs(ratio - std::round(ratio)) > 1e-9 || ratio < 1.0) {
      root.fail("simulation.output_sample", "must be a whole multiple of controller.inner_sample");
    }
  }
  m.trajectory = read_trajectory(root.map("trajectory"));
  {
    // fly() flies duration / inner_sample whole inner steps.
    const double ratio = m.trajectory.duration / m.controller.inner_sample;
    if (std::abs(ratio - std::round(ratio)) > 1e-9 * std::max(1.0, ratio)) {
      root.fail("trajectory.duration", "must be a whole multiple of controller.inner_sample");
    }
  }
  m.reliability = read_reliability(root.map("reliability"), m.initial_reliability);
  m.loss_of_control = root.has("loss_of_control") ? read_loss(root.map("loss_of_control")) : LossOfControlConfig{};
  {
    std::optional<double> delay;
    m.fdd = read_fdd(root.map("fdd"), delay, true);
    m.detection_delay = delay.value_or(0.0);
    if (m.fdd.type == "residual") {
      try {
        estimation::validate(m.fdd.residual, m.controller.inner_sample);
      } catch (const std::invalid_argument& e) {
        root.fail("fdd", e.what());
      }
    }
  }
  if (root.has("sensors")) m.sensors = read_sensors(root, "sensors");
  if (root.has("plant")) m.plant = read_plant(root.map("plant"));

  {
    YamlMap cases = root.map("cases");
    for (const std::string& name : cases.keys()) {
      YamlMap c = cases.map(name);
      CaseConfig cc;
      cc.name = name;
      cc.policy = c.string("policy");
      if (!kPolicies.count(cc.policy)) c.fail("policy", "unknown policy '" + cc.policy + "' (known: Nominal, A, A*, B, B*)");
      cc.algorithm2 = c.boolean("algorithm2", false);
      cc.redefine_on_bounds = c.boolean("redefine_on_bounds", cc.policy == "A*" || cc.policy == "B*");
      cc.saturation = c.string("saturation", cc.saturation);
      if (!kSaturations.count(cc.saturation)) {
        c.fail("saturation", "unknown saturation '" + cc.saturation + "' (known: paper, clamp, least_squares, prioritized)");
      }
      c.reject_unknown();
      m.cases.push_back(cc);
    }
    cases.reject_unknown();
    if (m.cases.empty()) root.fail("cases", "must define at least one case");
  }
  {
    YamlMap scenarios = root.map("scenarios");
    for (const std::string& name : scenarios.keys()) {
      YamlMap s = scenarios.map(name);
      ScenarioConfig sc;
      sc.name = name;
      for (const YamlMap& f : s.map_list("faults")) {
        FaultConfig fc;
        fc.rotor = f.integer("rotor");
        fc.time = f.number("time");
        fc.effectiveness = f.number("effectiveness", 0.0);
        f.reject_unknown();
        if (fc.time < 0.0 || fc.time >= m.trajectory.duration) {
          f.fail("time", "must lie inside the mission [0, " + std::to_string(m.trajectory.duration) + ")");
        }
        if (fc.effectiveness < 0.0 || fc.effectiveness >= 1.0) f.fail("effectiveness", "must lie in [0, 1)");
        if (fc.rotor < 1) f.fail("rotor", "must be a rotor number >= 1");
        sc.faults.push_back(fc);
      }
      sc.cases = s.strings("cases");
      sc.plots = s.boolean("plots", sc.plots);
      if (s.has("sensors")) sc.sensors = read_sensors(s, "sensors");
      if (s.has("plant")) sc.plant = read_plant(s.map("plant"));
      if (s.has("fdd")) {
        sc.fdd = read_fdd(s.map("fdd"), sc.detection_delay, false);
        if (sc.fdd->type == "fixed_delay" && !sc.detection_delay) sc.detection_delay = m.detection_delay;
        if (sc.fdd->type == "residual") {
          try {
            estimation::validate(sc.fdd->residual, m.controller.inner_sample);
          } catch (const std::invalid_argument& e) {
            s.fail("fdd", e.what());
          }
        }
      }
      s.reject_unknown();
      for (std::size_t k = 0; k < sc.cases.size(); ++k) {
        const std::string& cname = sc.cases[k];
        if (std::none_of(m.cases.begin(), m.cases.end(), [&](const CaseConfig& c) { return c.name == cname; })) {
          s.fail("cases[" + std::to_string(k) + "]", "no case named '" + cname + "' in cases");
        }
      }
      m.scenarios.push_back(sc);
    }
    scenarios.reject_unknown();
    if (m.scenarios.empty()) root.fail("scenarios", "must define at least one scenario");
  }
  root.reject_unknown();
  return m;
}

FlightSettings flight_settings(const MissionConfig& m, const ScenarioConfig& s) {
  FlightSettings f;
  f.sensors = s.sensors.value_or(m.sensors);
  f.plant = s.plant.value_or(m.plant);
  f.fdd = s.fdd.value_or(m.fdd);
  f.detection_delay = s.detection_delay.value_or(m.detection_delay);
  return f;
}

void validate_for(const MissionConfig& m, int rotor_count) {
  if (static_cast<int>(m.initial_reliability.size()) != rotor_count) {
    throw InputError(m.file, "reliability.initial",
                     "has " + std::to_string(m.initial_reliability.size()) + " entries but the airframe has " +
                         std::to_string(rotor_count) + " rotors");
  }
  for (const ScenarioConfig& s : m.scenarios) {
    for (std::size_t k = 0; k < s.faults.size(); ++k) {
      if (s.faults[k].rotor > rotor_count) {
        throw InputError(m.file, "scenarios." + s.name + ".faults[" + std::to_string(k) + "].rotor",
                         "rotor " + std::to_string(s.faults[k].rotor) + " does not exist (the airframe has " +
                             std::to_string(rotor_count) + " rotors)");
      }
    }
  }
}

}  // namespace hamr::mission
