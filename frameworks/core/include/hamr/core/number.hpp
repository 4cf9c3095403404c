#pragma once
/// @file number.hpp
/// The one number syntax of hamr's input files (URDF attributes and RotorS
/// constants, mission and campaign YAML values, the campaign's results CSV),
/// and the one way a number outside its range is reported.
///
/// Syntax (the whole text, no blanks, decimal only):
///   real  = [+-] ( digits [ "." [digits] ] | "." digits ) [ (e|E) [+-] digits ]
///   whole = [+-] digits
/// "nan", "inf", hexadecimal, digit separators and trailing text are not
/// numbers; a real literal is converted by std::from_chars (correctly rounded)
/// and must be finite: "1e999" overflows and is rejected, as is a literal
/// whose magnitude is below the smallest subnormal double (it would read as 0).
///
/// Messages quote literals through quote(), which abbreviates a long literal
/// (a 309-digit number appears as its first digits and its length), and print
/// values through number_text() (shortest round-trip form, at most 24
/// characters). Ranges are Bounds: an interval with open or closed ends and a
/// unit, printed as "(0, 1000] m/s^2".

#include <cstddef>
#include <string>
#include <string_view>

namespace hamr {

/// Why a literal is not a number of the expected kind.
enum class NumberFault {
  None,       ///< a number
  Empty,      ///< nothing (or only blanks where blanks are not trimmed)
  Syntax,     ///< not in the syntax above ("abc", "1.0abc", "0x10")
  NotFinite,  ///< "nan", "inf" (also YAML's ".nan", ".inf"), or a real that overflows ("1e999")
  Underflow,  ///< a non-zero real below the smallest subnormal ("1e-400")
  NotWhole,   ///< a real where a whole number is expected ("1.5", "1e3")
  TooLarge,   ///< a whole number outside the range of long long
};

struct RealLiteral {
  double value = 0.0;
  NumberFault fault = NumberFault::None;
  bool ok() const { return fault == NumberFault::None; }
};

struct WholeLiteral {
  long long value = 0;
  NumberFault fault = NumberFault::None;
  bool ok() const { return fault == NumberFault::None; }
};

/// The whole of `text` as a finite real in the syntax above.
RealLiteral parse_real(std::string_view text);

/// The whole of `text` as a whole number ([+-] digits).
WholeLiteral parse_whole(std::string_view text);

/// Shortest text that reads back to exactly v (std::to_chars): "120", "0.842",
/// "1e+300"; "inf", "-inf", "nan" for non-finite values.
std::string number_text(double v);

/// A computed value for a message, to 10 significant digits ("%.10g"):
/// 0.39999999999999997 reads 0.4.
std::string approx_text(double v);

/// `text` in single quotes for a message, made printable (escape.hpp: a line
/// feed as \n, U+202E as \u202e, a byte that is not UTF-8 as \xff); a text
/// longer than 32 bytes is cut to its first 24 and its length:
/// "'100000000000000000000000...' (309 characters)".
std::string quote(std::string_view text);

/// The problem sentence for a literal that failed with `fault` (!= None),
/// e.g. "'1.0abc' is not a number", "'1e999' is not a finite number".
std::string literal_problem(std::string_view text, NumberFault fault);

/// An interval of accepted values with open or closed ends and a unit.
struct Bounds {
  double lo = 0.0;
  double hi = 0.0;
  bool lo_open = false;
  bool hi_open = false;
  const char* unit = "";

  constexpr bool contains(double v) const { return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi); }
  /// "[0, 1e+06] kg", "(0, 1)".
  std::string text() const;
  /// "must lie in [0, 1e+06] kg, got 2e+06".
  std::string violation(double v) const;
};

/// Bounds [lo, hi].
constexpr Bounds closed(double lo, double hi, const char* unit = "") { return {lo, hi, false, false, unit}; }

/// Reads `text` as a real within `b`; throws hamr::InputError(file, element,
/// literal_problem(...) or b.violation(...)).
double read_real(std::string_view text, const Bounds& b, const std::string& file, const std::string& element);

/// Reads `text` as a whole number in [lo, hi]; throws hamr::InputError(file,
/// element, problem) otherwise.
long long read_whole(std::string_view text, long long lo, long long hi, const std::string& file,
                     const std::string& element);

/// Throws hamr::InputError(file, element, what + b.violation(v)) unless v is
/// finite and within b; for values derived from the input (a composite mass, a
/// position composed through the joint tree, a thrust limit k_b w^2).
void require_within(double v, const Bounds& b, const std::string& file, const std::string& element,
                    const std::string& what = "");

}  // namespace hamr
