#include "hamr/core/escape.hpp"

#include <cstdio>

#include "utf8.hpp"

namespace hamr {
namespace {

constexpr std::string_view kReplacement = "\xEF\xBF\xBD";  // U+FFFD

using detail::walk_utf8;

/// A character that never reaches a script or a message raw
/// (detail::control_code_point: C0, DEL, C1, the line and paragraph
/// separators, the bidirectional formatting characters).
bool control(std::string_view seq) { return detail::control_code_point(detail::utf8_code_point(seq)); }

}  // namespace

std::string valid_utf8(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  walk_utf8(
      text, [&](std::string_view seq, std::size_t) { out += seq; },
      [&](unsigned char, std::size_t) { out += kReplacement; });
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
      [&](std::string_view seq, std::size_t) {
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
      [&](unsigned char, std::size_t) {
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
      [&](std::string_view seq, std::size_t) {
        if (control(seq)) {
          out += ' ';
        } else {
          if (seq == "\"" || seq == "\\") out += '\\';
          out += seq;
        }
      },
      [&](unsigned char, std::size_t) { out += kReplacement; });
  return out + "\"";
}

std::string html_text(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  walk_utf8(
      text,
      [&](std::string_view seq, std::size_t) {
        if (seq == "&") {
          out += "&amp;";
        } else if (seq == "<") {
          out += "&lt;";
        } else if (seq == ">") {
          out += "&gt;";
        } else if (seq == "\"") {
          out += "&quot;";
        } else if (seq == "'") {
          out += "&#39;";
        } else if (control(seq)) {
          out += ' ';
        } else {
          out += seq;
        }
      },
      [&](unsigned char, std::size_t) { out += kReplacement; });
  return out;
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
      [&](std::string_view seq, std::size_t) {
        if (seq == "\\" && backslash) {
          out += "\\\\";
        } else if (seq == "\n") {
          out += "\\n";
        } else if (seq == "\r") {
          out += "\\r";
        } else if (seq == "\t") {
          out += "\\t";
        } else if (control(seq) && (seq.size() == 1 || static_cast<unsigned char>(seq[0]) == 0xC2)) {
          for (char c : seq) hex(static_cast<unsigned char>(c));  // C0, DEL, C1: their bytes
        } else if (control(seq)) {
          char buf[16];  // a separator or a bidirectional control: its code point
          std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(detail::utf8_code_point(seq)));
          out += buf;
        } else {
          out += seq;
        }
      },
      [&](unsigned char c, std::size_t) { hex(c); });
  return out;
}

}  // namespace

std::string printable(std::string_view text) { return escaped(text, true); }

std::string one_line(std::string_view text) { return escaped(text, false); }

}  // namespace hamr
