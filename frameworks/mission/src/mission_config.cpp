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

TrajectoryConfig read_trajectory(const YamlMap& m, double inner_sample) {
  TrajectoryConfig t;
  const std::string type = m.string("type", "lawnmower");
  if (type != "lawnmower") m.fail("type", "unknown trajectory type '" + type + "' (known: lawnmower)");
  const std::string corners = m.string("corners", to_string(t.corners));
  if (corners == "smooth") {
    t.corners = LawnmowerCorners::Smooth;
  } else if (corners == "step") {
    t.corners = LawnmowerCorners::Step;
  } else if (corners == "ramp") {
    t.corners = LawnmowerCorners::Ramp;
  } else {
    m.fail("corners", "unknown corners '" + corners + "' (known: smooth, step, ramp)");
  }
  t.field_length = m.positive("field_length", t.field_length);
  t.field_width = m.positive("field_width", t.field_width);
  t.lane_spacing = m.positive("lane_spacing", t.lane_spacing);
  t.altitude = m.positive("altitude", t.altitude);
  t.duration = m.positive("duration", t.duration);
  t.max_acceleration = m.positive("max_acceleration", t.max_acceleration);
  t.climb_speed = m.positive("climb_speed", t.climb_speed);
  t.hold = m.number("hold", t.hold);
  if (t.hold < 0.0) m.fail("hold", "must be non-negative");
  // Keys the chosen corners do not use are errors, not silently ignored.
  if (t.corners != LawnmowerCorners::Smooth) {
    const std::string yaw = m.string("corner_yaw", to_string(t.corner_yaw));
    if (yaw == "step") {
      t.corner_yaw = CornerYaw::Step;
    } else if (yaw != "turn") {
      m.fail("corner_yaw", "unknown corner_yaw '" + yaw + "' (known: turn, step)");
    }
  } else if (m.has("corner_yaw")) {
    m.fail("corner_yaw", "is used by corners: step | ramp only (smooth corners turn in place)");
  }
  if (t.corner_yaw == CornerYaw::Turn) {
    t.yaw_rate = m.positive("yaw_rate", t.yaw_rate);
  } else if (m.has("yaw_rate")) {
    m.fail("yaw_rate", "is not used by corner_yaw: step (the yaw steps at the corners)");
  }
  if (t.corners == LawnmowerCorners::Ramp) {
    t.corner_time = m.positive("corner_time");
    if (t.corner_time >= inner_sample) {
      m.fail("corner_time", "must be shorter than controller.inner_sample (a ramp far shorter than the control sample)");
    }
  } else if (m.has("corner_time")) {
    m.fail("corner_time", "is used by corners: ramp only");
  }
  m.reject_unknown();
  return t;
}

reliability::ReliabilityParameters read_reliability(const YamlMap& m, std::vector<double>& R0) {
  reliability::ReliabilityParameters p;
  const std::string reading = m.string("reading", reliability::to_string(p.reading));
  try {
    p.reading = reliability::load_reading_from_string(reading);
  } catch (const std::invalid_argument& e) {
    m.fail("reading", e.what());
  }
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
  p.udot_ref_per_umax = m.positive("udot_ref_per_umax");
  // The time constants belong to the time_constant reading only.
  if (p.reading == reliability::LoadReading::TimeConstant) {
    p.tau_u = m.positive("tau_u");
    p.tau_du = m.positive("tau_du");
  } else {
    for (const char* key : {"tau_u", "tau_du"}) {
      if (m.has(key)) m.fail(key, "is not used by reading " + reading + " (only by time_constant)");
    }
  }
  m.reject_unknown();
  return p;
}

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
  m.trajectory = read_trajectory(root.map("trajectory"), m.controller.inner_sample);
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
    YamlMap fdd = root.map("fdd");
    m.detection_delay = fdd.number("detection_delay");
    if (m.detection_delay < 0.0) fdd.fail("detection_delay", "must be non-negative");
    fdd.reject_unknown();
  }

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
