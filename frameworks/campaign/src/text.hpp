#pragma once
// Number and set formatting shared by the plan and the results (private).

#include <charconv>
#include <optional>
#include <string>
#include <system_error>

#include "hamr/core/rotor_set.hpp"

namespace hamr::campaign::detail {

/// Shortest text that reads back to exactly d (std::to_chars), e.g. "120", "0.842".
inline std::string number(double d) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, d);
  return std::string(buf, r.ptr);
}

/// Parses the whole of s as a double (std::from_chars); nullopt otherwise.
inline std::optional<double> parse_number(const std::string& s) {
  double d = 0.0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), d);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size() || s.empty()) return std::nullopt;
  return d;
}

/// "1+2" (1-based rotor numbers, ascending, joined by '+'); "" for the empty set.
inline std::string rotor_list(RotorSet s) {
  std::string out;
  for (int r : numbers(s)) {
    if (!out.empty()) out += '+';
    out += std::to_string(r);
  }
  return out;
}

}  // namespace hamr::campaign::detail
