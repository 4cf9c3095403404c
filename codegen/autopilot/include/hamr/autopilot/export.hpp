#pragma once
/// @file export.hpp
/// One entry point for `hamr export`: the file an autopilot takes for a
/// compiled airframe, with its name. Names come from the airframe name
/// through the one name -> file-name mapping (hamr::file_name_part:
/// [A-Za-z0-9_-] only), as for `hamr compile`'s outputs:
///   px4         NAME_px4.params     (px4_parameters.hpp)
///   ardupilot   NAME_ardupilot.lua  (ardupilot_script.hpp)
///   betaflight  NAME_betaflight.txt (betaflight_cli.hpp)

#include <string>

#include "hamr/autopilot/autopilot_frames.hpp"
#include "hamr/compiler/compiled_airframe.hpp"

namespace hamr::autopilot {

struct ExportedFile {
  std::string file_name;  ///< without directory
  std::string text;
};

/// The export of c for the autopilot. Throws hamr::InputError for what the
/// autopilot cannot represent (see each writer).
ExportedFile export_airframe(const CompiledAirframe& c, Autopilot autopilot);

}  // namespace hamr::autopilot
