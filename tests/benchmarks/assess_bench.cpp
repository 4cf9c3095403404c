// hamr assess on a one-hour log at 100 Hz (target: < 1 s): the reference
// octorotor's 8 rotors in actuator_motors and vehicle_local_position at
// 100 Hz each (720 000 rows), armed and in the air from the first row to the
// last, written by hamr's writer into memory. The core is what the command
// does between the file's bytes and the report: the read, the thrusts of the
// flight, the replay of (34)-(37) with R_S at every sample.
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>
#include <vector>

#include "hamr/assess/assessment.hpp"
#include "hamr/assess/flight_thrusts.hpp"
#include "hamr/flightlog/px4_topics.hpp"
#include "hamr/flightlog/ulog_reader.hpp"
#include "hamr/flightlog/ulog_writer.hpp"
#include "hamr/mission/mission_config.hpp"

namespace {

using namespace hamr;

constexpr int kRows = 360'000;  // 1 h at 100 Hz

std::string flight_hour() {
  flightlog::UlogWriter w(0);
  for (const flightlog::Format& f : flightlog::px4::all_formats()) w.add_format(f);
  const std::uint16_t armed = w.subscribe("actuator_armed"), land = w.subscribe("vehicle_land_detected");
  const std::uint16_t motors = w.subscribe("actuator_motors"), position = w.subscribe("vehicle_local_position");
  flightlog::Row a = w.row(armed), l = w.row(land);
  w.append(a.set("armed", 1));
  w.append(l.set("landed", 0));
  std::vector<double> m(w.value_columns(motors).size(), NAN), p(w.value_columns(position).size(), 0.0);
  for (int k = 0; k < kRows; ++k) {
    const std::uint64_t t = 10'000 * static_cast<std::uint64_t>(k + 1);
    const double s = 1e-2 * k;  // [s]
    m[0] = static_cast<double>(t);
    // Hover with manoeuvres (0.05 Hz) and jitter (7 Hz).
    for (int i = 1; i <= 8; ++i) m[i] = 0.4 + 0.1 * std::sin(0.3 * s + i) + 0.005 * std::sin(44.0 * s + 3 * i);
    m.back() = 0;
    w.append(motors, t, m);
    p[0] = static_cast<double>(t);
    w.append(position, t, p);
  }
  const std::uint64_t end = 10'000 * static_cast<std::uint64_t>(kRows);
  a.set_uint(a.field("timestamp"), end).set("armed", 0);
  l.set_uint(l.field("timestamp"), end).set("landed", 1);
  w.append(l);
  w.append(a);
  return w.bytes();
}

struct Fixture {
  std::string bytes = flight_hour();
  CompiledAirframe airframe = compile_airframe_file(HAMR_SOURCE_DIR "/airframes/octo_ppnnppnn.urdf");
  assess::AssessOptions options = [] {
    assess::AssessOptions o;
    o.parameters = mission::load_mission(HAMR_SOURCE_DIR "/examples/octorotor_reference/mission.yaml").reliability;
    return o;
  }();
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

void BM_AssessHour(benchmark::State& state) {
  const Fixture& f = fixture();
  for (auto _ : state) {
    const flightlog::FlightLog log = flightlog::read_ulog(f.bytes, "hour.ulg");
    const assess::FlightThrusts thrusts = assess::flight_thrusts(log, f.airframe.airframe.u_max());
    benchmark::DoNotOptimize(assess::assess(thrusts, f.airframe, f.options, "hour.ulg"));
  }
  state.counters["MB"] = static_cast<double>(f.bytes.size()) / 1e6;
  state.counters["samples"] = kRows;
}
BENCHMARK(BM_AssessHour)->Unit(benchmark::kMillisecond);

void BM_AssessHour_ThrustsOnly(benchmark::State& state) {
  const Fixture& f = fixture();
  const flightlog::FlightLog log = flightlog::read_ulog(f.bytes, "hour.ulg");
  for (auto _ : state) benchmark::DoNotOptimize(assess::flight_thrusts(log, f.airframe.airframe.u_max()));
}
BENCHMARK(BM_AssessHour_ThrustsOnly)->Unit(benchmark::kMillisecond);

void BM_AssessHour_ReplayOnly(benchmark::State& state) {
  const Fixture& f = fixture();
  const assess::FlightThrusts thrusts =
      assess::flight_thrusts(flightlog::read_ulog(f.bytes, "hour.ulg"), f.airframe.airframe.u_max());
  for (auto _ : state) benchmark::DoNotOptimize(assess::assess(thrusts, f.airframe, f.options, "hour.ulg"));
}
BENCHMARK(BM_AssessHour_ReplayOnly)->Unit(benchmark::kMillisecond);

void BM_AssessHour_Resampled10Hz(benchmark::State& state) {
  const Fixture& f = fixture();
  const assess::FlightThrusts thrusts =
      assess::flight_thrusts(flightlog::read_ulog(f.bytes, "hour.ulg"), f.airframe.airframe.u_max());
  assess::AssessOptions o = f.options;
  o.resample_hz = 10.0;
  for (auto _ : state) benchmark::DoNotOptimize(assess::assess(thrusts, f.airframe, o, "hour.ulg"));
}
BENCHMARK(BM_AssessHour_Resampled10Hz)->Unit(benchmark::kMillisecond);

}  // namespace
