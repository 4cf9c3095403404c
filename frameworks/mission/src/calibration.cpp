#include "hamr/mission/calibration.hpp"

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

std::string format_number(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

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
  const bool any = o.R_s_tf || std::any_of(o.t_m.begin(), o.t_m.end(), [](const ObservedMaintenance& m) { return m.observed; });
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
      root.fail("t_m", "has " + std::to_string(t_m.size()) + " entries but the airframe has " + std::to_string(n) +
                           " rotors");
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
    const std::string key(trim(std::string_view(t).substr(0, comma))), value(trim(std::string_view(t).substr(comma + 1)));
    if (!header) {
      if (key != "quantity" || value != "observed") throw InputError(path, where, "the header must be 'quantity,observed'");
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

/// The reliability state after replaying the flight: rotor i is set faulty
/// before step faulty_from[i], as the loop's prognostics does; the terms of
/// Lambda at the flight's fault step go to *before_fault.
reliability::ComponentReliability replay_state(const NominalFlight& f, const ReliabilityParameters& p,
                                               const Eigen::VectorXd& u_max, Eigen::VectorXd* max_G_du,
                                               std::vector<reliability::FailureIntegralTerms>* before_fault) {
  reliability::ComponentReliability h(p, f.R0, u_max);
  const int n = static_cast<int>(f.R0.size());
  const Eigen::Index fault_step = f.fault_step();
  for (Eigen::Index k = 0; k < f.u.cols(); ++k) {
    if (k == fault_step && before_fault) {
      for (int i = 0; i < n; ++i) before_fault->push_back(h.failure_integral_terms(i));
    }
    for (int i = 0; i < n && i < static_cast<int>(f.faulty_from.size()); ++i) {
      if (f.faulty_from[static_cast<std::size_t>(i)] == k) h.set_faulty(i);
    }
    h.step(f.dt, f.u.col(k));
    if (max_G_du) *max_G_du = max_G_du->cwiseMax(h.G_du());
  }
  return h;
}


/// Pattern search in log10 space from x inside the box [lo, hi] (one
/// coordinate at a time, steps halved when no move improves).
double pattern_search(const std::function<double(const std::vector<double>&)>& f, std::vector<double>& x, double c,
                      double step, const std::vector<double>& lo, const std::vector<double>& hi, int& evaluations) {
  for (; step > 1e-6; step *= 0.5) {
    bool improved = true;
    while (improved) {
      improved = false;
      for (std::size_t d = 0; d < x.size(); ++d) {
        for (double sign : {1.0, -1.0}) {
          std::vector<double> y = x;
          y[d] = std::clamp(y[d] + sign * step, lo[d], hi[d]);
          if (y[d] == x[d]) continue;
          const double cy = f(y);
          ++evaluations;
          if (cy < c) {
            c = cy;
            x = y;
            improved = true;
          }
        }
      }
    }
  }
  return c;
}

}  // namespace

std::pair<double, double> log10_range(FreeConstant k) {
  switch (k) {
    case FreeConstant::c: return {-3.0, 4.0};       // 1/s
    case FreeConstant::beta: return {-2.0, 2.0};
    case FreeConstant::gamma: return {0.0, 5.0};
    case FreeConstant::tau_u: return {-1.0, 8.0};   // s
    case FreeConstant::tau_du: return {-1.0, 8.0};  // s
  }
  return {0.0, 0.0};
}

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

Eigen::Index NominalFlight::fault_step() const {
  Eigen::Index first = -1;
  for (const Eigen::Index k : faulty_from) {
    if (k >= 0 && (first < 0 || k < first)) first = k;
  }
  return first;
}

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

namespace {

bool same_faults(const std::vector<FaultConfig>& a, const std::vector<FaultConfig>& b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](const FaultConfig& x, const FaultConfig& y) {
           return x.rotor == y.rotor && x.time == y.time && x.effectiveness == y.effectiveness && x.kind == y.kind;
         });
}

