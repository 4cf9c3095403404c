/// Airframe loading: URDF parse (tinyxml2 + urdfdom), frame composition,
/// exact composite mass properties, finalize().

#include <benchmark/benchmark.h>

#include <fstream>
#include <sstream>
#include <string>

#include "hamr/airframe/urdf_loader.hpp"

namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void BM_LoadAirframeFromString(benchmark::State& state, const char* name) {
  const std::string path = std::string(HAMR_SOURCE_DIR) + "/airframes/" + name + ".urdf";
  const std::string xml = slurp(path);
  for (auto _ : state) {
    hamr::Airframe af = hamr::load_airframe_from_string(xml, path);
    benchmark::DoNotOptimize(af.B_str.data());
  }
}

BENCHMARK_CAPTURE(BM_LoadAirframeFromString, octo_ppnnppnn, "octo_ppnnppnn")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_LoadAirframeFromString, dodeca_y12, "dodeca_y12")->Unit(benchmark::kMicrosecond);

}  // namespace
