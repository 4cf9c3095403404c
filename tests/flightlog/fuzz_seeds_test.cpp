// The seed corpus of tests/fuzz/fuzz_ulog: small logs written by hamr's
// writer, cut variants of them and the first 96 KiB of the SITL log of
// data/. The committed files (tests/fuzz/seeds/fuzz_ulog) must be what this
// test makes, and each reads as its name says; to rewrite them after a
// change of the writer:
//   HAMR_WRITE_FUZZ_SEEDS=1 build/bin/flightlog_test --gtest_filter='FuzzSeeds.*'
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>

#include "hamr/flightlog/px4_topics.hpp"
#include "hamr/flightlog/ulog_reader.hpp"
#include "hamr/flightlog/ulog_writer.hpp"
#include "test_files.hpp"

namespace {

using namespace hamr::flightlog;

const std::filesystem::path kSeeds = HAMR_SOURCE_DIR "/tests/fuzz/seeds/fuzz_ulog";

std::string minimal_log() {
  UlogWriter w(100);
  w.add_format(parse_format("t:uint64_t timestamp;float x;uint8_t[4] _padding0;"));
  const std::uint16_t t = w.subscribe("t");
  for (int k = 0; k < 3; ++k) w.append(t, 200 + static_cast<std::uint64_t>(k), {0.5 * k});
  return w.bytes();
}

/// Every PX4 topic of px4_topics.hpp with one row, and every other message kind.
std::string px4_topics_log() {
  UlogWriter w(1'000'000);
  for (const Format& f : px4::all_formats()) w.add_format(f);
  w.add_info("sys_name", "hamr");
  w.add_info("ver_sw_release", InfoValue::of(std::uint32_t{0x010F0000}));
  w.add_multi_info("boot", InfoValue::text("first "));
  w.add_multi_info("boot", InfoValue::text("second"), true);
  w.add_parameter("CA_ROTOR_COUNT", std::int32_t{4});
  w.add_parameter("MPC_THR_HOVER", 0.5f);
  w.add_default_parameter("MPC_THR_HOVER", 0.4f, 3);
  std::uint64_t t = 1'000'100;
  for (const Format& f : px4::all_formats()) {
    if (f.name == "esc_report") continue;  // nested in esc_status only
    const std::uint16_t id = w.subscribe(f.name);
    w.append(id, t++, std::vector<double>(w.value_columns(id).size(), 1.0));
  }
  w.log(LogLevel::Warning, t, "rotor 1 failed");
  w.log(LogLevel::Info, t, "tagged", 3);
  w.change_parameter("MPC_THR_HOVER", 0.6f);
  w.dropout(20);
  w.sync();
  return w.bytes();
}

/// minimal_log() cut inside its last row, with two rows appended (incompat bit 0).
std::string appended_log() {
  std::string bytes = minimal_log();
  bytes.resize(bytes.size() - 3);
  const std::uint64_t offset = bytes.size();
  bytes[16 + 3 + 8] = static_cast<char>(kIncompatDataAppended);
  std::memcpy(bytes.data() + 16 + 3 + 16, &offset, 8);
  const std::string cut = minimal_log();
  return bytes + cut.substr(cut.size() - 2 * 17);  // its last two data messages (3 + 2 + 12 bytes each)
}

std::map<std::string, std::string> seeds() {
  const std::string px4 = px4_topics_log();
  const std::string sitl = hamr::test::read_text(HAMR_SOURCE_DIR "/tests/flightlog/data/sample_px4_events.ulg");
  return {
      {"minimal.ulg", minimal_log()},
      {"px4_topics.ulg", px4},
      {"px4_topics_cut_data.ulg", px4.substr(0, px4.size() - 40)},
      {"px4_topics_cut_last_byte.ulg", px4.substr(0, px4.size() - 1)},
      {"px4_topics_cut_definitions.ulg", px4.substr(0, 200)},
      {"appended.ulg", appended_log()},
      {"sitl_first_96k.ulg", sitl.substr(0, 96 * 1024)},
  };
}

TEST(FuzzSeeds, AreWhatTheWriterWrites) {
  const bool write = std::getenv("HAMR_WRITE_FUZZ_SEEDS") != nullptr;
  if (write) std::filesystem::create_directories(kSeeds);
  for (const auto& [name, bytes] : seeds()) {
    SCOPED_TRACE(name);
    if (write) hamr::test::write_text(kSeeds / name, bytes);
    EXPECT_EQ(hamr::test::read_text(kSeeds / name), bytes);
  }
  EXPECT_EQ(hamr::test::listing(kSeeds).size(), seeds().size());
}

TEST(FuzzSeeds, ReadAsTheirNamesSay) {
  for (const auto& [name, bytes] : seeds()) {
    SCOPED_TRACE(name);
    if (name.find("cut_definitions") != std::string::npos) {
      EXPECT_THROW(read_ulog(bytes), hamr::InputError);
      continue;
    }
    const FlightLog log = read_ulog(bytes);
    EXPECT_EQ(log.cut_end.has_value(), name.find("cut") != std::string::npos || name.find("sitl") != std::string::npos);
    EXPECT_FALSE(log.subscriptions.empty());
  }
  const FlightLog appended = read_ulog(appended_log());
  EXPECT_EQ(appended.topic("t").timestamps(), (std::vector<std::uint64_t>{200, 201, 201, 202}));
  EXPECT_EQ(appended.skipped.cut_at_append, 1u);
}

}  // namespace
