#include "hamr/campaign/campaign.hpp"

#include "hamr/campaign/results.hpp"
#include "hamr/core/error.hpp"
#include "hamr/core/input_limits.hpp"
#include "hamr/mission/run.hpp"

namespace hamr::campaign {

Campaign load_campaign(const std::string& path) {
  Campaign c;
  c.config = load_campaign_config(path);
  c.mission = mission::load_mission(c.config.mission);
  LoadOptions load;
  load.gravity = c.mission.gravity;
  c.airframe = compile_airframe_file(c.mission.airframe, load);
  const int n = c.airframe.rotor_count();
  mission::validate_for(c.mission, n);
  validate_for(c.config, c.mission, n);
  if (!c.airframe.structure) {
    throw InputError(c.mission.airframe, "airframe", "has no controllable rotor set; nothing to fly");
  }
  mission::check_controller(c.mission, c.airframe.airframe);
  c.trajectory = mission::make_trajectory(c.mission);
  c.plan = make_plan(c.config, c.mission, c.airframe);
  c.fingerprint = fnv1a64_hex(canonical_text(c.plan) + "csv " + csv_header(n) + "\nmission\n" +
                              read_input_file(c.mission.file, limits::kYamlFile) + "\nairframe\n" +
                              read_input_file(c.mission.airframe, limits::kAirframeFile));
  return c;
}

}  // namespace hamr::campaign
