#include "hamr/autopilot/export.hpp"

#include "hamr/autopilot/ardupilot_script.hpp"
#include "hamr/autopilot/betaflight_cli.hpp"
#include "hamr/autopilot/px4_parameters.hpp"
#include "hamr/codegen/generated_header.hpp"

namespace hamr::autopilot {

ExportedFile export_airframe(const CompiledAirframe& c, Autopilot autopilot) {
  const std::string base = codegen::identifier(c.airframe.name);
  switch (autopilot) {
    case Autopilot::PX4: return {base + "_px4.params", px4_parameters(c)};
    case Autopilot::ArduPilot: return {base + "_ardupilot.lua", ardupilot_script(c)};
    case Autopilot::Betaflight: return {base + "_betaflight.txt", betaflight_cli(c)};
  }
  return {};
}

}  // namespace hamr::autopilot
