// hamr/core/number.hpp: the one number syntax of every input file, its
// messages (long literals abbreviated) and Bounds.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "expect_input_error.hpp"
#include "hamr/core/error.hpp"
#include "hamr/core/input_limits.hpp"
#include "hamr/core/number.hpp"

namespace hamr {
namespace {

TEST(ParseReal, DecimalSpellings) {
  const std::pair<const char*, double> cases[] = {{"0", 0.0},
                                                  {"-0", -0.0},
                                                  {"+1", 1.0},
                                                  {"1.", 1.0},
                                                  {".5", 0.5},
                                                  {"-.5", -0.5},
                                                  {"9.81", 9.81},
                                                  {"1e3", 1000.0},
                                                  {"1E+3", 1000.0},
                                                  {"2.5e-3", 2.5e-3},
                                                  {"00012", 12.0},
                                                  {"1e-310", 1e-310},
                                                  {"1.7976931348623157e308", std::numeric_limits<double>::max()}};
  for (const auto& [text, value] : cases) {
    SCOPED_TRACE(text);
    const RealLiteral r = parse_real(text);
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r.value, value);
    EXPECT_EQ(std::signbit(r.value), std::signbit(value));
  }
}

TEST(ParseReal, EverythingElseIsRefusedWithItsReason) {
  const std::pair<const char*, NumberFault> cases[] = {{"", NumberFault::Empty},
                                                       {" 1", NumberFault::Syntax},
                                                       {"1 ", NumberFault::Syntax},
                                                       {"1.0abc", NumberFault::Syntax},
                                                       {"0x10", NumberFault::Syntax},
                                                       {"1_000", NumberFault::Syntax},
                                                       {"1e", NumberFault::Syntax},
                                                       {"1e+", NumberFault::Syntax},
                                                       {".", NumberFault::Syntax},
                                                       {"+-1", NumberFault::Syntax},
                                                       {"--1", NumberFault::Syntax},
                                                       {"1,5", NumberFault::Syntax},
                                                       {"nan", NumberFault::NotFinite},
                                                       {"-NaN", NumberFault::NotFinite},
                                                       {"inf", NumberFault::NotFinite},
                                                       {"Infinity", NumberFault::NotFinite},
                                                       {".inf", NumberFault::NotFinite},
                                                       {"-.Inf", NumberFault::NotFinite},
                                                       {".nan", NumberFault::NotFinite},
                                                       {"1e999", NumberFault::NotFinite},
                                                       {"-1e309", NumberFault::NotFinite},
                                                       {"0.001e312", NumberFault::NotFinite},
                                                       {"1e-400", NumberFault::Underflow},
                                                       {"0.0001e-321", NumberFault::Underflow},
                                                       {"100e-330", NumberFault::Underflow}};
  for (const auto& [text, fault] : cases) {
    SCOPED_TRACE(text);
    EXPECT_EQ(parse_real(text).fault, fault);
  }
  // A zero never overflows: 0e999 is 0.
  EXPECT_TRUE(parse_real("0e999").ok());
}

TEST(ParseWhole, DigitsOnly) {
  EXPECT_EQ(parse_whole("42").value, 42);
  EXPECT_EQ(parse_whole("-7").value, -7);
  EXPECT_EQ(parse_whole("+7").value, 7);
  EXPECT_EQ(parse_whole("9223372036854775807").value, std::numeric_limits<long long>::max());
  EXPECT_EQ(parse_whole("1.0").fault, NumberFault::NotWhole);
  EXPECT_EQ(parse_whole("1e3").fault, NumberFault::NotWhole);
  EXPECT_EQ(parse_whole("0x10").fault, NumberFault::Syntax);
  EXPECT_EQ(parse_whole("").fault, NumberFault::Empty);
  EXPECT_EQ(parse_whole("9223372036854775808").fault, NumberFault::TooLarge);
}

TEST(Messages, LongLiteralsAreAbbreviated) {
  EXPECT_EQ(quote("9.81"), "'9.81'");
  const std::string digits = "1" + std::string(308, '0');
  EXPECT_EQ(quote(digits), "'100000000000000000000000...' (309 characters)");
  EXPECT_EQ(literal_problem(digits + "x", NumberFault::Syntax),
            "'100000000000000000000000...' (310 characters) is not a number");
  // Control characters never reach a message line: they are written out.
  EXPECT_EQ(quote("a\nb"), "'a\\nb'");
  EXPECT_EQ(quote("\xe2\x80\xae"
                  "evil"),
            "'\\u202e"
            "evil'");
  EXPECT_EQ(quote(std::string(40, 'x') + "\n"), "'" + std::string(24, 'x') + "...' (41 characters)");
  // A cut never splits a UTF-8 sequence.
  EXPECT_EQ(quote(std::string(23, 'x') + "\xc3\xa9" + std::string(20, 'y')),
            "'" + std::string(23, 'x') + "...' (45 characters)");
  // A value is printed in shortest round-trip form, never 309 digits.
  EXPECT_EQ(number_text(1e308), "1e+308");
  EXPECT_EQ(approx_text(0.1 + 0.2), "0.3");
}

TEST(Bounds, TextAndViolation) {
  const Bounds b{0.0, 1.0, true, false, "s"};
  EXPECT_FALSE(b.contains(0.0));
  EXPECT_TRUE(b.contains(1.0));
  EXPECT_FALSE(b.contains(std::nan("")));
  EXPECT_EQ(b.text(), "(0, 1] s");
  EXPECT_EQ(limits::kPosition.violation(1e200), "must lie in [-1000, 1000] m, got 1e+200");
}

TEST(ReadReal, ErrorsNameFileAndElement) {
  EXPECT_EQ(read_real("0.5", limits::kAnyNumber, "f.yaml", "k"), 0.5);
  const InputError e = test::expect_input_error([] { (void)read_real("2e9", limits::kAnyNumber, "f.yaml", "a.b"); });
  EXPECT_EQ(std::string(e.what()), "f.yaml: a.b: must lie in [-1e+09, 1e+09], got 2e+09");
  const InputError s = test::expect_input_error([] { (void)read_real("x", limits::kAnyNumber, "f.yaml", "a.b"); });
  EXPECT_EQ(std::string(s.what()), "f.yaml: a.b: 'x' is not a number");
  const InputError w = test::expect_input_error([] { (void)read_whole("12", 0, 10, "f.yaml", "n"); });
  EXPECT_EQ(std::string(w.what()), "f.yaml: n: must lie in [0, 10], got 12");
  const InputError d = test::expect_input_error(
      [] { require_within(std::numeric_limits<double>::infinity(), limits::kPosition, "f.urdf", "link 'a'", "x "); });
  EXPECT_EQ(std::string(d.what()), "f.urdf: link 'a': x must lie in [-1000, 1000] m, got inf");
}

// The limits keep products finite: the largest values of a zonotope generator
// (lever arm x thrust limit) to the fourth power (a 4 x 4 determinant) stay
// far below the largest double.
TEST(Limits, ProductsOfLimitsStayFinite) {
  const double generator = (limits::kPosition.hi * 2 + limits::kMomentConstant.hi) * limits::kThrustLimit.hi;
  EXPECT_TRUE(std::isfinite(24.0 * std::pow(generator, 4)));
  EXPECT_LT(std::pow(limits::kPositive.hi, 30), std::numeric_limits<double>::max());
  EXPECT_GT(std::pow(limits::kPositive.lo, 30), std::numeric_limits<double>::min());
}

}  // namespace
}  // namespace hamr
