#pragma once
/// @file campaign.hpp
/// A loaded fault campaign: the campaign file, its mission, the compiled
/// airframe, the trajectory and the run plan, all checked and read-only.
/// Everything a run needs is here, so runs are independent of each other and
/// of the order (and the thread, or the process) that flies them.

#include <string>

#include "hamr/campaign/campaign_config.hpp"
#include "hamr/campaign/run_plan.hpp"
#include "hamr/compiler/compiled_airframe.hpp"
#include "hamr/mission/mission_config.hpp"
#include "hamr/sim/trajectory.hpp"

namespace hamr::campaign {

struct Campaign {
  CampaignConfig config;
  mission::MissionConfig mission;
  CompiledAirframe airframe;
  sim::Trajectory trajectory;
  RunPlan plan;
  /// fnv1a64_hex of the plan's canonical_text(), the CSV header and the bytes
  /// of the mission and airframe files: results of another fingerprint are
  /// never mixed into this campaign's.
  std::string fingerprint;
};

/// Loads and checks a campaign file, its mission and airframe, and builds the
/// plan. Throws hamr::InputError naming the file (campaign, mission or
/// airframe), the key and the problem.
Campaign load_campaign(const std::string& path);

}  // namespace hamr::campaign
