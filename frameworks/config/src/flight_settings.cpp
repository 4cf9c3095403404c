#include "hamr/config/flight_settings.hpp"

#include "hamr/core/input_limits.hpp"
#include "hamr/core/number.hpp"
#include "hamr/estimation/state_estimator.hpp"

namespace hamr::config {
namespace {

namespace lim = hamr::limits;

/// The estimator's pre-flight alignment: [0, 600] s (10 minutes on the ground).
constexpr Bounds kAlignment = closed(0.0, 600.0, "s");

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

SensorsConfig read_sensors(const YamlMap& parent, const std::string& key) {
  SensorsConfig c;
  const YAML::Node v = parent.raw(key);
  if (v.IsScalar()) {
    if (v.Scalar() != "none") parent.fail(key, "must be 'none' or a map with type: imu_gnss");
    return c;
  }
  const YamlMap m = parent.map(key);
  c.enabled = m.choice("type", kSensorsTypeNames);
  if (!c.enabled) {
    m.reject_unknown();
    return c;
  }
  c.seed = static_cast<std::uint64_t>(m.whole("seed", 0, lim::kMaxWhole, static_cast<long long>(c.seed)));
  c.estimator = m.choice("estimator", kEstimatorNames, c.estimator);
  c.alignment = m.number("alignment", kAlignment, c.alignment);
  if (c.estimator != Estimator::Kalman && m.has("alignment")) {
    m.fail("alignment", "is used by estimator kalman only");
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
  p.motor_dynamics = m.choice("motor_dynamics", kMotorDynamicsNames, p.motor_dynamics);
  if (m.has("max_rotor_acceleration")) {
    if (p.motor_dynamics != MotorDynamics::FirstOrder) m.fail("max_rotor_acceleration", "needs motor_dynamics: first_order");
    p.max_rotor_acceleration = m.positive("max_rotor_acceleration");
  }
  m.reject_unknown();
  return p;
}

namespace {

/// The keys the residual and rpm detectors share: false_alarm_rate, confirmation_samples, revision_time.
template <class Parameters>
void read_confirmation(const YamlMap& m, Parameters& r) {
  r.false_alarm_rate = m.positive("false_alarm_rate", r.false_alarm_rate);
  r.confirmation_samples = static_cast<int>(m.whole("confirmation_samples", 1, 100, r.confirmation_samples));
  r.revision_time = m.number("revision_time", r.revision_time);
  if (r.revision_time < 0.0) m.fail("revision_time", "must be non-negative");
}

}  // namespace

FddConfig read_fdd(const YamlMap& m, std::optional<double>& delay, bool delay_required) {
  FddConfig f;
  f.type = m.choice("type", kFddTypeNames, f.type);
  switch (f.type) {
    case FddType::FixedDelay:
      if (delay_required || m.has("detection_delay")) delay = m.number("detection_delay", lim::kDelay);
      break;
    case FddType::Residual: {
      estimation::ResidualDetectorParameters& r = f.residual;
      read_confirmation(m, r);
      r.warmup_time = m.number("warmup_time", r.warmup_time);
      if (r.warmup_time < 0.0) m.fail("warmup_time", "must be non-negative");
      r.baseline_time_constant = m.positive("baseline_time_constant", r.baseline_time_constant);
      r.min_loss = m.number("min_loss", r.min_loss);
      if (!(r.min_loss > 0.0 && r.min_loss < 1.0)) m.fail("min_loss", "must lie in (0, 1)");
      break;
    }
    case FddType::Rpm: {
      estimation::RpmDetectorParameters& r = f.rpm;
      read_confirmation(m, r);
      r.min_speed = m.number("min_speed", r.min_speed);
      if (!(r.min_speed > 0.0 && r.min_speed < 1.0)) m.fail("min_speed", "must lie in (0, 1)");
      break;
    }
  }
  m.reject_unknown();
  return f;
}

void check_estimator(const SensorsConfig& s, double inner_sample, double gravity, const std::string& file,
                     const std::string& key) {
  if (!s.enabled || s.estimator != Estimator::Kalman) return;
  try {
    const estimation::StateEstimator design(s.parameters, inner_sample, gravity);
  } catch (const std::exception& e) {  // NumericalError from the DARE, std::invalid_argument
    throw InputError(file, key,
                     std::string("no steady-state Kalman filter for these sensor noises (") + e.what() +
                         "): give the gyroscope and accelerometer a larger noise_density or a random_walk, or use "
                         "estimator: direct");
  }
}

void validate_fdd(const FddConfig& f, double inner_sample) {
  if (f.type == FddType::Residual) estimation::validate(f.residual, inner_sample);
  if (f.type == FddType::Rpm) estimation::validate(f.rpm, inner_sample);
}


namespace {

/// A flight setting as one line of words (every parameter), one word at a time.
struct SettingsLine {
  std::string text;
  SettingsLine& operator<<(std::string_view word) {
    if (!text.empty() && text.back() != '\n') text += ' ';
    text += word;
    return *this;
  }
  SettingsLine& operator<<(double d) { return *this << std::string_view(number_text(d)); }
  SettingsLine& operator<<(const sim::ImuNoise& n) {
    return *this << n.noise_density << n.random_walk << n.bias_correlation_time << n.turn_on_bias_sigma;
  }
  SettingsLine& operator<<(const sim::WhiteNoise& w) { return *this << w.sigma << w.turn_on_bias_sigma; }
};

}  // namespace

std::string settings_text(const SensorsConfig& c) {
  SettingsLine s;
  s << "sensors" << sensors_type(c);
  if (c.enabled) {
    const sim::SensorParameters& q = c.parameters;
    s << "seed" << std::to_string(c.seed) << "estimator" << name_of(kEstimatorNames, c.estimator) << "alignment"
      << c.alignment << "gyroscope" << q.gyroscope << "accelerometer" << q.accelerometer << "position" << q.position
      << "velocity" << q.velocity << "tilt" << q.tilt << "heading" << q.heading;
  }
  return s.text;
}

std::string settings_text(const PlantConfig& p) {
  SettingsLine s;
  s << "plant" << name_of(kMotorDynamicsNames, p.motor_dynamics) << p.max_rotor_acceleration;
  return s.text;
}

std::string settings_text(const FddConfig& f) {
  SettingsLine s;
  s << "fdd" << name_of(kFddTypeNames, f.type);
  switch (f.type) {
    case FddType::FixedDelay: break;
    case FddType::Residual: {
      const estimation::ResidualDetectorParameters& r = f.residual;
      s << r.false_alarm_rate << std::to_string(r.confirmation_samples) << r.revision_time << r.warmup_time
        << r.baseline_time_constant << r.min_loss;
      break;
    }
    case FddType::Rpm: {
      const estimation::RpmDetectorParameters& r = f.rpm;
      s << r.false_alarm_rate << std::to_string(r.confirmation_samples) << r.revision_time << r.min_speed;
      break;
    }
  }
  return s.text;
}

}  // namespace hamr::config
