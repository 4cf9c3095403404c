#include "hamr/campaign/results.hpp"

#include "hamr/campaign/disagreement.hpp"

#include <limits>
#include <utility>
#include <map>

#include "text.hpp"

namespace hamr::campaign {
namespace {

using detail::number;

std::string opt_number(const std::optional<double>& d) { return d ? number(*d) : std::string(); }

std::string clean_text(std::string s) {
  for (char& ch : s) {
    if (ch == '\n' || ch == '\r') ch = ' ';
  }
  return s;
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char ch : s) q += (ch == '"') ? std::string("\"\"") : std::string(1, ch);
  return q + "\"";
}

std::optional<std::vector<std::string>> split_csv(const std::string& line) {
  std::vector<std::string> out;
  std::size_t i = 0;
  const std::size_t n = line.size();
  for (;;) {
    std::string f;
    if (i < n && line[i] == '"') {
      ++i;
      for (;;) {
        if (i >= n) return std::nullopt;  // unterminated quote
        if (line[i] == '"') {
          if (i + 1 < n && line[i + 1] == '"') {
            f += '"';
            i += 2;
          } else {
            ++i;
            break;
          }
        } else {
          f += line[i++];
        }
      }
      if (i < n && line[i] != ',') return std::nullopt;
    } else {
      while (i < n && line[i] != ',') {
        if (line[i] == '"' || line[i] == '\n' || line[i] == '\r') return std::nullopt;
        f += line[i++];
      }
    }
    out.push_back(std::move(f));
    if (i >= n) break;
    ++i;  // the comma
  }
  return out;
}

/// A whole number of type T (hamr::parse_whole, hamr/core/number.hpp).
template <class T>
bool parse_whole(const std::string& s, T& v) {
  const WholeLiteral w = hamr::parse_whole(s);
  if (!w.ok() || !std::in_range<T>(w.value)) return false;
  v = static_cast<T>(w.value);
  return true;
}

bool parse_opt(const std::string& s, std::optional<double>& v) {
  if (s.empty()) {
    v.reset();
    return true;
  }
  v = detail::parse_number(s);
  return v.has_value();
}

bool parse_rotors(const std::string& s, int n, RotorSet& set) {
  set = 0;
  if (s.empty()) return false;
  std::size_t i = 0;
  int last = 0;
  while (i <= s.size()) {
    const std::size_t j = std::min(s.find('+', i), s.size());
    int r = 0;
    if (!parse_whole(s.substr(i, j - i), r) || r <= last || r > n) return false;
    set |= RotorSet{1} << (r - 1);
    last = r;
    i = j + 1;
  }
  return true;
}

}  // namespace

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

std::vector<std::string> csv_columns(int n) {
  std::vector<std::string> c = {"index", "fault_set", "fault_count", "fault_time", "detection_delay", "effectiveness",
                                "case",  "policy",    "algorithm2",  "sample"};
  for (int i = 1; i <= n; ++i) c.push_back("R0_" + std::to_string(i));
  for (const char* s : {"predicted", "acai", "rank", "exact", "outcome", "agrees", "lost_control_at",
                        "lost_control_reason", "detection_time", "recovered_at", "final_time", "R_s_tf"}) {
    c.emplace_back(s);
  }
  for (int i = 1; i <= n; ++i) c.push_back("t_m_" + std::to_string(i));
  for (const char* s : {"rms_position_error", "max_position_error", "max_unallocated", "steps", "steps_saturated",
                        "steps_singular", "steps_redefined", "error"}) {
    c.emplace_back(s);
  }
  return c;
}

std::string csv_header(int n) {
  std::string s;
  for (const auto& c : csv_columns(n)) {
    if (!s.empty()) s += ',';
    s += c;
  }
  return s;
}

