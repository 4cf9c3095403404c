#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "hamr/core/input_limits.hpp"
#include "option_checks.hpp"
#include "hamr/codegen/report.hpp"
#include "hamr/compiler/compiled_airframe.hpp"

namespace hamr::cli {

void add_compile_command(CLI::App& app) {
  struct Options {
    std::string urdf;
    std::string out = ".";
    double gravity = 9.81;
    bool quiet = false;
    bool svg = true;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("compile", "Compile an airframe URDF into B_str, controllability, "
                                                "path/cut sets, meshes, RBD and generated C++");
  cmd->add_option("urdf", opt->urdf, "Airframe description (URDF with RotorS motor blocks)")->required();
  cmd->add_option("-o,--output", opt->out, "Output directory (created if needed)")->capture_default_str();
  cmd->add_option("-g,--gravity", opt->gravity, "Gravity [m/s^2]")
      ->capture_default_str()
      ->transform(real_in(limits::kGravity));
  cmd->add_flag("-q,--quiet", opt->quiet, "Print nothing on success");
  cmd->add_flag("!--no-svg", opt->svg, "Do not render the RBD to SVG");
  cmd->callback([opt] {
    LoadOptions load;
    load.gravity = opt->gravity;
    const CompiledAirframe c = compile_airframe_file(opt->urdf, load);
    const auto written = codegen::write_outputs(c, opt->out, opt->svg);
    if (!opt->quiet) {
      std::cout << codegen::summary(c);
      for (const auto& p : written) std::cout << "  wrote " << p.string() << "\n";
    }
  });
}

}  // namespace hamr::cli
