/// The airframe compiler: compile_airframe (B_str, ACAI of all rotors and of
/// every single failure, controllable quadrotors, rated and unbounded minimal
/// path/cut sets under the verdict rule of docs/verdict_rule.md, with their
/// boundary flags, structure function (40), meshes) on a
/// loaded airframe; load + compile from the file; and write_outputs (JSON,
/// generated header, RBD dot; no SVG).
/// Targets: octo_ppnnppnn < 50 ms, dodeca_y12 (12 rotors) < 2 s, each
/// large airframe of issue 25 (tests/data/large_airframes, 16 to 20 rotors)
/// < 1 s. The growth with the rotor count: BM_CompileRing/n, a flat ring of
/// n alternating rotors of total thrust-to-weight 5 (test_airframes.hpp).

#include <benchmark/benchmark.h>
#include <stdlib.h>

#include <filesystem>
#include <string>

#include "hamr/codegen/report.hpp"
#include "hamr/compiler/compiled_airframe.hpp"
#include "test_airframes.hpp"

namespace {

std::string airframe_path(const char* name) {
  const std::string shipped = std::string(HAMR_SOURCE_DIR) + "/airframes/" + name + ".urdf";
  return std::filesystem::exists(shipped)
             ? shipped
             : std::string(HAMR_SOURCE_DIR) + "/tests/data/large_airframes/" + name + ".urdf";
}

/// A flat ring of n alternating rotors, 1 kg per rotor, total thrust-to-weight 5.
hamr::Airframe ring(int n) {
  std::string spins;
  for (int k = 0; k < n; ++k) spins += k % 2 == 0 ? 'P' : 'N';
  const double mass = n, g = 9.81;
  return hamr::test::planar_multirotor("ring" + std::to_string(n), spins, mass, g, 0.05 * n, 0.016, 5.0 * mass * g / n);
}

void BM_CompileRing(benchmark::State& state) {
  const hamr::Airframe af = ring(static_cast<int>(state.range(0)));
  std::size_t paths = 0, nodes = 0;
  for (auto _ : state) {
    hamr::CompiledAirframe c = hamr::compile_airframe(af);
    paths = c.rated.min_path_sets.size();
    nodes = c.structure ? c.structure->diagram().decision_nodes() : 0;
    benchmark::DoNotOptimize(c.healthy.acai);
  }
  state.counters["path_sets"] = static_cast<double>(paths);
  state.counters["diagram_nodes"] = static_cast<double>(nodes);
}
BENCHMARK(BM_CompileRing)->Arg(8)->Arg(12)->Arg(16)->Arg(18)->Arg(20)->Arg(22)->Arg(24)->Unit(benchmark::kMillisecond);

void BM_CompileAirframe(benchmark::State& state, const char* name) {
  const hamr::Airframe af = hamr::load_airframe(airframe_path(name));
  for (auto _ : state) {
    hamr::CompiledAirframe c = hamr::compile_airframe(af);  // the copy of af is negligible
    benchmark::DoNotOptimize(c.healthy.acai);
  }
}

void BM_CompileAirframeFile(benchmark::State& state, const char* name) {
  const std::string path = airframe_path(name);
  for (auto _ : state) {
    hamr::CompiledAirframe c = hamr::compile_airframe_file(path);
    benchmark::DoNotOptimize(c.healthy.acai);
  }
}

/// write_outputs without or with the SVG (Graphviz dot on PATH; the drawing of a large airframe is grouped).
void write_outputs_bench(benchmark::State& state, const char* name, bool svg) {
  const hamr::CompiledAirframe c = hamr::compile_airframe_file(airframe_path(name));
  std::string templ = (std::filesystem::temp_directory_path() / "hamr-compiler-bench-XXXXXX").string();
  if (::mkdtemp(templ.data()) == nullptr) {
    state.SkipWithError("mkdtemp failed");
    return;
  }
  const std::filesystem::path dir = templ;
  for (auto _ : state) {
    auto written = hamr::codegen::write_outputs(c, dir, svg);
    benchmark::DoNotOptimize(written.data());
  }
  std::error_code ec;
  std::filesystem::remove_all(dir, ec);
}

void BM_WriteOutputsNoSvg(benchmark::State& state, const char* name) { write_outputs_bench(state, name, false); }
void BM_WriteOutputsWithSvg(benchmark::State& state, const char* name) { write_outputs_bench(state, name, true); }

BENCHMARK_CAPTURE(BM_CompileAirframe, octo_ppnnppnn, "octo_ppnnppnn")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_CompileAirframe, dodeca_y12, "dodeca_y12")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_CompileAirframeFile, octo_ppnnppnn, "octo_ppnnppnn")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_CompileAirframeFile, dodeca_y12, "dodeca_y12")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_WriteOutputsNoSvg, octo_ppnnppnn, "octo_ppnnppnn")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_WriteOutputsNoSvg, dodeca_y12, "dodeca_y12")->Unit(benchmark::kMillisecond);
#define HAMR_LARGE_AIRFRAME(NAME)                                                      \
  BENCHMARK_CAPTURE(BM_CompileAirframe, NAME, #NAME)->Unit(benchmark::kMillisecond);   \
  BENCHMARK_CAPTURE(BM_WriteOutputsNoSvg, NAME, #NAME)->Unit(benchmark::kMillisecond); \
  BENCHMARK_CAPTURE(BM_WriteOutputsWithSvg, NAME, #NAME)->Unit(benchmark::kMillisecond);
HAMR_LARGE_AIRFRAME(ring16_tw33)
HAMR_LARGE_AIRFRAME(coax16_8arms)
HAMR_LARGE_AIRFRAME(ring18_tw25)
HAMR_LARGE_AIRFRAME(tworing18_6_12)
HAMR_LARGE_AIRFRAME(ring20_tw5)

}  // namespace
