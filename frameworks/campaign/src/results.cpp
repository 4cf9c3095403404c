#include "hamr/campaign/results.hpp"

#include "hamr/campaign/disagreement.hpp"

#include <algorithm>
#include <limits>
#include <map>
#include <utility>

#include "hamr/mission/run.hpp"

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

bool parse_double(const std::string& s, double& v) {
  const auto d = detail::parse_number(s);
  if (d) v = *d;
  return d.has_value();
}

bool parse_opt(const std::string& s, std::optional<double>& v) {
  if (s.empty()) {
    v.reset();
    return true;
  }
  v = detail::parse_number(s);
  return v.has_value();
}

/// "1+2" as written by detail::rotor_list; "" is the empty set.
bool parse_rotors(const std::string& s, int n, RotorSet& set) {
  set = 0;
  if (s.empty()) return true;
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

bool parse_outcome(const std::string& s, Outcome& o) {
  for (const Outcome v : {Outcome::KeptControl, Outcome::LostControl, Outcome::Error}) {
    if (s == to_string(v)) {
      o = v;
      return true;
    }
  }
  return false;
}

bool parse_flag(const std::string& s, bool& b) {
  if (s != "0" && s != "1") return false;
  b = s == "1";
  return true;
}

/// When a column holds a value: for every run, only for flown runs (blank
/// when the outcome is Error), or only for runs that threw.
enum class CsvPresence { Always, Flown, Failed };

/// One column of results.csv, or with per_rotor one column per rotor
/// (NAME_1 .. NAME_n): its name, when it is filled, how a record writes it
/// (rotor i 0-based) and how a field reads back into a record (false:
/// malformed; n = rotor count). read == nullptr: derived from the columns
/// before it, the field must equal what the record writes. Fields are read
/// in column order, so a reader may rely on every column before it (the
/// flight columns on the outcome).
struct CsvColumn {
  const char* name;
  bool per_rotor;
  CsvPresence presence;
  std::string (*write)(const RunRecord& r, std::size_t i);
  bool (*read)(const std::string& s, std::size_t i, int n, RunRecord& r);
};

bool filled(const CsvColumn& c, const RunRecord& r) {
  switch (c.presence) {
    case CsvPresence::Always: return true;
    case CsvPresence::Flown: return r.outcome != Outcome::Error;
    case CsvPresence::Failed: return r.outcome == Outcome::Error;
  }
  return false;
}

// Columns holding one member of the record.
template <double RunRecord::*M>
constexpr CsvColumn number_column(const char* name, CsvPresence p) {
  return {name, false, p, [](const RunRecord& r, std::size_t) { return number(r.*M); },
          [](const std::string& s, std::size_t, int, RunRecord& r) { return parse_double(s, r.*M); }};
}
template <std::optional<double> RunRecord::*M>
constexpr CsvColumn optional_column(const char* name) {
  return {name, false, CsvPresence::Flown, [](const RunRecord& r, std::size_t) { return opt_number(r.*M); },
          [](const std::string& s, std::size_t, int, RunRecord& r) { return parse_opt(s, r.*M); }};
}
template <int RunRecord::*M>
constexpr CsvColumn count_column(const char* name) {
  return {name, false, CsvPresence::Flown, [](const RunRecord& r, std::size_t) { return std::to_string(r.*M); },
          [](const std::string& s, std::size_t, int, RunRecord& r) { return parse_whole(s, r.*M); }};
}
/// Names as they are (quoted when needed); messages with line breaks as spaces.
template <std::string RunRecord::*M, bool Message>
constexpr CsvColumn text_column(const char* name, CsvPresence p) {
  return {name, false, p, [](const RunRecord& r, std::size_t) { return Message ? clean_text(r.*M) : r.*M; },
          [](const std::string& s, std::size_t, int, RunRecord& r) {
            r.*M = s;
            return true;
          }};
}

/// Enumerations by their name tables (hamr/core/enum_names.hpp).
template <auto M, const auto& Names>
constexpr CsvColumn enum_column(const char* name) {
  return {name, false, CsvPresence::Always,
          [](const RunRecord& r, std::size_t) { return std::string(name_of(Names, r.*M)); },
          [](const std::string& s, std::size_t, int, RunRecord& r) {
            const auto v = value_of(Names, s);
            if (v) r.*M = *v;
            return v.has_value();
          }};
}

/// THE column order of results.csv (and of the partial files' rows): the
/// header, csv_line() and parse_csv_line() all follow this table.
const CsvColumn kCsvColumns[] = {
    {"index", false, CsvPresence::Always, [](const RunRecord& r, std::size_t) { return std::to_string(r.index); },
     [](const std::string& s, std::size_t, int, RunRecord& r) { return parse_whole(s, r.index); }},
    {"fault_set", false, CsvPresence::Always, [](const RunRecord& r, std::size_t) { return detail::rotor_list(r.fault_set); },
     [](const std::string& s, std::size_t, int n, RunRecord& r) { return parse_rotors(s, n, r.fault_set); }},
    {"fault_count", false, CsvPresence::Always,
     [](const RunRecord& r, std::size_t) { return std::to_string(set_size(r.fault_set)); }, nullptr},
    number_column<&RunRecord::fault_time>("fault_time", CsvPresence::Always),
    number_column<&RunRecord::detection_delay>("detection_delay", CsvPresence::Always),
    number_column<&RunRecord::effectiveness>("effectiveness", CsvPresence::Always),
    text_column<&RunRecord::case_name, false>("case", CsvPresence::Always),
    enum_column<&RunRecord::policy, allocation::kPolicyNames>("policy"),
    {"algorithm2", false, CsvPresence::Always, [](const RunRecord& r, std::size_t) { return std::string(r.algorithm2 ? "1" : "0"); },
     [](const std::string& s, std::size_t, int, RunRecord& r) { return parse_flag(s, r.algorithm2); }},
    {"sample", false, CsvPresence::Always, [](const RunRecord& r, std::size_t) { return std::to_string(r.sample); },
     [](const std::string& s, std::size_t, int, RunRecord& r) { return parse_whole(s, r.sample); }},
    {"setting", false, CsvPresence::Always, [](const RunRecord& r, std::size_t) { return std::to_string(r.setting); },
     [](const std::string& s, std::size_t, int, RunRecord& r) { return parse_whole(s, r.setting); }},
    enum_column<&RunRecord::sensors, config::kSensorsTypeNames>("sensors"),
    enum_column<&RunRecord::motor_dynamics, config::kMotorDynamicsNames>("motor_dynamics"),
    enum_column<&RunRecord::fdd, config::kFddTypeNames>("fdd"),
    {"sensor_seed", false, CsvPresence::Always,  // blank: no sensors
     [](const RunRecord& r, std::size_t) { return r.sensor_seed ? std::to_string(*r.sensor_seed) : std::string(); },
     [](const std::string& s, std::size_t, int, RunRecord& r) {
       r.sensor_seed.reset();
       if (s.empty()) return true;
       std::uint64_t v = 0;
       if (!parse_whole(s, v)) return false;
       r.sensor_seed = v;
       return true;
     }},
    {"R0", true, CsvPresence::Always, [](const RunRecord& r, std::size_t i) { return number(r.initial_reliability[i]); },
     [](const std::string& s, std::size_t i, int, RunRecord& r) { return parse_double(s, r.initial_reliability[i]); }},
    {"predicted", false, CsvPresence::Always,
     [](const RunRecord& r, std::size_t) { return std::string(r.prediction.controllable ? "controllable" : "uncontrollable"); },
     [](const std::string& s, std::size_t, int, RunRecord& r) {
       r.prediction.controllable = s == "controllable";
       return s == "controllable" || s == "uncontrollable";
     }},
    {"acai", false, CsvPresence::Always, [](const RunRecord& r, std::size_t) { return number(r.prediction.acai); },
     [](const std::string& s, std::size_t, int, RunRecord& r) { return parse_double(s, r.prediction.acai); }},
    {"rank", false, CsvPresence::Always, [](const RunRecord& r, std::size_t) { return std::to_string(r.prediction.rank); },
     [](const std::string& s, std::size_t, int, RunRecord& r) { return parse_whole(s, r.prediction.rank); }},
    {"exact", false, CsvPresence::Always, [](const RunRecord& r, std::size_t) { return std::string(r.prediction.exact ? "1" : "0"); },
     [](const std::string& s, std::size_t, int, RunRecord& r) { return parse_flag(s, r.prediction.exact); }},
    {"outcome", false, CsvPresence::Always, [](const RunRecord& r, std::size_t) { return std::string(to_string(r.outcome)); },
     [](const std::string& s, std::size_t, int, RunRecord& r) { return parse_outcome(s, r.outcome); }},
    {"agrees", false, CsvPresence::Flown, [](const RunRecord& r, std::size_t) { return std::string(r.agrees() ? "1" : "0"); },
     nullptr},
    optional_column<&RunRecord::lost_control_at>("lost_control_at"),
    text_column<&RunRecord::lost_control_reason, true>("lost_control_reason", CsvPresence::Flown),
    optional_column<&RunRecord::detection_time>("detection_time"),
    {"detection_latency", false, CsvPresence::Flown,
     [](const RunRecord& r, std::size_t) { return opt_number(r.detection_latency()); }, nullptr},
    {"isolated", false, CsvPresence::Flown,  // the declared rotors, as fault_set; the t_m_i "F" agree
     [](const RunRecord& r, std::size_t) { return detail::rotor_list(r.declared_faulty); },
     [](const std::string& s, std::size_t, int n, RunRecord& r) { return parse_rotors(s, n, r.declared_faulty); }},
    optional_column<&RunRecord::recovered_at>("recovered_at"),
    number_column<&RunRecord::final_time>("final_time", CsvPresence::Flown),
    number_column<&RunRecord::R_s_tf>("R_s_tf", CsvPresence::Flown),
    {"t_m", true, CsvPresence::Flown,  // "F": declared faulty by the FDD
     [](const RunRecord& r, std::size_t i) {
       if (contains(r.declared_faulty, static_cast<int>(i))) return std::string("F");
       return i < r.t_m.size() ? opt_number(r.t_m[i]) : std::string();
     },
     [](const std::string& s, std::size_t i, int, RunRecord& r) {
       if (s != "F") return parse_opt(s, r.t_m[i]);
       r.declared_faulty |= RotorSet{1} << i;
       return true;
     }},
    number_column<&RunRecord::rms_position_error>("rms_position_error", CsvPresence::Flown),
    number_column<&RunRecord::max_position_error>("max_position_error", CsvPresence::Flown),
    number_column<&RunRecord::max_unallocated>("max_unallocated", CsvPresence::Flown),
    count_column<&RunRecord::steps>("steps"),
    count_column<&RunRecord::steps_saturated>("steps_saturated"),
    count_column<&RunRecord::steps_singular>("steps_singular"),
    count_column<&RunRecord::steps_redefined>("steps_redefined"),
    {"error", false, CsvPresence::Failed,
     [](const RunRecord& r, std::size_t) { return clean_text(r.error.empty() ? std::string("unknown error") : r.error); },
     [](const std::string& s, std::size_t, int, RunRecord& r) {
       r.error = s;
       return true;
     }},
};

/// Calls f(column, rotor) for every field of a line for n rotors, in order.
template <class F>
void for_each_csv_field(std::size_t n, F&& f) {
  for (const CsvColumn& c : kCsvColumns) {
    for (std::size_t i = 0; i < (c.per_rotor ? n : 1); ++i) f(c, i);
  }
}

std::size_t csv_field_count(std::size_t n) {
  std::size_t k = 0;
  for_each_csv_field(n, [&](const CsvColumn&, std::size_t) { ++k; });
  return k;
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

nlohmann::json DetectionSummary::to_json() const {
  nlohmann::json t = {{"min", nullptr}, {"median", nullptr}, {"max", nullptr}};
  if (!latencies.empty()) {
    t["min"] = *std::min_element(latencies.begin(), latencies.end());
    t["median"] = *median(latencies);
    t["max"] = *std::max_element(latencies.begin(), latencies.end());
  }
  return {{"runs", runs},           {"false_alarms", false_alarms}, {"missed", missed},
          {"wrong_rotor", wrong_rotor}, {"correct", correct},       {"detection_time", t}};
}

std::vector<std::string> csv_columns(int n) {
  std::vector<std::string> names;
  for_each_csv_field(static_cast<std::size_t>(n), [&](const CsvColumn& c, std::size_t i) {
    names.push_back(c.per_rotor ? std::string(c.name) + "_" + std::to_string(i + 1) : std::string(c.name));
  });
  return names;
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
  std::string s;
  bool first = true;
  for_each_csv_field(r.initial_reliability.size(), [&](const CsvColumn& c, std::size_t i) {
    if (!first) s += ',';
    first = false;
    if (filled(c, r)) s += csv_field(c.write(r, i));
  });
  return s;
}

std::vector<std::string> csv_fields(const RunRecord& r) {
  std::vector<std::string> out;
  for_each_csv_field(r.initial_reliability.size(), [&](const CsvColumn& c, std::size_t i) {
    out.push_back(filled(c, r) ? c.write(r, i) : std::string());
  });
  return out;
}

std::optional<RunRecord> parse_csv_line(const std::string& line, int n) {
  const auto fields = split_csv(line);
  if (n < 0 || !fields || fields->size() != csv_field_count(static_cast<std::size_t>(n))) return std::nullopt;
  RunRecord r;
  r.initial_reliability.resize(static_cast<std::size_t>(n));
  r.t_m.resize(static_cast<std::size_t>(n));
  std::size_t k = 0;
  bool ok = true;
  // In column order: a reader may rely on the columns before it (see CsvColumn).
  for_each_csv_field(static_cast<std::size_t>(n), [&](const CsvColumn& c, std::size_t i) {
    const std::string& s = (*fields)[k++];
    if (!ok) return;
    if (!filled(c, r)) {
      ok = s.empty();
    } else if (c.read) {
      ok = c.read(s, i, n, r);
    } else {
      ok = s == c.write(r, i);  // derived: must be what the record writes
    }
  });
  if (!ok) return std::nullopt;
  if (r.outcome == Outcome::Error) r.t_m.clear();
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

namespace {

/// A summary statistic (ConfusionMatrix, DetectionSummary) over all runs, by
/// case (in the order of first appearance) and by fault-set size.
template <class Stat>
struct Grouped {
  Stat all;
  std::map<std::string, Stat> by_case;
  std::map<int, Stat> by_count;
  std::map<std::size_t, Stat> by_setting;
  void add(const RunRecord& r) {
    all.add(r);
    by_case[r.case_name].add(r);
    by_count[set_size(r.fault_set)].add(r);
    by_setting[r.setting].add(r);
  }
  nlohmann::json case_json(const std::vector<std::string>& case_order) const {
    nlohmann::json j = nlohmann::json::object();
    for (const auto& name : case_order) j[name] = by_case.at(name).to_json();
    return j;
  }
  /// {"K": stat} for the keys K of `by` (fault-set sizes, setting indices).
  template <class Key>
  static nlohmann::json keyed_json(const std::map<Key, Stat>& by) {
    nlohmann::json j = nlohmann::json::object();
    for (const auto& [key, m] : by) j[std::to_string(key)] = m.to_json();
    return j;
  }
};

}  // namespace

nlohmann::json summary_json(const std::vector<RunRecord>& records) {
  Grouped<ConfusionMatrix> matrix;
  Grouped<DetectionSummary> detection;
  std::vector<std::string> case_order;
  nlohmann::json disagreeing = nlohmann::json::array(), errors = nlohmann::json::array();
  const std::map<std::size_t, Explanation> explanations = explain_disagreements(records);
  std::map<std::string, std::size_t> causes;
  for (const DisagreementCause c : kDisagreementCauses) causes[to_string(c)] = 0;
  std::size_t kept = 0, lost = 0;
  for (const RunRecord& r : records) {
    if (!matrix.by_case.count(r.case_name)) case_order.push_back(r.case_name);
    matrix.add(r);
    detection.add(r);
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
  const ConfusionMatrix& all = matrix.all;
  nlohmann::json j;
  j["runs"] = records.size();
  j["kept_control"] = kept;
  j["lost_control"] = lost;
  j["errors"] = all.errors();
  j["agreements"] = all.agreements();
  j["disagreements"] = all.disagreements();
  j["confusion_matrix"] = all.to_json();
  j["by_case"] = matrix.case_json(case_order);
  j["by_fault_count"] = matrix.keyed_json(matrix.by_count);
  j["by_setting"] = matrix.keyed_json(matrix.by_setting);
  j["detection"] = {{"all", detection.all.to_json()},
                    {"by_case", detection.case_json(case_order)},
                    {"by_fault_count", detection.keyed_json(detection.by_count)},
                    {"by_setting", detection.keyed_json(detection.by_setting)}};
  j["disagreement_causes"] = causes;
  j["disagreeing_runs"] = disagreeing;
  j["error_runs"] = errors;
  return j;
}

}  // namespace hamr::campaign
