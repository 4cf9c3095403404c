/// The airframe compiler: compile_airframe (B_str, ACAI of all rotors and of
/// every single failure, controllable quadrotors, rated and unbounded minimal
/// path/cut sets under the verdict rule of docs/verdict_rule.md, with their
/// boundary flags, structure function (40), meshes) on a
/// loaded airframe; load + compile from the file; and write_outputs (JSON,
/// generated header, RBD dot; no SVG).
/// Targets: octo_ppnnppnn < 50 ms, dodeca_y12 (12 rotors) < 2 s.

#include <benchmark/benchmark.h>
#include <stdlib.h>

#include <filesystem>
#include <string>

#include "hamr/codegen/report.hpp"
#include "hamr/compiler/compiled_airframe.hpp"

namespace {

std::string airframe_path(const char* name) { return std::string(HAMR_SOURCE_DIR) + "/airframes/" + name + ".urdf"; }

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

void BM_WriteOutputsNoSvg(benchmark::State& state, const char* name) {
  const hamr::CompiledAirframe c = hamr::compile_airframe_file(airframe_path(name));
  std::string templ = (std::filesystem::temp_directory_path() / "hamr-compiler-bench-XXXXXX").string();
  if (::mkdtemp(templ.data()) == nullptr) {
    state.SkipWithError("mkdtemp failed");
    return;
  }
  const std::filesystem::path dir = templ;
  for (auto _ : state) {
    auto written = hamr::codegen::write_outputs(c, dir, /*svg=*/false);
    benchmark::DoNotOptimize(written.data());
  }
  std::error_code ec;
  std::filesystem::remove_all(dir, ec);
}

BENCHMARK_CAPTURE(BM_CompileAirframe, octo_ppnnppnn, "octo_ppnnppnn")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_CompileAirframe, dodeca_y12, "dodeca_y12")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_CompileAirframeFile, octo_ppnnppnn, "octo_ppnnppnn")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_CompileAirframeFile, dodeca_y12, "dodeca_y12")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_WriteOutputsNoSvg, octo_ppnnppnn, "octo_ppnnppnn")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_WriteOutputsNoSvg, dodeca_y12, "dodeca_y12")->Unit(benchmark::kMillisecond);

}  // namespace
