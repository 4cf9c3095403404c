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
/// Beside every fault set, the compiler's prediction: are the remaining rotors
/// controllable at the rated thrust limit (rank 4 and ACAI of Du et al. 2015 >
/// epsilon, hamr::controllability::assess under the compiled airframe's band:
/// the verdict rule of docs/verdict_rule.md)? For the reference octorotor a
/// double failure is predicted uncontrollable exactly when it contains a
/// minimal cut set of eq. (47) (paper Section 5.1).
/// The plan is a pure function of its inputs; its normalised text
/// (canonical_text()) identifies it for resuming (RunPlan::fingerprint).

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "hamr/campaign/campaign_config.hpp"
#include "hamr/core/text.hpp"
#include "hamr/compiler/compiled_airframe.hpp"
#include "hamr/core/rotor_set.hpp"
#include "hamr/mission/mission_config.hpp"

namespace hamr::campaign {

/// The compiler's verdict on a fault set (controllability::Assessment at ThrustLimit::Rated).
struct Prediction {
  bool controllable = false;  ///< rank 4 and hover point strictly inside the attainable set
  double acai = 0.0;          ///< > epsilon iff controllable; exactly 0 on the boundary
  int rank = 0;               ///< rank of the effective columns of B_str
  bool exact = false;         ///< exact (rational) arithmetic decided
  bool operator==(const Prediction&) const = default;
};

/// Prediction for the rotors `failed` left with effectiveness e in [0, 1):
/// e = 0 removes them (assess the complement); e > 0 keeps them with the
/// thrust range [0, e u_max]. Throws std::invalid_argument for e outside [0, 1).
Prediction predict(const CompiledAirframe& ca, RotorSet failed, double effectiveness);

/// Every subset of the n rotors with `size` elements, in the reports'
/// lexicographic order of their ascending rotor lists ({1,2} < {1,3} < ... < {7,8}).
/// Requires 1 <= size <= n <= kMaxRotors (std::invalid_argument).
std::vector<RotorSet> subsets_of_size(int n, int size);

/// Binomial coefficient C(n, k) (0 for k outside [0, n]).
std::uint64_t binomial(int n, int k);

/// R^0 of sample k: R_i = min + (max - min) u_i, i = 1..n, with u_i in [0, 1)
/// the top 53 bits of successive outputs of std::mt19937_64 seeded with
/// splitmix64(splitmix64(seed) + k). The generator's output sequence is fixed
/// by the C++ standard, so the draw depends only on (seed, k, n, min, max):
/// not on the platform, the thread count or the other samples.
std::vector<double> initial_reliability_sample(std::uint64_t seed, std::uint64_t k, int n, double min, double max);

/// One combination of the per-flight settings (the campaign's, or the
/// mission's where the campaign gives none); the detection delay is the
/// plan's dimension PlannedRun::delay, not the setting's.
using FlightSetting = config::FlightSettings;
using config::sensors_type;
using config::settings_text;

/// One run: indices into the plan's tables.
struct PlannedRun {
  std::size_t index = 0;      ///< position in RunPlan::runs
  std::size_t fault_set = 0;  ///< into RunPlan::fault_sets (and predictions)
  std::size_t fault_time = 0; ///< into RunPlan::fault_times
  std::size_t delay = 0;      ///< into RunPlan::detection_delays
  std::size_t sample = 0;     ///< into RunPlan::initial_reliabilities
  std::size_t setting = 0;    ///< into RunPlan::settings
  std::size_t case_index = 0; ///< into RunPlan::cases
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
  std::vector<Prediction> predictions;         ///< one per fault set
  std::vector<double> fault_times;
  std::vector<double> detection_delays;
  bool random_initial_reliability = false;     ///< false: the one sample is the mission's R^0
  std::vector<std::vector<double>> initial_reliabilities;  ///< one R^0 per sample
  std::vector<mission::CaseConfig> cases;
  /// Every combination sensors x plant x fdd of the campaign's settings
  /// (the mission's where it gives none; fdd fastest); at least one.
  std::vector<FlightSetting> settings;
  FaultFreeRuns fault_free;                    ///< the fault-free runs at the end of `runs`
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
  std::size_t sample = 0;                    ///< PlannedRun::sample
  std::size_t setting = 0;                   ///< PlannedRun::setting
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

/// The normalised text of the plan: every table, every flight setting and every run, numbers in shortest round-trip form. Two plans fly the same runs iff their texts agree.
std::string canonical_text(const RunPlan& plan);

/// 64-bit FNV-1a hash as 16 lowercase hex digits.
using hamr::fnv1a64_hex;

}  // namespace hamr::campaign