std::string faults_text(const std::vector<FaultConfig>& faults) {
  if (faults.empty()) return "without faults";
  std::string s = "with exactly the faults";
  for (const FaultConfig& f : faults) {
    s += " {rotor " + std::to_string(f.rotor) + ", time " + number_text(f.time) + " s, effectiveness " +
         number_text(f.effectiveness) + "}";
  }
  return s;
}

}  // namespace

namespace {

/// The scenario and the Nominal case an observation is compared with. A
/// scenario or case the observation names but the mission lacks is the
/// observation's problem (its file); a row matched by its faults that no
/// scenario has is the mission's.
std::pair<const ScenarioConfig*, const CaseConfig*> calibration_flight(const MissionConfig& m, const Observation& obs) {
  const ScenarioConfig* scenario = nullptr;
  for (const ScenarioConfig& s : m.scenarios) {
    if (obs.scenario.empty() ? same_faults(s.faults, obs.faults) : s.name == obs.scenario) {
      scenario = &s;
      break;
    }
  }
  if (!scenario) {
    if (!obs.scenario.empty()) {
      throw InputError(obs.source, "scenario", "the mission " + m.file + " has no scenario named " + quote(obs.scenario));
    }
    throw InputError(m.file, "scenarios", "no scenario " + faults_text(obs.faults) + " to compare " + obs.source + " with");
  }
  const CaseConfig* c = nullptr;
  for (const std::string& name : scenario->cases) {
    const CaseConfig& cc = m.case_named(name);
    if (obs.case_name.empty() ? cc.policy == allocation::Policy::Nominal : cc.name == obs.case_name) {
      c = &cc;
      break;
    }
  }
  if (!c) {
    if (!obs.case_name.empty()) {
      throw InputError(obs.source, "case",
                       "the scenario " + quote(scenario->name) + " of " + m.file + " has no case named " +
                           quote(obs.case_name));
    }
    throw InputError(m.file, "scenarios." + scenario->name + ".cases", "has no case with policy Nominal");
  }
  if (c->policy != allocation::Policy::Nominal) {
    throw InputError(m.file, "cases." + c->name,
                     std::string("has policy ") + to_string(c->policy) + "; only a Nominal case flies independently of the reliabilities");
  }
  return {scenario, c};
}

}  // namespace

void check_observation(const MissionConfig& m, const Observation& obs) { (void)calibration_flight(m, obs); }

NominalFlight nominal_flight(const MissionModel& model, const Observation& obs) {
  const MissionConfig& m = model.config;
  const auto [scenario, c] = calibration_flight(m, obs);
  // Record every inner sample: the thrusts (34)-(37) integrate.
  FlyOptions every_step;
  every_step.recording = Recording::InnerSamples;
  const RunResult r = fly(model, *scenario, *c, every_step);
  if (r.lost_control_at) {
    throw std::runtime_error("the " + c->name + " flight of scenario " + scenario->name + " lost control at " +
                             format_number("%g", *r.lost_control_at) + " s (" + r.lost_control_reason + ")");
  }
  NominalFlight f;
  f.scenario = scenario->name;
  f.case_name = c->name;
  f.dt = m.controller.inner_sample;
  f.t_f = m.trajectory.duration;
  const int n = model.airframe.rotor_count();
  f.R0 = Eigen::Map<const Eigen::VectorXd>(m.initial_reliability.data(), n);
  f.u.resize(n, static_cast<Eigen::Index>(r.samples.size()) - 1);
  for (std::size_t k = 1; k < r.samples.size(); ++k) f.u.col(static_cast<Eigen::Index>(k) - 1) = r.samples[k].u;
  // A diagnosed rotor's R_i is 0 from the sample of the diagnosis on (the
  // prognostics sets it before that step; R_i > 0 otherwise, R_i^0 > 0).
  f.faulty_from.assign(static_cast<std::size_t>(n), -1);
  for (int i = 0; i < n; ++i) {
    if (!contains(r.diagnosed, i) || !(f.R0(i) > 0.0)) continue;
    for (std::size_t k = 1; k < r.samples.size(); ++k) {
      if (r.samples[k].R(i) == 0.0) {
        f.faulty_from[static_cast<std::size_t>(i)] = static_cast<Eigen::Index>(k) - 1;
        break;
      }
    }
  }
  return f;
}

