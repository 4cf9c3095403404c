// The reader against an independent one: for the two public PX4 logs of
// tests/flightlog/data, hamr finds exactly what pyulog found
// (reference_pyulog.json, written by pyulog from the PX4/pyulog repository;
// data/README.md): start and last timestamps, every topic with data, its
// multi_id and sample count, the parameter count and the listed parameters,
// the ver_* and sys_name info, the logged-string and dropout counts, and
// min/max/mean/NaN count of every channel of actuator_motors and
// actuator_outputs. The only tolerance: pyulog's mean is numpy's float32
// mean, hamr's the double mean of the same float32 values (1e-6 relative).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <tuple>

#include "hamr/flightlog/ulog_reader.hpp"

namespace {

using hamr::flightlog::FlightLog;
using nlohmann::json;

const std::string kData = HAMR_SOURCE_DIR "/tests/flightlog/data/";

const json& reference() {
  static const json j = [] {
    std::ifstream in(kData + "reference_pyulog.json");
    return json::parse(in);
  }();
  return j;
}

class Reference : public ::testing::TestWithParam<std::string> {
 protected:
  const json& ref() const { return reference().at(GetParam()); }
  const FlightLog& log() const {
    static std::map<std::string, FlightLog> logs;
    auto it = logs.find(GetParam());
    if (it == logs.end()) it = logs.emplace(GetParam(), hamr::flightlog::read_ulog_file(kData + GetParam())).first;
    return it->second;
  }
};

TEST_P(Reference, Timestamps) {
  EXPECT_EQ(log().start_time_us, ref().at("start_timestamp_us").get<std::uint64_t>());
  EXPECT_EQ(log().last_time_us, ref().at("last_timestamp_us").get<std::uint64_t>());
  EXPECT_FALSE(log().cut_end.has_value());
}

TEST_P(Reference, TopicsWithTheirInstancesAndSampleCounts) {
  std::set<std::tuple<std::string, int, std::size_t>> expected, found;
  for (const json& t : ref().at("topics"))
    expected.emplace(t[0].get<std::string>(), t[1].get<int>(), t[2].get<std::size_t>());
  for (const auto& t : log().topics()) {
    if (t.rows > 0) found.emplace(t.name, t.multi_id, t.rows);
  }
  EXPECT_EQ(found, expected);
  EXPECT_EQ(log().skipped.unknown_msg_id, 0u);
}

TEST_P(Reference, Parameters) {
  EXPECT_EQ(log().parameters.size(), ref().at("parameter_count").get<std::size_t>());
  for (const auto& [name, value] : ref().at("parameters_selected").items()) {
    SCOPED_TRACE(name);
    const auto it = log().parameters.find(name);
    ASSERT_NE(it, log().parameters.end());
    if (value.is_number_integer()) {
      ASSERT_TRUE(std::holds_alternative<std::int32_t>(it->second));
      EXPECT_EQ(std::get<std::int32_t>(it->second), value.get<std::int64_t>());
    } else {
      ASSERT_TRUE(std::holds_alternative<float>(it->second));
      EXPECT_EQ(static_cast<double>(std::get<float>(it->second)), value.get<double>());
    }
  }
}

TEST_P(Reference, Info) {
  for (const auto& [key, value] : ref().at("info").items()) {
    SCOPED_TRACE(key);
    const auto it = log().info.find(key);
    ASSERT_NE(it, log().info.end());
    if (value.is_string()) {
      EXPECT_EQ(log().info_text(key), value.get<std::string>());
    } else {
      EXPECT_FALSE(it->second.is_text());
      EXPECT_EQ(it->second.integer(), value.get<std::int64_t>());
    }
  }
}

TEST_P(Reference, LoggedStringsAndDropouts) {
  EXPECT_EQ(log().messages.size(), ref().at("logged_messages").get<std::size_t>());
  EXPECT_EQ(log().dropouts.size(), ref().at("dropouts").get<std::size_t>());
}

TEST_P(Reference, ActuatorChannelStatistics) {
  ASSERT_FALSE(ref().at("series").empty());
  for (const auto& [key, series] : ref().at("series").items()) {
    SCOPED_TRACE(key);
    const std::string name = key.substr(0, key.find('/'));
    const int multi_id = std::stoi(key.substr(key.find('/') + 1));
    const auto& topic = log().topic(name, static_cast<std::uint8_t>(multi_id));
    ASSERT_EQ(topic.size(), series.at("samples").get<std::size_t>());
    EXPECT_EQ(topic.timestamps().front(), series.at("timestamp_first_last_us")[0].get<std::uint64_t>());
    EXPECT_EQ(topic.timestamps().back(), series.at("timestamp_first_last_us")[1].get<std::uint64_t>());
    ASSERT_FALSE(series.at("fields").empty());
    for (const auto& [field, stats] : series.at("fields").items()) {
      SCOPED_TRACE(field);
      const std::vector<double> v = topic.column(field);
      double lo = std::numeric_limits<double>::infinity(), hi = -lo, sum = 0.0;
      std::size_t nan = 0;
      for (double x : v) {
        if (std::isnan(x)) {
          ++nan;
          continue;
        }
        lo = std::min(lo, x);
        hi = std::max(hi, x);
        sum += x;
      }
      EXPECT_EQ(nan, stats.at("nan_count").get<std::size_t>());
      if (nan == v.size()) {  // pyulog: null, hamr prints no NaN as a result
        EXPECT_TRUE(stats.at("min").is_null() && stats.at("max").is_null() && stats.at("mean").is_null());
        continue;
      }
      EXPECT_EQ(lo, stats.at("min").get<double>());
      EXPECT_EQ(hi, stats.at("max").get<double>());
      const double mean = sum / static_cast<double>(v.size() - nan), expected = stats.at("mean").get<double>();
      EXPECT_NEAR(mean, expected, 1e-6 * std::max(1.0, std::fabs(expected)));
    }
  }
}

INSTANTIATE_TEST_SUITE_P(PyulogTestLogs, Reference, ::testing::Values("sample_px4_events.ulg", "sample_log_small.ulg"),
                         [](const auto& info) { return info.param.substr(0, info.param.find('.')); });

// Beyond the reference: properties of both logs the specification states,
// which a wrong offset, a lost padding field or a misread nested format would
// break (nothing here is a value copied from the file).
TEST_P(Reference, SpecificationProperties) {
  for (const auto& topic : log().subscriptions) {
    SCOPED_TRACE(topic.name());
    // "The timestamp must always be monotonic increasing for a message series."
    EXPECT_TRUE(std::is_sorted(topic.timestamps().begin(), topic.timestamps().end()));
    const auto columns = topic.columns();
    ASSERT_FALSE(columns.empty());
    EXPECT_EQ(columns.front().name, "timestamp");
    for (const auto& c : columns) {
      EXPECT_EQ(c.name.find("_padding"), std::string::npos) << c.name;
      EXPECT_LE(c.field.offset + hamr::flightlog::type_size(c.field.type), topic.row_size());
      EXPECT_EQ(topic.field(c.name), c.field) << c.name;  // every listed name reads back as itself
    }
    if (!topic.empty()) {
      EXPECT_EQ(topic.column("timestamp").back(), static_cast<double>(topic.timestamps().back()));
    }
  }
  for (const auto& m : log().messages) {
    EXPECT_NE(hamr::flightlog::log_level_name(m.level), "UNKNOWN");
    EXPECT_GE(m.time_us, log().start_time_us);
  }
  for (const auto& [key, lists] : log().multi_info) {  // a continued entry keeps its type
    for (const auto& list : lists) {
      for (const auto& v : list) EXPECT_EQ(v.type, list.front().type) << key;
    }
  }
}

// A nested format with a padding field before it: esc_status holds esc_report[8].
TEST(ReferenceLog, NestedFormatColumns) {
  const FlightLog log = hamr::flightlog::read_ulog_file(kData + "sample_px4_events.ulg");
  const auto& esc = log.topic("esc_status");
  ASSERT_GT(esc.size(), 0u);
  const auto report = log.layouts->find("esc_report");
  ASSERT_GE(report, 0);
  const std::uint32_t report_size = (*log.layouts)[static_cast<std::size_t>(report)].size;
  const auto first = esc.field("esc[0].esc_rpm"), last = esc.field("esc[7].esc_rpm");
  EXPECT_EQ(last.offset - first.offset, 7 * report_size);
  EXPECT_EQ(first.type, hamr::flightlog::BasicType::Int32);
  EXPECT_EQ(esc.column("esc[7].esc_rpm").size(), esc.size());
  EXPECT_THROW(esc.field("esc[8].esc_rpm"), std::out_of_range);
  EXPECT_THROW(esc.field("esc[0]"), std::out_of_range);
  EXPECT_THROW(esc.field("_padding0"), std::out_of_range);
}

}  // namespace
