#pragma once
// Number and set formatting shared by the plan and the results (private).

#include <optional>
#include <string>

#include "hamr/core/number.hpp"
#include "hamr/core/rotor_set.hpp"

namespace hamr::campaign::detail {

/// Shortest text that reads back to exactly d (hamr::number_text), e.g. "120", "0.842".
inline std::string number(double d) { return number_text(d); }

/// Parses the whole of s as a finite real in hamr's one number syntax
/// (hamr::parse_real, hamr/core/number.hpp); nullopt otherwise.
inline std::optional<double> parse_number(const std::string& s) {
  const RealLiteral r = parse_real(s);
  return r.ok() ? std::optional<double>(r.value) : std::nullopt;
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
