#include "hamr/autopilot/export.hpp"

#include "hamr/autopilot/ardupilot_script.hpp"
#include "hamr/autopilot/betaflight_cli.hpp"
#include "hamr/autopilot/px4_parameters.hpp"
#include "hamr/core/file_names.hpp"

namespace hamr::autopilot {

std::vector<ExportedFile> export_airframe(const CompiledAirframe& c, Autopilot autopilot,
                                          const ExportOptions& options) {
  const std::string base = file_name_part(c.airframe.name, c.airframe.source_file, "robot name");
  switch (autopilot) {
    case Autopilot::PX4: return {{base + "_px4.params", px4_parameters(c, options)}};
    case Autopilot::ArduPilot: {
      std::vector<ExportedFile> files{{base + "_ardupilot.parm", ardupilot_parameters(c, options)}};
      if (ardupilot_needs_script(c, options)) files.push_back({base + "_ardupilot.lua", ardupilot_script(c, options)});
      return files;
    }
    case Autopilot::Betaflight: return {{base + "_betaflight.txt", betaflight_cli(c, options)}};
  }
  return {};
}

}  // namespace hamr::autopilot
