#include "hamr/mission/mission_config.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>

#include "hamr/core/error.hpp"
#include "hamr/core/input_file.hpp"
#include "hamr/core/input_limits.hpp"
#include "hamr/core/names.hpp"
#include "hamr/core/number.hpp"
#include "hamr/core/rotor_set.hpp"
#include "hamr/mission/run.hpp"
#include "hamr/config/yaml_reader.hpp"

namespace hamr::mission {
namespace {

using config::YamlMap;
namespace lim = hamr::limits;

void check_size(const YamlMap& m, const std::string& key, const std::vector<double>& v, std::size_t n) {
  if (v.size() != n) m.fail(key, "must have " + std::to_string(n) + " entries, has " + std::to_string(v.size()));
}

/// LQR weights: Q >= 0, R > 0 (Section 3), each within the generic limits
/// so that the Riccati equation's products stay finite.
constexpr Bounds kStateWeight = lim::kNonNegative;
constexpr Bounds kInputWeight = lim::kPositive;
/// The outer loop's tilt limit: (0, 1.5) rad, below pi/2.
constexpr Bounds kMaxTilt{0.0, 1.5, true, true, "rad"};
constexpr Bounds kUnitInterval = closed(0.0, 1.0);
/// policy optimal: the trade-off weight w and the authority kappa [u_max] (docs/input_limits.md).
constexpr Bounds kOptimalWeight = kUnitInterval;
constexpr Bounds kOptimalAuthority = closed(0.0, 10.0, "u_max");
constexpr Bounds kOptimalConcentration = closed(0.0, 1e3);
constexpr Bounds kEffectiveness{0.0, 1.0, false, true, ""};  // [0, 1)
constexpr Bounds kThreshold{0.0, 1.0, true, true, ""};       // (0, 1)
/// The load-rate signal's band limit [0, 1000] Hz and gate [0, 1) of u_max
/// (load_rate_signal.hpp).
constexpr Bounds kRateCutoff = closed(0.0, 1e3, "Hz");
constexpr Bounds kRateGate{0.0, 1.0, false, true, ""};
/// The INDI filter's cutoff: (0, 1e3] Hz (and below the inner sample's Nyquist frequency).
constexpr Bounds kIndiCutoff{0.0, 1e3, true, false, "Hz"};

/// True when a / b is a whole number >= 1 (to 1e-9 relative).
bool whole_multiple(double a, double b) {
  const double ratio = a / b;
  return ratio >= 1.0 - 1e-9 && std::abs(ratio - std::round(ratio)) <= 1e-9 * std::max(1.0, ratio);
}

ControllerConfig read_controller(const YamlMap& m) {
  ControllerConfig c;
  c.inner_sample = m.number("inner_sample", lim::kTimeStep, c.inner_sample);
  c.outer_sample = m.number("outer_sample", lim::kTimeStep, c.outer_sample);
  c.Q_in = m.numbers("Q_in", kStateWeight, c.Q_in);
  c.R_in = m.numbers("R_in", kInputWeight, c.R_in);
  c.Q_o = m.numbers("Q_o", kStateWeight, c.Q_o);
  c.R_o = m.numbers("R_o", kInputWeight, c.R_o);
  c.max_tilt = m.number("max_tilt", kMaxTilt, c.max_tilt);
  c.inner = m.choice("inner", kInnerLoopNames, c.inner);
  c.indi_cutoff = m.number("indi_cutoff", kIndiCutoff, c.indi_cutoff);
  m.reject_unknown();
  check_size(m, "Q_in", c.Q_in, 8);
  check_size(m, "R_in", c.R_in, 4);
  check_size(m, "Q_o", c.Q_o, 4);
  check_size(m, "R_o", c.R_o, 2);
  if (!whole_multiple(c.outer_sample, c.inner_sample))
    m.fail("outer_sample", "must be a whole multiple of inner_sample");
  if (!(c.indi_cutoff * c.inner_sample < 0.5))
    m.fail("indi_cutoff", "must be below the Nyquist frequency 1 / (2 inner_sample)");
  return c;
}

TrajectoryConfig read_trajectory(const YamlMap& m, double inner_sample) {
  TrajectoryConfig t;
  const std::string type = m.string("type", "lawnmower");
  if (type != "lawnmower") m.fail("type", "unknown trajectory type '" + type + "' (known: lawnmower)");
  t.corners = m.choice("corners", kCornersNames, t.corners);
  t.field_length = m.number("field_length", lim::kDistance, t.field_length);
  t.field_width = m.number("field_width", lim::kDistance, t.field_width);
  t.lane_spacing = m.number("lane_spacing", lim::kDistance, t.lane_spacing);
  t.altitude = m.number("altitude", lim::kDistance, t.altitude);
  t.duration = m.number("duration", lim::kDuration, t.duration);
  t.max_acceleration = m.number("max_acceleration", lim::kAcceleration, t.max_acceleration);
  t.climb_speed = m.number("climb_speed", lim::kSpeed, t.climb_speed);
  t.hold = m.number("hold", lim::kDelay, t.hold);
  // Keys the chosen corners do not use are errors, not silently ignored.
  if (t.corners != LawnmowerCorners::Smooth) {
    t.corner_yaw = m.choice("corner_yaw", kCornerYawNames, t.corner_yaw);
  } else if (m.has("corner_yaw")) {
    m.fail("corner_yaw", "is used by corners: step | ramp only (smooth corners turn in place)");
  }
  if (t.corner_yaw == CornerYaw::Turn) {
    t.yaw_rate = m.number("yaw_rate", lim::kTurnRate, t.yaw_rate);
  } else if (m.has("yaw_rate")) {
    m.fail("yaw_rate", "is not used by corner_yaw: step (the yaw steps at the corners)");
  }
  if (t.corners == LawnmowerCorners::Ramp) {
    t.corner_time = m.positive("corner_time");
    if (t.corner_time >= inner_sample) {
      m.fail("corner_time",
             "must be shorter than controller.inner_sample (a ramp far shorter than the control sample)");
    }
  } else if (m.has("corner_time")) {
    m.fail("corner_time", "is used by corners: ramp only");
  }
  m.reject_unknown();
  return t;
}

reliability::ReliabilityParameters read_reliability(const YamlMap& m, std::vector<double>& R0) {
  reliability::ReliabilityParameters p;
  p.reading = m.choice("reading", reliability::kLoadReadingNames, p.reading);
  R0 = m.numbers("initial", kUnitInterval);
  if (R0.size() > static_cast<std::size_t>(kMaxRotors)) {
    m.fail("initial", "has " + std::to_string(R0.size()) + " entries, more than the " + std::to_string(kMaxRotors) +
                          " rotors hamr handles");
  }
  p.lambda0 = m.positive("lambda0", p.lambda0);
  p.beta = m.number("beta", lim::kNonNegative, p.beta);
  p.gamma = m.number("gamma", lim::kNonNegative, p.gamma);
  p.R_th = m.number("R_th", kThreshold, p.R_th);
  p.beta_factor = m.positive("beta_factor", p.beta_factor);
  p.udot_ref_per_umax = m.positive("udot_ref_per_umax");
  p.rate_cutoff = m.number("rate_cutoff", kRateCutoff, p.rate_cutoff);
  p.rate_gate = m.number("rate_gate", kRateGate, p.rate_gate);
  // The time constants belong to the time_constant reading only.
  if (p.reading == reliability::LoadReading::TimeConstant) {
    p.tau_u = m.positive("tau_u");
    p.tau_du = m.positive("tau_du");
  } else {
    for (const char* key : {"tau_u", "tau_du"}) {
      if (m.has(key))
        m.fail(key, std::string("is not used by reading ") + to_string(p.reading) + " (only by time_constant)");
    }
  }
  m.reject_unknown();
  return p;
}

}  // namespace

namespace {

using config::read_fdd;
using config::read_plant;
using config::read_sensors;

LossOfControlConfig read_loss(const YamlMap& m) {
  LossOfControlConfig l;
  l.max_attitude = m.positive("max_attitude", l.max_attitude);
  l.max_position_error = m.positive("max_position_error", l.max_position_error);
  // The allocation criterion is off unless both of its keys are given.
  const bool norm = m.has("max_unallocated"), duration = m.has("unallocated_duration");
  if (norm != duration) {
    m.fail(norm ? "max_unallocated" : "unallocated_duration",
           std::string("the allocation criterion needs both max_unallocated and unallocated_duration; ") +
               (norm ? "unallocated_duration" : "max_unallocated") + " is missing");
  }
  if (norm) l.unallocated = UnallocatedLimit{m.positive("max_unallocated"), m.positive("unallocated_duration")};
  m.reject_unknown();
  return l;
}

/// The work of one run, before any flight (lim::kMaxPlantSteps,
/// lim::kMaxRecordedSamples): a mission of 1e7 s or a step of 1e-9 s would
/// otherwise run for hours or exhaust memory far from the key that asked.
void check_work_per_run(const YamlMap& root, const MissionConfig& m) {
  const double t_f = m.trajectory.duration;
  check_plant_step(m, m.integration_step, root.file(), "simulation.integration_step");
  const double samples = t_f / m.output_sample + 1.0;
  if (samples > lim::kMaxRecordedSamples) {
    root.fail("simulation.output_sample", "trajectory.duration " + number_text(t_f) + " s / output_sample " +
                                              number_text(m.output_sample) + " s gives " + approx_text(samples) +
                                              " recorded samples per run, more than the limit " +
                                              number_text(lim::kMaxRecordedSamples));
  }
}

/// The runs of `hamr mission` together (lim::kMaxMissionRuns, and their
/// recorded samples lim::kMaxRecordedSamples), checked before any is flown.
void check_mission_work(const YamlMap& root, const MissionConfig& m) {
  std::size_t runs = 0;
  for (const ScenarioConfig& s : m.scenarios) runs += s.cases.size();
  if (runs > lim::kMaxMissionRuns) {
    root.fail("scenarios", "name " + std::to_string(runs) +
                               " runs (cases of all scenarios together), more than the "
                               "limit " +
                               std::to_string(lim::kMaxMissionRuns) + "; use a campaign for more");
  }
  const double samples = static_cast<double>(runs) * (m.trajectory.duration / m.output_sample + 1.0);
  if (samples > lim::kMaxRecordedSamples) {
    root.fail("simulation.output_sample", std::to_string(runs) + " runs record " + approx_text(samples) +
                                              " samples together, more than the limit " +
                                              number_text(lim::kMaxRecordedSamples) +
                                              " (raise output_sample or fly fewer cases)");
  }
}

}  // namespace

const CaseConfig& MissionConfig::case_named(const std::string& name) const {
  auto it = std::find_if(cases.begin(), cases.end(), [&](const CaseConfig& c) { return c.name == name; });
  if (it == cases.end()) throw InputError(file, "cases", "no case named " + quote(name));
  return *it;
}

MissionConfig load_mission(const std::string& path) {
  return load_mission_text(read_input_file(path, lim::kYamlFile), path, std::filesystem::path(path).parent_path());
}

MissionConfig load_mission_text(const std::string& text, const std::string& path,
                                const std::filesystem::path& base_dir) {
  if (text.size() > lim::kYamlFile.max_bytes) {
    throw InputError(path, "file",
                     "is larger than the limit of " + std::to_string(lim::kYamlFile.max_bytes) + " bytes for " +
                         lim::kYamlFile.kind);
  }
  MissionConfig m;
  m.file = path;
  YamlMap root(config::load_yaml_text(text, path), path, "");

  const std::filesystem::path airframe = root.string("airframe");
  m.airframe = airframe.is_absolute() ? airframe.string() : (base_dir / airframe).lexically_normal().string();
  m.gravity = root.number("gravity", lim::kGravity, m.gravity);

  {
    YamlMap sim = root.map("simulation");
    m.integration_step = sim.number("integration_step", lim::kTimeStep, m.integration_step);
    m.output_sample = sim.number("output_sample", lim::kTimeStep, m.output_sample);
    sim.reject_unknown();
  }
  m.controller = read_controller(root.map("controller"));
  // fly() records every output_sample / inner_sample inner steps.
  if (!whole_multiple(m.output_sample, m.controller.inner_sample)) {
    root.fail("simulation.output_sample", "must be a whole multiple of controller.inner_sample");
  }
  m.trajectory = read_trajectory(root.map("trajectory"), m.controller.inner_sample);
  // fly() flies duration / inner_sample whole inner steps.
  if (!whole_multiple(m.trajectory.duration, m.controller.inner_sample)) {
    root.fail("trajectory.duration", "must be a whole multiple of controller.inner_sample");
  }
  check_work_per_run(root, m);
  m.reliability = read_reliability(root.map("reliability"), m.initial_reliability);
  m.loss_of_control = root.has("loss_of_control") ? read_loss(root.map("loss_of_control")) : LossOfControlConfig{};
  {
    std::optional<double> delay;
    m.fdd = read_fdd(root.map("fdd"), delay, true);
    m.detection_delay = delay.value_or(0.0);
    try {
      config::validate_fdd(m.fdd, m.controller.inner_sample);
    } catch (const std::invalid_argument& e) {
      root.fail("fdd", e.what());
    }
  }
  if (root.has("sensors")) {
    m.sensors = read_sensors(root, "sensors");
    config::check_estimator(m.sensors, m.controller.inner_sample, m.gravity, path, "sensors");
  }
  if (root.has("plant")) m.plant = read_plant(root.map("plant"));

  {
    YamlMap cases = root.map("cases");
    for (const std::string& name : cases.keys()) {
      check_name(name, path, "cases");  // the one name rule (hamr/core/names.hpp), before any use
      YamlMap c = cases.map(name);
      CaseConfig cc;
      cc.name = name;
      cc.policy = c.choice("policy", allocation::kPolicyNames);
      if (cc.policy == allocation::Policy::Optimal) {
        cc.weight = c.number("weight", kOptimalWeight, cc.weight);
        cc.authority = c.number("authority", kOptimalAuthority, cc.authority);
        cc.concentration = c.number("concentration", kOptimalConcentration, cc.concentration);
      }
      cc.algorithm2 = c.boolean("algorithm2", false);
      cc.redefine_on_bounds = c.boolean("redefine_on_bounds", allocation::is_starred(cc.policy));
      cc.saturation = c.choice("saturation", allocation::kDesaturationNames, cc.saturation);
      if (c.has("inner")) cc.inner = c.choice("inner", kInnerLoopNames);
      c.reject_unknown();
      m.cases.push_back(cc);
    }
    cases.reject_unknown();
    if (m.cases.empty()) root.fail("cases", "must define at least one case");
  }
  std::set<std::string> case_names;
  for (const CaseConfig& c : m.cases) case_names.insert(c.name);
  {
    YamlMap scenarios = root.map("scenarios");
    for (const std::string& name : scenarios.keys()) {
      check_name(name, path, "scenarios");
      YamlMap s = scenarios.map(name);
      ScenarioConfig sc;
      sc.name = name;
      for (const YamlMap& f : s.map_list("faults")) {
        FaultConfig fc;
        fc.rotor = static_cast<int>(f.whole("rotor", 1, kMaxRotors));
        fc.time = f.number("time");
        fc.effectiveness = f.number("effectiveness", kEffectiveness, 0.0);
        fc.kind = f.choice("kind", sim::kFaultKindNames, sim::FaultKind::Motor);
        f.reject_unknown();
        if (fc.time < 0.0 || fc.time >= m.trajectory.duration) {
          f.fail("time", "must lie inside the mission [0, " + number_text(m.trajectory.duration) + ") s, got " +
                             number_text(fc.time));
        }
        sc.faults.push_back(fc);
      }
      sc.cases = s.strings("cases");
      sc.plots = s.boolean("plots", sc.plots);
      if (s.has("sensors")) {
        sc.sensors = read_sensors(s, "sensors");
        config::check_estimator(*sc.sensors, m.controller.inner_sample, m.gravity, path, s.where("sensors"));
      }
      if (s.has("plant")) sc.plant = read_plant(s.map("plant"));
      if (s.has("fdd")) {
        sc.fdd = read_fdd(s.map("fdd"), sc.detection_delay, false);
        if (sc.fdd->type == FddType::FixedDelay && !sc.detection_delay) sc.detection_delay = m.detection_delay;
        try {
          config::validate_fdd(*sc.fdd, m.controller.inner_sample);
        } catch (const std::invalid_argument& e) {
          s.fail("fdd", e.what());
        }
      }
      s.reject_unknown();
      for (std::size_t k = 0; k < sc.cases.size(); ++k) {
        if (!case_names.count(sc.cases[k])) {
          s.fail("cases[" + std::to_string(k) + "]", "no case named " + quote(sc.cases[k]) + " in cases");
        }
      }
      m.scenarios.push_back(sc);
    }
    scenarios.reject_unknown();
    if (m.scenarios.empty()) root.fail("scenarios", "must define at least one scenario");
  }
  check_mission_work(root, m);
  root.reject_unknown();
  return m;
}

void check_plant_step(const MissionConfig& m, double h, const std::string& file, const std::string& key) {
  if (!std::isfinite(h)) throw InputError(file, key, number_text(h) + " is not a finite number");
  if (!lim::kTimeStep.contains(h)) throw InputError(file, key, lim::kTimeStep.violation(h));
  if (h > m.controller.inner_sample) {
    throw InputError(file, key,
                     "must not exceed controller.inner_sample (" + number_text(m.controller.inner_sample) + " s)");
  }
  const double t_f = m.trajectory.duration;
  const double plant_steps = t_f / h;
  if (plant_steps > lim::kMaxPlantSteps) {
    throw InputError(file, key,
                     "trajectory.duration " + number_text(t_f) + " s / integration_step " + number_text(h) +
                         " s = " + approx_text(plant_steps) + " plant steps per run, more than the limit " +
                         number_text(lim::kMaxPlantSteps));
  }
}

FlightSettings flight_settings(const MissionConfig& m, const ScenarioConfig& s) {
  FlightSettings f;
  f.sensors = s.sensors.value_or(m.sensors);
  f.plant = s.plant.value_or(m.plant);
  f.fdd = s.fdd.value_or(m.fdd);
  f.detection_delay = s.detection_delay.value_or(m.detection_delay);
  return f;
}

std::uint64_t sample_memory(int rotor_count) {
  const auto n = static_cast<std::uint64_t>(std::max(rotor_count, 0));
  constexpr std::uint64_t kHeapBlock = 32;  // malloc's overhead per allocation
  return sizeof(Sample) + 2 * (8 * n + kHeapBlock) + 8 * (20 + 2 * n);
}

void validate_for(const MissionConfig& m, int rotor_count) {
  if (static_cast<int>(m.initial_reliability.size()) != rotor_count) {
    throw InputError(m.file, "reliability.initial",
                     "has " + std::to_string(m.initial_reliability.size()) + " entries but the airframe has " +
                         std::to_string(rotor_count) + " rotors");
  }
  // The time series of every run, held until the reports are written.
  std::size_t runs = 0;
  for (const ScenarioConfig& s : m.scenarios) runs += s.cases.size();
  const double samples = static_cast<double>(runs) * (m.trajectory.duration / m.output_sample + 1.0);
  const double bytes = samples * static_cast<double>(sample_memory(rotor_count));
  if (bytes > static_cast<double>(lim::kMaxMissionMemory)) {
    char gb[32];
    std::snprintf(gb, sizeof gb, "%.3g", bytes / 1e9);
    throw InputError(m.file, "simulation.output_sample",
                     std::to_string(runs) + " runs record " + approx_text(samples) + " samples of " +
                         std::to_string(rotor_count) + " rotors, about " + gb + " GB of memory (" +
                         std::to_string(sample_memory(rotor_count)) + " bytes per sample), more than the limit of " +
                         std::to_string(lim::kMaxMissionMemory >> 30) +
                         " GiB (raise output_sample or fly fewer cases)");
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