std::string csv_line(const RunRecord& r) {
  const std::size_t n = r.initial_reliability.size();
  const bool flown = r.outcome != Outcome::Error;
  std::vector<std::string> f = {std::to_string(r.index),
                                detail::rotor_list(r.fault_set),
                                std::to_string(set_size(r.fault_set)),
                                number(r.fault_time),
                                number(r.detection_delay),
                                number(r.effectiveness),
                                r.case_name,
                                r.policy,
                                r.algorithm2 ? "1" : "0",
                                std::to_string(r.sample)};
  for (double R : r.initial_reliability) f.push_back(number(R));
  f.push_back(r.prediction.controllable ? "controllable" : "uncontrollable");
  f.push_back(number(r.prediction.acai));
  f.push_back(std::to_string(r.prediction.rank));
  f.push_back(r.prediction.exact ? "1" : "0");
  f.push_back(to_string(r.outcome));
  f.push_back(flown ? (r.agrees() ? "1" : "0") : "");
  if (flown) {
    f.push_back(opt_number(r.lost_control_at));
    f.push_back(clean_text(r.lost_control_reason));
    f.push_back(opt_number(r.detection_time));
    f.push_back(opt_number(r.recovered_at));
    f.push_back(number(r.final_time));
    f.push_back(number(r.R_s_tf));
    for (std::size_t i = 0; i < n; ++i) {
      if (contains(r.declared_faulty, static_cast<int>(i))) {
        f.push_back("F");
      } else {
        f.push_back(i < r.t_m.size() ? opt_number(r.t_m[i]) : std::string());
      }
    }
    f.push_back(number(r.rms_position_error));
    f.push_back(number(r.max_position_error));
    f.push_back(number(r.max_unallocated));
    for (int k : {r.steps, r.steps_saturated, r.steps_singular, r.steps_redefined}) f.push_back(std::to_string(k));
    f.push_back("");
  } else {
    for (std::size_t k = 0; k < 6 + n + 7; ++k) f.push_back("");
    f.push_back(clean_text(r.error.empty() ? std::string("unknown error") : r.error));
  }
  std::string s;
  for (std::size_t k = 0; k < f.size(); ++k) {
    if (k) s += ',';
    s += csv_field(f[k]);
  }
  return s;
}

