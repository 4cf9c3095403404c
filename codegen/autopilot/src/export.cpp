#include "hamr/autopilot/export.hpp"

#include "hamr/autopilot/ardupilot_script.hpp"
#include "hamr/autopilot/betaflight_cli.hpp"
#include "hamr/autopilot/px4_parameters.hpp"
#include "hamr/core/file_names.hpp"

namespace hamr::autopilot {

ExportedFile export_airframe(const CompiledAirframe& c, Autopilot autopilot) {
  const std::string base = file_name_part(c.airframe.name, c.airframe.source_file, "robot name");
  switch (autopilot) {
    case Autopilot::PX4: return {base + "_px4.params", px4_parameters(c)};
    case Autopilot::ArduPilot: return {base + "_ardupilot.lua", ardupilot_script(c)};
    case Autopilot::Betaflight: return {base + "_betaflight.txt", betaflight_cli(c)};
  }
  return {};
}

}  // namespace hamr::autopilot
