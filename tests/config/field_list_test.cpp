// The field lists of the per-flight settings (hamr/config/field_list.hpp,
// flight_settings.hpp): the reader and the canonical text follow one list,
// so a key the list names is read and fingerprinted, and one it does not
// name is refused.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "hamr/config/field_list.hpp"
#include "hamr/config/flight_settings.hpp"
#include "hamr/core/error.hpp"

namespace hamr::config {
namespace {

/// Writes, for every field of a list, a YAML line `key: VALUE` with a valid
/// value other than the struct's default (groups as nested maps), and the
/// canonical words those values must give.
class ValueChooser {
 public:
  std::string yaml, words;

  void number(const std::string& key, double value, Rule rule) {
    const double v = rule == Rule::Any ? -value - 1.5 : (value == 0.375 ? 0.625 : 0.375);
    add(key, number_text(v));
  }
  void number(const std::string& key, double value, const Bounded& b) {
    const double v = value == b.bounds.lo ? b.bounds.hi : b.bounds.lo;
    add(key, number_text(v));
  }
  template <class I>
  void whole(const std::string& key, I value, long long lo, long long hi) {
    add(key, std::to_string(static_cast<long long>(value) == hi ? lo : hi));
  }
  template <class E, std::size_t N>
  void choice(const std::string& key, E value, const EnumNames<E, N>& names) {
    for (const auto& [v, name] : names.entries) {
      if (v != value) {
        add(key, std::string(name));
        return;
      }
    }
  }
  template <class S>
  void group(const std::string& key, const S& value) {
    ValueChooser inner;
    visit_fields(value, inner);
    yaml += key + ": {" + inner.yaml + "}, ";
    words += (words.empty() ? "" : " ") + inner.words;
  }

 private:
  void add(const std::string& key, const std::string& value) {
    yaml += key + ": " + value + ", ";
    words += (words.empty() ? "" : " ") + value;
  }
};

YamlMap map_of(const std::string& text, YAML::Node& holder) {
  holder = load_yaml_text("m: {" + text + "}\n", "test.yaml");
  return YamlMap(holder, "test.yaml", "").map("m");
}

/// Every field of T's list, given a non-default value in a map, is read into
/// the struct and appears in its canonical text in list order.
template <class T>
void expect_every_field_read_and_written() {
  const T defaults{};
  ValueChooser chooser;
  visit_fields(defaults, chooser);
  ASSERT_FALSE(chooser.yaml.empty());
  YAML::Node holder;
  const YamlMap m = map_of(chooser.yaml, holder);
  T read{};
  const FieldReader reader(m);
  visit_fields(read, reader);
  reader.done();
  EXPECT_EQ(fields_text(read), chooser.words) << chooser.yaml;
  EXPECT_NE(fields_text(read), fields_text(defaults));
}

TEST(FieldList, EveryFieldOfEverySettingIsReadAndWritten) {
  expect_every_field_read_and_written<sim::ImuNoise>();
  expect_every_field_read_and_written<sim::WhiteNoise>();
  expect_every_field_read_and_written<PlantConfig>();
  expect_every_field_read_and_written<SensorsConfig>();
  expect_every_field_read_and_written<estimation::ResidualDetectorParameters>();
  expect_every_field_read_and_written<estimation::RpmDetectorParameters>();
}

TEST(FieldList, AbsentKeysKeepTheDefaults) {
  YAML::Node holder;
  const YamlMap m = map_of("", holder);
  estimation::ResidualDetectorParameters r;
  const FieldReader reader(m);
  visit_fields(r, reader);
  reader.done();
  EXPECT_EQ(fields_text(r), fields_text(estimation::ResidualDetectorParameters{}));
}

TEST(FieldList, UnknownKeysAndBrokenRulesNameTheKey) {
  const auto message = [](const std::string& text) -> std::string {
    YAML::Node holder;
    const YamlMap m = map_of(text, holder);
    estimation::ResidualDetectorParameters r;
    try {
      const FieldReader reader(m);
      visit_fields(r, reader);
      reader.done();
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(message("min_los: 0.2").find("m.min_los"), std::string::npos) << message("min_los: 0.2");
  EXPECT_NE(message("min_loss: 1").find("m.min_loss: must lie in (0, 1)"), std::string::npos) << message("min_loss: 1");
  EXPECT_NE(message("revision_time: -1").find("m.revision_time: must be non-negative"), std::string::npos);
  EXPECT_NE(message("confirmation_samples: 101").find("m.confirmation_samples"), std::string::npos);
  EXPECT_NE(message("false_alarm_rate: 0").find("m.false_alarm_rate"), std::string::npos);
  EXPECT_EQ(message("min_loss: 0.5, warmup_time: 0"), "");
}

// The named text of a sensors setting: each field after its key, a group's
// values after the group's key (the format of the campaign plan's settings).
TEST(FieldList, SensorsTextNamesItsFields) {
  SensorsConfig s;
  s.enabled = true;
  const std::string t = settings_text(s);
  EXPECT_EQ(t.rfind("sensors imu_gnss seed 1 estimator kalman alignment 30 gyroscope ", 0), 0u) << t;
  EXPECT_NE(t.find(" tilt "), std::string::npos) << t;
  EXPECT_NE(t.find(" heading "), std::string::npos) << t;
  EXPECT_EQ(settings_text(SensorsConfig{}), "sensors none");
  EXPECT_EQ(settings_text(PlantConfig{}), "plant none inf");
}

}  // namespace
}  // namespace hamr::config
