#include "hamr/campaign/campaign.hpp"

#include "hamr/campaign/results_csv.hpp"
#include "hamr/core/error.hpp"
#include "hamr/core/input_limits.hpp"
#include "hamr/mission/run.hpp"

namespace hamr::campaign {

Campaign load_campaign(const std::string& path) {
  CampaignConfig config = load_campaign_config(path);
  mission::MissionConfig m = mission::load_mission(config.mission);
  LoadOptions load;
  load.gravity = m.gravity;
  CompiledAirframe airframe = compile_airframe_file(m.airframe, load);
  const int n = airframe.rotor_count();
  mission::validate_for(m, n);
  validate_for(config, m, n);
  if (!airframe.structure) throw InputError(m.airframe, "airframe", "has no controllable rotor set; nothing to fly");
  mission::MissionModel model = mission::make_mission_model(std::move(m), std::move(airframe));
  RunPlan plan = make_plan(config, model.config, model.airframe);
  std::string fingerprint = fnv1a64_hex(canonical_text(plan) + "csv " + csv_header(n) + "\nmission\n" +
                                        read_input_file(model.config.file, limits::kYamlFile) + "\nairframe\n" +
                                        read_input_file(model.config.airframe, limits::kAirframeFile));
  return Campaign{std::move(config), std::move(model), std::move(plan), std::move(fingerprint)};
}

}  // namespace hamr::campaign
