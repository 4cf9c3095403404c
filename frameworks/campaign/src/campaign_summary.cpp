#include "hamr/campaign/campaign_summary.hpp"

#include <algorithm>
#include <map>
#include <utility>

namespace hamr::campaign {

void DetectionSummary::add(const RunRecord& r) {
  const Detection d = classify_detection(r);
  if (d == Detection::NotFlown) return;
  ++runs;
  false_alarms += d == Detection::FalseAlarm;
  missed += d == Detection::Missed;
  wrong_rotor += d == Detection::WrongRotor;
  correct += d == Detection::Correct;
  if (d == Detection::Correct && r.detection_latency()) latencies.push_back(*r.detection_latency());
}

std::optional<double> median(std::vector<double> v) {
  if (v.empty()) return std::nullopt;
  std::sort(v.begin(), v.end());
  const std::size_t h = v.size() / 2;
  return v.size() % 2 ? v[h] : (v[h - 1] + v[h]) / 2.0;
}

DetectionSummary::Latency DetectionSummary::latency() const {
  if (latencies.empty()) return {};
  return {*std::min_element(latencies.begin(), latencies.end()), median(latencies),
          *std::max_element(latencies.begin(), latencies.end())};
}

nlohmann::json DetectionSummary::to_json() const {
  const auto value = [](const std::optional<double>& d) { return d ? nlohmann::json(*d) : nlohmann::json(nullptr); };
  const Latency t = latency();
  return {{"runs", runs},
          {"false_alarms", false_alarms},
          {"missed", missed},
          {"wrong_rotor", wrong_rotor},
          {"correct", correct},
          {"detection_time", {{"min", value(t.min)}, {"median", value(t.median)}, {"max", value(t.max)}}}};
}

void ConfusionMatrix::add(const RunRecord& r) {
  const std::size_t row = r.prediction.controllable ? 0 : 1;
  const std::size_t col = r.outcome == Outcome::KeptControl ? 0 : r.outcome == Outcome::LostControl ? 1 : 2;
  ++counts[row][col];
}

std::size_t ConfusionMatrix::total() const {
  std::size_t t = 0;
  for (const auto& row : counts) {
    for (std::size_t c : row) t += c;
  }
  return t;
}

nlohmann::json ConfusionMatrix::to_json() const {
  nlohmann::json j;
  const char* rows[2] = {"controllable", "uncontrollable"};
  for (std::size_t i = 0; i < 2; ++i) {
    j[rows[i]] = {{"kept_control", counts[i][0]}, {"lost_control", counts[i][1]}, {"error", counts[i][2]}};
  }
  return j;
}

nlohmann::json run_brief(const RunRecord& r) {
  auto opt = [](const std::optional<double>& d) { return d ? nlohmann::json(*d) : nlohmann::json(nullptr); };
  nlohmann::json j = {{"index", r.index},
                      {"fault_set", numbers(r.fault_set)},
                      {"fault_time", r.fault_time},
                      {"detection_delay", r.detection_delay},
                      {"case", r.case_name},
                      {"sample", r.sample},
                      {"setting", r.setting},
                      {"sensor_seed", r.sensor_seed ? nlohmann::json(*r.sensor_seed) : nlohmann::json(nullptr)},
                      {"predicted", r.prediction.controllable ? "controllable" : "uncontrollable"},
                      {"acai", r.prediction.acai},
                      {"outcome", to_string(r.outcome)}};
  if (r.outcome == Outcome::Error) {
    j["error"] = r.error;
  } else {
    j["lost_control_at"] = opt(r.lost_control_at);
    j["lost_control_reason"] = r.lost_control_reason;
    j["R_s_tf"] = r.R_s_tf;
    j["max_position_error"] = r.max_position_error;
    j["max_unallocated"] = r.max_unallocated;
  }
  return j;
}

template <class Stat>
void Grouped<Stat>::add(const RunRecord& r) {
  all.add(r);
  by_case[r.case_name].add(r);
  by_fault_count[set_size(r.fault_set)].add(r);
  by_setting[r.setting].add(r);
}
template struct Grouped<ConfusionMatrix>;
template struct Grouped<DetectionSummary>;

namespace {

/// {NAME: stat} in the order of `names` (nlohmann::json sorts the keys).
template <class Stat>
nlohmann::json case_json(const Grouped<Stat>& g, const std::vector<std::string>& names) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& name : names) j[name] = g.by_case.at(name).to_json();
  return j;
}

/// {"K": stat} for the keys K of `by` (fault-set sizes, setting indices).
template <class Key, class Stat>
nlohmann::json keyed_json(const std::map<Key, Stat>& by) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [key, m] : by) j[std::to_string(key)] = m.to_json();
  return j;
}

}  // namespace

std::size_t CampaignSummary::count(DisagreementCause c) const {
  std::size_t n = 0;
  for (const DisagreeingRun& d : disagreeing) n += d.explanation.cause == c;
  return n;
}

const Explanation* CampaignSummary::explanation_of(std::size_t position) const {
  const auto it = std::lower_bound(disagreeing.begin(), disagreeing.end(), position,
                                   [](const DisagreeingRun& d, std::size_t p) { return d.record < p; });
  return it != disagreeing.end() && it->record == position ? &it->explanation : nullptr;
}

