#pragma once
/// @file export.hpp
/// One entry point for `hamr export`: the files an autopilot takes for a
/// compiled airframe, with their names. Names come from the airframe name
/// through the one name -> file-name mapping (hamr::file_name_part:
/// [A-Za-z0-9_-] only), as for `hamr compile`'s outputs:
///   px4         NAME_px4.params                         (px4_parameters.hpp)
///   ardupilot   NAME_ardupilot.parm, NAME_ardupilot.lua (ardupilot_script.hpp;
///               the script only for a custom mix, not for a stock frame in
///               stock order)
///   betaflight  NAME_betaflight.txt                     (betaflight_cli.hpp)
/// Motor order and the stock-frame decision: stock_frames.hpp.

#include <string>
#include <vector>

#include "hamr/autopilot/autopilot_frames.hpp"
#include "hamr/autopilot/stock_frames.hpp"
#include "hamr/compiler/compiled_airframe.hpp"

namespace hamr::autopilot {

struct ExportedFile {
  std::string file_name;  ///< without directory
  std::string text;
};

/// The export of c for the autopilot, its main file first (the .params, the
/// .parm, the CLI text). Throws hamr::InputError for what the autopilot
/// cannot represent (see each writer) and for mirrored spins in stock order
/// without options.allow_mirrored.
std::vector<ExportedFile> export_airframe(const CompiledAirframe& c, Autopilot autopilot,
                                          const ExportOptions& options = {});

}  // namespace hamr::autopilot