Replay replay(const CompiledAirframe& ca, const NominalFlight& f, const ReliabilityParameters& p) {
  const int n = ca.rotor_count();
  Replay out;
  out.max_G_du = Eigen::VectorXd::Zero(n);
  const reliability::ComponentReliability h = replay_state(f, p, ca.airframe.u_max(), &out.max_G_du, &out.terms_before_fault);
  if (f.fault_step() >= 0) out.fault_time = static_cast<double>(f.fault_step()) * f.dt;
  out.R_s_tf = ca.system_reliability({h.R().data(), static_cast<std::size_t>(n)});
  for (int i = 0; i < n; ++i) {
    out.t_m.push_back(h.maintenance_time(i));
    out.terms.push_back(h.failure_integral_terms(i));
  }
  out.G_u = h.G_u();
  out.G_du = h.G_du();
  return out;
}

std::vector<Residual> residuals(const Replay& r, const Observation& obs, double t_f) {
  std::vector<Residual> out;
  if (obs.R_s_tf) {
    out.push_back({"R_s(t_f)", format_number("%.3f", *obs.R_s_tf), format_number("%.3f", r.R_s_tf),
                   (r.R_s_tf - *obs.R_s_tf) / *obs.R_s_tf});
  }
  for (std::size_t i = 0; i < obs.t_m.size() && i < r.t_m.size(); ++i) {
    const ObservedMaintenance& o = obs.t_m[i];
    if (!o.observed) continue;
    const double got = r.t_m[i] < 0.0 ? t_f : r.t_m[i];
    Residual res;
    res.quantity = "t_m r" + std::to_string(i + 1);
    res.observed = o.time ? format_number("%.0f", *o.time) : "-";
    res.got = r.t_m[i] < 0.0 ? "-" : format_number("%.0f", r.t_m[i]);
    if (o.time) {
      // An observed t_m of 0 (a rotor starting at or below R_th) is matched absolutely, in units of t_f.
      res.relative = (got - *o.time) / (*o.time > 0.0 ? *o.time : t_f);
    } else {
      res.relative = got < t_f ? (got - t_f) / t_f : 0.0;
    }
    out.push_back(res);
  }
  return out;
}

double cost(const std::vector<Residual>& rs) {
  double c = 0.0;
  for (const Residual& r : rs) c += r.relative * r.relative;
  return c;
}

const char* to_string(FreeConstant k) {
  switch (k) {
    case FreeConstant::c: return "c";
    case FreeConstant::beta: return "beta";
    case FreeConstant::gamma: return "gamma";
    case FreeConstant::tau_u: return "tau_u";
    case FreeConstant::tau_du: return "tau_du";
  }
  return "?";
}

std::vector<FreeConstant> default_free_constants(LoadReading reading) {
  if (reading == LoadReading::TimeConstant) return {FreeConstant::tau_u, FreeConstant::tau_du};
  return {FreeConstant::c};
}

std::vector<FreeConstant> parse_free_constants(const std::string& list, LoadReading reading) {
  std::vector<FreeConstant> out;
  std::stringstream in(list);
  for (std::string name; std::getline(in, name, ',');) {
    name = trim(name);
    FreeConstant k;
    if (name == "c") {
      k = FreeConstant::c;
    } else if (name == "beta") {
      k = FreeConstant::beta;
    } else if (name == "gamma") {
      k = FreeConstant::gamma;
    } else if (name == "tau_u") {
      k = FreeConstant::tau_u;
    } else if (name == "tau_du") {
      k = FreeConstant::tau_du;
    } else {
      throw std::invalid_argument("unknown constant '" + name + "' (known: c, beta, gamma, tau_u, tau_du)");
    }
    const bool time_constant = reading == LoadReading::TimeConstant;
    if (!time_constant && (k == FreeConstant::tau_u || k == FreeConstant::tau_du)) {
      throw std::invalid_argument(name + " is not used by reading " + std::string(reliability::to_string(reading)));
    }
    if (time_constant && k == FreeConstant::c) {
      throw std::invalid_argument("c is not free under reading time_constant (only c tau_du matters: fit tau_du)");
    }
    if (std::find(out.begin(), out.end(), k) != out.end()) throw std::invalid_argument("'" + name + "' is repeated");
    out.push_back(k);
  }
  if (out.empty()) throw std::invalid_argument("names no constant");
  return out;
}

