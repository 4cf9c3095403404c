#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "hamr/codegen/report.hpp"
#include "hamr/compiler/compiled_airframe.hpp"
#include "hamr/core/atomic_output.hpp"
#include "hamr/core/escape.hpp"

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
  cmd->add_option("-o,--output", opt->out, "Output directory (created if needed; written all at once at the end)")
      ->capture_default_str();
  cmd->add_option("-g,--gravity", opt->gravity, "Gravity [m/s^2]")
      ->capture_default_str()
      ->check(CLI::Validator(
          [](std::string& s) -> std::string {
            double g = 0.0;
            std::size_t used = 0;
            try {
              g = std::stod(s, &used);
            } catch (const std::exception&) {
              used = 0;
            }
            if (used != s.size() || !std::isfinite(g) || g <= 0.0) return "must be a finite number > 0, not '" + s + "'";
            return "";
          },
          "POSITIVE FINITE"));
  cmd->add_flag("-q,--quiet", opt->quiet, "Print nothing on success");
  cmd->add_flag("!--no-svg", opt->svg, "Do not render the RBD to SVG");
  cmd->callback([opt] {
    // The output directory first: created and writable before the compilation
    // (removed again when the input turns out to be bad).
    AtomicOutput out(opt->out);
    LoadOptions load;
    load.gravity = opt->gravity;
    const CompiledAirframe c = compile_airframe_file(opt->urdf, load);
    const codegen::WrittenOutputs w = codegen::write_outputs(c, out, opt->svg);
    out.commit();
    if (w.dot_missing) {
      std::fprintf(stderr, "hamr: warning: Graphviz dot is not on PATH: the RBD was not rendered to SVG (install "
                           "graphviz, or pass --no-svg)\n");
    }
    if (!opt->quiet) {
      std::cout << codegen::summary(c);
      for (const auto& p : w.files) std::cout << "  wrote " << printable(p.string()) << "\n";
    }
  });
}

}  // namespace hamr::cli
