// hamr/core/names.hpp: the one rule for names read from input files, and the
// escaping that keeps the characters it refuses out of every message line.

#include <gtest/gtest.h>

#include <string>

#include "expect_input_error.hpp"
#include "hamr/core/error.hpp"
#include "hamr/core/escape.hpp"
#include "hamr/core/names.hpp"

namespace hamr {
namespace {

std::string name_error(const std::string& name) {
  const InputError e = test::expect_input_error([&] { check_name(name, "m.yaml", "cases"); });
  EXPECT_EQ(e.file(), "m.yaml");
  EXPECT_EQ(e.element(), "cases");
  EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
  return e.problem();
}

TEST(CheckName, PrintableNamesPass) {
  for (const std::string name : {"Nominal", "A*", "a b", "it's", "say \"hi\"", "back\\slash", "$(id)", "`x`", "../x",
                                 "-Tpng", "r\xc3\xa9sum\xc3\xa9", "\xf0\x9f\x9a\x81 drone",
                                 "\xd7\xa9\xd7\x9c\xd7\x95\xd7\x9d", "....", "EOD", "\xe2\x80\x8b"}) {
    EXPECT_NO_THROW(check_name(name, "f", "e")) << printable(name);
    EXPECT_TRUE(valid_name(name));
  }
  EXPECT_NO_THROW(check_name(std::string(kMaxNameLength, 'x'), "f", "e"));
}

TEST(CheckName, EmptyAndLongNamesAreRefused) {
  EXPECT_EQ(name_error(""), "is an empty name");
  EXPECT_EQ(name_error(std::string(kMaxNameLength + 1, 'x')),
            "the name 'xxxxxxxxxxxxxxxxxxxxxxxx...' (201 characters) is longer than 200 bytes");
}

// C0 controls, DEL, C1 controls, the line and paragraph separators and the
// bidirectional formatting characters: each refused with its code point and
// position, the name in the message written out (no raw control character).
TEST(CheckName, ControlAndBidiCharactersAreRefused) {
  EXPECT_EQ(name_error("a\nb"),
            "the name 'a\\nb' holds a line feed (U+000A) at byte 1: a name is one line of printable text");
  EXPECT_EQ(name_error(std::string("a\0b", 3)),
            "the name 'a\\x00b' holds a NUL byte (U+0000) at byte 1: a name is one line of printable text");
  EXPECT_EQ(name_error("x\r"),
            "the name 'x\\r' holds a carriage return (U+000D) at byte 1: a name is one line of "
            "printable text");
  EXPECT_EQ(name_error("\t"), "the name '\\t' holds a tab (U+0009) at byte 0: a name is one line of printable text");
  EXPECT_EQ(name_error("\x1b[31m"),
            "the name '\\x1b[31m' holds an escape character (U+001B) at byte 0: a name is one line of printable text");
  EXPECT_EQ(name_error("a\x7f"),
            "the name 'a\\x7f' holds a control character (U+007F) at byte 1: a name is one line of printable text");
  EXPECT_EQ(name_error("\xc2\x9b"),
            "the name '\\xc2\\x9b' holds a control character (U+009B) at byte 0: a name is one line of printable text");
  EXPECT_EQ(name_error("a\xe2\x80\xa8"
                       "b"),
            "the name 'a\\u2028b' holds a line separator (U+2028) at byte 1: a name is one line of printable text");
  EXPECT_EQ(name_error("\xe2\x80\xa9"),
            "the name '\\u2029' holds a paragraph separator (U+2029) at byte 0: a name is one line of printable text");
  const struct {
    const char* utf8;
    const char* code;
  } bidi[] = {{"\xd8\x9c", "U+061C"},     {"\xe2\x80\x8e", "U+200E"}, {"\xe2\x80\x8f", "U+200F"},
              {"\xe2\x80\xaa", "U+202A"}, {"\xe2\x80\xab", "U+202B"}, {"\xe2\x80\xac", "U+202C"},
              {"\xe2\x80\xad", "U+202D"}, {"\xe2\x80\xae", "U+202E"}, {"\xe2\x81\xa6", "U+2066"},
              {"\xe2\x81\xa7", "U+2067"}, {"\xe2\x81\xa8", "U+2068"}, {"\xe2\x81\xa9", "U+2069"}};
  for (const auto& b : bidi) {
    const std::string p = name_error(std::string("ab") + b.utf8 + "c");
    EXPECT_NE(p.find(std::string("holds a bidirectional formatting character (") + b.code + ") at byte 2"),
              std::string::npos)
        << p;
    EXPECT_EQ(p.find(b.utf8), std::string::npos) << p;  // written out, not raw
  }
  // Neighbours of the refused ranges pass.
  for (const char* ok : {"\xe2\x80\x8d", "\xe2\x80\xa7", "\xe2\x80\xaf", "\xe2\x81\xa5", "\xe2\x81\xaa", "\xc2\xa0"}) {
    EXPECT_TRUE(valid_name(std::string("a") + ok)) << printable(ok);
  }
}

TEST(CheckName, InvalidUtf8IsRefused) {
  EXPECT_EQ(name_error("a\xff"), "the name 'a\\xff' is not valid UTF-8 (the byte 0xff at byte 1)");
  EXPECT_EQ(name_error("\xc0\xaf"), "the name '\\xc0\\xaf' is not valid UTF-8 (the byte 0xc0 at byte 0)");  // overlong
  EXPECT_EQ(name_error("\xed\xa0\x80"), "the name '\\xed\\xa0\\x80' is not valid UTF-8 (the byte 0xed at byte 0)");
}

// printable() and one_line() (every message line) write the separators and
// bidirectional controls as \uXXXX, the C0 and C1 controls as their bytes;
// the scripts get spaces for them.
TEST(CheckName, EscapingSpellsSeparatorsAndBidiControls) {
  EXPECT_EQ(printable("a\xe2\x80\xae"
                      "b"),
            "a\\u202eb");
  EXPECT_EQ(printable("\xe2\x80\xa8\xe2\x81\xa6\xd8\x9c"), "\\u2028\\u2066\\u061c");
  EXPECT_EQ(one_line("x\xe2\x80\xa9y"), "x\\u2029y");
  EXPECT_EQ(gnuplot_string("a\xe2\x80\xae"
                           "b"),
            "'a b'");
  EXPECT_EQ(dot_string("a\xe2\x80\xa8"
                       "b"),
            "\"a b\"");
  // A whole InputError message is one line, whatever its parts hold.
  const InputError e("f\nile",
                     "el\xe2\x80\xa8"
                     "ement",
                     "pro\rblem");
  EXPECT_EQ(std::string(e.what()), "f\\nile: el\\u2028ement: pro\\rblem");
  EXPECT_EQ(e.file(), "f\nile");
}

}  // namespace
}  // namespace hamr