double get(const ReliabilityParameters& p, FreeConstant k) {
  switch (k) {
    case FreeConstant::c: return p.udot_ref_per_umax;
    case FreeConstant::beta: return p.beta;
    case FreeConstant::gamma: return p.gamma;
    case FreeConstant::tau_u: return p.tau_u;
    case FreeConstant::tau_du: return p.tau_du;
  }
  return 0.0;
}

void set(ReliabilityParameters& p, FreeConstant k, double v) {
  switch (k) {
    case FreeConstant::c: p.udot_ref_per_umax = v; break;
    case FreeConstant::beta: p.beta = v; break;
    case FreeConstant::gamma: p.gamma = v; break;
    case FreeConstant::tau_u: p.tau_u = v; break;
    case FreeConstant::tau_du: p.tau_du = v; break;
  }
}

double total_cost(const CompiledAirframe& ca, const std::vector<CalibrationPoint>& points,
                  const ReliabilityParameters& p) {
  double c = 0.0;
  for (const CalibrationPoint& pt : points) c += cost(residuals(replay(ca, pt.flight, p), pt.observation, pt.flight.t_f));
  return c;
}

FitResult fit(const CompiledAirframe& ca, const std::vector<CalibrationPoint>& points, const ReliabilityParameters& start,
              const std::vector<FreeConstant>& free, const std::function<void(const std::string&)>& progress) {
  if (free.empty()) throw std::invalid_argument("fit: no constant to fit");
  if (points.empty()) throw std::invalid_argument("fit: no observation to fit");
  const auto say = [&](const std::string& s) {
    if (progress) progress(s);
  };
  const std::size_t d = free.size();
  const auto params_at = [&](const std::vector<double>& x) {
    ReliabilityParameters p = start;
    for (std::size_t j = 0; j < d; ++j) set(p, free[j], std::pow(10.0, x[j]));
    return p;
  };
  const auto f = [&](const std::vector<double>& x) { return total_cost(ca, points, params_at(x)); };

  // Grid: at most about 1600 points in all, at most 141 per constant.
  const int per_dim = std::clamp(static_cast<int>(std::floor(std::pow(1600.0, 1.0 / static_cast<double>(d)) + 1e-9)), 3, 141);
  std::size_t total = 1;
  for (std::size_t j = 0; j < d; ++j) total *= static_cast<std::size_t>(per_dim);
  say("grid: " + std::to_string(total) + " points (" + std::to_string(per_dim) + " per constant)");
  std::vector<std::pair<double, std::vector<double>>> grid;
  grid.reserve(total);
  std::vector<int> idx(d, 0);
  std::vector<double> lower(d), upper(d);
  double spacing = 1e300;
  for (std::size_t j = 0; j < d; ++j) {
    std::tie(lower[j], upper[j]) = log10_range(free[j]);
    spacing = std::min(spacing, (upper[j] - lower[j]) / (per_dim - 1));
  }
  for (std::size_t k = 0; k < total; ++k) {
    std::vector<double> x(d);
    for (std::size_t j = 0; j < d; ++j) {
      const auto [lo, hi] = log10_range(free[j]);
      x[j] = lo + (hi - lo) * idx[j] / (per_dim - 1);
    }
    grid.emplace_back(f(x), x);
    for (std::size_t j = 0; j < d && ++idx[j] == per_dim; ++j) idx[j] = 0;
    if ((k + 1) % 500 == 0 || k + 1 == total) say("grid: " + std::to_string(k + 1) + "/" + std::to_string(total));
  }
  std::sort(grid.begin(), grid.end(), [](const auto& a, const auto& b) { return a.first < b.first; });

  FitResult best;
  best.cost = 1e300;
  int evaluations = static_cast<int>(total);
  const std::size_t starts = std::min<std::size_t>(3, grid.size());
  for (std::size_t s = 0; s < starts; ++s) {
    std::vector<double> x = grid[s].second;
    const double c = pattern_search(f, x, grid[s].first, spacing / 2.0, lower, upper, evaluations);
    say("pattern search " + std::to_string(s + 1) + "/" + std::to_string(starts) + ": cost " + format_number("%.6g", c));
    if (c < best.cost) {
      best.cost = c;
      best.parameters = params_at(x);
      best.at_bound.clear();
      for (std::size_t j = 0; j < d; ++j) {
        if (x[j] == lower[j] || x[j] == upper[j]) best.at_bound.push_back(free[j]);
      }
    }
  }
  best.evaluations = evaluations;
  return best;
}

