#include "hamr/autopilot/qgc_parameter_file.hpp"

#include <cfloat>
#include <cstdint>
#include <limits>
#include <vector>

#include "hamr/autopilot/px4_parameters.hpp"
#include "hamr/core/error.hpp"
#include "hamr/core/input_file.hpp"
#include "hamr/core/input_limits.hpp"
#include "hamr/core/number.hpp"

namespace hamr::autopilot {
namespace {

constexpr long long kMaxSystemId = 255;  ///< MAVLink system and component ids are uint8

bool valid_name(std::string_view name) {
  if (name.empty() || name.size() > kMaxParameterName) return false;
  for (char c : name) {
    const bool ok = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
    if (!ok) return false;
  }
  return true;
}

std::vector<std::string_view> split_tabs(std::string_view line) {
  std::vector<std::string_view> fields;
  for (std::size_t start = 0;;) {
    const std::size_t tab = line.find('\t', start);
    fields.push_back(line.substr(start, tab == std::string_view::npos ? std::string_view::npos : tab - start));
    if (tab == std::string_view::npos) return fields;
    start = tab + 1;
  }
}

}  // namespace

Px4ParameterSet parse_qgc_parameters(std::string_view text, const std::string& source,
                                     std::set<std::string>* integers) {
  Px4ParameterSet out;
  std::map<std::string, std::size_t> line_of;  // name -> line number
  long long vehicle = 0;
  std::size_t vehicle_line = 0;
  constexpr std::string_view kBom = "\xEF\xBB\xBF";  // a UTF-8 byte order mark, as some editors write
  std::size_t pos = text.substr(0, kBom.size()) == kBom ? kBom.size() : 0;
  for (std::size_t number = 1; pos < text.size(); ++number) {
    const std::size_t end = text.find('\n', pos);
    std::string_view line = text.substr(pos, end == std::string_view::npos ? std::string_view::npos : end - pos);
    pos = end == std::string_view::npos ? text.size() : end + 1;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.empty() || line.front() == '#') continue;

    const std::string where = "line " + std::to_string(number);
    const std::vector<std::string_view> f = split_tabs(line);
    if (f.size() != 5) {
      throw InputError(source, where,
                       "expected 5 fields separated by tabs (VEHICLE_ID COMPONENT_ID NAME VALUE TYPE), found " +
                           std::to_string(f.size()));
    }
    const long long v = read_whole(f[0], 1, kMaxSystemId, source, where + ": VEHICLE_ID");
    if (vehicle_line == 0) {
      vehicle = v;
      vehicle_line = number;
    } else if (v != vehicle) {
      throw InputError(source, where + ": VEHICLE_ID",
                       std::to_string(v) + " differs from line " + std::to_string(vehicle_line) + "'s " +
                           std::to_string(vehicle) + " (a parameter file holds the parameters of one vehicle)");
    }
    read_whole(f[1], 0, kMaxSystemId, source, where + ": COMPONENT_ID");
    if (!valid_name(f[2])) {
      throw InputError(source, where + ": NAME",
                       quote(f[2]) + " is not a parameter name (1 to " + std::to_string(kMaxParameterName) +
                           " characters A-Z a-z 0-9 _)");
    }
    const std::string name(f[2]);
    const std::string at = where + ": " + name;
    const long long type = read_whole(f[4], 0, std::numeric_limits<std::uint32_t>::max(), source, at + ": TYPE");
    double value = 0.0;
    if (type == kMavParamInt32) {
      value = static_cast<double>(read_whole(f[3], std::numeric_limits<std::int32_t>::min(),
                                             std::numeric_limits<std::int32_t>::max(), source, at));
    } else if (type == kMavParamReal32) {
      value = read_real(f[3], closed(-FLT_MAX, FLT_MAX), source, at);
    } else {
      throw InputError(source, at + ": TYPE",
                       std::to_string(type) + " is not a PX4 parameter type (6: INT32, 9: REAL32)");
    }
    if (const auto [it, fresh] = line_of.emplace(name, number); !fresh) {
      throw InputError(source, at, "repeated: the parameter is also on line " + std::to_string(it->second));
    }
    out.emplace(name, value);
    if (integers && type == kMavParamInt32) integers->insert(name);
  }
  if (out.empty()) {
    throw InputError(source, "file",
                     "holds no parameter line (VEHICLE_ID<TAB>COMPONENT_ID<TAB>NAME<TAB>VALUE<TAB>TYPE)");
  }
  return out;
}

Px4ParameterSet read_qgc_parameter_file(const std::string& path) {
  return parse_qgc_parameters(read_input_file(path, limits::kParameterFile), path);
}

}  // namespace hamr::autopilot
