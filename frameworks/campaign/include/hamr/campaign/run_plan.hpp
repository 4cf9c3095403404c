#pragma once
/// @file run_plan.hpp
/// The run plan of a fault campaign: the Cartesian product
///   fault sets x fault times x detection delays x R^0 samples x flight
///   settings x cases,
/// enumerated in that order (the case varies fastest), then the fault-free
/// runs (CampaignConfig::fault_free) as
///   seeds x R^0 samples x flight settings x cases,
/// run i = plan.runs[i]. The empty fault set (no fault) is a fault set like
/// any other: predicted by the same rule (the healthy airframe).
/// Beside every fault set, the compiler's prediction (prediction.hpp); the
/// fault sets of a size: fault_sets.hpp; the R^0 samples:
/// initial_reliability.hpp.
/// The plan is a pure function of its inputs; its normalised text
/// (canonical_text()) identifies it for resuming (Campaign::fingerprint).

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "hamr/campaign/campaign_config.hpp"
#include "hamr/campaign/fault_sets.hpp"
#include "hamr/campaign/initial_reliability.hpp"
#include "hamr/campaign/prediction.hpp"
#include "hamr/core/text.hpp"
#include "hamr/compiler/compiled_airframe.hpp"
#include "hamr/core/rotor_set.hpp"
#include "hamr/mission/mission_config.hpp"

namespace hamr::campaign {

/// One combination of the per-flight settings (the campaign's, or the
/// mission's where the campaign gives none); the detection delay is the
/// plan's dimension PlannedRun::delay, not the setting's.
using FlightSetting = config::FlightSettings;
using config::sensors_type;
using config::settings_text;

/// One run: indices into the plan's tables.
struct PlannedRun {
  std::size_t index = 0;       ///< position in RunPlan::runs
  std::size_t fault_set = 0;   ///< into RunPlan::fault_sets (and predictions)
  std::size_t fault_time = 0;  ///< into RunPlan::fault_times
  std::size_t delay = 0;       ///< into RunPlan::detection_delays
  std::size_t sample = 0;      ///< into RunPlan::initial_reliabilities
  std::size_t setting = 0;     ///< into RunPlan::settings
  std::size_t case_index = 0;  ///< into RunPlan::cases
  /// The seed of the run's sensor noise: the flight settings' sensors.seed,
  /// or first_seed + k for fault-free run k; unset when the run flies
  /// without sensors.
  std::optional<std::uint64_t> sensor_seed;
};

struct RunPlan {
  int rotor_count = 0;
  double effectiveness = 0.0;
  sim::FaultKind fault_kind = sim::FaultKind::Motor;  ///< of every fault (CampaignConfig::fault_kind)
  std::vector<RotorSet> fault_sets;
  /// The campaign's own fault sets are fault_sets[0, listed_fault_sets);
  /// the empty set of the fault-free runs may follow.
  std::size_t listed_fault_sets = 0;
  std::vector<Prediction> predictions;  ///< one per fault set
  std::vector<double> fault_times;
  std::vector<double> detection_delays;
  bool random_initial_reliability = false;                 ///< false: the one sample is the mission's R^0
  std::vector<std::vector<double>> initial_reliabilities;  ///< one R^0 per sample
  std::vector<mission::CaseConfig> cases;
  /// Every combination sensors x plant x fdd of the campaign's settings
  /// (the mission's where it gives none; fdd fastest); at least one.
  std::vector<FlightSetting> settings;
  FaultFreeRuns fault_free;  ///< the fault-free runs at the end of `runs`
  std::vector<PlannedRun> runs;

  std::size_t size() const { return runs.size(); }
};

/// A run's identity: everything the plan fixes about run `index`, resolved
/// from the plan's tables (the first half of its RunRecord, results.hpp).
/// Compared as one value: a record read back from a partial file belongs to
/// the plan iff its parameters equal the plan's (PartialStore).
struct RunParameters {
  std::size_t index = 0;
  RotorSet fault_set = 0;
  double fault_time = 0.0, detection_delay = 0.0, effectiveness = 0.0;
  std::string case_name;
  allocation::Policy policy = allocation::Policy::Nominal;
  bool algorithm2 = false;
  std::size_t sample = 0;   ///< PlannedRun::sample
  std::size_t setting = 0;  ///< PlannedRun::setting
  // That setting's sensors type (with sensors: imu_gnss), plant.motor_dynamics and fdd.type.
  bool sensors = false;
  config::MotorDynamics motor_dynamics = config::MotorDynamics::None;
  config::FddType fdd = config::FddType::FixedDelay;
  std::optional<std::uint64_t> sensor_seed;  ///< PlannedRun::sensor_seed (unset: no sensors)
  std::vector<double> initial_reliability;   ///< R^0, one per rotor
  Prediction prediction;                     ///< of the fault set

  bool operator==(const RunParameters&) const = default;
};

/// The parameters of run `index` of the plan (std::out_of_range past its end).
RunParameters run_parameters(const RunPlan& plan, std::size_t index);

/// Builds the plan. A fault-free run's fault set is the empty set (added to
/// fault_sets after the campaign's sets unless they list it) and its
/// fault_time and delay are index 0 (nothing is injected). Requires validate_for(c, m, ca.rotor_count()) to have
/// passed; throws hamr::InputError (check_plan_size(): the key of the largest
/// factor) when the campaign would have more than c.run_limit runs.
RunPlan make_plan(const CampaignConfig& c, const mission::MissionConfig& m, const CompiledAirframe& ca);

/// The normalised text of the plan: every table, every flight setting and every run, numbers in shortest round-trip
/// form. Two plans fly the same runs iff their texts agree.
std::string canonical_text(const RunPlan& plan);

/// 64-bit FNV-1a hash as 16 lowercase hex digits.
using hamr::fnv1a64_hex;

}  // namespace hamr::campaign
