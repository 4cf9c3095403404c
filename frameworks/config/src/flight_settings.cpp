#include "hamr/config/flight_settings.hpp"

#include "hamr/core/input_limits.hpp"
#include "hamr/core/number.hpp"
#include "hamr/estimation/state_estimator.hpp"

namespace hamr::config {
namespace {

namespace lim = hamr::limits;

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
  const FieldReader fields(m);
  if (c.enabled) {
    if (m.has("alignment") && m.choice("estimator", kEstimatorNames, c.estimator) != Estimator::Kalman) {
      m.fail("alignment", "is used by estimator kalman only");
    }
    visit_fields(c, fields);
  }
  fields.done();
  return c;
}

PlantConfig read_plant(const YamlMap& m) {
  PlantConfig p;
  if (m.has("max_rotor_acceleration") &&
      m.choice("motor_dynamics", kMotorDynamicsNames, p.motor_dynamics) != MotorDynamics::FirstOrder) {
    m.fail("max_rotor_acceleration", "needs motor_dynamics: first_order");
  }
  const FieldReader fields(m);
  visit_fields(p, fields);
  fields.done();
  return p;
}

FddConfig read_fdd(const YamlMap& m, std::optional<double>& delay, bool delay_required) {
  FddConfig f;
  f.type = m.choice("type", kFddTypeNames, f.type);
  const FieldReader fields(m);
  switch (f.type) {
    case FddType::FixedDelay:
      if (delay_required || m.has("detection_delay")) delay = m.number("detection_delay", lim::kDelay);
      break;
    case FddType::Residual: visit_fields(f.residual, fields); break;
    case FddType::Rpm: visit_fields(f.rpm, fields); break;
  }
  fields.done();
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

std::string settings_text(const SensorsConfig& c) {
  std::string s = "sensors";
  FieldText t(s, /*named=*/true);
  t.word(sensors_type(c));
  if (c.enabled) visit_fields(c, t);
  return s;
}

std::string settings_text(const PlantConfig& p) { return "plant " + fields_text(p); }

std::string settings_text(const FddConfig& f) {
  std::string s = "fdd";
  FieldText t(s);
  t.word(name_of(kFddTypeNames, f.type));
  switch (f.type) {
    case FddType::FixedDelay: break;
    case FddType::Residual: visit_fields(f.residual, t); break;
    case FddType::Rpm: visit_fields(f.rpm, t); break;
  }
  return s;
}

}  // namespace hamr::config
