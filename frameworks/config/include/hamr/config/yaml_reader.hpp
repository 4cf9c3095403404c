#pragma once
/// @file yaml_reader.hpp
/// Strict reading of YAML input files (mission files, campaign files): every
/// key must be known and given once, every value of the right type and within
/// its range; errors are hamr::InputError naming the file, the key path (e.g.
/// "scenarios.faulty.faults[0].rotor") and the problem. The reader of every
/// hamr input file in YAML (mission, campaign, calibration observations);
/// not meant as a general YAML API.
///
/// The rules, for every key of every file (also keys added later):
///  - the file is read by hamr::read_input_file (regular files only, at most
///    limits::kYamlFile.max_bytes) and holds one YAML document whose top level
///    is a map;
///  - a key appears once per map (yaml-cpp itself would keep the first of
///    two silently): a repeat names the key and both lines;
///  - aliases (*name, also merge keys <<: *name) are refused: the values are
///    written out, so the work of reading a file is linear in its size;
///  - keys are at most limits::kMaxKeyLength characters, maps and lists nest
///    at most limits::kMaxYamlDepth levels;
///  - a number is a plain (unquoted, untagged) scalar in the strict syntax of
///    hamr/core/number.hpp: `gravity: "9.81"` is a string, not a number; it
///    must lie within the key's Bounds (limits::kAnyNumber, kPositive, ...
///    when the key has no limit of its own), so that no later product
///    overflows; a whole number is written as digits;
///  - a boolean is a plain `true` or `false`.

#include <yaml-cpp/yaml.h>

#include <optional>
#include <set>
#include <string>
#include <vector>

#include "hamr/core/enum_names.hpp"
#include "hamr/core/error.hpp"
#include "hamr/core/input_limits.hpp"
#include "hamr/core/number.hpp"

namespace hamr::config {

class YamlMap {
 public:
  YamlMap(const YAML::Node& node, std::string file, std::string path);

  /// Required / optional numbers within b (limits::kAnyNumber by default).
  double number(const std::string& key, const Bounds& b = limits::kAnyNumber) const;
  double number(const std::string& key, const Bounds& b, double fallback) const;
  double number(const std::string& key, double fallback) const;
  /// Numbers within limits::kPositive.
  double positive(const std::string& key) const;
  double positive(const std::string& key, double fallback) const;
  /// Whole numbers in [lo, hi] (integer(): [-kMaxWhole, kMaxWhole]).
  long long whole(const std::string& key, long long lo, long long hi) const;
  long long whole(const std::string& key, long long lo, long long hi, long long fallback) const;
  int integer(const std::string& key) const;
  bool boolean(const std::string& key, bool fallback) const;
  std::string string(const std::string& key) const;
  std::string string(const std::string& key, const std::string& fallback) const;
  /// Lists of numbers, each within b.
  std::vector<double> numbers(const std::string& key, const Bounds& b = limits::kAnyNumber) const;
  std::vector<double> numbers(const std::string& key, const Bounds& b, const std::vector<double>& fallback) const;
  std::vector<double> numbers(const std::string& key, const std::vector<double>& fallback) const;
  std::vector<std::string> strings(const std::string& key) const;
  /// An enumeration by its table (hamr/core/enum_names.hpp): a plain
  /// scalar spelled as one of the table's names; any other text fails with
  /// "unknown NOUN 'TEXT' (known: ...)".
  template <class E, std::size_t N>
  E choice(const std::string& key, const EnumNames<E, N>& names) const {
    return choice_of(key, string(key), names);
  }
  template <class E, std::size_t N>
  E choice(const std::string& key, const EnumNames<E, N>& names, E fallback) const {
    return has(key) ? choice(key, names) : fallback;
  }

  /// A number or a whole number from a node the caller walks itself (an item
  /// of a nested list); `key` is the item's key path below this map.
  double number_of(const std::string& key, const YAML::Node& v, const Bounds& b) const;
  long long whole_of(const std::string& key, const YAML::Node& v, long long lo, long long hi) const;

  bool has(const std::string& key) const;
  /// A nested map (required).
  YamlMap map(const std::string& key) const;
  /// A list of maps (missing -> empty).
  std::vector<YamlMap> map_list(const std::string& key) const;
  /// The raw node of a key (marks it as read; a null node when missing), for
  /// values whose shape the caller checks itself (e.g. a map or a list).
  YAML::Node raw(const std::string& key) const { return get(key); }
  /// The keys of a nested map, in file order.
  std::vector<std::string> keys() const;

  /// Throws for every key that was not read: call after reading all fields.
  void reject_unknown() const;

  const std::string& file() const { return file_; }
  std::string where(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  const std::string& path() const { return path_; }
  [[noreturn]] void fail(const std::string& key, const std::string& problem) const;

 private:
  template <class E, std::size_t N>
  E choice_of(const std::string& key, const std::string& text, const EnumNames<E, N>& names) const {
    if (const std::optional<E> v = value_of(names, text)) return *v;
    fail(key, "unknown " + std::string(names.noun) + " " + quote(text) + " (known: " + known_names(names) + ")");
  }
  YAML::Node get(const std::string& key) const;  // marks the key as read
  YAML::Node node_;
  std::string file_, path_;
  mutable std::set<std::string> read_;
};

/// Loads a YAML file whose top level is a map, by the rules above;
/// InputError for unreadable files, syntax errors (with line and column),
/// repeated keys, aliases, over-long keys and too deep nesting.
YAML::Node load_yaml_file(const std::string& path);

/// The same for text already read (`path` names it in messages).
YAML::Node load_yaml_text(const std::string& text, const std::string& path);

}  // namespace hamr::config
