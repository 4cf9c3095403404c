#pragma once
/// @file text.hpp
/// Small text helpers every module shares, each written once: trimming and
/// the 64-bit FNV-1a hash (Fowler, Noll, Vo; offset basis 14695981039346656037,
/// prime 1099511628211) used for fingerprints, and printf-style numbers for
/// printed tables. Escaping and one-line messages
/// are in escape.hpp, numbers in number.hpp, names in names.hpp.

#include <cstdint>
#include <string>
#include <string_view>

namespace hamr {

/// `s` without the leading and trailing characters of `blanks`.
constexpr std::string_view trim(std::string_view s, std::string_view blanks = " \t\r\n") {
  const auto b = s.find_first_not_of(blanks);
  if (b == std::string_view::npos) return {};
  return s.substr(b, s.find_last_not_of(blanks) - b + 1);
}

inline constexpr std::uint64_t kFnv1a64Offset = 14695981039346656037ull;

/// FNV-1a of `bytes` continued from the hash `h` (kFnv1a64Offset to start).
constexpr std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t h = kFnv1a64Offset) {
  for (const char ch : bytes) {
    h ^= static_cast<unsigned char>(ch);
    h *= 1099511628211ull;
  }
  return h;
}

/// FNV-1a of the 8 bytes of `v`, least significant first, continued from `h`.
constexpr std::uint64_t fnv1a64(std::uint64_t v, std::uint64_t h) {
  for (int b = 0; b < 8; ++b, v >>= 8) h = (h ^ (v & 0xffu)) * 1099511628211ull;
  return h;
}

/// fnv1a64(text) as 16 lower-case hex digits.
std::string fnv1a64_hex(std::string_view text);

/// One number through a printf conversion (`fmt` holds exactly one, for a
/// double: "%.3f", "%g"), for tables meant to be read; the round-trip text
/// of a number is number_text (number.hpp).
std::string format_number(const char* fmt, double v);

}  // namespace hamr
