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

}  // namespace

Eigen::Index NominalFlight::fault_step() const {
  Eigen::Index first = -1;
  for (const Eigen::Index k : faulty_from) {
    if (k >= 0 && (first < 0 || k < first)) first = k;
  }
  return first;
}

namespace {

bool same_faults(const std::vector<FaultConfig>& a, const std::vector<FaultConfig>& b) {
  return a.size() == b.size() &&
         std::equal(a.begin(), a.end(), b.begin(), [](const FaultConfig& x, const FaultConfig& y) {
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
      throw InputError(obs.source, "scenario",
                       "the mission " + m.file + " has no scenario named " + quote(obs.scenario));
    }
    throw InputError(m.file, "scenarios",
                     "no scenario " + faults_text(obs.faults) + " to compare " + obs.source + " with");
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
      throw InputError(
          obs.source, "case",
          "the scenario " + quote(scenario->name) + " of " + m.file + " has no case named " + quote(obs.case_name));
    }
    throw InputError(m.file, "scenarios." + scenario->name + ".cases", "has no case with policy Nominal");
  }
  if (c->policy != allocation::Policy::Nominal) {
    throw InputError(m.file, "cases." + c->name,
                     std::string("has policy ") + to_string(c->policy) +
                         "; only a Nominal case flies independently of the reliabilities");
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
  const reliability::ComponentReliability h =
      replay_state(f, p, ca.airframe.u_max(), &out.max_G_du, &out.terms_before_fault);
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

}  // namespace hamr::mission
