// Formats resolved into layouts: offsets and sizes from the specification's
// type sizes (packed fields, nested formats expanded, trailing padding left
// out of the logged size), field paths, columns, and the value encodings.
#include "hamr/flightlog/ulog_layout.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "hamr/flightlog/px4_topics.hpp"

namespace {

using namespace hamr::flightlog;

/// motor: 2 + 4 + 1 = 7 bytes; vehicle: 8 + 12 + 2 * 7 + 1 + 3 (padding) = 38.
Layouts vehicle_layouts() {
  return Layouts({parse_format("motor:int16_t rpm;float thrust;bool ok;"),
                  parse_format("vehicle:uint64_t timestamp;float[3] v;motor[2] m;char c;uint8_t[3] _padding0;")});
}

TEST(Layout, OffsetsSizesAndTimestamp) {
  const Layouts L = vehicle_layouts();
  const int v = L.find("vehicle");
  ASSERT_EQ(v, 1);
  EXPECT_EQ(L.find("nothing"), -1);
  EXPECT_EQ(L[0].size, 7u);
  EXPECT_EQ(L[0].logged_size, 7u);
  EXPECT_FALSE(L[0].timestamp.has_value());
  EXPECT_EQ(L[1].size, 38u);
  EXPECT_EQ(L[1].logged_size, 35u);  // the trailing _padding0 is not logged
  EXPECT_EQ(L[1].timestamp, 0u);
  EXPECT_EQ(L.field(v, "timestamp"), (FieldRef{BasicType::UInt64, 0}));
  EXPECT_EQ(L.field(v, "v[2]"), (FieldRef{BasicType::Float, 16}));
  EXPECT_EQ(L.field(v, "m[0].rpm"), (FieldRef{BasicType::Int16, 20}));
  EXPECT_EQ(L.field(v, "m[1].thrust"), (FieldRef{BasicType::Float, 29}));
  EXPECT_EQ(L.field(v, "m[1].ok"), (FieldRef{BasicType::Bool, 33}));
  EXPECT_EQ(L.field(v, "c"), (FieldRef{BasicType::Char, 34}));
}

TEST(Layout, ColumnsFlattenArraysAndNestedFormatsWithoutPadding) {
  const Layouts L = vehicle_layouts();
  std::vector<std::string> names;
  for (const Column& c : L.columns(1)) {
    names.push_back(c.name);
    EXPECT_EQ(L.field(1, c.name), c.field) << c.name;
  }
  EXPECT_EQ(names, (std::vector<std::string>{"timestamp", "v[0]", "v[1]", "v[2]", "m[0].rpm", "m[0].thrust", "m[0].ok",
                                             "m[1].rpm", "m[1].thrust", "m[1].ok", "c"}));
}

TEST(Layout, BadPathsNameWhatIsWrong) {
  const Layouts L = vehicle_layouts();
  const auto problem = [&](const char* path) {
    try {
      L.field(1, path);
    } catch (const std::out_of_range& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(problem("w"), "field 'w' of 'vehicle': 'vehicle' has no field 'w'");
  EXPECT_EQ(problem("v"), "field 'v' of 'vehicle': 'v' is an array of 3: name an element, 'v[0]' to 'v[2]'");
  EXPECT_EQ(problem("v[3]"), "field 'v[3]' of 'vehicle': 'v' is an array of 3: name an element, 'v[0]' to 'v[2]'");
  EXPECT_NE(problem("v[-1]").find("is an array of 3"), std::string::npos);
  EXPECT_NE(problem("v[1"), "no error");
  EXPECT_EQ(problem("c[0]"), "field 'c[0]' of 'vehicle': 'c' is not an array");
  EXPECT_EQ(problem("m[0]"), "field 'm[0]' of 'vehicle': 'm' is a nested 'motor': name one of its fields");
  EXPECT_EQ(problem("m[0].speed"), "field 'm[0].speed' of 'vehicle': 'motor' has no field 'speed'");
  EXPECT_EQ(problem("timestamp.x"), "field 'timestamp.x' of 'vehicle': 'timestamp' is a uint64_t, not a format");
  EXPECT_EQ(problem("_padding0[0]"), "field '_padding0[0]' of 'vehicle': '_padding0' is padding");
  EXPECT_NE(problem(""), "no error");
}

TEST(Layout, FormatTextRoundTrip) {
  for (const Format& f : px4::all_formats()) {
    SCOPED_TRACE(f.name);
    EXPECT_EQ(parse_format(format_text(f)), f);
  }
  EXPECT_NO_THROW(Layouts{px4::all_formats()});
  const Format f = parse_format("a:uint64_t timestamp;;float[12] x;");  // empty pieces are skipped
  EXPECT_EQ(f.fields.size(), 2u);
  EXPECT_EQ(f.fields[1], (Field{"float", "x", 12}));
  EXPECT_THROW(parse_format("a uint64_t timestamp;"), FormatError);  // no ':'
  EXPECT_THROW(parse_format("a:uint64_t;"), FormatError);            // no name
  EXPECT_THROW(parse_format("a:float[] x;"), FormatError);
  EXPECT_THROW(parse_format("a:float[0] x;"), FormatError);
  EXPECT_THROW(parse_format("a:float[65536] x;"), FormatError);
  EXPECT_THROW(parse_format("a:float[1x] x;"), FormatError);
}

TEST(Layout, Px4TopicsMatchTheirPublishedSizes) {
  // Sizes from the field types of the PX4 messages (the generator pads to 8 bytes).
  const Layouts L(px4::all_formats());
  for (std::size_t i = 0; i < L.size(); ++i) {
    SCOPED_TRACE(L[i].name);
    EXPECT_EQ(L[i].size % 8, 0u);
    EXPECT_EQ(L[i].timestamp, 0u);
  }
  const int motors = L.find("actuator_motors");
  EXPECT_EQ(L[motors].size, 8u + 8 + 12 * 4 + 2 + 6);
  EXPECT_EQ(L[motors].logged_size, L[motors].size - 6);
}

TEST(Encoding, RangesOfEveryType) {
  std::uint8_t b[8] = {};
  for (BasicType t : {BasicType::Int8, BasicType::UInt8, BasicType::Int16, BasicType::UInt16, BasicType::Int32,
                      BasicType::UInt32, BasicType::Int64, BasicType::UInt64}) {
    SCOPED_TRACE(std::string(type_name(t)));
    const double bits = 8.0 * static_cast<double>(type_size(t));
    const bool is_signed = type_name(t)[0] == 'i';
    const double lo = is_signed ? -std::ldexp(1.0, static_cast<int>(bits) - 1) : 0.0;
    const double past =
        is_signed ? std::ldexp(1.0, static_cast<int>(bits) - 1) : std::ldexp(1.0, static_cast<int>(bits));
    encode_number(t, lo, b);
    EXPECT_EQ(decode_number(t, b), lo);
    EXPECT_THROW(encode_number(t, past, b), std::invalid_argument);
    EXPECT_THROW(encode_number(t, lo - (bits < 64 ? 1.0 : 4096.0), b), std::invalid_argument);
    EXPECT_THROW(encode_number(t, 0.5, b), std::invalid_argument);
    EXPECT_THROW(encode_number(t, std::nan(""), b), std::invalid_argument);
    ASSERT_EQ(basic_type(type_name(t)), t);
  }
  encode_number(BasicType::Float, std::nan(""), b);
  EXPECT_TRUE(std::isnan(decode_number(BasicType::Float, b)));
  encode_number(BasicType::Float, -std::numeric_limits<double>::infinity(), b);
  EXPECT_EQ(decode_number(BasicType::Float, b), -std::numeric_limits<double>::infinity());
  EXPECT_THROW(encode_number(BasicType::Float, 1e39, b), std::invalid_argument);
  EXPECT_THROW(encode_number(BasicType::Bool, 2.0, b), std::invalid_argument);
  encode_number(BasicType::Double, 0.1, b);
  EXPECT_EQ(decode_number(BasicType::Double, b), 0.1);
  EXPECT_EQ(basic_type("float32"), std::nullopt);
}

TEST(Encoding, InfoValues) {
  EXPECT_EQ(InfoValue::text("PX4").type_text(), "char[3]");
  EXPECT_EQ(InfoValue::text("").type_text(), "char[0]");
  EXPECT_EQ(InfoValue::of(std::uint32_t{0x010F0000}).integer(), 0x010F0000);
  EXPECT_EQ(InfoValue::of(std::int32_t{-5}).type_text(), "int32_t");
  EXPECT_EQ(InfoValue::of(std::int64_t{-5}).integer(), -5);
  EXPECT_EQ(InfoValue::of(0.25f).number(), 0.25);
  EXPECT_EQ(InfoValue::of(std::nan("")).integer(), 0);
  EXPECT_EQ(log_level_name('4'), "WARNING");
  EXPECT_EQ(log_level_name(4), "UNKNOWN");
}

}  // namespace
