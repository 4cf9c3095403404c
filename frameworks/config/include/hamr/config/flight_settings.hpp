#pragma once
/// @file flight_settings.hpp
/// The per-flight settings: the sensors and the state estimator, the plant
/// beyond (7)-(19) (motor dynamics) and the fault detection and diagnosis.
/// A mission file gives them at its top level and per scenario, a campaign
/// file as lists it flies every combination of (docs/fault_tolerance.md,
/// docs/campaigns.md). One type per setting, one reader per setting, one
/// canonical text per setting (the campaign's fingerprints and summary), all
/// here so that the mission and the campaign read and write them alike.

#include <cstdint>
#include <limits>
#include <optional>
#include <string>

#include "hamr/config/field_list.hpp"
#include "hamr/config/yaml_reader.hpp"
#include "hamr/core/enum_names.hpp"
#include "hamr/estimation/residual_detector.hpp"
#include "hamr/estimation/rpm_detector.hpp"
#include "hamr/sim/sensors.hpp"

namespace hamr::config {

/// The `type` of a sensors setting: none (the exact state) or imu_gnss
/// (SensorsConfig::enabled).
inline constexpr EnumNames<bool, 2> kSensorsTypeNames{"sensors type", {{{false, "none"}, {true, "imu_gnss"}}}};

/// The state estimator behind the sensors.
enum class Estimator {
  Kalman,  ///< the Kalman filters of estimation/state_estimator.hpp
  Direct,  ///< the raw measurements
};
inline constexpr EnumNames<Estimator, 2> kEstimatorNames{
    "estimator", {{{Estimator::Kalman, "kalman"}, {Estimator::Direct, "direct"}}}};

/// The rotors' response to a thrust command.
enum class MotorDynamics {
  None,        ///< the commanded thrust at once (the paper's, Section 2)
  FirstOrder,  ///< sim/motor_dynamics.hpp
};
inline constexpr EnumNames<MotorDynamics, 2> kMotorDynamicsNames{
    "motor dynamics", {{{MotorDynamics::None, "none"}, {MotorDynamics::FirstOrder, "first_order"}}}};

/// The fault detection and diagnosis (one class per method:
/// estimation/rotor_fault_detector.hpp).
enum class FddType {
  FixedDelay,  ///< the paper's oracle: each fault of the injector, detection_delay later
  Residual,    ///< estimation/residual_detector.hpp
  Rpm,         ///< estimation/rpm_detector.hpp
};
inline constexpr EnumNames<FddType, 3> kFddTypeNames{
    "fdd type", {{{FddType::FixedDelay, "fixed_delay"}, {FddType::Residual, "residual"}, {FddType::Rpm, "rpm"}}}};

/// The sensors and the state estimator. Disabled (`sensors: none`, the
/// paper's setting): the controller and the detector read the exact state.
struct SensorsConfig {
  bool enabled = false;
  sim::SensorParameters parameters;  ///< defaults: sim::SensorParameters
  std::uint64_t seed = 1;            ///< of the noise of a run
  Estimator estimator = Estimator::Kalman;
  /// Pre-flight alignment [s] (kalman only): the estimator runs on the
  /// sensors of the vehicle at rest on the ground for this long before t = 0,
  /// as an autopilot's estimator converges before it may arm
  /// (docs/fault_tolerance.md, "Alignment"). 0: the estimate starts from the
  /// first in-flight sample with zero biases.
  double alignment = 30.0;
};

/// The plant beyond (7)-(19).
struct PlantConfig {
  MotorDynamics motor_dynamics = MotorDynamics::None;
  double max_rotor_acceleration = std::numeric_limits<double>::infinity();  ///< [rad/s^2], first_order only
};

/// The fault detection and diagnosis; the parameters of the chosen type
/// (the fixed delay's is FlightSettings::detection_delay, a campaign
/// dimension of its own).
struct FddConfig {
  FddType type = FddType::FixedDelay;
  estimation::ResidualDetectorParameters residual;  ///< type residual
  estimation::RpmDetectorParameters rpm;            ///< type rpm
};

/// The settings one flight flies with.
struct FlightSettings {
  SensorsConfig sensors;
  PlantConfig plant;
  FddConfig fdd;
  double detection_delay = 1.0;  ///< [s], fdd type fixed_delay
};

/// The estimator's pre-flight alignment: [0, 600] s (10 minutes on the ground).
inline constexpr Bounds kAlignment = closed(0.0, 600.0, "s");

// The field lists (field_list.hpp) of the settings: their keys in a mission
// or campaign file, in the order of the canonical text.

template <>
struct FieldList<sim::ImuNoise> {
  template <class S, class V>
  static void visit(S& n, V& v) {
    v.number("noise_density", n.noise_density, Rule::NonNegative);
    v.number("random_walk", n.random_walk, Rule::NonNegative);
    v.number("bias_correlation_time", n.bias_correlation_time, Rule::Positive);
    v.number("turn_on_bias_sigma", n.turn_on_bias_sigma, Rule::NonNegative);
  }
};

template <>
struct FieldList<sim::WhiteNoise> {
  template <class S, class V>
  static void visit(S& w, V& v) {
    v.number("sigma", w.sigma, Rule::NonNegative);
    v.number("turn_on_bias_sigma", w.turn_on_bias_sigma, Rule::NonNegative);
  }
};

/// The sensors of an imu_gnss setting (its `type` is read apart: `none` may be a scalar).
template <>
struct FieldList<SensorsConfig> {
  template <class S, class V>
  static void visit(S& c, V& v) {
    v.whole("seed", c.seed, 0, limits::kMaxWhole);
    v.choice("estimator", c.estimator, kEstimatorNames);
    v.number("alignment", c.alignment, Bounded{kAlignment});
    v.group("gyroscope", c.parameters.gyroscope);
    v.group("accelerometer", c.parameters.accelerometer);
    v.group("position", c.parameters.position);
    v.group("velocity", c.parameters.velocity);
    v.group("tilt", c.parameters.tilt);
    v.group("heading", c.parameters.heading);
  }
};

template <>
struct FieldList<PlantConfig> {
  template <class S, class V>
  static void visit(S& p, V& v) {
    v.choice("motor_dynamics", p.motor_dynamics, kMotorDynamicsNames);
    v.number("max_rotor_acceleration", p.max_rotor_acceleration, Rule::Positive);
  }
};

/// The keys the residual and rpm detectors share, first in both lists.
template <class S, class V>
void visit_confirmation(S& r, V& v) {
  v.number("false_alarm_rate", r.false_alarm_rate, Rule::Positive);
  v.whole("confirmation_samples", r.confirmation_samples, 1, 100);
  v.number("revision_time", r.revision_time, Rule::NonNegative);
}

template <>
struct FieldList<estimation::ResidualDetectorParameters> {
  template <class S, class V>
  static void visit(S& r, V& v) {
    visit_confirmation(r, v);
    v.number("warmup_time", r.warmup_time, Rule::NonNegative);
    v.number("baseline_time_constant", r.baseline_time_constant, Rule::Positive);
    v.number("min_loss", r.min_loss, Rule::OpenUnit);
  }
};

template <>
struct FieldList<estimation::RpmDetectorParameters> {
  template <class S, class V>
  static void visit(S& r, V& v) {
    visit_confirmation(r, v);
    v.number("min_speed", r.min_speed, Rule::OpenUnit);
  }
};

/// `KEY: none` or `KEY: {type: imu_gnss, ...}` of `parent`.
SensorsConfig read_sensors(const YamlMap& parent, const std::string& key);
/// The `plant` map.
PlantConfig read_plant(const YamlMap& m);
/// The `fdd` map; its detection_delay (type fixed_delay) goes to `delay`
/// (required when `delay_required`).
FddConfig read_fdd(const YamlMap& m, std::optional<double>& delay, bool delay_required);

/// The detector's parameters against the inner sample (residual, rpm);
/// throws std::invalid_argument.
void validate_fdd(const FddConfig& f, double inner_sample);
/// Designs the Kalman filters of a sensors setting (estimator: kalman) as
/// the flight will, at the inner sample and gravity: noises the design
/// cannot take (a near-zero noise density with no random walk makes the
/// filter's Riccati equation undetectable) are bad input naming `file` and
/// `key` (InputError), found before any flight.
void check_estimator(const SensorsConfig& s, double inner_sample, double gravity, const std::string& file,
                     const std::string& key);

/// The `type` word of a sensors setting: "none" or "imu_gnss" (kSensorsTypeNames).
inline const char* sensors_type(const SensorsConfig& s) { return name_of(kSensorsTypeNames, s.enabled).data(); }
/// Canonical one-line texts of the settings, by their field lists (FieldText:
/// every parameter in list order, numbers in the round-trip syntax of
/// hamr/core/number.hpp): equal texts are equal settings (the campaign's
/// duplicate check, plan and summary). "sensors TYPE" with, for imu_gnss,
/// each field after its key; "plant" and "fdd TYPE" with the values alone.
std::string settings_text(const SensorsConfig& s);
std::string settings_text(const PlantConfig& p);
std::string settings_text(const FddConfig& f);

}  // namespace hamr::config
