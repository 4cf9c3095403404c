#include "hamr/core/names.hpp"

#include <cstdio>
#include <optional>

#include "hamr/core/error.hpp"
#include "hamr/core/number.hpp"
#include "utf8.hpp"

namespace hamr {
namespace {

/// "a line feed (U+000A)", "U+202E" for a refused code point.
std::string described(char32_t c) {
  char hex[16];
  std::snprintf(hex, sizeof hex, "U+%04X", static_cast<unsigned>(c));
  const char* what = nullptr;
  switch (c) {
    case 0x00: what = "a NUL byte"; break;
    case 0x09: what = "a tab"; break;
    case 0x0A: what = "a line feed"; break;
    case 0x0D: what = "a carriage return"; break;
    case 0x1B: what = "an escape character"; break;
    case 0x2028: what = "a line separator"; break;
    case 0x2029: what = "a paragraph separator"; break;
    default: what = c >= 0x061C ? "a bidirectional formatting character" : "a control character"; break;
  }
  return std::string(what) + " (" + hex + ")";
}

/// The problem of `name`, none when it follows the rule.
std::optional<std::string> name_problem(std::string_view name) {
  if (name.empty()) return "is an empty name";
  if (name.size() > kMaxNameLength) {
    return "the name " + quote(name) + " is longer than " + std::to_string(kMaxNameLength) + " bytes";
  }
  std::optional<std::string> problem;
  detail::walk_utf8(
      name,
      [&](std::string_view seq, std::size_t at) {
        const char32_t c = detail::utf8_code_point(seq);
        if (!problem && detail::control_code_point(c)) {
          problem = "the name " + quote(name) + " holds " + described(c) + " at byte " + std::to_string(at) +
                    ": a name is one line of printable text";
        }
      },
      [&](unsigned char b, std::size_t at) {
        if (problem) return;
        char hex[8];
        std::snprintf(hex, sizeof hex, "0x%02x", b);
        problem =
            "the name " + quote(name) + " is not valid UTF-8 (the byte " + hex + " at byte " + std::to_string(at) + ")";
      });
  return problem;
}

}  // namespace

void check_name(std::string_view name, const std::string& file, const std::string& element) {
  if (auto p = name_problem(name)) throw InputError(file, element, *p);
}

bool valid_name(std::string_view name) { return !name_problem(name).has_value(); }

}  // namespace hamr
