/// Airframe loading: URDF parse (tinyxml2 + urdfdom), frame composition,
/// exact composite mass properties, finalize(); and the loader's cost in the
/// depth of the joint tree (a chain of N links, tests/support/chain_urdf.hpp),
/// beside the cost of urdfdom's own parse of the same text, which the loader
/// cannot avoid (urdfdom parses the XML again with TinyXML 1 and builds its
/// model), and of tinyxml2's parse.

#include <benchmark/benchmark.h>
#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

#include <fstream>
#include <sstream>
#include <string>

#include "chain_urdf.hpp"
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

// The whole loader on a chain of N links (massless, or 1 mg each: then the
// exact composite-mass sums have N + 5 terms). Linear: time / N constant.
// Chains above limits::kMaxLinks load with LoadOptions::max_links raised.
void BM_LoadChain(benchmark::State& state) {
  const std::string xml = hamr::test::chain_urdf(static_cast<int>(state.range(0)), state.range(1) ? 1e-6 : 0.0);
  hamr::LoadOptions options;
  options.max_links = 200'000;
  for (auto _ : state) {
    hamr::Airframe af = hamr::load_airframe_from_string(xml, "chain.urdf", options);
    benchmark::DoNotOptimize(af.B_str.data());
  }
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_LoadChain)
    ->ArgsProduct({{1'000, 10'000, 100'000}, {0, 1}})
    ->ArgNames({"links", "masses"})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

// urdfdom alone on the same text (its share of BM_LoadChain).
void BM_UrdfdomParseChain(benchmark::State& state) {
  const std::string xml = hamr::test::chain_urdf(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(xml);
    benchmark::DoNotOptimize(model.get());
  }
}
BENCHMARK(BM_UrdfdomParseChain)->Arg(1'000)->Arg(10'000)->Arg(100'000)->Unit(benchmark::kMillisecond)->Iterations(3);

// tinyxml2 alone on the same text (the loader's own XML parse).
void BM_Tinyxml2ParseChain(benchmark::State& state) {
  const std::string xml = hamr::test::chain_urdf(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    tinyxml2::XMLDocument doc;
    benchmark::DoNotOptimize(doc.Parse(xml.data(), xml.size()));
  }
}
BENCHMARK(BM_Tinyxml2ParseChain)->Arg(1'000)->Arg(10'000)->Arg(100'000)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
