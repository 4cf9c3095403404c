#include "hamr/core/number.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <system_error>

#include "hamr/core/error.hpp"
#include "hamr/core/escape.hpp"

namespace hamr {
namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }

/// Length of the run of digits starting at i.
std::size_t digit_run(std::string_view s, std::size_t i) {
  std::size_t j = i;
  while (j < s.size() && is_digit(s[j])) ++j;
  return j - i;
}

/// True when s is a real literal of the grammar in number.hpp; `whole` tells
/// whether it has neither a fraction nor an exponent.
bool real_syntax(std::string_view s, bool& whole) {
  std::size_t i = 0;
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
  const std::size_t int_digits = digit_run(s, i);
  i += int_digits;
  std::size_t frac_digits = 0;
  whole = true;
  if (i < s.size() && s[i] == '.') {
    whole = false;
    ++i;
    frac_digits = digit_run(s, i);
    i += frac_digits;
  }
  if (int_digits == 0 && frac_digits == 0) return false;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    whole = false;
    ++i;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    const std::size_t exp_digits = digit_run(s, i);
    if (exp_digits == 0) return false;
    i += exp_digits;
  }
  return i == s.size();
}

/// floor(log10 |x|) of a literal of the checked grammar with a non-zero
/// digit (clamped to +-100000): out of range above 0 means overflow.
long decimal_magnitude(std::string_view s) {
  std::size_t i = (s[0] == '+' || s[0] == '-') ? 1 : 0;
  long position = 0;  // decimal exponent of the digit at i
  const std::size_t int_digits = digit_run(s, i);
  position = static_cast<long>(int_digits) - 1;
  long first = 0;
  bool found = false;
  for (; i < s.size() && s[i] != 'e' && s[i] != 'E'; ++i) {
    if (s[i] == '.') continue;
    if (s[i] != '0' && !found) {
      first = position;
      found = true;
    }
    --position;
  }
  long exponent = 0;
  if (i < s.size()) {
    ++i;
    const bool negative = s[i] == '-';
    if (s[i] == '+' || s[i] == '-') ++i;
    for (; i < s.size(); ++i) exponent = std::min(exponent * 10 + (s[i] - '0'), 100000L);
    if (negative) exponent = -exponent;
  }
  return found ? first + exponent : 0;
}

/// "nan", "inf", "infinity" and YAML's ".nan", ".inf" in any case, signed.
bool names_non_finite(std::string_view s) {
  if (!s.empty() && (s.front() == '+' || s.front() == '-')) s.remove_prefix(1);
  if (!s.empty() && s.front() == '.') s.remove_prefix(1);
  std::string lower;
  for (char c : s) lower += static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
  return lower == "nan" || lower == "inf" || lower == "infinity";
}

/// The fault of a text that is not in the grammar (None when it is; then
/// `whole` tells whether it has neither a fraction nor an exponent).
NumberFault syntax_fault(std::string_view s, bool& whole) {
  if (s.empty()) return NumberFault::Empty;
  if (!real_syntax(s, whole)) return names_non_finite(s) ? NumberFault::NotFinite : NumberFault::Syntax;
  return NumberFault::None;
}

}  // namespace

RealLiteral parse_real(std::string_view s) {
  RealLiteral r;
  bool whole = false;
  r.fault = syntax_fault(s, whole);
  if (!r.ok()) return r;
  // std::from_chars takes no leading '+'; the syntax is already checked.
  const std::string_view body = s.front() == '+' ? s.substr(1) : s;
  const auto [ptr, ec] = std::from_chars(body.data(), body.data() + body.size(), r.value);
  if (ec == std::errc::result_out_of_range) {
    r.fault = decimal_magnitude(body) >= 0 ? NumberFault::NotFinite : NumberFault::Underflow;
    r.value = 0.0;
    return r;
  }
  if (ec != std::errc() || ptr != body.data() + body.size() || !std::isfinite(r.value)) {
    r.fault = NumberFault::Syntax;  // not reached for the checked grammar; kept strict
    r.value = 0.0;
  }
  return r;
}

WholeLiteral parse_whole(std::string_view s) {
  WholeLiteral w;
  bool whole = false;
  w.fault = syntax_fault(s, whole);
  if (!w.ok()) return w;
  if (!whole) {
    w.fault = NumberFault::NotWhole;
    return w;
  }
  const std::string_view body = s.front() == '+' ? s.substr(1) : s;
  const auto [ptr, ec] = std::from_chars(body.data(), body.data() + body.size(), w.value);
  if (ec != std::errc() || ptr != body.data() + body.size()) {
    w.fault = NumberFault::TooLarge;
    w.value = 0;
  }
  return w;
}

std::string number_text(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string approx_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

std::string quote(std::string_view text) {
  constexpr std::size_t kShown = 24, kMaxWhole = 32;
  // Appended piecewise: `"'" + std::string` trips GCC 12's false -Wrestrict.
  std::string out("'");
  if (text.size() <= kMaxWhole) return out.append(printable(text)).append("'");
  // The first kShown bytes, not cutting a UTF-8 sequence in two.
  std::size_t cut = kShown;
  while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) --cut;
  return out.append(printable(text.substr(0, cut)))
      .append("...' (")
      .append(std::to_string(text.size()))
      .append(" characters)");
}

std::string literal_problem(std::string_view text, NumberFault fault) {
  switch (fault) {
    case NumberFault::None: break;
    case NumberFault::Empty: return "is empty, expected a number";
    case NumberFault::Syntax: return quote(text) + " is not a number";
    case NumberFault::NotFinite: return quote(text) + " is not a finite number";
    case NumberFault::Underflow: return quote(text) + " is too small to be represented (it underflows a double)";
    case NumberFault::NotWhole: return quote(text) + " is not a whole number";
    case NumberFault::TooLarge: return quote(text) + " is too large a whole number";
  }
  return quote(text) + " is a number";
}

std::string Bounds::text() const {
  std::string s = lo_open ? "(" : "[";
  s += number_text(lo) + ", " + number_text(hi) + (hi_open ? ")" : "]");
  if (unit != nullptr && *unit != '\0') s += std::string(" ") + unit;
  return s;
}

std::string Bounds::violation(double v) const { return "must lie in " + text() + ", got " + number_text(v); }

double read_real(std::string_view text, const Bounds& b, const std::string& file, const std::string& element) {
  const RealLiteral r = parse_real(text);
  if (!r.ok()) throw InputError(file, element, literal_problem(text, r.fault));
  if (!b.contains(r.value)) throw InputError(file, element, b.violation(r.value));
  return r.value;
}

long long read_whole(std::string_view text, long long lo, long long hi, const std::string& file,
                     const std::string& element) {
  const WholeLiteral w = parse_whole(text);
  if (!w.ok()) throw InputError(file, element, literal_problem(text, w.fault));
  if (w.value < lo || w.value > hi) {
    throw InputError(
        file, element,
        "must lie in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + std::to_string(w.value));
  }
  return w.value;
}

void require_within(double v, const Bounds& b, const std::string& file, const std::string& element,
                    const std::string& what) {
  if (!(std::isfinite(v) && b.contains(v))) throw InputError(file, element, what + b.violation(v));
}

}  // namespace hamr
