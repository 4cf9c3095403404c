// libFuzzer target: hamr::mission::load_mission on arbitrary bytes written to
// a per-process temporary file. Expected outcome: a MissionConfig or
// hamr::InputError. Any other exception, a crash or a sanitizer report is a bug.
// A successfully loaded mission is also checked against an 8-rotor airframe
// (validate_for), which must also succeed or throw hamr::InputError.

#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"
#include "hamr/mission/mission_config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static hamr::fuzz::TempInputFile file("fuzz_mission", ".yaml");
  const std::string& path = file.write(data, size);
  hamr::fuzz::expect_success_or_input_error("fuzz_mission", [&] {
    const hamr::mission::MissionConfig m = hamr::mission::load_mission(path);
    hamr::mission::validate_for(m, 8);
  });
  return 0;
}
