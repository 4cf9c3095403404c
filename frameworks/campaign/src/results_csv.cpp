#include "hamr/campaign/results_csv.hpp"

#include <algorithm>
#include <utility>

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
template <auto M>  // double RunParameters::* or FlightOutcome::*
constexpr CsvColumn number_column(const char* name, CsvPresence p) {
  return {name, false, p, [](const RunRecord& r, std::size_t) { return number(r.*M); },
          [](const std::string& s, std::size_t, int, RunRecord& r) { return parse_double(s, r.*M); }};
}
template <auto M>  // std::optional<double> FlightOutcome::*
constexpr CsvColumn optional_column(const char* name) {
  return {name, false, CsvPresence::Flown, [](const RunRecord& r, std::size_t) { return opt_number(r.*M); },
          [](const std::string& s, std::size_t, int, RunRecord& r) { return parse_opt(s, r.*M); }};
}
template <auto M>  // int FlightOutcome::*
constexpr CsvColumn count_column(const char* name) {
  return {name, false, CsvPresence::Flown, [](const RunRecord& r, std::size_t) { return std::to_string(r.*M); },
          [](const std::string& s, std::size_t, int, RunRecord& r) { return parse_whole(s, r.*M); }};
}
/// Names as they are (quoted when needed); messages with line breaks as spaces.
template <auto M, bool Message>  // std::string RunParameters::* or FlightOutcome::*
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
    {"fault_set", false, CsvPresence::Always,
     [](const RunRecord& r, std::size_t) { return detail::rotor_list(r.fault_set); },
     [](const std::string& s, std::size_t, int n, RunRecord& r) { return parse_rotors(s, n, r.fault_set); }},
    {"fault_count", false, CsvPresence::Always,
     [](const RunRecord& r, std::size_t) { return std::to_string(set_size(r.fault_set)); }, nullptr},
    number_column<&RunRecord::fault_time>("fault_time", CsvPresence::Always),
    number_column<&RunRecord::detection_delay>("detection_delay", CsvPresence::Always),
    number_column<&RunRecord::effectiveness>("effectiveness", CsvPresence::Always),
    text_column<&RunRecord::case_name, false>("case", CsvPresence::Always),
    enum_column<&RunRecord::policy, allocation::kPolicyNames>("policy"),
    {"algorithm2", false, CsvPresence::Always,
     [](const RunRecord& r, std::size_t) { return std::string(r.algorithm2 ? "1" : "0"); },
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
    {"R0", true, CsvPresence::Always,
     [](const RunRecord& r, std::size_t i) { return number(r.initial_reliability[i]); },
     [](const std::string& s, std::size_t i, int, RunRecord& r) { return parse_double(s, r.initial_reliability[i]); }},
    {"predicted", false, CsvPresence::Always,
     [](const RunRecord& r, std::size_t) {
       return std::string(r.prediction.controllable ? "controllable" : "uncontrollable");
     },
     [](const std::string& s, std::size_t, int, RunRecord& r) {
       r.prediction.controllable = s == "controllable";
       return s == "controllable" || s == "uncontrollable";
     }},
    {"acai", false, CsvPresence::Always, [](const RunRecord& r, std::size_t) { return number(r.prediction.acai); },
     [](const std::string& s, std::size_t, int, RunRecord& r) { return parse_double(s, r.prediction.acai); }},
    {"rank", false, CsvPresence::Always,
     [](const RunRecord& r, std::size_t) { return std::to_string(r.prediction.rank); },
     [](const std::string& s, std::size_t, int, RunRecord& r) { return parse_whole(s, r.prediction.rank); }},
    {"exact", false, CsvPresence::Always,
     [](const RunRecord& r, std::size_t) { return std::string(r.prediction.exact ? "1" : "0"); },
     [](const std::string& s, std::size_t, int, RunRecord& r) { return parse_flag(s, r.prediction.exact); }},
    {"outcome", false, CsvPresence::Always,
     [](const RunRecord& r, std::size_t) { return std::string(to_string(r.outcome)); },
     [](const std::string& s, std::size_t, int, RunRecord& r) { return parse_outcome(s, r.outcome); }},
    {"agrees", false, CsvPresence::Flown,
     [](const RunRecord& r, std::size_t) { return std::string(r.agrees() ? "1" : "0"); }, nullptr},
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
     [](const RunRecord& r, std::size_t) {
       return clean_text(r.error.empty() ? std::string("unknown error") : r.error);
     },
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

}  // namespace hamr::campaign
