#include "hamr/mission/yaml_reader.hpp"

#include <cmath>
#include <fstream>

namespace hamr::mission::detail {

YamlMap::YamlMap(const YAML::Node& node, std::string file, std::string path)
    : node_(node), file_(std::move(file)), path_(std::move(path)) {
  if (!node_.IsMap()) throw InputError(file_, path_.empty() ? "document" : path_, "must be a map of keys");
}

void YamlMap::fail(const std::string& key, const std::string& problem) const {
  throw InputError(file_, where(key), problem);
}

bool YamlMap::has(const std::string& key) const { return static_cast<bool>(node_[key]); }

YAML::Node YamlMap::get(const std::string& key) const {
  read_.insert(key);
  return node_[key];
}

namespace {
double as_number(const YamlMap& m, const std::string& key, const YAML::Node& v) {
  if (!v.IsScalar()) m.fail(key, "must be a number");
  double d = 0.0;
  try {
    d = v.as<double>();
  } catch (const YAML::Exception&) {
    m.fail(key, "must be a number, got '" + v.Scalar() + "'");
  }
  if (!std::isfinite(d)) m.fail(key, "must be finite, got '" + v.Scalar() + "'");
  return d;
}
}  // namespace

double YamlMap::number(const std::string& key) const {
  YAML::Node v = get(key);
  if (!v) fail(key, "is missing");
  return as_number(*this, key, v);
}
double YamlMap::number(const std::string& key, double fallback) const {
  return has(key) ? number(key) : (read_.insert(key), fallback);
}
double YamlMap::positive(const std::string& key) const {
  double d = number(key);
  if (!(d > 0.0)) fail(key, "must be positive, got " + std::to_string(d));
  return d;
}
double YamlMap::positive(const std::string& key, double fallback) const {
  return has(key) ? positive(key) : (read_.insert(key), fallback);
}
int YamlMap::integer(const std::string& key) const {
  double d = number(key);
  if (std::floor(d) != d || std::abs(d) > 1e9) fail(key, "must be a whole number");
  return static_cast<int>(d);
}
bool YamlMap::boolean(const std::string& key, bool fallback) const {
  YAML::Node v = get(key);
  if (!v) return fallback;
  try {
    if (v.IsScalar()) return v.as<bool>();
  } catch (const YAML::Exception&) {
  }
  fail(key, "must be true or false");
}
std::string YamlMap::string(const std::string& key) const {
  YAML::Node v = get(key);
  if (!v) fail(key, "is missing");
  if (!v.IsScalar()) fail(key, "must be a string");
  return v.Scalar();
}
std::string YamlMap::string(const std::string& key, const std::string& fallback) const {
  return has(key) ? string(key) : (read_.insert(key), fallback);
}
std::vector<double> YamlMap::numbers(const std::string& key) const {
  YAML::Node v = get(key);
  if (!v) fail(key, "is missing");
  if (!v.IsSequence()) fail(key, "must be a list of numbers");
  std::vector<double> out;
  for (std::size_t k = 0; k < v.size(); ++k) {
    out.push_back(as_number(*this, key + "[" + std::to_string(k) + "]", v[k]));
  }
  return out;
}
std::vector<double> YamlMap::numbers(const std::string& key, const std::vector<double>& fallback) const {
  return has(key) ? numbers(key) : (read_.insert(key), fallback);
}
std::vector<std::string> YamlMap::strings(const std::string& key) const {
  YAML::Node v = get(key);
  if (!v) fail(key, "is missing");
  if (!v.IsSequence()) fail(key, "must be a list of strings");
  std::vector<std::string> out;
  for (std::size_t k = 0; k < v.size(); ++k) {
    if (!v[k].IsScalar()) fail(key + "[" + std::to_string(k) + "]", "must be a string");
    out.push_back(v[k].Scalar());
  }
  return out;
}
YamlMap YamlMap::map(const std::string& key) const {
  YAML::Node v = get(key);
  if (!v) fail(key, "is missing");
  if (!v.IsMap()) fail(key, "must be a map of keys");
  return YamlMap(v, file_, where(key));
}
std::vector<YamlMap> YamlMap::map_list(const std::string& key) const {
  YAML::Node v = get(key);
  std::vector<YamlMap> out;
  if (!v || v.IsNull()) return out;
  if (!v.IsSequence()) fail(key, "must be a list");
  for (std::size_t k = 0; k < v.size(); ++k) {
    const std::string item = where(key) + "[" + std::to_string(k) + "]";
    if (!v[k].IsMap()) throw InputError(file_, item, "must be a map of keys");
    out.emplace_back(v[k], file_, item);
  }
  return out;
}
std::vector<std::string> YamlMap::keys() const {
  std::vector<std::string> out;
  for (const auto& kv : node_) out.push_back(kv.first.Scalar());
  return out;
}
void YamlMap::reject_unknown() const {
  for (const auto& kv : node_) {
    const std::string k = kv.first.Scalar();
    if (!read_.count(k)) fail(k, "unknown key");
  }
}

YAML::Node load_yaml_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "file", "cannot be opened");
  try {
    YAML::Node root = YAML::LoadFile(path);
    if (!root.IsMap()) throw InputError(path, "document", "must be a YAML map of keys");
    return root;
  } catch (const YAML::ParserException& e) {
    throw InputError(path, "line " + std::to_string(e.mark.line + 1) + ", column " + std::to_string(e.mark.column + 1),
                     "YAML syntax error: " + e.msg);
  } catch (const YAML::Exception& e) {
    throw InputError(path, "document", std::string("cannot be read as YAML: ") + e.what());
  }
}

}  // namespace hamr::mission::detail
