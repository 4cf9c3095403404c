// ULog read throughput (hamr::flightlog), target >= 200 MB/s on one core:
//  - the real PX4 SITL log of the tests (1.6 MB, 31 s, 84 subscriptions),
//    from memory and from its file (read_input_file included);
//  - a synthetic hour: actuator_motors and vehicle_local_position at 100 Hz
//    each (720 000 rows), written by hamr's writer into memory.
// And the writer on that hour, for the cost of logging a run.
#include <benchmark/benchmark.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "hamr/flightlog/px4_topics.hpp"
#include "hamr/flightlog/ulog_reader.hpp"
#include "hamr/flightlog/ulog_writer.hpp"

namespace {

using namespace hamr::flightlog;

const std::string kSitlLog = HAMR_SOURCE_DIR "/tests/flightlog/data/sample_px4_events.ulg";

std::string file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// One hour at 100 Hz of actuator_motors (4 motors of 12 channels, NaN for
/// the rest) and vehicle_local_position.
std::string synthetic_hour() {
  UlogWriter w(1'000'000);
  w.add_format(px4::actuator_motors());
  w.add_format(px4::vehicle_local_position());
  w.add_info("sys_name", "hamr");
  const std::uint16_t motors = w.subscribe("actuator_motors");
  const std::uint16_t position = w.subscribe("vehicle_local_position");
  std::vector<double> m(w.value_columns(motors).size(), NAN), p(w.value_columns(position).size(), 0.0);
  for (int k = 0; k < 360'000; ++k) {
    const std::uint64_t t = 1'000'000 + 10'000 * static_cast<std::uint64_t>(k);
    m[0] = static_cast<double>(t);
    for (int i = 1; i <= 4; ++i) m[i] = 0.5 + 0.1 * std::sin(1e-3 * k + i);
    m.back() = 0;
    w.append(motors, t, m);
    p[0] = static_cast<double>(t);
    p[5] = std::sin(1e-4 * k);
    w.append(position, t + 1, p);
  }
  return w.bytes();
}

const std::string& hour() {
  static const std::string bytes = synthetic_hour();
  return bytes;
}

void BM_ReadSitlLog_Memory(benchmark::State& state) {
  const std::string bytes = file_bytes(kSitlLog);
  for (auto _ : state) benchmark::DoNotOptimize(read_ulog(bytes, kSitlLog));
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * bytes.size()));
}
BENCHMARK(BM_ReadSitlLog_Memory)->Unit(benchmark::kMillisecond);

void BM_ReadSitlLog_File(benchmark::State& state) {
  const std::size_t size = file_bytes(kSitlLog).size();
  for (auto _ : state) benchmark::DoNotOptimize(read_ulog_file(kSitlLog));
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * size));
}
BENCHMARK(BM_ReadSitlLog_File)->Unit(benchmark::kMillisecond);

void BM_ReadSyntheticHour_Memory(benchmark::State& state) {
  const std::string& bytes = hour();
  for (auto _ : state) benchmark::DoNotOptimize(read_ulog(bytes, "synthetic"));
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * bytes.size()));
  state.counters["MB"] = static_cast<double>(bytes.size()) / 1e6;
}
BENCHMARK(BM_ReadSyntheticHour_Memory)->Unit(benchmark::kMillisecond);

void BM_WriteSyntheticHour(benchmark::State& state) {
  std::size_t size = 0;
  for (auto _ : state) {
    const std::string bytes = synthetic_hour();
    size = bytes.size();
    benchmark::DoNotOptimize(bytes.data());
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * size));
}
BENCHMARK(BM_WriteSyntheticHour)->Unit(benchmark::kMillisecond);

}  // namespace
