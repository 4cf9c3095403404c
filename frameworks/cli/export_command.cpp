#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "hamr/autopilot/export.hpp"
#include "hamr/codegen/report.hpp"
#include "hamr/compiler/compiled_airframe.hpp"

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
    // Everything is checked and produced before anything is written.
    const autopilot::Autopilot target = autopilot::parse_autopilot(opt->format);
    LoadOptions load;
    load.gravity = opt->gravity;
    const CompiledAirframe c = compile_airframe_file(opt->urdf, load);
    const autopilot::ExportedFile file = autopilot::export_airframe(c, target);
    const std::filesystem::path dir(opt->out);
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) throw std::runtime_error(dir.string() + ": cannot create output directory: " + ec.message());
    codegen::write_files_atomically({{dir / file.file_name, file.text}});
    if (!opt->quiet) std::cout << "wrote " << (dir / file.file_name).string() << "\n";
  });
}

}  // namespace hamr::cli
