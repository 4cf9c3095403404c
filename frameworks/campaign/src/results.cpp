#include "hamr/campaign/results.hpp"

#include "hamr/mission/run.hpp"

namespace hamr::campaign {

const char* to_string(Outcome o) {
  switch (o) {
    case Outcome::KeptControl: return "kept_control";
    case Outcome::LostControl: return "lost_control";
    case Outcome::Error: return "error";
  }
  return "?";
}

bool RunRecord::agrees() const {
  if (outcome == Outcome::Error) return false;
  return prediction.controllable == (outcome == Outcome::KeptControl);
}

std::optional<double> RunRecord::detection_latency() const {
  if (outcome == Outcome::Error || fault_set == 0 || !detection_time) return std::nullopt;
  // Both times are on the reported (nanosecond) grid; so is their difference,
  // which reads 0.1 and not 0.09999999999999432.
  return mission::grid_time(*detection_time - fault_time);
}

Detection classify_detection(const RunRecord& r) {
  if (r.outcome == Outcome::Error) return Detection::NotFlown;
  const bool declared = r.detection_time.has_value() || r.declared_faulty != 0;
  if (r.fault_set == 0) return declared ? Detection::FalseAlarm : Detection::Correct;
  if (r.detection_time && *r.detection_time < r.fault_time) return Detection::FalseAlarm;
  if (!declared) return Detection::Missed;
  return r.declared_faulty == r.fault_set ? Detection::Correct : Detection::WrongRotor;
}

}  // namespace hamr::campaign
