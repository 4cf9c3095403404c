#pragma once
// Shared helpers of the hamr::campaign tests: temporary directories, campaign
// files written from YAML text, the short test mission (tests/campaign/data/
// short_mission.yaml: the reference octorotor and controller of Salazar et
// al. 2020 on a 150 s path) and the reference campaign.

#include <atomic>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include "hamr/campaign/campaign.hpp"
#include "hamr/core/error.hpp"

#include "expect_input_error.hpp"
#include "test_files.hpp"

namespace hamr::campaign::test {

namespace fs = std::filesystem;

inline const std::string kShortMission = HAMR_CAMPAIGN_TEST_DATA "/short_mission.yaml";
inline const std::string kReferenceCampaign = HAMR_SOURCE_DIR "/examples/octorotor_reference/campaign.yaml";
inline const std::string kReferenceMission = HAMR_SOURCE_DIR "/examples/octorotor_reference/mission.yaml";

using hamr::test::read_text;
using hamr::test::TempDir;
using hamr::test::write_text;

/// Writes a campaign file dir/name: "mission: <mission>" followed by `body`.
inline std::string write_campaign(const TempDir& dir, const std::string& name, const std::string& body,
                                  const std::string& mission = kShortMission) {
  const fs::path p = dir.path() / name;
  write_text(p, "mission: " + mission + "\n" + body);
  return p.string();
}

using hamr::test::expect_input_error;

}  // namespace hamr::campaign::test
