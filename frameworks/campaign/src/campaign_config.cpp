#include "hamr/campaign/campaign_config.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <stdexcept>

#include "hamr/core/error.hpp"
#include "hamr/mission/yaml_reader.hpp"

namespace hamr::campaign {
namespace {

using mission::detail::YamlMap;

std::string item(const std::string& key, std::size_t k) { return key + "[" + std::to_string(k) + "]"; }

std::string number_text(double d) {
  std::string s = std::to_string(d);
  s.erase(s.find_last_not_of('0') + 1);
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s;
}

/// A whole number from a raw YAML scalar (checked like YamlMap::integer).
int whole_number(const YamlMap& m, const std::string& key, const YAML::Node& v) {
  if (!v.IsScalar()) m.fail(key, "must be a whole number");
  double d = 0.0;
  try {
    d = v.as<double>();
  } catch (const YAML::Exception&) {
    m.fail(key, "must be a whole number, got '" + v.Scalar() + "'");
  }
  if (!std::isfinite(d) || std::floor(d) != d || std::abs(d) > 1e9) m.fail(key, "must be a whole number");
  return static_cast<int>(d);
}

/// A non-empty list of whole numbers, each >= lowest, without repeats.
std::vector<int> whole_numbers(const YamlMap& m, const std::string& key, int lowest, const std::string& what) {
  const std::vector<double> v = m.numbers(key);
  if (v.empty()) m.fail(key, "must not be empty");
  std::vector<int> out;
  for (std::size_t k = 0; k < v.size(); ++k) {
    if (std::floor(v[k]) != v[k] || std::abs(v[k]) > 1e9) m.fail(item(key, k), "must be a whole number");
    const int n = static_cast<int>(v[k]);
    if (n < lowest) m.fail(item(key, k), "must be " + what + " >= " + std::to_string(lowest));
    if (std::find(out.begin(), out.end(), n) != out.end()) m.fail(item(key, k), "repeats " + std::to_string(n));
    out.push_back(n);
  }
  return out;
}

/// A non-empty list of distinct numbers, each >= 0.
std::vector<double> nonnegative_numbers(const YamlMap& m, const std::string& key) {
  const std::vector<double> v = m.numbers(key);
  if (v.empty()) m.fail(key, "must not be empty");
  for (std::size_t k = 0; k < v.size(); ++k) {
    if (v[k] < 0.0) m.fail(item(key, k), "must be non-negative");
    if (std::find(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v[k]) != v.begin() + static_cast<std::ptrdiff_t>(k)) {
      m.fail(item(key, k), "repeats " + number_text(v[k]));
    }
  }
  return v;
}

/// An explicit list of rotor sets: [[1], [1, 2], ...], 1-based, each non-empty,
/// no rotor twice in a set, no set twice (as sets).
std::vector<std::vector<int>> rotor_sets(const YamlMap& m, const std::string& key, const YAML::Node& v) {
  if (!v.IsSequence()) m.fail(key, "must be a list of rotor sets, e.g. [[1], [1, 2]]");
  if (v.size() == 0) m.fail(key, "must list at least one rotor set");
  std::vector<std::vector<int>> out, sorted;
  for (std::size_t k = 0; k < v.size(); ++k) {
    const YAML::Node s = v[k];
    if (!s.IsSequence()) m.fail(item(key, k), "must be a list of rotor numbers, e.g. [1, 2]");
    if (s.size() == 0) m.fail(item(key, k), "must name at least one rotor");
    std::vector<int> set;
    for (std::size_t j = 0; j < s.size(); ++j) {
      const std::string kj = item(item(key, k), j);
      const int r = whole_number(m, kj, s[j]);
      if (r < 1) m.fail(kj, "must be a rotor number >= 1");
      if (std::find(set.begin(), set.end(), r) != set.end()) m.fail(kj, "repeats rotor " + std::to_string(r));
      set.push_back(r);
    }
    std::vector<int> key_set = set;
    std::sort(key_set.begin(), key_set.end());
    const auto dup = std::find(sorted.begin(), sorted.end(), key_set);
    if (dup != sorted.end()) {
      m.fail(item(key, k), "repeats the rotor set of " + m.where(item(key, static_cast<std::size_t>(dup - sorted.begin()))));
    }
    sorted.push_back(key_set);
    out.push_back(set);
  }
  return out;
}

}  // namespace

CampaignConfig load_campaign_config(const std::string& path) {
  CampaignConfig c;
  c.file = path;
  YamlMap root(mission::detail::load_yaml_file(path), path, "");

  const std::filesystem::path mission = root.string("mission");
  c.mission = mission.is_absolute()
                  ? mission.string()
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
        c.fault_set_sizes = whole_numbers(m, "sizes", 1, "a set size");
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

  c.fault_times = nonnegative_numbers(root, "fault_times");
  if (root.has("detection_delays")) c.detection_delays = nonnegative_numbers(root, "detection_delays");
  c.effectiveness = root.number("effectiveness", 0.0);
  if (c.effectiveness < 0.0 || c.effectiveness >= 1.0) root.fail("effectiveness", "must lie in [0, 1)");

  if (root.has("policies")) {
    c.policies = root.strings("policies");
    if (c.policies.empty()) root.fail("policies", "must not be empty");
    for (std::size_t k = 0; k < c.policies.size(); ++k) {
      if (std::find(c.policies.begin(), c.policies.begin() + static_cast<std::ptrdiff_t>(k), c.policies[k]) !=
          c.policies.begin() + static_cast<std::ptrdiff_t>(k)) {
        root.fail(item("policies", k), "repeats '" + c.policies[k] + "'");
      }
    }
  }

  if (root.has("random_initial_reliability")) {
    const YamlMap m = root.map("random_initial_reliability");
    RandomInitialReliability& r = c.random_initial_reliability;
    if (m.has("samples")) r.samples = m.integer("samples");
    if (r.samples < 0) m.fail("samples", "must be >= 0");
    if (m.has("seed")) {
      const int seed = m.integer("seed");
      if (seed < 0) m.fail("seed", "must be >= 0");
      r.seed = static_cast<std::uint64_t>(seed);
    }
    r.min = m.number("min", r.min);
    r.max = m.number("max", r.max);
    m.reject_unknown();
    if (r.min < 0.0 || r.min > 1.0) m.fail("min", "must lie in [0, 1]");
    if (r.max < 0.0 || r.max > 1.0) m.fail("max", "must lie in [0, 1]");
    if (r.min > r.max) m.fail("min", "must not exceed max");
  }
  if (root.has("sensors")) c.sensors = mission::detail::read_sensors(root, "sensors");
  if (root.has("plant")) c.plant = mission::detail::read_plant(root.map("plant"));
  if (root.has("fdd")) {
    std::optional<double> delay;
    c.fdd = mission::detail::read_fdd(root.map("fdd"), delay, false);
    if (delay) root.fail("fdd.detection_delay", "give the fixed delays as detection_delays");
  }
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
  const mission::FddConfig& fdd = c.fdd ? *c.fdd : m.fdd;
  if (fdd.type != "fixed_delay" && !c.detection_delays.empty()) {
    fail("detection_delays", "applies to the fdd type fixed_delay only; this campaign flies the " + fdd.type +
                                 " detector");
  }
  if (c.fdd && c.fdd->type == "residual") {
    try {
      estimation::validate(c.fdd->residual, m.controller.inner_sample);
    } catch (const std::invalid_argument& e) {
      fail("fdd", e.what());
    }
  }
  for (std::size_t k = 0; k < c.policies.size(); ++k) {
    const std::string& name = c.policies[k];
    if (std::none_of(m.cases.begin(), m.cases.end(), [&](const mission::CaseConfig& cc) { return cc.name == name; })) {
      std::string known;
      for (const auto& cc : m.cases) {
        if (!known.empty()) known += ", ";
        known += cc.name;
      }
      fail(item("policies", k), "no case named '" + name + "' in the cases of " + m.file + " (known: " + known + ")");
    }
  }
}

}  // namespace hamr::campaign
