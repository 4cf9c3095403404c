#pragma once
/// @file hostile_names.hpp
/// Names an attacker or a careless user can write into a mission file or a
/// URDF (scenario, case, robot names), for the regression tests of every path
/// that takes a name into a file name, a gnuplot script, a DOT drawing or a
/// message. Each one that would run a command, if pasted unescaped, runs
/// `touch CANARY`: the tests check that CANARY never appears. The names that
/// the one name rule refuses (hamr::valid_name, hamr/core/names.hpp: control
/// characters, separators, bidirectional controls, invalid UTF-8) must be
/// refused at load, naming the file; the others must go through.

#include <string>
#include <vector>

namespace hamr::test {

struct HostileName {
  std::string label;  ///< test label ([A-Za-z0-9_])
  std::string text;
};

/// The hostile names, the command ones touching `canary` (an absolute path).
inline std::vector<HostileName> hostile_names(const std::string& canary) {
  const std::string touch = "touch " + canary;
  return {
      {"single_quote", "it's"},
      {"quote_then_system", "x'.system(\"" + touch + "\").'"},
      {"system_call", "system(\"" + touch + "\")"},
      {"double_quotes", "say \"hi\""},
      {"backquotes_in_double_quotes", "\"`" + touch + "`\""},
      {"backquotes", "`" + touch + "`"},
      {"dollar_paren", "$(" + touch + ")"},
      {"shell_quote_break", "'; " + touch + "; '"},
      {"backslashes", "back\\slash\\"},
      {"trailing_backslash", "end\\"},
      {"newline_shell_escape", "x\n!" + touch + "\n"},
      {"newline_system", "x'\nsystem('" + touch + "')\n#"},
      {"carriage_return", "a\rb"},
      {"nul", std::string("a\0b", 3)},
      {"non_utf8", "\xff\xfe\x80z"},
      {"gnuplot_macro", "@fmt"},
      {"datablock_end", "EOD"},
      {"dot_html", "<b>bold</b>"},
      {"dot_escapes", "\\N\\G\\L"},
      {"dot_statement_break", "\"]; x [shape=box label=\""},
      {"terminal_escape", "\x1b[31mred\x1b[0m\xc2\x9b"},
      {"bidi_override", "evil\xe2\x80\xaetxt.exe"},  // U+202E: reads "evilexe.txt"
      {"bidi_isolate",
       "a\xe2\x81\xa7"
       "b\xe2\x81\xa9"},  // U+2067 ... U+2069
      {"line_separator",
       "a\xe2\x80\xa8"
       "b"},  // U+2028
      {"path_traversal", "../../etc/x"},
      {"absolute_path", "/tmp/x"},
      {"dash_option", "-Tpng"},
  };
}

}  // namespace hamr::test
