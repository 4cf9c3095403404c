#pragma once
/// @file campaign_summary.hpp
/// The statistics of a fault campaign's records: the confusion matrix
/// prediction x outcome, the detection counts, both over all runs and by
/// case, fault-set size and flight setting, and the runs where prediction
/// and outcome disagree, each with its cause (disagreement.hpp). One typed
/// CampaignSummary, read by summary.json's writer (to_json), the CLI and
/// the campaign page.

#include <array>
#include <cstddef>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "hamr/campaign/campaign.hpp"
#include "hamr/campaign/disagreement.hpp"
#include "hamr/campaign/results.hpp"

namespace hamr::campaign {

/// The detection block of summary.json for a group of runs.
struct DetectionSummary {
  std::size_t runs = 0;  ///< flown runs (Error excluded)
  std::size_t false_alarms = 0, missed = 0, wrong_rotor = 0, correct = 0;
  std::vector<double> latencies;  ///< detection_latency() of the correct faulty runs
  void add(const RunRecord& r);
  /// min, median and max of the latencies (each unset without a correct faulty run).
  struct Latency {
    std::optional<double> min, median, max;
  };
  Latency latency() const;
  /// {"runs", "false_alarms", "missed", "wrong_rotor", "correct",
  ///  "detection_time": {"min", "median", "max"} (each null without a
  ///  correct faulty run)}
  nlohmann::json to_json() const;
};

/// The median of v (the mean of the two middle values for an even count);
/// nullopt for an empty v.
std::optional<double> median(std::vector<double> v);

/// Counts of prediction (rows: controllable, uncontrollable) x outcome
/// (columns: kept control, lost control, error).
struct ConfusionMatrix {
  std::array<std::array<std::size_t, 3>, 2> counts{};
  void add(const RunRecord& r);
  std::size_t total() const;
  std::size_t agreements() const { return counts[0][0] + counts[1][1]; }
  std::size_t disagreements() const { return counts[0][1] + counts[1][0]; }
  std::size_t errors() const { return counts[0][2] + counts[1][2]; }
  std::size_t kept_control() const { return counts[0][0] + counts[1][0]; }
  std::size_t lost_control() const { return counts[0][1] + counts[1][1]; }
  /// {"controllable": {"kept_control", "lost_control", "error"}, "uncontrollable": {...}}
  nlohmann::json to_json() const;
};

/// A statistic (ConfusionMatrix, DetectionSummary) over all runs, by case,
/// by fault-set size and by flight setting.
template <class Stat>
struct Grouped {
  Stat all;
  std::map<std::string, Stat> by_case;
  std::map<int, Stat> by_fault_count;
  std::map<std::size_t, Stat> by_setting;
  void add(const RunRecord& r);
};

/// A run whose outcome disagrees with the prediction, and why.
struct DisagreeingRun {
  std::size_t record = 0;  ///< its position in the records summarised
  Explanation explanation;
};

/// The summary of the finished runs of a campaign. It refers to the records
/// it was made from by their positions (the records are not copied: a
/// campaign may list every run); pass the same records where asked.
struct CampaignSummary {
  Grouped<ConfusionMatrix> matrix;  ///< errors(), agreements(), disagreements() of matrix.all
  Grouped<DetectionSummary> detection;
  std::vector<std::string> case_order;      ///< the cases in the order of their first run
  std::vector<DisagreeingRun> disagreeing;  ///< in the records' order
  std::vector<std::size_t> error_records;   ///< positions of the runs that threw, in order

  /// The disagreeing runs attributed to cause c.
  std::size_t count(DisagreementCause c) const;
  /// The explanation of the record at `position` if it disagrees, else nullptr.
  const Explanation* explanation_of(std::size_t position) const;
};

/// The summary of `records` (sorted by index, as a campaign's are).
CampaignSummary summarize(const std::vector<RunRecord>& records);

/// The summary of `records` as summary.json holds it:
/// {"runs", "kept_control", "lost_control", "errors", "agreements",
///  "disagreements", "confusion_matrix", "by_case": {CASE: matrix},
///  "by_fault_count": {"1": matrix, ...}, "by_setting": {"0": matrix, ...},
///  "detection": {"all": DetectionSummary, "by_case": {CASE: ...},
///  "by_fault_count": {"0": ...}, "by_setting": {"0": ...}},
///  "disagreement_causes": {CAUSE: count} (every cause), "disagreeing_runs":
///  [run_brief + "cause", "cause_detail"], "error_runs": [run_brief]}.
nlohmann::json to_json(const CampaignSummary& s, const std::vector<RunRecord>& records);
/// to_json(summarize(records), records).
nlohmann::json summary_json(const std::vector<RunRecord>& records);

/// The summary.json document of a complete campaign: to_json(summary,
/// records) with the campaign and mission files, the airframe, the rotor
/// count, the fingerprint and the plan ("plan": fault sets with their
/// predictions, fault times, delays, effectiveness, fault kind, R^0 samples,
/// settings, cases, fault-free runs, run count).
nlohmann::json summary_document(const Campaign& c, const CampaignSummary& summary,
                                const std::vector<RunRecord>& records);

/// A short description of a run for reports: {"index", "fault_set" (1-based
/// list), "fault_time", "detection_delay", "case", "sample", "setting", "sensor_seed", "predicted",
/// "acai", "outcome", "lost_control_at", "lost_control_reason", "R_s_tf", "error"}.
nlohmann::json run_brief(const RunRecord& r);

}  // namespace hamr::campaign
