#include "hamr/campaign/campaign_config.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>

#include "hamr/campaign/results.hpp"
#include "hamr/campaign/run_plan.hpp"
#include "hamr/core/error.hpp"
#include "hamr/core/input_limits.hpp"
#include "hamr/core/names.hpp"
#include "hamr/core/number.hpp"
#include "hamr/config/yaml_reader.hpp"

namespace hamr::campaign {
namespace {

using config::YamlMap;
namespace lim = hamr::limits;

/// A fault time [s]: within the longest mission (checked against this
/// mission's t_f by validate_for()).
constexpr Bounds kFaultTime = closed(0.0, lim::kDuration.hi, "s");
constexpr Bounds kEffectiveness{0.0, 1.0, false, true, ""};  // [0, 1)
constexpr Bounds kUnitInterval = closed(0.0, 1.0);

std::string item(const std::string& key, std::size_t k) { return key + "[" + std::to_string(k) + "]"; }

/// A non-empty list of whole numbers in [lowest, kMaxRotors], without repeats.
std::vector<int> whole_numbers(const YamlMap& m, const std::string& key, int lowest) {
  const YAML::Node v = m.raw(key);
  if (!v.IsSequence()) m.fail(key, "must be a list of whole numbers");
  if (v.size() == 0) m.fail(key, "must not be empty");
  std::vector<int> out;
  std::set<int> seen;
  for (std::size_t k = 0; k < v.size(); ++k) {
    const int n = static_cast<int>(m.whole_of(item(key, k), v[k], lowest, kMaxRotors));
    if (!seen.insert(n).second) m.fail(item(key, k), "repeats " + std::to_string(n));
    out.push_back(n);
  }
  return out;
}

/// A non-empty list of distinct numbers within b.
std::vector<double> distinct_numbers(const YamlMap& m, const std::string& key, const Bounds& b) {
  const std::vector<double> v = m.numbers(key, b);
  if (v.empty()) m.fail(key, "must not be empty");
  std::set<double> seen;
  for (std::size_t k = 0; k < v.size(); ++k) {
    if (!seen.insert(v[k]).second) m.fail(item(key, k), "repeats " + number_text(v[k]));
  }
  return v;
}

/// An explicit list of rotor sets: [[1], [1, 2], ...], 1-based, [] the empty
/// set (no fault), no rotor twice in a set, no set twice (as sets).
std::vector<std::vector<int>> rotor_sets(const YamlMap& m, const std::string& key, const YAML::Node& v) {
  if (!v.IsSequence()) m.fail(key, "must be a list of rotor sets, e.g. [[1], [1, 2]]");
  if (v.size() == 0) m.fail(key, "must list at least one rotor set");
  std::vector<std::vector<int>> out;
  std::map<std::vector<int>, std::size_t> first;  // sorted set -> its first index
  for (std::size_t k = 0; k < v.size(); ++k) {
    const YAML::Node s = v[k];
    if (!s.IsSequence()) m.fail(item(key, k), "must be a list of rotor numbers, e.g. [1, 2], or [] for no fault");
    if (s.size() > static_cast<std::size_t>(kMaxRotors)) {
      m.fail(item(key, k), "names " + std::to_string(s.size()) + " rotors, more than " + std::to_string(kMaxRotors));
    }
    std::vector<int> set;
    for (std::size_t j = 0; j < s.size(); ++j) {
      const std::string kj = item(item(key, k), j);
      const int r = static_cast<int>(m.whole_of(kj, s[j], 1, kMaxRotors));
      if (std::find(set.begin(), set.end(), r) != set.end()) m.fail(kj, "repeats rotor " + std::to_string(r));
      set.push_back(r);
    }
    std::vector<int> sorted = set;
    std::sort(sorted.begin(), sorted.end());
    const auto [dup, fresh] = first.emplace(std::move(sorted), k);
    if (!fresh) m.fail(item(key, k), "repeats the rotor set of " + m.where(item(key, dup->second)));
    out.push_back(set);
  }
  return out;
}

/// `KEY: SETTING` or `KEY: [SETTING, ...]`, each SETTING read by
/// read(parent, key) (a list item as the key "KEY[k]" of a map of its own,
/// so that errors name it); no setting twice (settings_text()). Missing: empty.
template <class T, class Read>
std::vector<T> settings_list(const YamlMap& root, const std::string& key, const Read& read) {
  if (!root.has(key)) return {};
  const YAML::Node v = root.raw(key);
  if (!v.IsSequence()) return {read(root, key)};
  if (v.size() == 0) root.fail(key, "must not be an empty list of settings");
  std::vector<T> out;
  std::map<std::string, std::size_t> first;  // settings_text -> index
  for (std::size_t k = 0; k < v.size(); ++k) {
    YAML::Node one(YAML::NodeType::Map);
    one[item(key, k)] = v[k];
    out.push_back(read(YamlMap(one, root.file(), ""), item(key, k)));
    const auto [dup, fresh] = first.emplace(settings_text(out.back()), k);
    if (!fresh) root.fail(item(key, k), "repeats the setting of " + item(key, dup->second));
  }
  return out;
}

/// `fault_free: {runs: N, first_seed: S}`: N in [1, kMaxFaultFreeRuns], the
/// seeds S .. S + N - 1 within the sensor seeds' range [0, kMaxWhole].
FaultFreeRuns fault_free_runs(const YamlMap& root) {
  const YamlMap m = root.map("fault_free");
  FaultFreeRuns f;
  f.runs = static_cast<int>(m.whole("runs", 1, lim::kMaxFaultFreeRuns));
  f.first_seed =
      static_cast<std::uint64_t>(m.whole("first_seed", 0, lim::kMaxWhole, static_cast<long long>(f.first_seed)));
  m.reject_unknown();
  const std::uint64_t last = f.first_seed + static_cast<std::uint64_t>(f.runs) - 1;
  if (last > static_cast<std::uint64_t>(lim::kMaxWhole)) {
    m.fail("first_seed", "the seeds " + std::to_string(f.first_seed) + " .. " + std::to_string(last) +
                             " of the fault-free runs must not exceed " + std::to_string(lim::kMaxWhole) +
                             " (the range of sensors.seed)");
  }
  return f;
}

}  // namespace

CampaignConfig load_campaign_config(const std::string& path) {
  CampaignConfig c;
  c.file = path;
  YamlMap root(config::load_yaml_file(path), path, "");

  const std::filesystem::path mission = root.string("mission");
  c.mission = mission.is_absolute() ? mission.string()
                                    : (std::filesystem::path(path).parent_path() / mission).lexically_normal().string();

  if (root.has("fault_sets")) {
    const YAML::Node fs = root.raw("fault_sets");
    if (fs.IsSequence()) {
      c.fault_sets = rotor_sets(root, "fault_sets", fs);
      c.fault_sets_key = "fault_sets";
      c.fault_set_sizes.clear();
    } else if (fs.IsMap()) {
      const YamlMap m = root.map("fault_sets");
      if (m.has("sizes") && m.has("sets")) root.fail("fault_sets", "give either sizes or sets, not both");
      if (m.has("sizes")) {
        c.fault_set_sizes = whole_numbers(m, "sizes", 1);
        c.fault_sets_key = "fault_sets.sizes";
      } else if (m.has("sets")) {
        c.fault_sets = rotor_sets(m, "sets", m.raw("sets"));
        c.fault_sets_key = "fault_sets.sets";
        c.fault_set_sizes.clear();
      } else {
        root.fail("fault_sets", "must give sizes (e.g. {sizes: [1, 2]}) or sets (e.g. {sets: [[1], [1, 2]]})");
      }
      m.reject_unknown();
    } else {
      root.fail("fault_sets", "must be a map {sizes: [...]} or {sets: [...]}, or a list of rotor sets");
    }
  }

  c.fault_times = distinct_numbers(root, "fault_times", kFaultTime);
  if (root.has("detection_delays")) c.detection_delays = distinct_numbers(root, "detection_delays", lim::kDelay);
  c.effectiveness = root.number("effectiveness", kEffectiveness, 0.0);
  if (root.has("fault_kind")) {
    c.fault_kind = root.choice("fault_kind", sim::kFaultKindNames);
  }
  c.run_limit = static_cast<std::uint64_t>(
      root.whole("run_limit", 1, static_cast<long long>(lim::kMaxCampaignRuns), static_cast<long long>(c.run_limit)));

  if (root.has("policies")) {
    c.policies = root.strings("policies");
    if (c.policies.empty()) root.fail("policies", "must not be empty");
    std::set<std::string> seen;
    for (std::size_t k = 0; k < c.policies.size(); ++k) {
      check_name(c.policies[k], path, item("policies", k));  // case names: the one name rule (names.hpp)
      if (!seen.insert(c.policies[k]).second) root.fail(item("policies", k), "repeats " + quote(c.policies[k]));
    }
  }

  if (root.has("random_initial_reliability")) {
    const YamlMap m = root.map("random_initial_reliability");
    RandomInitialReliability& r = c.random_initial_reliability;
    r.samples = static_cast<int>(m.whole("samples", 0, static_cast<long long>(lim::kMaxCampaignRuns), r.samples));
    r.seed = static_cast<std::uint64_t>(m.whole("seed", 0, lim::kMaxWhole, static_cast<long long>(r.seed)));
    r.min = m.number("min", kUnitInterval, r.min);
    r.max = m.number("max", kUnitInterval, r.max);
    m.reject_unknown();
    if (r.min > r.max) m.fail("min", "must not exceed max");
  }
  if (root.has("fault_free")) c.fault_free = fault_free_runs(root);
  c.sensors = settings_list<mission::SensorsConfig>(
      root, "sensors", [](const YamlMap& parent, const std::string& key) { return config::read_sensors(parent, key); });
  c.plant = settings_list<mission::PlantConfig>(
      root, "plant", [](const YamlMap& parent, const std::string& key) { return config::read_plant(parent.map(key)); });
  c.fdd = settings_list<mission::FddConfig>(root, "fdd", [](const YamlMap& parent, const std::string& key) {
    std::optional<double> delay;
    mission::FddConfig f = config::read_fdd(parent.map(key), delay, false);
    if (delay) parent.fail(key + ".detection_delay", "give the fixed delays as detection_delays");
    return f;
  });
  root.reject_unknown();
  return c;
}

void validate_for(const CampaignConfig& c, const mission::MissionConfig& m, int rotor_count) {
  auto fail = [&](const std::string& key, const std::string& problem) { throw InputError(c.file, key, problem); };
  const double t_f = m.trajectory.duration;
  for (std::size_t k = 0; k < c.fault_times.size(); ++k) {
    if (c.fault_times[k] >= t_f) {
      fail(item("fault_times", k), "must lie inside the mission [0, " + number_text(t_f) + ") of " + m.file);
    }
  }
  for (std::size_t k = 0; k < c.fault_set_sizes.size(); ++k) {
    if (c.fault_set_sizes[k] > rotor_count) {
      fail(item("fault_sets.sizes", k), "must not exceed the rotor count " + std::to_string(rotor_count) +
                                            " of the airframe, got " + std::to_string(c.fault_set_sizes[k]));
    }
  }
  for (std::size_t k = 0; k < c.fault_sets.size(); ++k) {
    for (std::size_t j = 0; j < c.fault_sets[k].size(); ++j) {
      if (c.fault_sets[k][j] > rotor_count) {
        fail(item(item(c.fault_sets_key, k), j), "rotor " + std::to_string(c.fault_sets[k][j]) +
                                                     " does not exist (the airframe has " +
                                                     std::to_string(rotor_count) + " rotors)");
      }
    }
  }
  const std::vector<mission::FddConfig> fdds = c.fdd.empty() ? std::vector<mission::FddConfig>{m.fdd} : c.fdd;
  for (std::size_t k = 0; k < fdds.size(); ++k) {
    if (fdds[k].type != config::FddType::FixedDelay && !c.detection_delays.empty()) {
      fail("detection_delays", "applies to the fdd type fixed_delay only; this campaign flies the " +
                                   std::string(name_of(config::kFddTypeNames, fdds[k].type)) + " detector");
    }
  }
  for (std::size_t k = 0; k < c.fdd.size(); ++k) {
    try {
      config::validate_fdd(c.fdd[k], m.controller.inner_sample);
    } catch (const std::invalid_argument& e) {
      fail(c.fdd.size() > 1 ? item("fdd", k) : "fdd", e.what());
    }
  }
  for (std::size_t k = 0; k < c.sensors.size(); ++k) {
    config::check_estimator(c.sensors[k], m.controller.inner_sample, m.gravity, c.file,
                            c.sensors.size() > 1 ? item("sensors", k) : "sensors");
  }
  const std::vector<mission::SensorsConfig> sensors =
      c.sensors.empty() ? std::vector<mission::SensorsConfig>{m.sensors} : c.sensors;
  for (std::size_t k = 0; k < sensors.size(); ++k) {
    if (c.fault_free.runs > 1 && !sensors[k].enabled) {
      const std::string which = c.sensors.size() > 1 ? " (" + item("sensors", k) + " has none)" : "";
      fail("fault_free.runs", "more than one fault-free run needs sensors (sensors: {type: imu_gnss})" + which +
                                  ": without sensor noise every fault-free run is the same flight");
    }
  }
  std::set<std::string> cases;
  std::string known;
  for (const auto& cc : m.cases) {
    cases.insert(cc.name);
    if (cases.size() <= 12) known += (known.empty() ? "" : ", ") + cc.name;
  }
  if (cases.size() > 12) known += ", ...";
  for (std::size_t k = 0; k < c.policies.size(); ++k) {
    if (!cases.count(c.policies[k])) {
      fail(item("policies", k),
           "no case named " + quote(c.policies[k]) + " in the cases of " + m.file + " (known: " + known + ")");
    }
  }
  check_plan_size(c, m, rotor_count);
}

void check_plan_size(const CampaignConfig& c, const mission::MissionConfig& m, int rotor_count) {
  struct Factor {
    long double count;
    std::string key;                ///< the key that sets it
    const char* what;               ///< plural noun
    bool omitted_when_one = false;  ///< left out of the message when 1 (the settings lists)
  };
  long double sets = static_cast<long double>(c.fault_sets.size());
  for (int s : c.fault_set_sizes) sets += static_cast<long double>(binomial(rotor_count, s));
  const bool all_cases = c.policies.empty();
  const Factor samples{static_cast<long double>(std::max(1, c.random_initial_reliability.samples)),
                       "random_initial_reliability.samples", "R0 samples"};
  const Factor cases{static_cast<long double>(all_cases ? m.cases.size() : c.policies.size()), "policies", "cases"};
  const auto count = [](std::size_t n) { return static_cast<long double>(std::max<std::size_t>(n, 1)); };
  const Factor settings[] = {{count(c.sensors.size()), "sensors", "sensors settings", true},
                             {count(c.plant.size()), "plant", "plant settings", true},
                             {count(c.fdd.size()), "fdd", "fdd settings", true}};
  const Factor faulty[] = {
      {sets, c.fault_sets_key, "fault sets"},
      {static_cast<long double>(c.fault_times.size()), "fault_times", "fault times"},
      {static_cast<long double>(c.detection_delays.empty() ? 1 : c.detection_delays.size()), "detection_delays",
       "detection delays"},
      samples,
      settings[0],
      settings[1],
      settings[2],
      cases,
  };
  const Factor fault_free[] = {{static_cast<long double>(c.fault_free.runs), "fault_free.runs", "fault-free runs"},
                               samples,
                               settings[0],
                               settings[1],
                               settings[2],
                               cases};
  const Factor* largest = &faulty[0];
  // "a x b x c" and its product; the largest factor so far in `largest`.
  const auto product = [&](const auto& factors, std::string& text) {
    long double total = 1.0L;
    for (const Factor& f : factors) {
      total *= f.count;
      if (f.count > largest->count) largest = &f;
      if (f.count == 1.0L && f.omitted_when_one) continue;
      if (!text.empty()) text += " x ";
      text += approx_text(static_cast<double>(f.count)) + " " + f.what;
    }
    return total;
  };
  std::string text, free_text;
  long double total = product(faulty, text);
  if (c.fault_free.runs > 0) {
    total += product(fault_free, free_text);
    text += " + " + free_text;
  }
  const std::string& key = largest->key;
  if (total > static_cast<long double>(c.run_limit)) {
    const std::string why = text + " = " + approx_text(static_cast<double>(total)) + " runs, more than ";
    if (c.run_limit < limits::kMaxCampaignRuns) {
      throw InputError(c.file, key,
                       why + "run_limit " + std::to_string(c.run_limit) + " (set run_limit: N, at most " +
                           std::to_string(limits::kMaxCampaignRuns) + ", to fly a campaign this large)");
    }
    throw InputError(c.file, key, why + "the limit of " + std::to_string(limits::kMaxCampaignRuns) + " runs");
  }
  // Within run_limit (at most 1e7 runs): the memory the plan needs, before it is enumerated.
  const auto runs = static_cast<std::uint64_t>(total);
  const auto sample_count = static_cast<std::uint64_t>(samples.count);
  const std::uint64_t bytes = campaign_memory(runs, sample_count, rotor_count);
  if (bytes > limits::kMaxCampaignMemory) {
    const auto kilo = [](double v) {  // three significant digits
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.3g", v / 1e3);
      return std::string(buf);
    };
    const double per_run = static_cast<double>(campaign_memory(1, 0, rotor_count));
    const double per_sample = static_cast<double>(campaign_memory(0, 1, rotor_count));
    throw InputError(c.file, key,
                     text + " = " + approx_text(static_cast<double>(total)) + " runs need about " +
                         kilo(static_cast<double>(bytes) / 1e6) + " GB of memory (" + kilo(per_run) + " kB per run" +
                         (sample_count > 1 ? " and " + kilo(per_sample) + " kB per R0 sample" : "") + " for " +
                         std::to_string(rotor_count) +
                         " rotors: the plan, the records, the results and the summary are held in memory), more than "
                         "the limit of " +
                         std::to_string(limits::kMaxCampaignMemory >> 30) + " GiB; split the campaign");
  }
}

std::uint64_t campaign_memory(std::uint64_t runs, std::uint64_t samples, int rotor_count) {
  const auto n = static_cast<std::uint64_t>(std::max(rotor_count, 0));
  constexpr std::uint64_t kHeapBlock = 32;  // malloc's overhead and rounding per allocation
  // A results row: about 40 fields of at most 24 characters, 4 per rotor.
  const std::uint64_t row = 400 + 4 * 25 * n;
  const std::uint64_t record = sizeof(RunRecord) + 8 * n + 16 * n + 2 * kHeapBlock + row / 4;  // + strings
  const std::uint64_t per_run = sizeof(PlannedRun) + 64 +  // the plan, its text line
                                2 * record +               // flown (or read back) and merged
                                2 * (row + kHeapBlock) +   // results.csv's text, a partial file's text and lines
                                2048;                      // its entry of summary.json (parsed and dumped)
  const std::uint64_t per_sample = sizeof(std::vector<double>) + 8 * n + kHeapBlock + 25 * n + 8;
  const std::uint64_t cap = std::numeric_limits<std::uint64_t>::max() / 4;
  if (runs > cap / per_run || samples > cap / per_sample) return cap;
  return runs * per_run + samples * per_sample;
}

}  // namespace hamr::campaign
