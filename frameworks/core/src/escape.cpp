#include "hamr/core/escape.hpp"

#include <cstdio>

namespace hamr {
namespace {

constexpr std::string_view kReplacement = "\xEF\xBF\xBD";  // U+FFFD

bool continuation(unsigned char c) { return (c & 0xC0) == 0x80; }

/// Length of the valid UTF-8 sequence starting at s[i], 0 when invalid
/// (RFC 3629: no overlong forms, no surrogates, at most U+10FFFF).
std::size_t sequence_length(std::string_view s, std::size_t i) {
  const auto at = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = at(i);
  const std::size_t left = s.size() - i;
  if (c < 0x80) return 1;
  if (c >= 0xC2 && c <= 0xDF) return left >= 2 && continuation(at(i + 1)) ? 2 : 0;
  if (c >= 0xE0 && c <= 0xEF) {
    if (left < 3 || !continuation(at(i + 1)) || !continuation(at(i + 2))) return 0;
    if (c == 0xE0 && at(i + 1) < 0xA0) return 0;  // overlong
    if (c == 0xED && at(i + 1) > 0x9F) return 0;  // surrogates
    return 3;
  }
  if (c >= 0xF0 && c <= 0xF4) {
    if (left < 4 || !continuation(at(i + 1)) || !continuation(at(i + 2)) || !continuation(at(i + 3))) return 0;
    if (c == 0xF0 && at(i + 1) < 0x90) return 0;  // overlong
    if (c == 0xF4 && at(i + 1) > 0x8F) return 0;  // above U+10FFFF
    return 4;
  }
  return 0;
}

/// Calls valid(sequence) for every valid UTF-8 sequence of `text` and
/// invalid(byte) for every byte that starts none.
template <class Valid, class Invalid>
void walk_utf8(std::string_view text, Valid&& valid, Invalid&& invalid) {
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t n = sequence_length(text, i);
    if (n == 0) {
      invalid(static_cast<unsigned char>(text[i]));
      ++i;
    } else {
      valid(text.substr(i, n));
      i += n;
    }
  }
}

/// C0 controls, DEL and the C1 controls U+0080-U+009F (terminal escapes).
bool control(std::string_view seq) {
  const auto c = static_cast<unsigned char>(seq.front());
  if (seq.size() == 1) return c < 0x20 || c == 0x7F;
  return seq.size() == 2 && c == 0xC2 && static_cast<unsigned char>(seq[1]) < 0xA0;
}

}  // namespace

std::string valid_utf8(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  walk_utf8(text, [&](std::string_view seq) { out += seq; }, [&](unsigned char) { out += kReplacement; });
  return out;
}

std::string gnuplot_string(std::string_view text) {
  // Runs of text between quotes as 'single-quoted' constants, each quote as
  // the constant "'", joined by gnuplot's string concatenation '.'.
  std::string out, run;
  bool in_run = false;
  auto close_run = [&] {
    if (!in_run) return;
    if (!out.empty()) out += '.';
    out += "'" + run + "'";
    run.clear();
    in_run = false;
  };
  walk_utf8(
      text,
      [&](std::string_view seq) {
        if (seq == "'") {
          close_run();
          if (!out.empty()) out += '.';
          out += "\"'\"";
          return;
        }
        in_run = true;
        if (control(seq)) {
          run += ' ';
        } else {
          run += seq;
        }
      },
      [&](unsigned char) {
        in_run = true;
        run += kReplacement;
      });
  close_run();
  return out.empty() ? "''" : out;
}

std::string dot_string(std::string_view text) {
  std::string out = "\"";
  walk_utf8(
      text,
      [&](std::string_view seq) {
        if (control(seq)) {
          out += ' ';
        } else {
          if (seq == "\"" || seq == "\\") out += '\\';
          out += seq;
        }
      },
      [&](unsigned char) { out += kReplacement; });
  return out + "\"";
}

namespace {

std::string escaped(std::string_view text, bool backslash) {
  std::string out;
  out.reserve(text.size());
  auto hex = [&](unsigned char c) {
    char buf[8];
    std::snprintf(buf, sizeof buf, "\\x%02x", c);
    out += buf;
  };
  walk_utf8(
      text,
      [&](std::string_view seq) {
        if (seq == "\\" && backslash) {
          out += "\\\\";
        } else if (seq == "\n") {
          out += "\\n";
        } else if (seq == "\r") {
          out += "\\r";
        } else if (seq == "\t") {
          out += "\\t";
        } else if (control(seq)) {
          for (char c : seq) hex(static_cast<unsigned char>(c));
        } else {
          out += seq;
        }
      },
      hex);
  return out;
}

}  // namespace

std::string printable(std::string_view text) { return escaped(text, true); }

std::string one_line(std::string_view text) { return escaped(text, false); }

}  // namespace hamr
