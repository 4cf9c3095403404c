#include "hamr/mission/observation.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "hamr/core/error.hpp"
#include "hamr/core/input_file.hpp"
#include "hamr/core/input_limits.hpp"
#include "hamr/core/names.hpp"
#include "hamr/core/number.hpp"
#include "hamr/core/text.hpp"
#include "hamr/config/yaml_reader.hpp"

namespace hamr::mission {

namespace {

using reliability::LoadReading;
using reliability::ReliabilityParameters;

/// A whole field as a finite real in core's one number syntax (number.hpp).
std::optional<double> parse_finite(const std::string& text) {
  const RealLiteral r = parse_real(text);
  if (!r.ok()) return std::nullopt;
  return r.value;
}

bool means_after(const std::string& s) { return s == "after" || s == "-"; }

void check_R_s(const std::string& file, const std::string& element, double v) {
  if (!(v > 0.0 && v <= 1.0)) throw InputError(file, element, "must lie in (0, 1]: the cost divides by it");
}

ObservedMaintenance maintenance_value(const std::string& file, const std::string& element, const std::string& text,
                                      double t_f) {
  ObservedMaintenance m;
  m.observed = true;
  if (means_after(text)) return m;
  const auto v = parse_finite(text);
  if (!v) throw InputError(file, element, "must be a time in seconds, 'after' or '-', got " + quote(text));
  if (*v < 0.0 || *v > t_f) {
    throw InputError(file, element, "must lie in [0, t_f = " + format_number("%g", t_f) + "] s (or be 'after')");
  }
  m.time = *v;
  return m;
}

void require_something_observed(const Observation& o) {
  const bool any =
      o.R_s_tf || std::any_of(o.t_m.begin(), o.t_m.end(), [](const ObservedMaintenance& m) { return m.observed; });
  if (!any) throw InputError(o.source, "document", "observes nothing (give R_s_tf or at least one t_m)");
}

Observation load_yaml_observation(const std::string& path, int n, double t_f) {
  Observation o;
  o.source = path;
  o.t_m.assign(static_cast<std::size_t>(n), {});
  config::YamlMap root(config::load_yaml_file(path), path, "");
  o.scenario = root.string("scenario", "");
  o.case_name = root.string("case", "");
  if (!o.scenario.empty()) check_name(o.scenario, path, "scenario");
  if (!o.case_name.empty()) check_name(o.case_name, path, "case");
  if (root.has("R_s_tf")) {
    o.R_s_tf = root.number("R_s_tf");
    check_R_s(path, "R_s_tf", *o.R_s_tf);
  }
  const YAML::Node t_m = root.raw("t_m");
  if (t_m) {
    if (!t_m.IsSequence()) root.fail("t_m", "must be a list with one entry per rotor");
    if (static_cast<int>(t_m.size()) != n) {
      root.fail("t_m",
                "has " + std::to_string(t_m.size()) + " entries but the airframe has " + std::to_string(n) + " rotors");
    }
    for (std::size_t i = 0; i < t_m.size(); ++i) {
      const std::string element = "t_m[" + std::to_string(i) + "]";
      if (t_m[i].IsNull()) continue;  // not observed
      if (!t_m[i].IsScalar()) throw InputError(path, element, "must be a time in seconds, 'after', '-' or null");
      o.t_m[i] = maintenance_value(path, element, t_m[i].Scalar(), t_f);
    }
  }
  root.reject_unknown();
  return o;
}

Observation load_csv_observation(const std::string& path, int n, double t_f) {
  std::istringstream in(read_input_file(path, limits::kYamlFile));
  Observation o;
  o.source = path;
  o.t_m.assign(static_cast<std::size_t>(n), {});
  std::set<std::string> seen;
  std::string line;
  int line_no = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string where = "line " + std::to_string(line_no);
    const std::string t(trim(line));
    if (t.empty() || t[0] == '#') continue;
    const auto comma = t.find(',');
    if (comma == std::string::npos || t.find(',', comma + 1) != std::string::npos) {
      throw InputError(path, where, "must have two fields 'quantity,observed'");
    }
    const std::string key(trim(std::string_view(t).substr(0, comma))),
        value(trim(std::string_view(t).substr(comma + 1)));
    if (!header) {
      if (key != "quantity" || value != "observed")
        throw InputError(path, where, "the header must be 'quantity,observed'");
      header = true;
      continue;
    }
    if (!seen.insert(key).second) throw InputError(path, where, "repeats the quantity " + quote(key));
    if (key == "scenario") {
      check_name(value, path, where);
      o.scenario = value;
    } else if (key == "case") {
      check_name(value, path, where);
      o.case_name = value;
    } else if (key == "R_s_tf") {
      const auto v = parse_finite(value);
      if (!v) throw InputError(path, where, "R_s_tf must be a number, got " + quote(value));
      check_R_s(path, where, *v);
      o.R_s_tf = *v;
    } else if (key.rfind("t_m_", 0) == 0) {
      const std::string num = key.substr(4);
      const auto r = parse_finite(num);
      if (!r || *r != std::floor(*r) || *r < 1 || *r > n || num.find_first_not_of("0123456789") != std::string::npos) {
        throw InputError(path, where, quote(key) + " names no rotor (t_m_1 .. t_m_" + std::to_string(n) + ")");
      }
      o.t_m[static_cast<std::size_t>(*r) - 1] = maintenance_value(path, where, value, t_f);
    } else {
      throw InputError(path, where, "unknown quantity " + quote(key) + " (known: R_s_tf, t_m_I, scenario, case)");
    }
  }
  if (!header) throw InputError(path, "document", "is empty (expected the header 'quantity,observed')");
  return o;
}

}  // namespace

Observation table2_nominal_fault_free() {
  Observation o;
  o.source = "Table 2 (nominal, fault-free)";
  o.R_s_tf = 0.269;
  const std::optional<double> after;
  const std::vector<std::optional<double>> t_m = {448.0, after, after, after, 660.0, after, after, 279.0};
  for (const auto& t : t_m) o.t_m.push_back({true, t});
  return o;
}

Observation table2_nominal_faulty() {
  Observation o;
  o.source = "Table 2 (nominal, faulty)";
  o.faults = {FaultConfig{1, 120.0, 0.0}};
  o.R_s_tf = 0.069;
  const std::optional<double> after;
  o.t_m.push_back({false, after});  // rotor 1: faulty (R_1 = 0 from the FDD's report)
  for (const auto& t : std::vector<std::optional<double>>{443.0, after, after, 626.0, after, after, 238.0}) {
    o.t_m.push_back({true, t});
  }
  return o;
}

std::vector<Observation> table2_observations() { return {table2_nominal_fault_free(), table2_nominal_faulty()}; }

Observation load_observation(const std::string& path, int rotor_count, double t_f) {
  const std::string ext = std::filesystem::path(path).extension().string();
  Observation o;
  if (ext == ".yaml" || ext == ".yml") {
    o = load_yaml_observation(path, rotor_count, t_f);
  } else if (ext == ".csv") {
    o = load_csv_observation(path, rotor_count, t_f);
  } else {
    throw InputError(path, "file", "unknown format '" + ext + "' (expected .yaml, .yml or .csv)");
  }
  require_something_observed(o);
  return o;
}

}  // namespace hamr::mission
