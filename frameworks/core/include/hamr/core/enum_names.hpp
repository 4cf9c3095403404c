#pragma once
/// @file enum_names.hpp
/// The one spelling of an enumeration in files and reports: a table of
/// (value, name) pairs per enum, declared next to the enum, from which the
/// reader (name -> value, with the list of known names for the error), the
/// writers (value -> name: CSV, JSON, canonical text of fingerprints) and
/// the Python binding all take their text. A configuration value is
/// dispatched on the enum, never by comparing its text.
///
///   enum class Estimator { Kalman, Direct };
///   inline constexpr EnumNames<Estimator, 2> kEstimatorNames{"estimator",
///       {{{Estimator::Kalman, "kalman"}, {Estimator::Direct, "direct"}}}};
///   name_of(kEstimatorNames, Estimator::Direct)       // "direct"
///   value_of(kEstimatorNames, "kalman")               // Estimator::Kalman
///   known_names(kEstimatorNames)                      // "kalman, direct"

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace hamr {

template <class E, std::size_t N>
struct EnumNames {
  std::string_view noun;  ///< what the value is, in messages: "policy", "fdd type"
  std::array<std::pair<E, std::string_view>, N> entries;
};

/// The name of `v` ("?" for a value outside the table, which a table that
/// lists every enumerator never gives).
template <class E, std::size_t N>
constexpr std::string_view name_of(const EnumNames<E, N>& t, E v) {
  for (const auto& [value, name] : t.entries) {
    if (value == v) return name;
  }
  return "?";
}

/// The value named `name` (exact spelling), nullopt for any other text.
template <class E, std::size_t N>
constexpr std::optional<E> value_of(const EnumNames<E, N>& t, std::string_view name) {
  for (const auto& [value, n] : t.entries) {
    if (n == name) return value;
  }
  return std::nullopt;
}

/// The names in table order, ", "-separated (for "known: ..." in messages).
template <class E, std::size_t N>
std::string known_names(const EnumNames<E, N>& t) {
  std::string s;
  for (const auto& entry : t.entries) {
    if (!s.empty()) s += ", ";
    s += entry.second;
  }
  return s;
}

}  // namespace hamr
