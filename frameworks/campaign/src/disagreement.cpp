#include "hamr/campaign/disagreement.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <set>
#include <tuple>

namespace hamr::campaign {

namespace {

std::string format(const char* fmt, double a, double b = 0.0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, fmt, a, b);
  return buf;
}

/// The runs that differ from r only in detection delay and case.
using SiblingKey = std::tuple<RotorSet, double, double, std::size_t, std::size_t, std::optional<std::uint64_t>>;
SiblingKey key_of(const RunRecord& r) {
  return {r.fault_set, r.fault_time, r.effectiveness, r.sample, r.setting, r.sensor_seed};
}

Explanation explain(const RunRecord& r, const std::vector<const RunRecord*>& siblings) {
  if (!r.prediction.controllable) {
    return {DisagreementCause::KeptWhenUncontrollable,
            format("kept control to %.6g s although the remaining rotors are predicted uncontrollable (ACAI %.3g)",
                   r.final_time, r.prediction.acai)};
  }
  const double lost = r.lost_control_at.value_or(r.final_time);
  if (r.fault_set == 0) {
    return {DisagreementCause::Unexplained,
            format("lost control at %.6g s without a fault", lost) + " (" + r.lost_control_reason + ")"};
  }
  // The FDD reports at fault time + delay; a run that ended earlier has no report.
  const double report = r.detection_time.value_or(r.fault_time + r.detection_delay);
  if (lost < report) {
    return {DisagreementCause::BlindInterval,
            format("lost control %.3g s after the fault, %.3g s before the FDD report", lost - r.fault_time,
                   report - lost)};
  }
  const RunRecord* shorter = nullptr;  // the longest shorter delay of the same case that kept control
  double other_delay = -1.0;           // the longest delay <= r's under which another case kept control
  for (const RunRecord* s : siblings) {
    if (s->outcome != Outcome::KeptControl || s->detection_delay > r.detection_delay) continue;
    if (s->case_name == r.case_name) {
      if (s->detection_delay < r.detection_delay && (!shorter || s->detection_delay > shorter->detection_delay)) {
        shorter = s;
      }
    } else {
      other_delay = std::max(other_delay, s->detection_delay);
    }
  }
  const std::string lost_text = format("lost control %.3g s after the FDD report", lost - report) + " (" +
                                std::to_string(r.steps_saturated) + " saturated allocation steps)";
  if (shorter) {
    return {DisagreementCause::DetectionDelay,
            lost_text + format("; kept control with a detection delay of %.6g s", shorter->detection_delay)};
  }
  if (other_delay >= 0.0) {
    std::set<std::string> names;  // sorted: independent of the record order
    for (const RunRecord* s : siblings) {
      if (s->outcome == Outcome::KeptControl && s->case_name != r.case_name && s->detection_delay == other_delay) {
        names.insert(s->case_name);
      }
    }
    std::string list;
    for (const std::string& c : names) list += (list.empty() ? "" : ", ") + c;
    return {DisagreementCause::AllocationPolicy, lost_text + "; lost with every delay up to this one, while " + list +
                                                     format(" kept control with a delay of %.6g s", other_delay)};
  }
  return {DisagreementCause::FailedRecovery,
          lost_text + ": the recovery after the blind interval failed (" + r.lost_control_reason + ")"};
}

}  // namespace

const char* to_string(DisagreementCause c) {
  switch (c) {
    case DisagreementCause::KeptWhenUncontrollable: return "kept_when_uncontrollable";
    case DisagreementCause::BlindInterval: return "blind_interval";
    case DisagreementCause::DetectionDelay: return "detection_delay";
    case DisagreementCause::AllocationPolicy: return "allocation_policy";
    case DisagreementCause::FailedRecovery: return "failed_recovery";
    case DisagreementCause::Unexplained: return "unexplained";
  }
  return "?";
}

std::map<std::size_t, Explanation> explain_disagreements(const std::vector<RunRecord>& records) {
  std::map<SiblingKey, std::vector<const RunRecord*>> groups;
  for (const RunRecord& r : records) groups[key_of(r)].push_back(&r);
  std::map<std::size_t, Explanation> out;
  for (const RunRecord& r : records) {
    if (r.outcome == Outcome::Error || r.agrees()) continue;
    out[r.index] = explain(r, groups[key_of(r)]);
  }
  return out;
}

}  // namespace hamr::campaign
