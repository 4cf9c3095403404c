// The escaping of names for gnuplot, DOT and messages (hamr/core/escape.hpp),
// checked against the installed gnuplot and Graphviz: every hostile name is
// shown as written (made valid UTF-8, control characters as spaces), and none
// runs a command (the canary file is never created).

#include "hamr/core/escape.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "hamr/core/process.hpp"
#include "hostile_names.hpp"
#include "test_files.hpp"

namespace hamr {
namespace {

namespace fs = std::filesystem;
using test::TempDir;

/// What gnuplot and dot must show for `name`: valid UTF-8, controls (C0, DEL, C1, the line and paragraph
/// separators, the bidirectional formatting characters) as spaces.
std::string shown_as(const std::string& name) {
  const std::string v = valid_utf8(name);
  std::string out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const auto c = static_cast<unsigned char>(v[i]);
    if (c < 0x20 || c == 0x7F) {
      out += ' ';
    } else if (c == 0xC2 && i + 1 < v.size() && static_cast<unsigned char>(v[i + 1]) < 0xA0) {
      out += ' ';
      ++i;
    } else if (c == 0xD8 && i + 1 < v.size() && static_cast<unsigned char>(v[i + 1]) == 0x9C) {  // U+061C
      out += ' ';
      ++i;
    } else if (c == 0xE2 && i + 2 < v.size()) {
      // U+200E, U+200F, U+2028-U+202E, U+2066-U+2069: separators and bidirectional controls.
      const auto b = static_cast<unsigned char>(v[i + 1]), d = static_cast<unsigned char>(v[i + 2]);
      const bool control =
          (b == 0x80 && (d == 0x8E || d == 0x8F || (d >= 0xA8 && d <= 0xAE))) || (b == 0x81 && d >= 0xA6 && d <= 0xA9);
      if (control) {
        out += ' ';
        i += 2;
      } else {
        out += v[i];
      }
    } else {
      out += v[i];
    }
  }
  return out;
}

std::string xml_unescaped(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '&') {
      out += s[i];
      continue;
    }
    const std::size_t semi = s.find(';', i);
    const std::string entity = s.substr(i + 1, semi - i - 1);
    if (entity == "amp") {
      out += '&';
    } else if (entity == "lt") {
      out += '<';
    } else if (entity == "gt") {
      out += '>';
    } else if (entity == "quot") {
      out += '"';
    } else if (entity == "apos") {
      out += '\'';
    } else if (entity.size() > 1 && entity[0] == '#' && entity[1] != 'x' && std::stoi(entity.substr(1)) < 0x80) {
      out += static_cast<char>(std::stoi(entity.substr(1)));  // Graphviz writes '-' as &#45;
    } else {
      ADD_FAILURE() << "unexpected entity &" << entity << ";";
    }
    i = semi;
  }
  return out;
}

class HostileNameEscaping : public testing::TestWithParam<test::HostileName> {
 protected:
  TempDir tmp_{"escape"};
  std::string canary() const { return (tmp_.path() / "CANARY").string(); }
  std::string name() const {
    // The parameter was made with a placeholder canary: rebuild it for this directory.
    for (const auto& h : test::hostile_names(canary())) {
      if (h.label == GetParam().label) return h.text;
    }
    return {};
  }
};

// print writes the string to stderr; the plot sets a title, a key title and
// an output file from the same string: all run, nothing else does.
TEST_P(HostileNameEscaping, GnuplotShowsTheNameAndRunsNothing) {
  if (!find_program("gnuplot")) GTEST_SKIP() << "gnuplot not installed";
  const std::string s = gnuplot_string(name());
  EXPECT_EQ(s.find('\n'), std::string::npos);
  test::write_text(tmp_ / "t.gp", "print " + s + "\nset terminal svg\nset output 'out.svg'\nset title " + s +
                                      " noenhanced\nset xtics noenhanced (" + s + " 0)\nplot x title " + s +
                                      " noenhanced\n");
  const ProcessResult r = run_process({.argv = {"gnuplot", "t.gp"}, .cwd = tmp_.path()});
  EXPECT_EQ(r.exit_status, 0) << r.err;
  EXPECT_EQ(r.err, shown_as(name()) + "\n");
  EXPECT_FALSE(fs::exists(canary()));
  EXPECT_EQ(test::listing(tmp_.path()), (std::vector<std::string>{"out.svg", "t.gp"}));
}

TEST_P(HostileNameEscaping, DotShowsTheNameAsALabelAndAsAnId) {
  if (!find_program("dot")) GTEST_SKIP() << "Graphviz dot not installed";
  const std::string s = dot_string(name());
  const std::string graph = "graph g {\n  a [label=" + s + "];\n  " + s + " -- a;\n}\n";
  const ProcessResult r =
      run_process({.argv = {"dot", "-Tsvg"}, .cwd = tmp_.path(), .input = graph, .capture_output = true});
  EXPECT_EQ(r.exit_status, 0) << r.err;
  EXPECT_EQ(r.err, "") << graph;
  // The node "a": its <title>, then the <text> of its label.
  const std::size_t node = r.out.find("<title>a</title>");
  ASSERT_NE(node, std::string::npos) << r.out;
  const std::size_t text = r.out.find('>', r.out.find("<text", node)) + 1;
  const std::string label = xml_unescaped(r.out.substr(text, r.out.find("</text>", text) - text));
  EXPECT_EQ(label, shown_as(name())) << graph;
  // Exactly the two nodes of the graph: nothing was added by the name.
  std::size_t nodes = 0;
  for (std::size_t at = r.out.find("class=\"node\""); at != std::string::npos;
       at = r.out.find("class=\"node\"", at + 1)) {
    ++nodes;
  }
  EXPECT_EQ(nodes, 2u) << r.out;
  EXPECT_FALSE(fs::exists(canary()));
  EXPECT_TRUE(test::listing(tmp_.path()).empty());
}

