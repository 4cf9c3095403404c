#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "hamr/autopilot/export.hpp"
#include "hamr/compiler/compiled_airframe.hpp"
#include "hamr/core/atomic_output.hpp"
#include "hamr/core/escape.hpp"

namespace hamr::cli {

void add_export_command(CLI::App& app) {
  struct Options {
    std::string urdf;
    std::string format;
    std::string out = ".";
    double gravity = 9.81;
    bool quiet = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("export", "Export an airframe to an autopilot: PX4 parameters, an ArduPilot "
                                               "motor-matrix script or a Betaflight custom mixer");
  cmd->add_option("urdf", opt->urdf, "Airframe description (URDF with RotorS motor blocks)")->required();
  cmd->add_option("-f,--format", opt->format, "px4 | ardupilot | betaflight")->required();
  cmd->add_option("-o,--output", opt->out, "Output directory (created if needed)")->capture_default_str();
  cmd->add_option("-g,--gravity", opt->gravity, "Gravity [m/s^2] (hover point of the failure verdicts)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_flag("-q,--quiet", opt->quiet, "Print nothing on success");
  cmd->callback([opt] {
    // The output directory first (created and writable, removed again on bad
    // input), then everything is produced before the file is put in place.
    const autopilot::Autopilot target = autopilot::parse_autopilot(opt->format);
    AtomicOutput out(opt->out);
    LoadOptions load;
    load.gravity = opt->gravity;
    const CompiledAirframe c = compile_airframe_file(opt->urdf, load);
    const autopilot::ExportedFile file = autopilot::export_airframe(c, target);
    out.write(file.file_name, file.text);
    const std::vector<std::filesystem::path> written = out.commit();
    if (!opt->quiet) {
      for (const auto& p : written) std::cout << "wrote " << printable(p.string()) << "\n";
    }
  });
}

}  // namespace hamr::cli
