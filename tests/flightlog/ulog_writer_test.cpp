// The writer: what it writes reads back as written (every message kind,
// every field type at its extremes, nested formats, multi_id instances),
// PX4's topic layouts are the ones a real PX4 log has, the file appears
// atomically, misuse is refused without writing anything, and appended data
// (a crash dump after a cut) is read as the specification says.
#include "hamr/flightlog/ulog_writer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "hamr/flightlog/px4_topics.hpp"
#include "hamr/flightlog/ulog_reader.hpp"
#include "test_files.hpp"
#include "ulog_bytes.hpp"

namespace {

using namespace hamr::flightlog;

const Format kAllTypes = parse_format(
    "all_types:uint64_t timestamp;int8_t a;uint8_t b;int16_t c;uint16_t d;int32_t e;uint32_t f;int64_t g;"
    "uint64_t h;float i;double j;bool k;char[4] l;uint8_t[3] _padding0;");

/// The sizes of the data messages of a file, in order.
std::vector<std::size_t> data_message_sizes(const std::string& bytes) {
  std::vector<std::size_t> sizes;
  for (std::size_t pos = kHeaderSize; pos + 3 <= bytes.size();) {
    const std::size_t size = load<std::uint16_t>(reinterpret_cast<const std::uint8_t*>(bytes.data()) + pos);
    if (bytes[pos + 2] == 'D') sizes.push_back(size);
    pos += 3 + size;
  }
  return sizes;
}

struct Written {
  std::string bytes;
  std::vector<std::uint64_t> motor_times;
  std::vector<std::vector<double>> motor_values;  ///< per row: the values after the timestamp
};

/// A log with every message kind the writer has.
Written write_everything() {
  UlogWriter w(1'700'000'000'000'000);
  for (const Format& f : px4::all_formats()) w.add_format(f);
  w.add_format(kAllTypes);
  w.add_info("sys_name", "hamr");
  w.add_info("ver_sw_release", InfoValue::of(std::uint32_t{0x010F00FF}));
  w.add_info("time_ref_utc", InfoValue::of(std::int32_t{-3600}));
  w.add_info("empty", "");
  w.add_multi_info("perf", InfoValue::text("part one, "));
  w.add_multi_info("perf", InfoValue::text("part two"), true);
  w.add_multi_info("perf", InfoValue::text("second entry"));
  w.add_parameter("CA_ROTOR_COUNT", std::int32_t{8});
  w.add_parameter("MPC_THR_HOVER", 0.5f);
  w.add_default_parameter("MPC_THR_HOVER", 0.4f, 1);
  w.add_default_parameter("CA_ROTOR_COUNT", std::int32_t{4}, 3);

  Written out;
  const std::uint16_t motors = w.subscribe("actuator_motors");
  const std::uint16_t motors2 = w.subscribe("actuator_motors", 2);
  const std::uint16_t esc = w.subscribe("esc_status");
  const std::uint16_t all = w.subscribe("all_types");
  EXPECT_EQ(motors, 0);
  EXPECT_EQ(all, 3);
  const std::size_t columns = w.value_columns(motors).size();
  EXPECT_EQ(columns, 1u + 12 + 1);  // timestamp_sample, control[0..11], reversible_flags
  for (int k = 0; k < 50; ++k) {
    const std::uint64_t t = 1'700'000'000'000'000 + 10'000 * static_cast<std::uint64_t>(k);
    std::vector<double> v(columns, std::numeric_limits<double>::quiet_NaN());
    v[0] = static_cast<double>(t - 500);
    for (int m = 0; m < 4; ++m) v[1 + m] = 0.1 * m + 0.001 * k;
    v[13] = k % 4;
    w.append(motors, t, v);
    out.motor_times.push_back(t);
    out.motor_values.push_back(v);
    if (k == 20) {
      w.change_parameter("MPC_THR_HOVER", 0.6f);
      w.log(LogLevel::Warning, t, "rotor 1 failed");
      w.log(LogLevel::Info, t + 1, "tagged \x1b[32mcolour\x1b[0m", 7);
      w.dropout(30);
      w.sync();
    }
  }
  w.append(motors2, 1'700'000'000'000'001, std::vector<double>(columns, 0.0));
  Row r = w.row(esc);
  r.set_uint(r.field("timestamp"), 1'700'000'000'000'002).set("esc_count", 8).set("esc[7].esc_rpm", -12345);
  r.set("esc[0].esc_voltage", 16.5).set(r.field("esc[7].esc_power"), -100);
  w.append(r);
  Row a = w.row(all);
  a.set_uint(a.field("timestamp"), std::numeric_limits<std::uint64_t>::max())
      .set("a", -128)
      .set("b", 255)
      .set("c", -32768)
      .set("d", 65535)
      .set("e", -2147483648.0)
      .set("f", 4294967295.0)
      .set("g", -9223372036854775808.0)
      .set_uint(a.field("h"), std::numeric_limits<std::uint64_t>::max())
      .set("i", -std::numeric_limits<double>::infinity())
      .set("j", 1e300)
      .set("k", 1)
      .set("l[0]", 'h')
      .set("l[3]", 255);
  w.append(a);
  out.bytes = w.bytes();
  return out;
}

TEST(Writer, EverythingReadsBackAsWritten) {
  const Written written = write_everything();
  const FlightLog log = read_ulog(written.bytes, "written.ulg");
  EXPECT_EQ(log.version, kFileVersion);
  EXPECT_EQ(log.start_time_us, 1'700'000'000'000'000u);
  ASSERT_TRUE(log.flag_bits.has_value());
  EXPECT_EQ(log.flag_bits->compat[0], kCompatDefaultParameters);
  EXPECT_EQ(log.flag_bits->incompat, (std::array<std::uint8_t, 8>{}));

  std::vector<Format> formats = px4::all_formats();
  formats.push_back(kAllTypes);
  EXPECT_EQ(log.formats(), formats);

  EXPECT_EQ(log.info_text("sys_name"), "hamr");
  EXPECT_EQ(log.info.at("ver_sw_release"), InfoValue::of(std::uint32_t{0x010F00FF}));
  EXPECT_EQ(log.info.at("time_ref_utc").integer(), -3600);
  EXPECT_EQ(log.info_text("empty"), "");
  const auto& perf = log.multi_info.at("perf");
  ASSERT_EQ(perf.size(), 2u);
  EXPECT_EQ(perf[0], (std::vector<InfoValue>{InfoValue::text("part one, "), InfoValue::text("part two")}));
  EXPECT_EQ(perf[1], (std::vector<InfoValue>{InfoValue::text("second entry")}));

  EXPECT_EQ(log.parameters.size(), 2u);
  EXPECT_EQ(log.parameters.at("CA_ROTOR_COUNT"), ParamValue(std::int32_t{8}));
  EXPECT_EQ(log.parameters.at("MPC_THR_HOVER"), ParamValue(0.5f));
  EXPECT_EQ(log.default_parameters.system.at("MPC_THR_HOVER"), ParamValue(0.4f));
  EXPECT_EQ(log.default_parameters.system.at("CA_ROTOR_COUNT"), ParamValue(std::int32_t{4}));
  EXPECT_EQ(log.default_parameters.configuration.size(), 1u);
  const std::uint64_t t20 = written.motor_times[20];
  EXPECT_EQ(log.parameter_changes, (std::vector<ParameterChange>{{t20, "MPC_THR_HOVER", 0.6f}}));
  EXPECT_EQ(log.messages, (std::vector<LoggedMessage>{{'4', std::nullopt, t20, "rotor 1 failed"},
                                                      {'6', 7, t20 + 1, "tagged \x1b[32mcolour\x1b[0m"}}));
  EXPECT_EQ(log.dropouts, (std::vector<Dropout>{{t20, 30}}));
  EXPECT_EQ(log.sync_messages, 1u);

  const auto topics = log.topics();
  ASSERT_EQ(topics.size(), 4u);
  EXPECT_EQ(topics[1].name, "actuator_motors");
  EXPECT_EQ(topics[1].multi_id, 2);
  EXPECT_EQ(topics[1].rows, 1u);
  const Topic& motors = log.topic("actuator_motors");
  EXPECT_EQ(motors.timestamps(), written.motor_times);
  EXPECT_EQ(log.last_time_us, std::numeric_limits<std::uint64_t>::max());  // the all_types row
  const auto columns = motors.columns();
  for (std::size_t c = 1; c < columns.size(); ++c) {
    const std::vector<double> v = motors.column(columns[c].name);
    for (std::size_t k = 0; k < v.size(); ++k) {
      const double expected = columns[c].field.type == BasicType::Float
                                  ? static_cast<double>(static_cast<float>(written.motor_values[k][c - 1]))
                                  : written.motor_values[k][c - 1];
      if (std::isnan(expected)) {
        EXPECT_TRUE(std::isnan(v[k])) << columns[c].name;
      } else {
        EXPECT_EQ(v[k], expected) << columns[c].name << " row " << k;
      }
    }
  }

  const Topic& esc = log.topic("esc_status");
  EXPECT_EQ(esc.column("esc[7].esc_rpm"), std::vector<double>{-12345});
  EXPECT_EQ(esc.column("esc[0].esc_voltage"), std::vector<double>{16.5});
  EXPECT_EQ(esc.column("esc[7].esc_power"), std::vector<double>{-100});
  EXPECT_EQ(esc.column("esc[1].esc_rpm"), std::vector<double>{0});

  const Topic& all = log.topic("all_types");
  const auto value = [&](const char* path) { return all.column(path).at(0); };
  EXPECT_EQ(all.timestamps(), std::vector<std::uint64_t>{std::numeric_limits<std::uint64_t>::max()});
  EXPECT_EQ(value("a"), -128);
  EXPECT_EQ(value("b"), 255);
  EXPECT_EQ(value("c"), -32768);
  EXPECT_EQ(value("d"), 65535);
  EXPECT_EQ(value("e"), -2147483648.0);
  EXPECT_EQ(value("f"), 4294967295.0);
  EXPECT_EQ(value("g"), -9223372036854775808.0);
  EXPECT_EQ(load<std::uint64_t>(all.row(0).data() + all.field("h").offset), std::numeric_limits<std::uint64_t>::max());
  EXPECT_EQ(value("i"), -std::numeric_limits<double>::infinity());
  EXPECT_EQ(value("j"), 1e300);
  EXPECT_EQ(value("k"), 1);
  EXPECT_EQ(value("l[0]"), 'h');
  EXPECT_EQ(value("l[3]"), 255);
  EXPECT_EQ(log.skipped.unknown_type + log.skipped.unknown_msg_id + log.skipped.ignored, 0u);
}

TEST(Writer, DataMessagesLeaveOutTheTrailingPadding) {
  const Written written = write_everything();
  const Layouts layouts(px4::all_formats());
  const std::uint32_t logged = layouts[static_cast<std::size_t>(layouts.find("actuator_motors"))].logged_size;
  const std::vector<std::size_t> sizes = data_message_sizes(written.bytes);
  ASSERT_EQ(sizes.size(), 53u);  // 50 + 1 actuator_motors rows, one esc_status, one all_types
  EXPECT_EQ(sizes.front(), 2 + logged);
  EXPECT_EQ(logged, layouts[static_cast<std::size_t>(layouts.find("actuator_motors"))].size - 6);
}

TEST(Writer, Px4TopicsAreTheLayoutsOfARealPx4Log) {
  const FlightLog px4_log = read_ulog_file(HAMR_SOURCE_DIR "/tests/flightlog/data/sample_px4_events.ulg");
  for (const Format& f : px4::all_formats()) {
    SCOPED_TRACE(f.name);
    const int i = px4_log.layouts->find(f.name);
    ASSERT_GE(i, 0);
    EXPECT_EQ(px4_log.formats()[static_cast<std::size_t>(i)], f);
  }
}

TEST(Writer, SaveIsAtomicAndReadable) {
  const hamr::test::TempDir dir("ulog");
  UlogWriter w(5);
  w.add_format(px4::vehicle_attitude());
  const std::uint16_t att = w.subscribe("vehicle_attitude");
  w.append(att, 10, {9, 1, 0, 0, 0, 0, 0, 0, 0, 0});
  w.save(dir / "runs" / "attitude.ulg");
  EXPECT_EQ(hamr::test::listing(dir / "runs"), std::vector<std::string>{"attitude.ulg"});
  const FlightLog log = read_ulog_file((dir / "runs" / "attitude.ulg").string());
  EXPECT_EQ(log.topic("vehicle_attitude").column("q[0]"), std::vector<double>{1});
  EXPECT_EQ(log.topic("vehicle_attitude").column("timestamp_sample"), std::vector<double>{9});
  EXPECT_EQ(hamr::test::read_text(dir / "runs" / "attitude.ulg"), w.bytes());
}

TEST(Writer, MisuseIsRefusedAndWritesNothing) {
  UlogWriter w(0);
  w.add_format(px4::actuator_motors());
  w.add_format(parse_format("no_time:float x;"));
  const std::uint16_t m = w.subscribe("actuator_motors");
  const std::string before = w.bytes();
  const auto message = [](auto&& f) {
    try {
      f();
    } catch (const std::logic_error& e) {  // std::invalid_argument, std::out_of_range for a field path
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message([&] { w.add_format(parse_format("a:uint64_t timestamp;b x;")); }),
            "format 'a', field 'x': has the unknown type 'b'");
  EXPECT_EQ(message([&] { w.add_format(px4::actuator_motors()); }), "format 'actuator_motors': is defined twice");
  EXPECT_EQ(message([&] { w.subscribe("nothing"); }), "UlogWriter: no format 'nothing' to subscribe");
  EXPECT_EQ(message([&] { w.subscribe("no_time"); }), "UlogWriter: format 'no_time' has no 'uint64_t timestamp' field");
  EXPECT_EQ(message([&] { w.subscribe("actuator_motors"); }),
            "UlogWriter: format 'actuator_motors' with multi_id 0 is subscribed already");
  EXPECT_EQ(message([&] {
              w.append(m, 1, {1, 2, 3});
            }),
            "UlogWriter: msg_id 0 ('actuator_motors') takes 14 values besides the timestamp, got 3");
  std::vector<double> v(14, 0.0);
  v[13] = 70000;  // reversible_flags is a uint16_t
  EXPECT_EQ(message([&] { w.append(m, 1, v); }),
            "UlogWriter: reversible_flags: 70000 is not a whole number within the range of uint16_t");
  EXPECT_EQ(message([&] { w.append(7, 1, v); }), "UlogWriter: msg_id 7 is not subscribed");
  EXPECT_EQ(message([&] { w.add_info("bad name", "x"); }),
            "UlogWriter: the name 'bad name' is not a valid name ([a-zA-Z0-9_-/])");
  EXPECT_EQ(message([&] { w.add_info("long", std::string(70000, 'x')); }),
            "UlogWriter: the info message of 70017 bytes is longer than the 65535 a ULog message holds");
  EXPECT_EQ(message([&] { UlogWriter(0).change_parameter("X", 1.0f); }),
            "UlogWriter: a parameter change needs a subscription or logged string before it");
  EXPECT_EQ(message([&] { w.add_default_parameter("X", 1.0f, 0); }),
            "UlogWriter: default parameter 'X' needs a default type (bit 0 or 1)");
  Row r = w.row(m);
  EXPECT_THROW(r.set("control[12]", 1), std::out_of_range);
  EXPECT_EQ(message([&] { r.set_uint(r.field("reversible_flags"), std::uint64_t{1} << 60); }),
            "UlogWriter: 1152921504606846976 is outside the range of uint16_t (msg_id 0, byte 64)");
  EXPECT_EQ(w.bytes(), before);
}

// Appended data (incompat bit 0): the log was cut inside a message, then a
// crash dump was appended at the offset the flag bits name.
TEST(Writer, AppendedDataIsReadAfterTheCut) {
  UlogWriter w(0);
  w.add_format(px4::actuator_motors());
  const std::uint16_t m = w.subscribe("actuator_motors");
  for (int k = 0; k < 10; ++k) w.append(m, 100 + static_cast<std::uint64_t>(k), std::vector<double>(14, k));
  std::string bytes = w.bytes();
  bytes.resize(bytes.size() - 5);  // the last row is cut
  const std::uint64_t offset = bytes.size();
  bytes[16 + 3 + 8] = static_cast<char>(kIncompatDataAppended);
  std::memcpy(bytes.data() + 16 + 3 + 16, &offset, 8);
  // Appended: two more rows (the same msg_id) and a logged string.
  const Layouts layouts({px4::actuator_motors()});
  std::string row(2 + layouts[0].logged_size, '\0');
  for (std::uint64_t t : {200, 201}) {
    std::memcpy(row.data(), &m, 2);
    std::memcpy(row.data() + 2, &t, 8);
    bytes += hamr::test::le(static_cast<std::uint16_t>(row.size())) + "D" + row;
  }
  bytes += hamr::test::le(std::uint16_t{9 + 5}) + "L" + std::string("3") + hamr::test::le(std::uint64_t{202}) + "crash";
  const FlightLog log = read_ulog(bytes);
  EXPECT_EQ(log.topic("actuator_motors").timestamps(),
            (std::vector<std::uint64_t>{100, 101, 102, 103, 104, 105, 106, 107, 108, 200, 201}));
  EXPECT_EQ(log.skipped.cut_at_append, 1u);
  ASSERT_EQ(log.messages.size(), 1u);
  EXPECT_EQ(log.messages[0].text, "crash");
  EXPECT_FALSE(log.cut_end.has_value());
  EXPECT_EQ(log.flag_bits->appended_offsets[0], offset);
}

}  // namespace
