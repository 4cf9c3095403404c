#pragma once
/// @file option_checks.hpp
/// CLI11 checks of numeric options in hamr's one number syntax
/// (hamr/core/number.hpp), with the option's limit (hamr/core/input_limits.hpp):
/// `--gravity nan`, `--max-runs -1` or `-j 0x10` are errors naming the
/// option ("--gravity: 'nan' is not a finite number"). The accepted text is
/// rewritten in canonical decimal form, so that CLI11's own conversion
/// (strtod, or strtoull with base 0, which would read "010" as 8 and "-1" as
/// 2^64 - 1) reads exactly the value checked here.

#include <CLI/CLI.hpp>

#include <string>

#include "hamr/core/number.hpp"

namespace hamr::cli {

/// A real within b.
inline CLI::Validator real_in(const Bounds& b) {
  return CLI::Validator(
      [b](std::string& text) -> std::string {
        const RealLiteral r = parse_real(text);
        if (!r.ok()) return literal_problem(text, r.fault);
        if (!b.contains(r.value)) return b.violation(r.value);
        text = number_text(r.value);
        return {};
      },
      "NUMBER in " + b.text());
}

/// A whole number in [lo, hi].
inline CLI::Validator whole_in(long long lo, long long hi) {
  return CLI::Validator(
      [lo, hi](std::string& text) -> std::string {
        const WholeLiteral w = parse_whole(text);
        if (!w.ok()) return literal_problem(text, w.fault);
        if (w.value < lo || w.value > hi) {
          return "must lie in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + std::to_string(w.value);
        }
        text = std::to_string(w.value);
        return {};
      },
      "INT in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
}

}  // namespace hamr::cli
