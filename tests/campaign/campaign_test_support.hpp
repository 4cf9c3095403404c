#pragma once
// Shared helpers of the hamr::campaign tests: temporary directories, campaign
// files written from YAML text, the short test mission (tests/campaign/data/
// short_mission.yaml: the reference octorotor and controller of Salazar et
// al. 2020 on a 150 s path) and the reference campaign.

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include <gtest/gtest.h>
#include <unistd.h>

#include "hamr/campaign/campaign.hpp"
#include "hamr/campaign/executor.hpp"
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

/// A stand-in for mission::fly that simulates nothing (the tests of the
/// drivers and the store count and move runs; the flights themselves are
/// tested in executor_test.cpp): a run whose faults include rotor 1 loses
/// control 0.5 s after the fault, every other run keeps control to 150 s;
/// R_s(t_f) = 1 / (1 + the number of faults). Each call first sleeps `pause`.
inline Flight quick_flight(std::chrono::milliseconds pause = std::chrono::milliseconds(0)) {
  return [pause](const mission::MissionContext&, const mission::ScenarioConfig& s, const mission::CaseConfig& cc) {
    if (pause.count() > 0) std::this_thread::sleep_for(pause);
    mission::RunResult r;
    r.scenario = s.name;
    r.case_name = cc.name;
    r.final_time = 150.0;
    r.R_s_tf = 1.0 / (1.0 + static_cast<double>(s.faults.size()));
    for (const auto& f : s.faults) {
      if (f.rotor == 1) {
        r.lost_control_at = f.time + 0.5;
        r.lost_control_reason = "attitude limit exceeded";
        r.final_time = *r.lost_control_at;
      }
    }
    r.steps = 100;
    return r;
  };
}

}  // namespace hamr::campaign::test
