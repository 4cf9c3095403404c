#pragma once
/// @file campaign_config.hpp
/// A fault campaign file (YAML): which faults to inject into which mission,
/// when, with which FDD delay, under which allocation cases, and from which
/// initial reliabilities. The campaign flies the mission of
/// `mission:` (airframe, controller, trajectory, reliability model and case
/// definitions come from it; its scenarios are not used) once per point of
///   fault sets x fault times x detection delays x R^0 samples x flight
///   settings x cases,
/// the flight settings being the mission's sensors, plant and FDD or the
/// campaign's own (each one setting or a list), followed by the fault-free
/// runs (FaultFreeRuns) when the file asks for them. Example:
/// examples/octorotor_reference/campaign.yaml; docs/campaigns.md ("The
/// campaign file") lists every key.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "hamr/core/input_limits.hpp"
#include "hamr/mission/mission_config.hpp"

namespace hamr::campaign {

/// Random initial reliabilities R_i^0 ~ U[min, max], drawn per sample k from
/// (seed, k) only (see initial_reliability_sample()). samples = 0 keeps the
/// mission file's reliability.initial.
struct RandomInitialReliability {
  int samples = 0;
  std::uint64_t seed = 1;
  double min = 0.7;
  double max = 1.0;
};

/// Fault-free runs (`fault_free: {runs: N, first_seed: S}`): the empty fault
/// set flown N times per R0 sample and case, run k (0-based) with the sensor
/// noise seed S + k, after the runs of the Cartesian product. They count the
/// detector's false alarms. runs = 0: none.
struct FaultFreeRuns {
  int runs = 0;
  std::uint64_t first_seed = 1;
};

struct CampaignConfig {
  std::string file;     ///< the campaign file
  std::string mission;  ///< mission file, resolved relative to the campaign file
  /// Fault sets: either every rotor subset of these sizes (`fault_sets:
  /// {sizes: [1, 2]}`, the default) or the explicit list below.
  std::vector<int> fault_set_sizes{1, 2};
  /// Explicit sets, 1-based rotor numbers, file order; [] is the empty set
  /// (no fault: the healthy airframe, flown once per plan point).
  std::vector<std::vector<int>> fault_sets;
  /// Key path of the fault sets in the file: "fault_sets" (also when absent),
  /// "fault_sets.sets" or "fault_sets.sizes".
  std::string fault_sets_key = "fault_sets";
  std::vector<double> fault_times;       ///< every rotor of a set fails at this time [s]
  std::vector<double> detection_delays;  ///< FDD delays [s]; empty: the mission's fdd.detection_delay
  double effectiveness = 0.0;            ///< remaining effectiveness of a failed rotor, in [0, 1)
  /// What failed (`fault_kind`; the thrust is the same, the ESC telemetry is
  /// not: sim/faults.hpp): every fault of the campaign.
  sim::FaultKind fault_kind = sim::FaultKind::Motor;
  std::vector<std::string> policies;  ///< case names of the mission; empty: all its cases
  RandomInitialReliability random_initial_reliability;
  FaultFreeRuns fault_free;  ///< `fault_free`
  /// Per-flight settings replacing the mission file's top-level ones (the
  /// keys `sensors`, `plant`, `fdd` of a mission file;
  /// docs/fault_tolerance.md), each one setting or a list of settings: the
  /// campaign flies every combination (sensors x plant x fdd, the fdd
  /// varying fastest). Empty: the mission's. The fixed FDD delay is not given
  /// in `fdd` but as detection_delays.
  std::vector<mission::SensorsConfig> sensors;
  std::vector<mission::PlantConfig> plant;
  std::vector<mission::FddConfig> fdd;
  /// The most runs the campaign may have (`run_limit`, at most
  /// limits::kMaxCampaignRuns): a campaign of millions of runs starts only
  /// when its file asks for it.
  std::uint64_t run_limit = limits::kDefaultCampaignRuns;
};

/// Reads a campaign file and checks everything that does not need the
/// mission or the airframe (types, unknown keys, ranges, duplicates). The
/// mission path is resolved relative to the campaign file.
/// Throws hamr::InputError naming the file, the key and the problem.
CampaignConfig load_campaign_config(const std::string& path);

/// Checks the parts that depend on the mission and the airframe: fault times
/// inside the mission [0, t_f), fault-set sizes in [1, n], rotor numbers in
/// [1, n], policies naming cases of the mission, the residual detector's
/// parameters against the mission's inner sample, detection_delays only
/// when every FDD setting is the fixed delay, fault_free.runs > 1 only when
/// every sensors setting has sensors (else every fault-free run is the same
/// flight), and check_plan_size().
/// Throws hamr::InputError naming the campaign file and the key.
void validate_for(const CampaignConfig& c, const mission::MissionConfig& m, int rotor_count);

/// The plan's size before anything is enumerated: fault sets x fault times x
/// detection delays x R0 samples x settings x cases, plus fault-free runs x
/// R0 samples x settings x cases (settings = sensors x plant x fdd), must not
/// exceed c.run_limit, and the memory it needs (campaign_memory()) must not
/// exceed limits::kMaxCampaignMemory. The error names the key of the
/// largest factor (the one to reduce) and the whole count.
void check_plan_size(const CampaignConfig& c, const mission::MissionConfig& m, int rotor_count);

/// The memory a campaign holds at its peak [bytes], estimated from its
/// counts before anything is enumerated: per run, the planned run and its
/// line of the plan's text, its record twice (flown and merged, or read back
/// from a partial file), its results row twice (results.csv and the partial
/// file's text) and its entry of summary.json (at most every run is listed
/// there); per R0 sample, the sample and its line of the plan's text. An
/// upper estimate: tests/campaign/run_plan_test.cpp measures the plan,
/// records, rows and summary of a campaign against it.
std::uint64_t campaign_memory(std::uint64_t runs, std::uint64_t samples, int rotor_count);

}  // namespace hamr::campaign
