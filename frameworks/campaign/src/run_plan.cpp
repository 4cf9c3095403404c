#include "hamr/campaign/run_plan.hpp"

#include <algorithm>
#include <type_traits>

#include "hamr/core/error.hpp"
#include "text.hpp"

namespace hamr::campaign {

namespace {

/// The combinations sensors x plant x fdd (the fdd fastest), the mission's
/// setting where the campaign gives none.
std::vector<FlightSetting> flight_settings(const CampaignConfig& c, const mission::MissionConfig& m) {
  const auto or_mission = [](const auto& list, const auto& own) {
    return list.empty() ? std::vector<std::decay_t<decltype(own)>>{own} : list;
  };
  std::vector<FlightSetting> out;
  for (const auto& s : or_mission(c.sensors, m.sensors)) {
    for (const auto& p : or_mission(c.plant, m.plant)) {
      for (const auto& f : or_mission(c.fdd, m.fdd)) out.push_back({s, p, f});
    }
  }
  return out;
}

/// Appends the runs R0 samples x settings x cases of fault set f, fault time
/// t and delay d; seed(setting) is the sensor seed (unset without sensors).
template <class Seed>
void add_runs(RunPlan& p, std::size_t f, std::size_t t, std::size_t d, const Seed& seed) {
  for (std::size_t s = 0; s < p.initial_reliabilities.size(); ++s) {
    for (std::size_t g = 0; g < p.settings.size(); ++g) {
      const FlightSetting& fs = p.settings[g];
      const auto sensor_seed = fs.sensors.enabled ? std::optional<std::uint64_t>(seed(fs)) : std::nullopt;
      for (std::size_t k = 0; k < p.cases.size(); ++k) p.runs.push_back({p.runs.size(), f, t, d, s, g, k, sensor_seed});
    }
  }
}

/// Appends the fault-free runs (seeds x R0 samples x settings x cases) to
/// p.runs: the empty fault set (added to the tables unless listed), fault
/// time and delay index 0, run k's sensor seed f.first_seed + k.
void add_fault_free_runs(RunPlan& p, const FaultFreeRuns& f, const CompiledAirframe& ca) {
  p.fault_free = f;
  if (f.runs == 0) return;
  auto empty = std::find(p.fault_sets.begin(), p.fault_sets.end(), RotorSet{0});
  const std::size_t e = static_cast<std::size_t>(empty - p.fault_sets.begin());
  if (empty == p.fault_sets.end()) {
    p.fault_sets.push_back(0);
    p.predictions.push_back(predict(ca, 0, p.effectiveness));
  }
  for (int k = 0; k < f.runs; ++k) {
    add_runs(p, e, 0, 0, [&](const FlightSetting&) { return f.first_seed + static_cast<std::uint64_t>(k); });
  }
}

}  // namespace

RunPlan make_plan(const CampaignConfig& c, const mission::MissionConfig& m, const CompiledAirframe& ca) {
  RunPlan p;
  const int n = ca.rotor_count();
  p.rotor_count = n;
  p.effectiveness = c.effectiveness;
  p.fault_kind = c.fault_kind;

  // Count first: never enumerate an absurd campaign.
  check_plan_size(c, m, n);

  for (int s : c.fault_set_sizes) {
    const auto sub = subsets_of_size(n, s);
    p.fault_sets.insert(p.fault_sets.end(), sub.begin(), sub.end());
  }
  for (const auto& set : c.fault_sets) p.fault_sets.push_back(from_numbers(set, n));
  for (RotorSet s : p.fault_sets) p.predictions.push_back(predict(ca, s, c.effectiveness));

  p.fault_times = c.fault_times;
  p.detection_delays = c.detection_delays.empty() ? std::vector<double>{m.detection_delay} : c.detection_delays;
  const RandomInitialReliability& rr = c.random_initial_reliability;
  p.random_initial_reliability = rr.samples > 0;
  if (p.random_initial_reliability) {
    for (int k = 0; k < rr.samples; ++k) {
      p.initial_reliabilities.push_back(
          initial_reliability_sample(rr.seed, static_cast<std::uint64_t>(k), n, rr.min, rr.max));
    }
  } else {
    p.initial_reliabilities.push_back(m.initial_reliability);
  }
  p.settings = flight_settings(c, m);
  if (c.policies.empty()) {
    p.cases = m.cases;
  } else {
    for (const auto& name : c.policies) p.cases.push_back(m.case_named(name));
  }

  const std::size_t listed = p.listed_fault_sets = p.fault_sets.size();
  const std::size_t per_point = p.initial_reliabilities.size() * p.settings.size() * p.cases.size();
  p.runs.reserve(listed * p.fault_times.size() * p.detection_delays.size() * per_point +
                 static_cast<std::size_t>(c.fault_free.runs) * per_point);
  for (std::size_t f = 0; f < listed; ++f) {
    for (std::size_t t = 0; t < p.fault_times.size(); ++t) {
      for (std::size_t d = 0; d < p.detection_delays.size(); ++d) {
        add_runs(p, f, t, d, [&](const FlightSetting& g) { return g.sensors.seed; });
      }
    }
  }
  add_fault_free_runs(p, c.fault_free, ca);
  return p;
}

RunParameters run_parameters(const RunPlan& p, std::size_t index) {
  const PlannedRun& run = p.runs.at(index);
  const mission::CaseConfig& cc = p.cases[run.case_index];
  const FlightSetting& g = p.settings[run.setting];
  RunParameters r;
  r.index = run.index;
  r.fault_set = p.fault_sets[run.fault_set];
  r.fault_time = p.fault_times[run.fault_time];
  r.detection_delay = p.detection_delays[run.delay];
  r.effectiveness = p.effectiveness;
  r.case_name = cc.name;
  r.policy = cc.policy;
  r.algorithm2 = cc.algorithm2;
  r.sample = run.sample;
  r.setting = run.setting;
  r.sensors = g.sensors.enabled;
  r.motor_dynamics = g.plant.motor_dynamics;
  r.fdd = g.fdd.type;
  r.sensor_seed = run.sensor_seed;
  r.initial_reliability = p.initial_reliabilities[run.sample];
  r.prediction = p.predictions[run.fault_set];
  return r;
}

std::string canonical_text(const RunPlan& p) {
  using detail::number;
  std::string s = "hamr campaign plan v1\nrotors " + std::to_string(p.rotor_count) + "\neffectiveness " +
                  number(p.effectiveness) + "\n";
  // Motor faults (the default) add no line: the plans of earlier campaigns keep their text.
  if (p.fault_kind != sim::FaultKind::Motor) s += std::string("fault_kind ") + sim::to_string(p.fault_kind) + "\n";
  for (std::size_t f = 0; f < p.fault_sets.size(); ++f) {
    const Prediction& q = p.predictions[f];
    s += "fault_set " + std::to_string(f) + " " + detail::rotor_list(p.fault_sets[f]) + " predicted " +
         (q.controllable ? "1" : "0") + " " + number(q.acai) + " " + std::to_string(q.rank) + "\n";
  }
  for (double t : p.fault_times) s += "fault_time " + number(t) + "\n";
  for (double d : p.detection_delays) s += "detection_delay " + number(d) + "\n";
  s += std::string("random_initial_reliability ") + (p.random_initial_reliability ? "1" : "0") + "\n";
  for (const auto& R : p.initial_reliabilities) {
    s += "R0";
    for (double r : R) {
      s += ' ';
      s += number(r);
    }
    s += "\n";
  }
  for (const auto& c : p.cases) {
    s += "case " + c.name + " " + to_string(c.policy) + " " + (c.algorithm2 ? "1" : "0") + " " +
         (c.redefine_on_bounds ? "1" : "0");
    if (c.policy == allocation::Policy::Optimal) {  // the parameters of optimal_allocation.hpp
      s += " " + number(c.weight) + " " + number(c.authority) + " " + number(c.concentration);
    }
    // Named only when not the default, so that the plans of earlier campaigns keep their text.
    if (c.saturation != allocation::Desaturation::Paper) {
      s += " saturation " + std::string(name_of(allocation::kDesaturationNames, c.saturation));
    }
    if (c.inner) s += " inner " + std::string(name_of(mission::kInnerLoopNames, *c.inner));
    s += "\n";
  }
  for (std::size_t g = 0; g < p.settings.size(); ++g) {
    const FlightSetting& fs = p.settings[g];
    s += "setting " + std::to_string(g) + "\n" + settings_text(fs.sensors) + "\n" + settings_text(fs.plant) + "\n" +
         settings_text(fs.fdd) + "\n";
  }
  if (p.fault_free.runs > 0) {
    s += "fault_free " + std::to_string(p.fault_free.runs) + " " + std::to_string(p.fault_free.first_seed) + "\n";
  }
  for (const PlannedRun& r : p.runs) {
    s += "run " + std::to_string(r.index) + " " + std::to_string(r.fault_set) + " " + std::to_string(r.fault_time) +
         " " + std::to_string(r.delay) + " " + std::to_string(r.sample) + " " + std::to_string(r.setting) + " " +
         std::to_string(r.case_index) + " " + (r.sensor_seed ? std::to_string(*r.sensor_seed) : std::string("-")) +
         "\n";
  }
  return s;
}

}  // namespace hamr::campaign