CampaignSummary summarize(const std::vector<RunRecord>& records) {
  CampaignSummary s;
  const std::map<std::size_t, Explanation> explanations = explain_disagreements(records);
  for (std::size_t k = 0; k < records.size(); ++k) {
    const RunRecord& r = records[k];
    if (!s.matrix.by_case.count(r.case_name)) s.case_order.push_back(r.case_name);
    s.matrix.add(r);
    s.detection.add(r);
    if (r.outcome == Outcome::Error) {
      s.error_records.push_back(k);
    } else if (!r.agrees()) {
      s.disagreeing.push_back({k, explanations.at(r.index)});
    }
  }
  return s;
}

nlohmann::json to_json(const CampaignSummary& s, const std::vector<RunRecord>& records) {
  nlohmann::json disagreeing = nlohmann::json::array(), errors = nlohmann::json::array();
  for (const std::size_t k : s.error_records) errors.push_back(run_brief(records.at(k)));
  for (const DisagreeingRun& d : s.disagreeing) {
    nlohmann::json brief = run_brief(records.at(d.record));
    brief["cause"] = to_string(d.explanation.cause);
    brief["cause_detail"] = d.explanation.detail;
    disagreeing.push_back(std::move(brief));
  }
  std::map<std::string, std::size_t> causes;
  for (const DisagreementCause c : kDisagreementCauses) causes[to_string(c)] = s.count(c);
  const ConfusionMatrix& all = s.matrix.all;
  nlohmann::json j;
  j["runs"] = all.total();
  j["kept_control"] = all.kept_control();
  j["lost_control"] = all.lost_control();
  j["errors"] = all.errors();
  j["agreements"] = all.agreements();
  j["disagreements"] = all.disagreements();
  j["confusion_matrix"] = all.to_json();
  j["by_case"] = case_json(s.matrix, s.case_order);
  j["by_fault_count"] = keyed_json(s.matrix.by_fault_count);
  j["by_setting"] = keyed_json(s.matrix.by_setting);
  j["detection"] = {{"all", s.detection.all.to_json()},
                    {"by_case", case_json(s.detection, s.case_order)},
                    {"by_fault_count", keyed_json(s.detection.by_fault_count)},
                    {"by_setting", keyed_json(s.detection.by_setting)}};
  j["disagreement_causes"] = causes;
  j["disagreeing_runs"] = disagreeing;
  j["error_runs"] = errors;
  return j;
}

nlohmann::json summary_json(const std::vector<RunRecord>& records) { return to_json(summarize(records), records); }

nlohmann::json summary_document(const Campaign& c, const CampaignSummary& summary,
                                const std::vector<RunRecord>& records) {
  const RunPlan& p = c.plan;
  nlohmann::json cases = nlohmann::json::array();
  for (const auto& cc : p.cases) {
    cases.push_back({{"name", cc.name},
                     {"policy", to_string(cc.policy)},
                     {"algorithm2", cc.algorithm2},
                     {"redefine_on_bounds", cc.redefine_on_bounds}});
  }
  nlohmann::json sets = nlohmann::json::array();
  for (std::size_t f = 0; f < p.fault_sets.size(); ++f) {
    const Prediction& q = p.predictions[f];
    sets.push_back({{"rotors", numbers(p.fault_sets[f])},
                    {"predicted", q.controllable ? "controllable" : "uncontrollable"},
                    {"acai", q.acai},
                    {"rank", q.rank},
                    {"exact", q.exact}});
  }
  nlohmann::json settings = nlohmann::json::array();
  for (const FlightSetting& g : p.settings) {
    settings.push_back({{"sensors", sensors_type(g.sensors)},
                        {"sensor_seed", g.sensors.enabled ? nlohmann::json(g.sensors.seed) : nlohmann::json(nullptr)},
                        {"motor_dynamics", name_of(config::kMotorDynamicsNames, g.plant.motor_dynamics)},
                        {"fdd", name_of(config::kFddTypeNames, g.fdd.type)},
                        {"parameters", {settings_text(g.sensors), settings_text(g.plant), settings_text(g.fdd)}}});
  }
  nlohmann::json j = to_json(summary, records);
  j["campaign"] = c.config.file;
  j["mission"] = c.model.config.file;
  j["airframe"] = c.model.airframe.airframe.name;
  j["rotor_count"] = p.rotor_count;
  j["fingerprint"] = c.fingerprint;
  j["plan"] = {{"fault_sets", sets},
               {"fault_times", p.fault_times},
               {"detection_delays", p.detection_delays},
               {"effectiveness", p.effectiveness},
               {"fault_kind", sim::to_string(p.fault_kind)},
               {"initial_reliability_samples", p.random_initial_reliability ? p.initial_reliabilities.size() : 0},
               {"settings", settings},
               {"cases", cases},
               {"fault_free", {{"runs", p.fault_free.runs}, {"first_seed", p.fault_free.first_seed}}},
               {"runs", p.size()}};
  return j;
}

}  // namespace hamr::campaign