std::optional<RunRecord> parse_csv_line(const std::string& line, int n) {
  const auto fields = split_csv(line);
  if (!fields || fields->size() != csv_columns(n).size()) return std::nullopt;
  const std::vector<std::string>& f = *fields;
  RunRecord r;
  std::size_t k = 0;
  auto next = [&]() -> const std::string& { return f[k++]; };
  auto num = [&](double& d) {
    const auto v = detail::parse_number(next());
    if (v) d = *v;
    return v.has_value();
  };
  int fault_count = 0;
  bool ok = parse_whole(next(), r.index) && parse_rotors(next(), n, r.fault_set) && parse_whole(next(), fault_count) &&
            fault_count == set_size(r.fault_set) && num(r.fault_time) && num(r.detection_delay) && num(r.effectiveness);
  if (!ok) return std::nullopt;
  r.case_name = next();
  r.policy = next();
  const std::string alg2 = next();
  if (alg2 != "0" && alg2 != "1") return std::nullopt;
  r.algorithm2 = alg2 == "1";
  if (!parse_whole(next(), r.sample)) return std::nullopt;
  r.initial_reliability.resize(static_cast<std::size_t>(n));
  for (double& R : r.initial_reliability) {
    if (!num(R)) return std::nullopt;
  }
  const std::string predicted = next();
  if (predicted != "controllable" && predicted != "uncontrollable") return std::nullopt;
  r.prediction.controllable = predicted == "controllable";
  if (!num(r.prediction.acai) || !parse_whole(next(), r.prediction.rank)) return std::nullopt;
  const std::string exact = next();
  if (exact != "0" && exact != "1") return std::nullopt;
  r.prediction.exact = exact == "1";
  const std::string outcome = next();
  if (outcome == "kept_control") {
    r.outcome = Outcome::KeptControl;
  } else if (outcome == "lost_control") {
    r.outcome = Outcome::LostControl;
  } else if (outcome == "error") {
    r.outcome = Outcome::Error;
  } else {
    return std::nullopt;
  }
  ++k;  // "agrees" is derived
  if (r.outcome != Outcome::Error) {
    if (!parse_opt(next(), r.lost_control_at)) return std::nullopt;
    r.lost_control_reason = next();
    if (!parse_opt(next(), r.detection_time) || !parse_opt(next(), r.recovered_at) || !num(r.final_time) ||
        !num(r.R_s_tf)) {
      return std::nullopt;
    }
    r.t_m.resize(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
      const std::string& s = next();
      if (s == "F") {
        r.declared_faulty |= RotorSet{1} << i;
      } else if (!parse_opt(s, r.t_m[static_cast<std::size_t>(i)])) {
        return std::nullopt;
      }
    }
    if (!num(r.rms_position_error) || !num(r.max_position_error) || !num(r.max_unallocated)) return std::nullopt;
    for (int* c : {&r.steps, &r.steps_saturated, &r.steps_singular, &r.steps_redefined}) {
      if (!parse_whole(next(), *c)) return std::nullopt;
    }
  } else {
    k += 6 + static_cast<std::size_t>(n) + 7;
  }
  r.error = next();
  // Only lines exactly as csv_line writes them are accepted.
  if (csv_line(r) != line) return std::nullopt;
  return r;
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

nlohmann::json summary_json(const std::vector<RunRecord>& records) {
  ConfusionMatrix all;
  std::map<std::string, ConfusionMatrix> by_case;
  std::map<int, ConfusionMatrix> by_count;
  std::vector<std::string> case_order;
  nlohmann::json disagreeing = nlohmann::json::array(), errors = nlohmann::json::array();
  const std::map<std::size_t, Explanation> explanations = explain_disagreements(records);
  std::map<std::string, std::size_t> causes;
  for (const DisagreementCause c : {DisagreementCause::KeptWhenUncontrollable, DisagreementCause::BlindInterval,
                                    DisagreementCause::DetectionDelay, DisagreementCause::AllocationPolicy,
                                    DisagreementCause::Unexplained}) {
    causes[to_string(c)] = 0;
  }
  std::size_t kept = 0, lost = 0;
  for (const RunRecord& r : records) {
    all.add(r);
    if (!by_case.count(r.case_name)) case_order.push_back(r.case_name);
    by_case[r.case_name].add(r);
    by_count[set_size(r.fault_set)].add(r);
    kept += r.outcome == Outcome::KeptControl;
    lost += r.outcome == Outcome::LostControl;
    if (r.outcome == Outcome::Error) {
      errors.push_back(run_brief(r));
    } else if (!r.agrees()) {
      const Explanation& e = explanations.at(r.index);
      nlohmann::json brief = run_brief(r);
      brief["cause"] = to_string(e.cause);
      brief["cause_detail"] = e.detail;
      disagreeing.push_back(std::move(brief));
      ++causes[to_string(e.cause)];
    }
  }
  nlohmann::json j;
  j["runs"] = records.size();
  j["kept_control"] = kept;
  j["lost_control"] = lost;
  j["errors"] = all.errors();
  j["agreements"] = all.agreements();
  j["disagreements"] = all.disagreements();
  j["confusion_matrix"] = all.to_json();
  nlohmann::json bc = nlohmann::json::object(), bn = nlohmann::json::object();
  for (const auto& name : case_order) bc[name] = by_case[name].to_json();
  for (const auto& [count, m] : by_count) bn[std::to_string(count)] = m.to_json();
  j["by_case"] = bc;
  j["by_fault_count"] = bn;
  j["disagreement_causes"] = causes;
  j["disagreeing_runs"] = disagreeing;
  j["error_runs"] = errors;
  return j;
}

}  // namespace hamr::campaign
