// libFuzzer target: hamr::campaign::load_campaign_config on arbitrary bytes
// written to a per-process temporary file. Expected outcome: a CampaignConfig
// or hamr::InputError. Any other exception, a crash or a sanitizer report is a
// bug. A successfully loaded campaign is also checked (validate_for) against
// the reference mission (examples/octorotor_reference/mission.yaml, 8 rotors),
// loaded once; that check must also succeed or throw hamr::InputError.

#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"
#include "hamr/campaign/campaign_config.hpp"
#include "hamr/mission/mission_config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const hamr::mission::MissionConfig reference =
      hamr::mission::load_mission(HAMR_SOURCE_DIR "/examples/octorotor_reference/mission.yaml");
  static hamr::fuzz::TempInputFile file("fuzz_campaign", ".yaml");
  const std::string& path = file.write(data, size);
  hamr::fuzz::expect_success_or_input_error("fuzz_campaign", [&] {
    const hamr::campaign::CampaignConfig c = hamr::campaign::load_campaign_config(path);
    hamr::campaign::validate_for(c, reference, 8);
  });
  return 0;
}
