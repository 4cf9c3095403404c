// libFuzzer target: hamr::mission::load_observation (the observation file of
// `hamr calibrate --observed`) on arbitrary bytes, written to a per-process
// temporary file as CSV or as YAML (the first byte chooses; the rest is the
// file). Expected outcome: an Observation or hamr::InputError whose message
// is one line. A loaded observation must observe something, within its
// ranges: R_s_tf finite in (0, 1] (an observed 0 made the fit's cost inf),
// every observed time finite in [0, t_f]. Any other exception, a crash or a
// sanitizer report is a bug.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "fuzz_support.hpp"
#include "hamr/mission/calibration_fit.hpp"
#include "hamr/mission/calibration_report.hpp"

namespace {

constexpr int kRotors = 8;
constexpr double kFinalTime = 684.0;

[[noreturn]] void fail(const char* what) {
  std::fprintf(stderr, "fuzz_observations: %s\n", what);
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static hamr::fuzz::TempInputFile csv("fuzz_observations", ".csv");
  static hamr::fuzz::TempInputFile yaml("fuzz_observations", ".yaml");
  if (size == 0) return 0;
  const bool as_csv = (data[0] & 1) == 0;
  const std::string& path = (as_csv ? csv : yaml).write(data + 1, size - 1);
  try {
    const hamr::mission::Observation o = hamr::mission::load_observation(path, kRotors, kFinalTime);
    bool any = o.R_s_tf.has_value();
    if (o.R_s_tf && !(std::isfinite(*o.R_s_tf) && *o.R_s_tf > 0.0 && *o.R_s_tf <= 1.0)) fail("R_s_tf outside (0, 1]");
    if (o.t_m.size() != static_cast<std::size_t>(kRotors)) fail("t_m not one entry per rotor");
    for (const auto& m : o.t_m) {
      any = any || m.observed;
      if (m.time && !(std::isfinite(*m.time) && *m.time >= 0.0 && *m.time <= kFinalTime)) fail("t_m outside [0, t_f]");
    }
    if (!any) fail("an observation that observes nothing");
  } catch (const hamr::InputError& e) {
    if (std::string(e.what()).find('\n') != std::string::npos) fail("a message of more than one line");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz_observations: unexpected exception (not hamr::InputError): %s\n", e.what());
    std::abort();
  }
  return 0;
}
