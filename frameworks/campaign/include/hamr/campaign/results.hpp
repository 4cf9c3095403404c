#pragma once
/// @file results.hpp
/// The results of a fault campaign: one record per run (the plan's
/// parameters, the compiler's prediction, the flight's outcome), its CSV line
/// (stable column order, numbers in shortest round-trip form, so that a line
/// read back and written again is byte-identical), and the summary: the
/// confusion matrix prediction x outcome and the runs where they disagree.

#include <array>
#include <cstdint>
#include <cstddef>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "hamr/campaign/run_plan.hpp"
#include "hamr/core/rotor_set.hpp"

namespace hamr::campaign {

/// What happened to a run.
enum class Outcome {
  KeptControl,  ///< flew to t_f
  LostControl,  ///< the mission's loss-of-control criterion ended the run
  Error,        ///< the run threw (message in RunRecord::error)
};
const char* to_string(Outcome o);

struct RunRecord {
  // The run (from the plan).
  std::size_t index = 0;
  RotorSet fault_set = 0;
  double fault_time = 0.0, detection_delay = 0.0, effectiveness = 0.0;
  std::string case_name;
  allocation::Policy policy = allocation::Policy::Nominal;
  bool algorithm2 = false;
  std::size_t sample = 0;
  std::size_t setting = 0;                  ///< PlannedRun::setting
  // That setting's sensors type (with sensors: imu_gnss), plant.motor_dynamics and fdd.type.
  bool sensors = false;
  config::MotorDynamics motor_dynamics = config::MotorDynamics::None;
  config::FddType fdd = config::FddType::FixedDelay;
  std::optional<std::uint64_t> sensor_seed;  ///< PlannedRun::sensor_seed (unset: no sensors)
  std::vector<double> initial_reliability;  ///< R^0, one per rotor
  Prediction prediction;
  // The flight (blank in the CSV when outcome is Error).
  Outcome outcome = Outcome::Error;
  std::optional<double> lost_control_at;
  std::string lost_control_reason;
  std::optional<double> detection_time, recovered_at;
  double final_time = 0.0;
  double R_s_tf = 0.0;                      ///< R_S at the end of the run (40)
  RotorSet declared_faulty = 0;             ///< rotors the FDD reported (t_m "F")
  std::vector<std::optional<double>> t_m;   ///< maintenance times (R_i <= R_th), one per rotor
  double rms_position_error = 0.0, max_position_error = 0.0, max_unallocated = 0.0;
  int steps = 0, steps_saturated = 0, steps_singular = 0, steps_redefined = 0;
  std::string error;                        ///< what() of the exception, Error only

  /// Prediction and outcome agree: controllable and kept control, or
  /// uncontrollable and lost control. False for Error.
  bool agrees() const;
  /// Time from the fault to the first declaration, detection_time -
  /// fault_time [s] rounded to the nanosecond like every reported time
  /// (mission::grid_time; negative: declared before the fault); unset
  /// without a declaration, for the empty fault set and for Error.
  std::optional<double> detection_latency() const;
};

/// How a flown run's FDD did (docs/campaigns.md "Detection"). In this order:
/// a declaration without a fault or before it is a false alarm; a fault never
/// declared is missed; a declared set (at the end) other than the fault set
/// is a wrong rotor; otherwise the run is correct (a fault-free run without a
/// declaration, or the fault set declared at or after the fault).
enum class Detection { NotFlown, FalseAlarm, Missed, WrongRotor, Correct };
Detection classify_detection(const RunRecord& r);

/// The detection block of summary.json for a group of runs.
struct DetectionSummary {
  std::size_t runs = 0;  ///< flown runs (Error excluded)
  std::size_t false_alarms = 0, missed = 0, wrong_rotor = 0, correct = 0;
  std::vector<double> latencies;  ///< detection_latency() of the correct faulty runs
  void add(const RunRecord& r);
  /// {"runs", "false_alarms", "missed", "wrong_rotor", "correct",
  ///  "detection_time": {"min", "median", "max"} (each null without a
  ///  correct faulty run)}
  nlohmann::json to_json() const;
};

/// The median of v (the mean of the two middle values for an even count);
/// nullopt for an empty v.
std::optional<double> median(std::vector<double> v);

/// The CSV columns for n rotors, in their fixed order.
std::vector<std::string> csv_columns(int rotor_count);
/// The header line (no newline).
std::string csv_header(int rotor_count);
/// One CSV line (no newline). Fields with ',', '"' or line breaks are quoted;
/// line breaks inside messages become spaces.
std::string csv_line(const RunRecord& r);
/// The fields of csv_line(r) before quoting, one per csv_columns() column
/// (blank: empty): for readers of the columns (hamr.campaign's arrays).
std::vector<std::string> csv_fields(const RunRecord& r);
/// Parses a line written by csv_line for n rotors; nullopt when it is not one
/// (wrong field count, malformed numbers or names, truncated).
std::optional<RunRecord> parse_csv_line(const std::string& line, int rotor_count);

/// Counts of prediction (rows: controllable, uncontrollable) x outcome
/// (columns: kept control, lost control, error).
struct ConfusionMatrix {
  std::array<std::array<std::size_t, 3>, 2> counts{};
  void add(const RunRecord& r);
  std::size_t total() const;
  std::size_t agreements() const { return counts[0][0] + counts[1][1]; }
  std::size_t disagreements() const { return counts[0][1] + counts[1][0]; }
  std::size_t errors() const { return counts[0][2] + counts[1][2]; }
  /// {"controllable": {"kept_control", "lost_control", "error"}, "uncontrollable": {...}}
  nlohmann::json to_json() const;
};

/// The summary of the finished runs (records sorted by index):
/// {"runs", "kept_control", "lost_control", "errors", "agreements",
///  "disagreements", "confusion_matrix", "by_case": {CASE: matrix},
///  "by_fault_count": {"1": matrix, ...}, "by_setting": {"0": matrix, ...},
///  "detection": {"all": DetectionSummary, "by_case": {CASE: ...},
///  "by_fault_count": {"0": ...}, "by_setting": {"0": ...}},
///  "disagreement_causes": {CAUSE: count}, "disagreeing_runs": [run_brief +
///  "cause", "cause_detail"], "error_runs": [...]} (causes: disagreement.hpp).
nlohmann::json summary_json(const std::vector<RunRecord>& records);

/// A short description of a run for reports: {"index", "fault_set" (1-based
/// list), "fault_time", "detection_delay", "case", "sample", "setting", "sensor_seed", "predicted",
/// "acai", "outcome", "lost_control_at", "lost_control_reason", "R_s_tf", "error"}.
nlohmann::json run_brief(const RunRecord& r);

}  // namespace hamr::campaign