TEST_P(HostileNameEscaping, PrintableIsOneValidLineWithoutControls) {
  const std::string p = printable(name());
  EXPECT_EQ(valid_utf8(p), p);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto c = static_cast<unsigned char>(p[i]);
    EXPECT_TRUE(c >= 0x20 && c != 0x7F) << "byte " << i << " of " << p;
    if (c == 0xC2 && i + 1 < p.size()) {
      EXPECT_GE(static_cast<unsigned char>(p[i + 1]), 0xA0) << p;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Names, HostileNameEscaping, testing::ValuesIn(test::hostile_names("/nonexistent/CANARY")),
                         [](const testing::TestParamInfo<test::HostileName>& info) { return info.param.label; });

TEST(Escape, GnuplotStringsAreSingleQuotedConstantsAndQuotesConcatenated) {
  EXPECT_EQ(gnuplot_string("A*2"), "'A*2'");
  EXPECT_EQ(gnuplot_string("it's"), "'it'.\"'\".'s'");
  EXPECT_EQ(gnuplot_string("'x''"), "\"'\".'x'.\"'\".\"'\"");
  EXPECT_EQ(gnuplot_string("a\nb\x7f"), "'a b '");
  EXPECT_EQ(gnuplot_string("`x`\"$(y)\\"), "'`x`\"$(y)\\'");
  EXPECT_EQ(gnuplot_string(""), "''");
}

TEST(Escape, DotStringsEscapeQuotesAndBackslashes) {
  EXPECT_EQ(dot_string("mesh {1,2}"), "\"mesh {1,2}\"");
  EXPECT_EQ(dot_string("a\"b\\c"), "\"a\\\"b\\\\c\"");
  EXPECT_EQ(dot_string("a\nb"), "\"a b\"");
}

TEST(Escape, PrintableSpellsControlsAndBadBytes) {
  EXPECT_EQ(printable("a\nb\tc\rd"), "a\\nb\\tc\\rd");
  EXPECT_EQ(printable(std::string("a\0b", 3)), "a\\x00b");
  EXPECT_EQ(printable("\xff"), "\\xff");
  EXPECT_EQ(printable("a\\b"), "a\\\\b");
  EXPECT_EQ(printable("\x1b[0m"), "\\x1b[0m");
  EXPECT_EQ(printable("\xc2\x9b"), "\\xc2\\x9b");
  EXPECT_EQ(printable("r\xc3\xa9sum\xc3\xa9 \xf0\x9f\x98\x80"), "r\xc3\xa9sum\xc3\xa9 \xf0\x9f\x98\x80");
}

TEST(Escape, HtmlTextEscapesMarkupAndBlanksControls) {
  EXPECT_EQ(html_text("A*2"), "A*2");
  EXPECT_EQ(html_text("<b>x</b> & \"q\" 'a'"), "&lt;b&gt;x&lt;/b&gt; &amp; &quot;q&quot; &#39;a&#39;");
  EXPECT_EQ(html_text("&amp;"), "&amp;amp;");  // a reference in a name is text, shown as written
  EXPECT_EQ(html_text(std::string("a\0b\nc\x7f", 6)), "a b c ");
  EXPECT_EQ(html_text("evil\xe2\x80\xaetxt"), "evil txt");  // U+202E, right-to-left override
  EXPECT_EQ(html_text("\xff<"), "\xEF\xBF\xBD&lt;");
  EXPECT_EQ(html_text("r\xc3\xa9sum\xc3\xa9"), "r\xc3\xa9sum\xc3\xa9");
  // Whatever the name, the text holds no character that starts or ends markup or an attribute.
  for (const auto& h : test::hostile_names("/nonexistent/CANARY")) {
    const std::string t = html_text(h.text);
    EXPECT_EQ(t.find_first_of("<>\"'"), std::string::npos) << h.label;
    EXPECT_EQ(valid_utf8(t), t) << h.label;
    for (std::size_t at = t.find('&'); at != std::string::npos; at = t.find('&', at + 1)) {
      const std::string ref = t.substr(at, t.find(';', at) - at + 1);
      EXPECT_TRUE(ref == "&amp;" || ref == "&lt;" || ref == "&gt;" || ref == "&quot;" || ref == "&#39;") << h.label;
    }
  }
}

TEST(Escape, ValidUtf8ReplacesEveryInvalidByte) {
  const std::string r = "\xEF\xBF\xBD";
  EXPECT_EQ(valid_utf8("plain"), "plain");
  EXPECT_EQ(valid_utf8("\xf0\x9f\x98\x80"), "\xf0\x9f\x98\x80");
  EXPECT_EQ(valid_utf8("\xc0\xaf"), r + r);                  // overlong '/'
  EXPECT_EQ(valid_utf8("\xe0\x80\xaf"), r + r + r);          // overlong, 3 bytes
  EXPECT_EQ(valid_utf8("\xed\xa0\x80"), r + r + r);          // surrogate U+D800
  EXPECT_EQ(valid_utf8("\xf4\x90\x80\x80"), r + r + r + r);  // above U+10FFFF
  EXPECT_EQ(valid_utf8("a\xe2\x82"), "a" + r + r);           // cut short
  EXPECT_EQ(valid_utf8("\x80z"), r + "z");                   // lone continuation
}

}  // namespace
}  // namespace hamr
