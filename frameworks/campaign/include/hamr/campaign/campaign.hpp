#pragma once
/// @file campaign.hpp
/// A loaded fault campaign: the campaign file, the model of its mission
/// (mission/mission_model.hpp: configuration, compiled airframe, trajectory,
/// controller) and the run plan, all checked and read-only.
/// Everything a run needs is here, so runs are independent of each other and
/// of the order (and the thread, or the process) that flies them.

#include <string>

#include "hamr/campaign/campaign_config.hpp"
#include "hamr/campaign/run_plan.hpp"
#include "hamr/mission/mission_model.hpp"

namespace hamr::campaign {

struct Campaign {
  CampaignConfig config;
  /// The mission every run flies (its scenarios are not used): one model,
  /// each run's differences in its scenario and mission::FlyOptions.
  mission::MissionModel model;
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
