#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "airframe_arguments.hpp"
#include "commands.hpp"
#include "option_checks.hpp"
#include "hamr/autopilot/export.hpp"
#include "hamr/compiler/compiled_airframe.hpp"
#include "hamr/core/atomic_output.hpp"
#include "hamr/core/escape.hpp"
#include "hamr/core/input_limits.hpp"

namespace hamr::cli {

void add_export_command(CLI::App& app) {
  struct Options {
    AirframeArguments airframe;
    std::string format;
    std::string motor_order = "stock";
    bool mirrored = false;
    std::string out = ".";
    bool quiet = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("export",
                                     "Export an airframe to an autopilot: PX4 parameters, an ArduPilot "
                                     "motor-matrix script or a Betaflight custom mixer");
  cmd->add_option("urdf", opt->airframe.urdf, "Airframe description (URDF with RotorS motor blocks)")->required();
  cmd->add_option("-f,--format", opt->format, "px4 | ardupilot | betaflight")->required();
  cmd->add_option("--motor-order", opt->motor_order,
                  "stock: the autopilot's own motor numbering where the airframe is one of its stock frames; "
                  "urdf: motor i = URDF rotor i")
      ->capture_default_str();
  cmd->add_flag("--mirrored-spins", opt->mirrored,
                "Export an airframe whose spins mirror a stock frame's in the stock motor order anyway");
  cmd->add_option("--name", opt->airframe.name, "Airframe name in place of the URDF's robot name (file names)");
  cmd->add_option("-o,--output", opt->out, "Output directory (created if needed)")->capture_default_str();
  cmd->add_option("-g,--gravity", opt->airframe.gravity, "Gravity [m/s^2] (hover point of the failure verdicts)")
      ->capture_default_str()
      ->transform(real_in(limits::kGravity));
  cmd->add_option("--margin", opt->airframe.margin,
                  "Verdict margin epsilon [N] of hamr's verdicts, as for hamr compile")
      ->transform(real_in(limits::kNonNegative));
  cmd->add_flag("-q,--quiet", opt->quiet, "Print nothing on success");
  cmd->callback([opt] {
    // The output directory first (created and writable, removed again on bad
    // input), then everything is produced before the file is put in place.
    const autopilot::Autopilot target = autopilot::parse_autopilot(opt->format);
    autopilot::ExportOptions options;
    options.motor_order = autopilot::parse_motor_order(opt->motor_order);
    options.allow_mirrored = opt->mirrored;
    AtomicOutput out(opt->out);
    const CompiledAirframe c = compile_airframe(opt->airframe);
    for (const autopilot::ExportedFile& file : autopilot::export_airframe(c, target, options)) {
      out.write(file.file_name, file.text);
    }
    const std::vector<std::filesystem::path> written = out.commit();
    if (!opt->quiet) {
      for (const auto& p : written) std::cout << "wrote " << printable(p.string()) << "\n";
    }
  });
}

}  // namespace hamr::cli
