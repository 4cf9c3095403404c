#pragma once
// Shared helpers of the hamr assess tests: a shortened copy of the reference
// mission (its reliability section unchanged), its runs flown with their
// traces and written as ULogs the way `hamr mission --ulog` writes them, and
// a copy of a log rewritten through the writer with its rows edited.

#include <yaml-cpp/yaml.h>

#include <functional>
#include <string>
#include <vector>

#include "hamr/autopilot/px4_log.hpp"
#include "hamr/compiler/compiled_airframe.hpp"
#include "hamr/flightlog/ulog_reader.hpp"
#include "hamr/flightlog/ulog_writer.hpp"
#include "hamr/mission/flights.hpp"
#include "hamr/mission/mission_config.hpp"
#include "hamr/mission/run.hpp"
#include "hamr/mission/run_ulog.hpp"
#include "test_files.hpp"

namespace hamr::assess::test {

namespace fs = std::filesystem;

inline const std::string kReferenceMission = HAMR_SOURCE_DIR "/examples/octorotor_reference/mission.yaml";
inline const std::string kSitlLog = HAMR_SOURCE_DIR "/tests/flightlog/data/sample_px4_events.ulg";
inline const std::string kVtolLog = HAMR_SOURCE_DIR "/tests/flightlog/data/sample_log_small.ulg";

/// The reference mission shortened: a 20 m x 10 m field at 5 m in 120 s,
/// fault-free and with rotor 1 blocked at 60 s, cases Nominal and B*. The
/// airframe, controller and reliability sections are the reference's.
inline std::string write_short_mission(const fs::path& dir) {
  YAML::Node root = YAML::LoadFile(kReferenceMission);
  root["airframe"] = HAMR_SOURCE_DIR "/airframes/octo_ppnnppnn.urdf";
  YAML::Node t = root["trajectory"];
  t["field_length"] = 20;
  t["field_width"] = 10;
  t["altitude"] = 5;
  t["duration"] = 120;
  YAML::Node scenarios;
  scenarios["fault_free"]["faults"] = YAML::Node(YAML::NodeType::Sequence);
  scenarios["fault_free"]["cases"].push_back("Nominal");
  scenarios["fault_free"]["cases"].push_back("B*");
  YAML::Node fault;
  fault["rotor"] = 1;
  fault["time"] = 60.0;
  fault["effectiveness"] = 0.0;
  scenarios["faulty"]["faults"].push_back(fault);
  scenarios["faulty"]["cases"].push_back("Nominal");
  scenarios["faulty"]["cases"].push_back("B*");
  root["scenarios"] = scenarios;
  YAML::Emitter e;
  e << root;
  const fs::path p = dir / "short_mission.yaml";
  hamr::test::write_text(p, std::string(e.c_str()) + "\n");
  return p.string();
}

/// What `hamr mission --ulog` gives a run's log: the project's version and
/// the airframe's parameters as the export writes them.
inline mission::RunUlogOptions ulog_options(const CompiledAirframe& c) {
  return {"test", autopilot::px4_log_parameters(c)};
}

/// The short mission's runs, flown once per test program with their traces,
/// and their ULogs.
struct FlownMission {
  std::string file;
  mission::MissionConfig config;
  CompiledAirframe airframe;
  std::vector<mission::RunResult> runs;
  std::vector<std::string> logs;  ///< the ULog bytes of each run
};

inline const FlownMission& flown_short_mission() {
  static const hamr::test::TempDir dir("assess");
  static const FlownMission f = [] {
    FlownMission out;
    out.file = write_short_mission(dir.path());
    out.config = mission::load_mission(out.file);
    out.airframe = compile_airframe_file(out.config.airframe);
    const mission::MissionModel model = mission::make_mission_model(out.config, out.airframe);
    mission::FlyOptions options;
    options.record_trace = true;
    out.runs = mission::fly_mission(model, 0, {}, options);
    for (const mission::RunResult& r : out.runs)
      out.logs.push_back(mission::run_ulog(r, model, ulog_options(out.airframe)));
    return out;
  }();
  return f;
}

/// A copy of `log` written again through the writer: its info, parameters,
/// formats, every topic's rows (edit(topic name, columns, values) may change
/// the values of a row, in the writer's column order) and logged messages.
inline std::string rewrite(
    const flightlog::FlightLog& log,
    const std::function<void(const std::string&, const std::vector<flightlog::Column>&, std::vector<double>&)>& edit) {
  flightlog::UlogWriter w(log.start_time_us);
  for (const auto& [name, value] : log.info) w.add_info(name, value);
  for (const auto& [name, value] : log.parameters) w.add_parameter(name, value);
  for (const flightlog::Format& f : log.formats()) w.add_format(f);
  for (const flightlog::Topic& t : log.subscriptions) {
    const std::uint16_t id = w.subscribe(t.name(), t.multi_id());
    const std::vector<flightlog::Column> columns = w.value_columns(id);
    std::vector<std::vector<double>> values;
    for (const flightlog::Column& c : columns) values.push_back(t.column(c.field));
    std::vector<double> row(columns.size());
    for (std::size_t k = 0; k < t.size(); ++k) {
      for (std::size_t c = 0; c < columns.size(); ++c) row[c] = values[c][k];
      edit(t.name(), columns, row);
      w.append(id, t.timestamps()[k], row);
    }
  }
  for (const flightlog::LoggedMessage& m : log.messages) {
    w.log(static_cast<flightlog::LogLevel>(m.level), m.time_us, m.text, m.tag);
  }
  return w.bytes();
}

}  // namespace hamr::assess::test