std::string calibration_report(const Replay& r, const Observation& obs, double t_f) {
  std::ostringstream o;
  const std::vector<Residual> rs = residuals(r, obs, t_f);
  o << "| quantity | observed (" << obs.source << ") | hamr | relative residual |\n|---|---|---|---|\n";
  for (const Residual& x : rs) {
    o << "| " << x.quantity << " | " << x.observed << " | " << x.got << " | " << format_number("%+.1f%%", 100.0 * x.relative)
      << " |\n";
  }
  o << "\ncost (sum of squared relative residuals) = " << format_number("%.4g", cost(rs)) << "\n\n";
  o << "| rotor | t_m | Lambda(t_f) | baseline | load beta G_u | rate gamma G_du | G_u(t_f) | G_du(t_f) | max G_du |\n"
       "|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < r.terms.size(); ++i) {
    const auto& t = r.terms[i];
    const double L = t.total();
    const auto share = [&](double v) { return L > 0.0 ? format_number("%.1f%%", 100.0 * v / L) : std::string("-"); };
    o << "| " << i + 1 << " | " << (r.t_m[i] < 0.0 ? std::string("-") : format_number("%.0f", r.t_m[i])) << " | "
      << format_number("%.4f", L) << " | " << share(t.baseline) << " | " << share(t.load) << " | " << share(t.rate)
      << " | " << format_number("%.3f", r.G_u(static_cast<Eigen::Index>(i))) << " | "
      << format_number("%.3f", r.G_du(static_cast<Eigen::Index>(i))) << " | "
      << format_number("%.3f", r.max_G_du(static_cast<Eigen::Index>(i))) << " |\n";
  }
  if (!r.terms_before_fault.empty()) {
    o << "\nShares of Lambda before the fault (0 .. " << format_number("%g", r.fault_time)
      << " s) and of its growth after it (to t_f):\n\n"
         "| rotor | Lambda before | baseline | load | rate | Lambda after | baseline | load | rate |\n"
         "|---|---|---|---|---|---|---|---|---|\n";
    for (std::size_t i = 0; i < r.terms.size() && i < r.terms_before_fault.size(); ++i) {
      const auto& b = r.terms_before_fault[i];
      const reliability::FailureIntegralTerms a{r.terms[i].baseline - b.baseline, r.terms[i].load - b.load,
                                                r.terms[i].rate - b.rate};
      const auto shares = [&](const reliability::FailureIntegralTerms& t) {
        const double L = t.total();
        const auto share = [&](double v) { return L > 0.0 ? format_number("%.1f%%", 100.0 * v / L) : std::string("-"); };
        return format_number("%.4f", L) + " | " + share(t.baseline) + " | " + share(t.load) + " | " + share(t.rate);
      };
      o << "| " << i + 1 << " | " << shares(b) << " | " << shares(a) << " |\n";
    }
  }
  return o.str();
}

}  // namespace hamr::mission
