// Hostile files: every class of bad input ends in the one hamr::InputError
// naming the file, the element and the problem (a single line), or, where the
// specification says to, in a documented skip or discard. The files are
// built byte by byte (ulog_bytes.hpp).
#include <fcntl.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <functional>

#include "expect_input_error.hpp"
#include "hamr/flightlog/ulog_reader.hpp"
#include "test_files.hpp"
#include "ulog_bytes.hpp"

namespace {

using hamr::InputError;
using hamr::flightlog::read_ulog;
using hamr::flightlog::ReadOptions;
using hamr::test::le;
using hamr::test::UlogBytes;

const ReadOptions kStrict{.allow_cut_end = false};

/// The error reading `bytes` as "hostile.ulg" gives; checks it is one line.
InputError refused(const UlogBytes& bytes, const ReadOptions& options = {}) {
  InputError e = hamr::test::expect_input_error([&] { read_ulog(bytes.str(), "hostile.ulg", options); });
  EXPECT_EQ(e.file(), "hostile.ulg");
  EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
  return e;
}

/// "t:uint64_t timestamp;float x;" (12-byte rows).
UlogBytes with_format() {
  UlogBytes b;
  b.format("t:uint64_t timestamp;float x;");
  return b;
}
std::string row(std::uint64_t t, float x) { return le(t) + le(x); }

/// prefix followed by k ("f12"), built without GCC 12's false -Wrestrict on "literal" + std::string.
std::string name(const char* prefix, int k) { return std::string(prefix).append(std::to_string(k)); }

/// A valid log: the format, its subscription as msg_id 0 and three rows.
UlogBytes valid_log() {
  UlogBytes b = with_format();
  b.subscribe(0, "t");
  for (std::uint64_t t : {10, 20, 30}) b.data(0, row(t, 0.5f));
  return b;
}

TEST(Hostile, TheValidBaseLogReads) {
  const auto log = read_ulog(valid_log().str());
  EXPECT_EQ(log.topic("t").timestamps(), (std::vector<std::uint64_t>{10, 20, 30}));
  EXPECT_EQ(log.topic("t").column("x"), (std::vector<double>{0.5, 0.5, 0.5}));
}

// ---- Header and truncation --------------------------------------------------

TEST(Hostile, ShorterThanTheHeader) {
  const std::string bytes = valid_log().str();
  for (std::size_t n : {std::size_t{0}, std::size_t{6}, std::size_t{15}}) {
    const InputError e = hamr::test::expect_input_error([&] { read_ulog(bytes.substr(0, n), "short.ulg"); });
    EXPECT_EQ(e.element(), "header");
    EXPECT_EQ(e.problem(), "the file has " + std::to_string(n) + " bytes, fewer than the 16 of a ULog header");
  }
}

TEST(Hostile, WrongMagic) {
  std::string bytes = valid_log().str();
  bytes[6] = 0x36;
  const InputError e = hamr::test::expect_input_error([&] { read_ulog(bytes, "x.ulg"); });
  EXPECT_EQ(e.element(), "header");
  EXPECT_EQ(e.problem(), "is not a ULog file (it does not start with 'ULog' 01 12 35)");
  EXPECT_EQ(std::string(e.what()), "x.ulg: header: is not a ULog file (it does not start with 'ULog' 01 12 35)");
}

TEST(Hostile, CutInTheDefinitionsIsAlwaysRefused) {
  const UlogBytes defs = with_format();
  const std::size_t format_at = 16 + 3 + 40;
  for (std::size_t cut : {format_at + 1, format_at + 10}) {
    UlogBytes b(false);
    b.raw(defs.str().substr(16, cut - 16));
    const InputError e = refused(b);
    EXPECT_EQ(e.element(), "message at byte " + std::to_string(format_at));
    EXPECT_NE(e.problem().find("past the end of the file (" + std::to_string(cut) +
                               " bytes): the log is cut in its "
                               "definitions section"),
              std::string::npos)
        << e.problem();
  }
}

TEST(Hostile, CutInTheDataSectionIsDiscardedOrRefused) {
  const UlogBytes full = valid_log();
  const std::size_t last_at = full.size() - (3 + 2 + 12);
  UlogBytes cut(false);
  cut.raw(full.str().substr(16, full.size() - 16 - 4));
  const auto log = read_ulog(cut.str());
  EXPECT_EQ(log.topic("t").timestamps(), (std::vector<std::uint64_t>{10, 20}));
  ASSERT_TRUE(log.cut_end.has_value());
  EXPECT_EQ(log.cut_end->offset, last_at);
  EXPECT_EQ(log.cut_end->missing, 4u);
  const InputError e = refused(cut, kStrict);
  EXPECT_EQ(e.element(), "message at byte " + std::to_string(last_at));
  EXPECT_EQ(e.problem(),
            "runs 4 bytes past the end of the file (" + std::to_string(cut.size()) + " bytes): the log is cut");
}

TEST(Hostile, MessageSizePastTheEndOfTheFile) {
  UlogBytes data = valid_log();
  const std::size_t at = data.size();
  data.message('D', le(std::uint16_t{0}) + row(40, 1.0f), 60000);  // claims 60000 bytes, has 14
  EXPECT_EQ(read_ulog(data.str()).cut_end->missing, 60000u - 14u);
  EXPECT_EQ(refused(data, kStrict).element(), "message at byte " + std::to_string(at));

  UlogBytes defs;
  defs.message('F', "t:uint64_t timestamp;", 65535);
  const InputError e = refused(defs);
  EXPECT_EQ(e.element(), "message at byte 59");
  EXPECT_NE(e.problem().find("the log is cut in its definitions section"), std::string::npos);
}

// ---- Formats ------------------------------------------------------------------

/// "ELEMENT: PROBLEM" of the error a log of these formats (and nothing else) gives.
std::string format_error(std::initializer_list<std::string> formats) {
  UlogBytes b;
  for (const std::string& f : formats) b.format(f);
  const InputError e = refused(b);
  return e.element() + ": " + e.problem();
}

TEST(Hostile, FormatThatIncludesItself) {
  EXPECT_EQ(format_error({"a:uint64_t timestamp;a self;"}), "format 'a': includes itself (a -> a)");
  EXPECT_EQ(format_error({"a:uint64_t timestamp;b[2] x;", "b:c y;", "c:uint8_t k;a z;"}),
            "format 'a': includes itself (a -> b -> c -> a)");
  // Subscribed or not, every format is checked.
  UlogBytes subscribed;
  subscribed.format("x:uint64_t timestamp;y a;").format("y:x b;").subscribe(0, "x");
  EXPECT_EQ(refused(subscribed).problem(), "includes itself (x -> y -> x)");
}

TEST(Hostile, UnknownFieldType) {
  EXPECT_EQ(format_error({"a:uint64_t timestamp;float32 x;"}), "format 'a', field 'x': has the unknown type 'float32'");
}

TEST(Hostile, AbsurdArraySizes) {
  for (const char* n : {"70000", "4294967296", "0", ""}) {
    EXPECT_EQ(format_error({std::string("a:uint64_t timestamp;float[") + n + "] x;"}),
              std::string("format 'a': the field 'float[") + n +
                  "] x' is not 'type name' or 'type[N] name' with N from 1 to 65535");
  }
  EXPECT_EQ(format_error({"a:uint64_t timestamp;float[20000] x;"}),
            "format 'a': is larger than 65535 bytes, the most a ULog message holds (at field 'x')");
  // 10 x 40000 bytes: the product overflows the message, not an integer.
  EXPECT_EQ(format_error({"b:float[10000] v;", "a:uint64_t timestamp;b[10] x;"}),
            "format 'a': is larger than 65535 bytes, the most a ULog message holds (at field 'x')");
}

TEST(Hostile, BadNames) {
  EXPECT_EQ(format_error({"a:uint64_t timestamp;float x.y;"}),
            "format 'a', field 'x.y': the field name 'x.y' is not a valid name ([a-zA-Z0-9_], not empty)");
  EXPECT_EQ(format_error({"float:uint64_t timestamp;"}), "format 'float': has the name of a basic type");
  EXPECT_EQ(format_error({"a:uint64_t timestamp;float x;double x;"}), "format 'a', field 'x': appears twice");
  EXPECT_EQ(format_error({"a:"}), "format 'a': has no fields");
  EXPECT_EQ(format_error({"a:uint64_t timestamp;", "a:uint64_t timestamp;float x;"}), "format 'a': is defined twice");
  EXPECT_NE(format_error({"a:uint64_t timestamp;float " + std::string(129, 'x') + ";"})
                .find("is longer than the limit of 128 bytes"),
            std::string::npos);
  // Control characters, quotes and invalid UTF-8 in a name stay escaped, on one line.
  EXPECT_EQ(format_error({std::string("a\n\x1b[31mred\xff:uint64_t timestamp;")}).substr(0, 29),
            "format 'a\\n\\x1b[31mred\\xff': ");
}

TEST(Hostile, NestingDepthLimit) {
  const auto chain = [](int levels) {  // f0 holds f1 ... holds f<levels-1>
    UlogBytes b;
    for (int k = 0; k + 1 < levels; ++k) b.format(name("f", k) + ":" + name("f", k + 1) + " x;");
    b.format(name("f", levels - 1) + ":uint8_t x;");
    return b;
  };
  EXPECT_NO_THROW(read_ulog(chain(8).str()));
  const InputError e = refused(chain(9));
  EXPECT_EQ(e.element(), "format 'f0'");
  EXPECT_EQ(e.problem(), "nests formats more than 8 levels deep (f0 -> f1 -> f2 -> f3 -> f4 -> f5 -> f6 -> f7 -> f8)");
}

TEST(Hostile, TooManyFormats) {
  UlogBytes b;
  std::size_t at = 0;
  for (int k = 0; k <= 10'000; ++k) {
    at = b.size();
    b.format(name("f", k) + ":uint8_t x;");
  }
  const InputError e = refused(b);
  EXPECT_EQ(e.element(), "format message at byte " + std::to_string(at));
  EXPECT_EQ(e.problem(), "the log has more formats than the limit of 10000");
}

TEST(Hostile, TooManyFields) {
  std::string fields;
  for (int k = 0; k <= 1000; ++k) fields += name("uint8_t x", k) + ";";
  UlogBytes one;
  one.format("a:" + fields);
  InputError e = refused(one);
  EXPECT_EQ(e.element(), "format 'a'");
  EXPECT_EQ(e.problem(), "has more than the limit of 1000 fields");

  fields.erase(fields.rfind("uint8_t"));  // 1000 fields: allowed in one format
  UlogBytes many;
  std::size_t at = 0;
  for (int k = 0; k <= 100; ++k) {
    at = many.size();
    many.format(name("f", k) + ":" + fields);
  }
  e = refused(many);
  EXPECT_EQ(e.element(), "format message at byte " + std::to_string(at));
  EXPECT_EQ(e.problem(), "the formats have more than the limit of 100000 fields together");
}

// ---- Subscriptions and data ---------------------------------------------------

TEST(Hostile, TooManySubscriptions) {
  UlogBytes b;
  for (int f = 0; f < 40; ++f) b.format(name("t", f) + ":uint64_t timestamp;");
  std::size_t at = 0;
  std::uint16_t id = 0;
  for (int f = 0; f < 40 && id <= 10'000; ++f) {
    for (int m = 0; m < 256 && id <= 10'000; ++m) {
      at = b.size();
      b.subscribe(id++, name("t", f), static_cast<std::uint8_t>(m));
    }
  }
  const InputError e = refused(b);
  EXPECT_EQ(e.element(), "subscription message at byte " + std::to_string(at));
  EXPECT_EQ(e.problem(), "the log has more subscriptions than the limit of 10000");
}

TEST(Hostile, DuplicateMsgIdAndInstance) {
  UlogBytes ids = with_format();
  ids.format("u:uint64_t timestamp;").subscribe(0, "t");
  const std::size_t at = ids.size();
  ids.subscribe(0, "u");
  InputError e = refused(ids);
  EXPECT_EQ(e.element(), "subscription message at byte " + std::to_string(at));
  EXPECT_EQ(e.problem(), "msg_id 0 is already subscribed (to 't', multi_id 0)");

  UlogBytes instance = with_format();
  instance.subscribe(0, "t", 1).subscribe(1, "t", 1);
  e = refused(instance);
  EXPECT_EQ(e.problem(), "format 't' with multi_id 1 is subscribed twice");
}

TEST(Hostile, SubscriptionOfUnknownFormatOrWithoutTimestamp) {
  UlogBytes unknown = with_format();
  unknown.subscribe(3, "vehicle_status");
  InputError e = refused(unknown);
  EXPECT_EQ(e.problem(), "msg_id 3 subscribes to the unknown format 'vehicle_status'");

  UlogBytes none;
  none.format("n:float x;").subscribe(0, "n");
  EXPECT_EQ(refused(none).problem(), "format 'n' has no 'uint64_t timestamp' field");
  UlogBytes wrong;
  wrong.format("w:float timestamp;").subscribe(0, "w");
  EXPECT_EQ(refused(wrong).problem(), "format 'w' has no 'uint64_t timestamp' field (its timestamp is not a uint64_t)");
}

TEST(Hostile, DataForAnUnknownMsgIdIsSkippedAndCounted) {
  UlogBytes b = valid_log();
  b.data(7, row(40, 1.0f)).data(7, "x").data(0, row(50, 2.0f));
  const auto log = read_ulog(b.str());
  EXPECT_EQ(log.skipped.unknown_msg_id, 2u);
  EXPECT_EQ(log.topic("t").timestamps(), (std::vector<std::uint64_t>{10, 20, 30, 50}));
  EXPECT_EQ(log.last_time_us, 1'000'000u);  // the header's start time is later than every row
}

TEST(Hostile, DataRowOfTheWrongSize) {
  UlogBytes shorter = valid_log();
  const std::size_t at = shorter.size();
  shorter.data(0, le(std::uint64_t{40}));
  InputError e = refused(shorter);
  EXPECT_EQ(e.element(), "data message at byte " + std::to_string(at));
  EXPECT_EQ(e.problem(), "has a row of 8 bytes for msg_id 0 ('t'), whose format has 12");
  UlogBytes longer = valid_log();
  longer.data(0, row(40, 1.0f) + "x");
  EXPECT_EQ(refused(longer).problem(), "has a row of 13 bytes for msg_id 0 ('t'), whose format has 12");

  // With a trailing padding field the row may hold it or not.
  UlogBytes padded;
  padded.format("p:uint64_t timestamp;float x;uint8_t[4] _padding0;").subscribe(0, "p");
  padded.data(0, row(1, 1.0f)).data(0, row(2, 2.0f) + std::string(4, '\0'));
  const auto log = read_ulog(padded.str());
  EXPECT_EQ(log.topic("p").column("x"), (std::vector<double>{1.0, 2.0}));
  EXPECT_EQ(log.topic("p").row_size(), 12u);
  padded.data(0, row(3, 3.0f) + std::string(5, '\0'));
  EXPECT_EQ(refused(padded).problem(), "has a row of 17 bytes for msg_id 0 ('p'), whose format has 12 to 16");
  UlogBytes empty = valid_log();
  empty.message('D', "x");
  EXPECT_EQ(refused(empty).problem(), "has 1 bytes, fewer than the 2 of its msg_id");
}

// ---- Flag bits and appended data ------------------------------------------------

UlogBytes with_flags(const std::array<std::uint8_t, 8>& incompat, const std::array<std::uint64_t, 3>& offsets,
                     std::size_t body = 40) {
  UlogBytes b(false);
  std::string flags(8, '\0');
  for (std::uint8_t x : incompat) flags += static_cast<char>(x);
  for (std::uint64_t o : offsets) flags += le(o);
  flags.resize(body, '\0');
  b.message('B', flags);
  return b;
}

TEST(Hostile, UnknownIncompatFlags) {
  InputError e = refused(with_flags({0x03, 0, 0, 0, 0, 0, 0, 0}, {0, 0, 0}));
  EXPECT_EQ(e.element(), "flag bits");
  EXPECT_EQ(e.problem(),
            "incompat_flags[0] has the unknown bits 0x02: the log uses a ULog feature this reader does not know");
  e = refused(with_flags({0, 0, 0, 0x80, 0, 0, 0, 0}, {0, 0, 0}));
  EXPECT_EQ(e.problem(),
            "incompat_flags[3] has the unknown bits 0x80: the log uses a ULog feature this reader does not know");
  // Unknown compat bits and a longer message are fine (the specification says to ignore both).
  UlogBytes b = with_flags({0, 0, 0, 0, 0, 0, 0, 0}, {0, 0, 0}, 48);
  b.raw(with_format().str().substr(16 + 43)).subscribe(0, "t").data(0, row(5, 1));
  EXPECT_EQ(read_ulog(b.str()).topic("t").size(), 1u);
  EXPECT_EQ(refused(with_flags({}, {}, 20)).problem(), "has 20 bytes, fewer than the 40 it needs");
  UlogBytes late = valid_log();
  const std::size_t at = late.size();
  late.message('B', std::string(40, '\0'));
  e = refused(late);
  EXPECT_EQ(e.element(), "flag bits message at byte " + std::to_string(at));
  EXPECT_EQ(e.problem(), "is not the first message");
}

TEST(Hostile, AppendedOffsets) {
  const auto problem = [](const std::array<std::uint64_t, 3>& offsets) {
    UlogBytes b = with_flags({1, 0, 0, 0, 0, 0, 0, 0}, offsets);
    b.raw(valid_log().str().substr(16 + 43));
    const InputError e = refused(b);
    EXPECT_EQ(e.element(), "flag bits");
    return e.problem();
  };
  const std::string size = std::to_string(valid_log().size());
  EXPECT_EQ(problem({1'000'000, 0, 0}),
            "the appended offset 1000000 does not lie after 59 and within the file (" + size + " bytes)");
  EXPECT_EQ(problem({30, 0, 0}),
            "the appended offset 30 does not lie after 59 and within the file (" + size + " bytes)");
  EXPECT_EQ(problem({120, 100, 0}),
            "the appended offset 100 does not lie after 120 and within the file (" + size + " bytes)");
  EXPECT_EQ(problem({0, 100, 0}), "a non-zero appended offset follows a zero one");
  EXPECT_EQ(problem({70, 0, 0}), "the appended offset 70 lies inside the definitions section");
  // Offsets without the incompat bit are ignored.
  UlogBytes b = with_flags({0, 0, 0, 0, 0, 0, 0, 0}, {30, 0, 0});
  b.raw(valid_log().str().substr(16 + 43));
  EXPECT_EQ(read_ulog(b.str()).topic("t").size(), 3u);
}

// ---- Info, parameters, strings ------------------------------------------------

TEST(Hostile, InfoAndParameterMessages) {
  const auto problem = [](char type, const std::string& body) {
    UlogBytes b;
    b.message(type, body);
    const InputError e = refused(b);
    EXPECT_EQ(e.element(), hamr::flightlog::message_kind(static_cast<std::uint8_t>(type)) + " at byte 59");
    return e.problem();
  };
  EXPECT_EQ(problem('I', std::string(1, '\xc8') + "uint8_t x"), "has a key of 200 bytes in a body of 10");
  EXPECT_EQ(problem('I', UlogBytes::key_value("uint32_t", "abcd")),
            "the key 'uint32_t' is not 'type name' ([a-zA-Z0-9_-/])");
  EXPECT_EQ(problem('I', UlogBytes::key_value("string name", "abcd")),
            "the key 'string name' does not have a basic type (with an array size up to 65535)");
  EXPECT_EQ(problem('I', UlogBytes::key_value("uint32_t x", "abc")),
            "the value of 'uint32_t x' has 3 bytes, its type needs 4");
  EXPECT_EQ(problem('I', UlogBytes::key_value("char[5] x", "abc")),
            "the value of 'char[5] x' has 3 bytes, its type needs 5");
  EXPECT_EQ(problem('I', ""), "is empty");
  EXPECT_EQ(problem('M', ""), "is empty");
  EXPECT_EQ(problem('P', UlogBytes::key_value("double X", le(1.0))),
            "parameter 'X' has the type double, not int32_t or float");
  EXPECT_EQ(problem('P', UlogBytes::key_value("int32_t[2] X", le(std::uint64_t{1}))),
            "parameter 'X' has the type int32_t[2], not int32_t or float");
  EXPECT_EQ(problem('Q', std::string(1, '\0') + UlogBytes::key_value("float X", le(1.0f))),
            "has no default type set (bit 0: system, bit 1: configuration)");
  // char[0], as PX4 writes it, is an empty text.
  UlogBytes ok;
  ok.message('M', std::string(1, '\1') + UlogBytes::key_value("char[0] perf", ""));
  EXPECT_EQ(read_ulog(ok.str()).multi_info.at("perf").at(0).at(0).bytes, "");
}

TEST(Hostile, MessagesTooShortForTheirFields) {
  const auto problem = [](char type, std::size_t size) {
    UlogBytes b = valid_log();
    const std::size_t at = b.size();
    b.message(type, std::string(size, '\0'));
    const InputError e = refused(b);
    EXPECT_EQ(e.element(),
              hamr::flightlog::message_kind(static_cast<std::uint8_t>(type)) + " at byte " + std::to_string(at));
    return e.problem();
  };
  EXPECT_EQ(problem('L', 8), "has 8 bytes, fewer than the 9 it needs");
  EXPECT_EQ(problem('C', 10), "has 10 bytes, fewer than the 11 it needs");
  EXPECT_EQ(problem('O', 1), "has 1 bytes, fewer than the 2 of its duration");
  EXPECT_EQ(problem('A', 2), "has 2 bytes, fewer than the 3 of multi_id and msg_id");
}

TEST(Hostile, UnknownMessagesAreSkipped) {
  UlogBytes b = valid_log();
  b.message('X', "future").message('\0', "").format("late:uint64_t timestamp;").message('R', le(std::uint16_t{0}));
  b.data(0, row(40, 1.0f));
  const auto log = read_ulog(b.str());
  EXPECT_EQ(log.skipped.unknown_type, 2u);
  EXPECT_EQ(log.skipped.ignored, 2u);
  EXPECT_EQ(log.topic("t").size(), 4u);
  EXPECT_EQ(log.layouts->find("late"), -1);
}

// ---- Counts bounded by limits ---------------------------------------------------

TEST(Hostile, CountLimits) {
  const auto last_error = [](char type, std::size_t n, const std::function<std::string(std::size_t)>& body) {
    UlogBytes b = valid_log();
    std::size_t at = 0;
    for (std::size_t k = 0; k < n; ++k) {
      at = b.size();
      b.message(type, body(k));
    }
    const InputError e = refused(b);
    EXPECT_EQ(e.element(),
              hamr::flightlog::message_kind(static_cast<std::uint8_t>(type)) + " at byte " + std::to_string(at));
    return e.problem();
  };
  const auto keyed = [](const char* type, std::size_t k) {
    return UlogBytes::key_value(std::string(type) + " k" + std::to_string(k), std::string(4, '\0'));
  };
  EXPECT_EQ(last_error('I', 100'001, [&](std::size_t k) { return keyed("int32_t", k); }),
            "the log has more info entries than the limit of 100000");
  EXPECT_EQ(last_error('O', 1'000'001, [](std::size_t) { return le(std::uint16_t{1}); }),
            "the log has more dropouts than the limit of 1000000");
  EXPECT_EQ(last_error('L', 1'000'001, [](std::size_t) { return std::string(9, '6'); }),
            "the log has more logged strings than the limit of 1000000");
  // Repeating one key does not count against the limit (the last value wins).
  UlogBytes same = valid_log();
  for (int k = 0; k < 200'000; ++k) same.message('I', UlogBytes::key_value("int32_t k", le(k)));
  EXPECT_EQ(read_ulog(same.str()).info.at("k").integer(), 199'999);
}

// ---- Files ------------------------------------------------------------------------

TEST(Hostile, OnlyRegularFilesWithinTheSizeLimit) {
  const hamr::test::TempDir dir("ulog-files");
  InputError e = hamr::test::expect_input_error([&] { hamr::flightlog::read_ulog_file(dir.path().string()); });
  EXPECT_EQ(e.element(), "file");
  EXPECT_EQ(e.problem(), "is a directory, not a regular file");
  e = hamr::test::expect_input_error([&] { hamr::flightlog::read_ulog_file("/dev/zero"); });
  EXPECT_EQ(e.problem(), "is a character device, not a regular file");
  e = hamr::test::expect_input_error([&] { hamr::flightlog::read_ulog_file((dir / "missing.ulg").string()); });
  EXPECT_EQ(e.problem(), "cannot be opened (No such file or directory)");
  // A sparse file one byte over the limit: refused by its size, nothing read.
  const std::string big = (dir / "big.ulg").string();
  const int fd = ::open(big.c_str(), O_CREAT | O_WRONLY, 0600);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::ftruncate(fd, (off_t{1} << 30) + 1), 0);
  ::close(fd);
  e = hamr::test::expect_input_error([&] { hamr::flightlog::read_ulog_file(big); });
  EXPECT_EQ(e.file(), big);
  EXPECT_EQ(e.problem(),
            "is larger than the limit of 1073741824 bytes for a ULog flight log (it has 1073741825 bytes)");
}

}  // namespace
