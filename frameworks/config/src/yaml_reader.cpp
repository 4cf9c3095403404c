#include "hamr/config/yaml_reader.hpp"

#include <yaml-cpp/eventhandler.h>

#include <map>
#include <sstream>

namespace hamr::config {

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

/// The text of a plain scalar, or the reason the node is not one.
std::optional<std::string> plain_scalar(const YAML::Node& v, std::string& why) {
  if (!v.IsScalar()) {
    why = v.IsSequence() ? "a list" : v.IsMap() ? "a map" : "nothing";
    return std::nullopt;
  }
  if (v.Tag() != "?") {
    why = v.Tag() == "!" ? "the quoted string " + quote(v.Scalar()) : "a value tagged " + quote(v.Tag());
    return std::nullopt;
  }
  return v.Scalar();
}

}  // namespace

double YamlMap::number_of(const std::string& key, const YAML::Node& v, const Bounds& b) const {
  std::string why;
  const auto text = plain_scalar(v, why);
  if (!text) fail(key, "must be a number, got " + why);
  const RealLiteral r = parse_real(*text);
  if (!r.ok()) fail(key, literal_problem(*text, r.fault));
  if (!b.contains(r.value)) fail(key, b.violation(r.value));
  return r.value;
}

long long YamlMap::whole_of(const std::string& key, const YAML::Node& v, long long lo, long long hi) const {
  std::string why;
  const auto text = plain_scalar(v, why);
  if (!text) fail(key, "must be a whole number, got " + why);
  const WholeLiteral w = parse_whole(*text);
  if (!w.ok()) fail(key, literal_problem(*text, w.fault));
  if (w.value < lo || w.value > hi) {
    fail(key, "must lie in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + std::to_string(w.value));
  }
  return w.value;
}

double YamlMap::number(const std::string& key, const Bounds& b) const {
  YAML::Node v = get(key);
  if (!v) fail(key, "is missing");
  return number_of(key, v, b);
}
double YamlMap::number(const std::string& key, const Bounds& b, double fallback) const {
  return has(key) ? number(key, b) : (read_.insert(key), fallback);
}
double YamlMap::number(const std::string& key, double fallback) const {
  return number(key, limits::kAnyNumber, fallback);
}
double YamlMap::positive(const std::string& key) const { return number(key, limits::kPositive); }
double YamlMap::positive(const std::string& key, double fallback) const {
  return number(key, limits::kPositive, fallback);
}
long long YamlMap::whole(const std::string& key, long long lo, long long hi) const {
  YAML::Node v = get(key);
  if (!v) fail(key, "is missing");
  return whole_of(key, v, lo, hi);
}
long long YamlMap::whole(const std::string& key, long long lo, long long hi, long long fallback) const {
  return has(key) ? whole(key, lo, hi) : (read_.insert(key), fallback);
}
int YamlMap::integer(const std::string& key) const {
  return static_cast<int>(whole(key, -limits::kMaxWhole, limits::kMaxWhole));
}
bool YamlMap::boolean(const std::string& key, bool fallback) const {
  YAML::Node v = get(key);
  if (!v) return fallback;
  std::string why;
  const auto text = plain_scalar(v, why);
  if (text && *text == "true") return true;
  if (text && *text == "false") return false;
  fail(key, "must be true or false, got " + (text ? quote(*text) : why));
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
std::vector<double> YamlMap::numbers(const std::string& key, const Bounds& b) const {
  YAML::Node v = get(key);
  if (!v) fail(key, "is missing");
  if (!v.IsSequence()) fail(key, "must be a list of numbers");
  std::vector<double> out;
  out.reserve(v.size());
  for (std::size_t k = 0; k < v.size(); ++k) out.push_back(number_of(key + "[" + std::to_string(k) + "]", v[k], b));
  return out;
}
std::vector<double> YamlMap::numbers(const std::string& key, const Bounds& b,
                                     const std::vector<double>& fallback) const {
  return has(key) ? numbers(key, b) : (read_.insert(key), fallback);
}
std::vector<double> YamlMap::numbers(const std::string& key, const std::vector<double>& fallback) const {
  return numbers(key, limits::kAnyNumber, fallback);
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

namespace {

std::string line_of(const YAML::Mark& m) { return std::to_string(m.line + 1); }

/// The structural rules of yaml_reader.hpp, checked on the parser's event
/// stream (linear in the file: aliases are events, never expanded): one
/// document, no aliases, every key a plain scalar of at most kMaxKeyLength
/// characters given once per map, nesting at most kMaxYamlDepth.
class StructureCheck final : public YAML::EventHandler {
 public:
  explicit StructureCheck(const std::string& file) : file_(file) {}

  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++documents_ > 1) throw InputError(file_, "line " + line_of(mark), "a second YAML document: give one");
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { node(mark, nullptr); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override {
    throw InputError(file_, where_next(mark), "aliases (*name) are not supported: write the value out");
  }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t, const std::string& value) override {
    node(mark, &value);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    open(mark, false);
  }
  void OnSequenceEnd() override { levels_.pop_back(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    open(mark, true);
  }
  void OnMapEnd() override { levels_.pop_back(); }

 private:
  struct Level {
    bool map = false;
    std::string path;                  ///< key path of this map or list ("" at the top)
    bool at_key = true;                ///< (maps) the next node is a key
    std::string key;                   ///< (maps) the key of the value that follows
    std::size_t index = 0;             ///< (lists) index of the next item
    std::map<std::string, int> lines;  ///< (maps) key -> line
  };

  /// Key path of the node that comes next.
  std::string path_next() const {
    if (levels_.empty()) return "";
    const Level& l = levels_.back();
    if (l.map) return l.path.empty() ? l.key : l.path + "." + l.key;
    return l.path + "[" + std::to_string(l.index) + "]";
  }
  std::string where_next(const YAML::Mark& mark) const {
    const std::string p = levels_.empty() || (levels_.back().map && levels_.back().at_key) ? "" : path_next();
    return p.empty() ? "line " + line_of(mark) : p;
  }

  /// A key of a map, or a value (then the map's next node is a key again).
  bool key(const YAML::Mark& mark, const std::string* scalar) {
    if (levels_.empty() || !levels_.back().map || !levels_.back().at_key) return false;
    Level& l = levels_.back();
    if (scalar == nullptr)
      throw InputError(file_, l.path.empty() ? "line " + line_of(mark) : l.path,
                       "a key on line " + line_of(mark) + " is not a plain name");
    if (scalar->size() > limits::kMaxKeyLength) {
      throw InputError(file_, l.path.empty() ? "line " + line_of(mark) : l.path,
                       "the key " + quote(*scalar) + " on line " + line_of(mark) + " is longer than " +
                           std::to_string(limits::kMaxKeyLength) + " characters");
    }
    const auto [it, fresh] = l.lines.emplace(*scalar, mark.line + 1);
    if (!fresh) {
      throw InputError(file_, l.path.empty() ? *scalar : l.path + "." + *scalar,
                       "is given twice, on lines " + std::to_string(it->second) + " and " + line_of(mark) +
                           " (each key may appear once)");
    }
    l.key = *scalar;
    l.at_key = false;
    return true;
  }
  void value_done() {
    if (levels_.empty()) return;
    Level& l = levels_.back();
    if (l.map) {
      l.at_key = true;
    } else {
      ++l.index;
    }
  }
  void node(const YAML::Mark& mark, const std::string* scalar) {
    if (key(mark, scalar)) return;
    value_done();
  }
  void open(const YAML::Mark& mark, bool map) {
    if (!levels_.empty() && levels_.back().map && levels_.back().at_key) key(mark, nullptr);  // a map or list as key
    if (levels_.size() >= limits::kMaxYamlDepth) {
      throw InputError(file_, path_next().empty() ? "line " + line_of(mark) : path_next(),
                       "nests maps and lists deeper than " + std::to_string(limits::kMaxYamlDepth) + " levels");
    }
    Level l;
    l.map = map;
    l.path = path_next();
    value_done();  // the parent's item is this map or list
    levels_.push_back(std::move(l));
  }

  const std::string& file_;
  std::vector<Level> levels_;
  int documents_ = 0;
};

}  // namespace

YAML::Node load_yaml_text(const std::string& text, const std::string& path) {
  try {
    {
      std::istringstream in(text);
      YAML::Parser parser(in);
      StructureCheck check(path);
      while (parser.HandleNextDocument(check)) {
      }
    }
    YAML::Node root = YAML::Load(text);
    if (!root.IsMap()) throw InputError(path, "document", "must be a YAML map of keys");
    return root;
  } catch (const YAML::ParserException& e) {
    throw InputError(path, "line " + std::to_string(e.mark.line + 1) + ", column " + std::to_string(e.mark.column + 1),
                     "YAML syntax error: " + e.msg);
  } catch (const YAML::Exception& e) {
    throw InputError(path, "document", std::string("cannot be read as YAML: ") + e.what());
  }
}

YAML::Node load_yaml_file(const std::string& path) {
  return load_yaml_text(read_input_file(path, limits::kYamlFile), path);
}

}  // namespace hamr::config
