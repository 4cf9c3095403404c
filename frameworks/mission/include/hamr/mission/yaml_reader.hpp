#pragma once
/// @file yaml_reader.hpp
/// Strict reading of YAML input files (mission files, campaign files): every
/// key must be known, every value of the right type and range; errors are
/// hamr::InputError naming the file, the key path (e.g.
/// "scenarios.faulty.faults[0].rotor") and the problem. Shared by hamr::mission
/// and hamr::campaign; not meant as a general YAML API (namespace detail).

#include <yaml-cpp/yaml.h>

#include <functional>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "hamr/core/error.hpp"

namespace hamr::mission::detail {

class YamlMap {
 public:
  YamlMap(const YAML::Node& node, std::string file, std::string path);

  /// Required / optional scalar fields. Numbers must be finite.
  double number(const std::string& key) const;
  double number(const std::string& key, double fallback) const;
  double positive(const std::string& key) const;
  double positive(const std::string& key, double fallback) const;
  bool boolean(const std::string& key, bool fallback) const;
  std::string string(const std::string& key) const;
  std::string string(const std::string& key, const std::string& fallback) const;
  int integer(const std::string& key) const;
  std::vector<double> numbers(const std::string& key) const;
  std::vector<double> numbers(const std::string& key, const std::vector<double>& fallback) const;
  std::vector<std::string> strings(const std::string& key) const;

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
  YAML::Node get(const std::string& key) const;  // marks the key as read
  YAML::Node node_;
  std::string file_, path_;
  mutable std::set<std::string> read_;
};

/// Loads a YAML file whose top level is a map; InputError for unreadable
/// files and syntax errors (with line and column).
YAML::Node load_yaml_file(const std::string& path);

}  // namespace hamr::mission::detail
