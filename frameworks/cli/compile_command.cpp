#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "airframe_arguments.hpp"
#include "commands.hpp"
#include "hamr/core/input_limits.hpp"
#include "option_checks.hpp"
#include "hamr/codegen/report.hpp"
#include "hamr/compiler/compiled_airframe.hpp"
#include "hamr/core/atomic_output.hpp"
#include "hamr/core/escape.hpp"

namespace hamr::cli {

void add_compile_command(CLI::App& app) {
  struct Options {
    AirframeArguments airframe;
    std::string out = ".";
    bool quiet = false;
    bool svg = true;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("compile",
                                     "Compile an airframe URDF into B_str, controllability, "
                                     "path/cut sets, meshes, RBD and generated C++");
  cmd->add_option("urdf", opt->airframe.urdf, "Airframe description (URDF with RotorS motor blocks)")->required();
  cmd->add_option("-o,--output", opt->out, "Output directory (created if needed; written all at once at the end)")
      ->capture_default_str();
  cmd->add_option("-g,--gravity", opt->airframe.gravity, "Gravity [m/s^2]")
      ->capture_default_str()
      ->transform(real_in(limits::kGravity));
  cmd->add_option("--margin", opt->airframe.margin,
                  "Verdict margin epsilon [N]: a rotor set is controllable iff rank 4 and ACAI > epsilon "
                  "(default 6 delta F, docs/verdict_rule.md; 0: exact verdicts on the numbers as given)")
      ->transform(real_in(limits::kNonNegative));
  cmd->add_option("--name", opt->airframe.name,
                  "Airframe name in place of the URDF's robot name: the output file names and the generated "
                  "header's namespace (hamr_add_airframe's NAME; must pass hamr's name rule unchanged)");
  cmd->add_flag("-q,--quiet", opt->quiet, "Print nothing on success");
  cmd->add_flag("!--no-svg", opt->svg, "Do not render the RBD to SVG");
  cmd->callback([opt] {
    // The output directory first: created and writable before the compilation
    // (removed again when the input turns out to be bad).
    AtomicOutput out(opt->out);
    const CompiledAirframe c = compile_airframe(opt->airframe);
    const codegen::WrittenOutputs w = codegen::write_outputs(c, out, opt->svg);
    out.commit();
    if (w.dot_missing) {
      std::fprintf(stderr,
                   "hamr: warning: Graphviz dot is not on PATH: the RBD was not rendered to SVG (install "
                   "graphviz, or pass --no-svg)\n");
    }
    if (!w.dot_timed_out.empty()) {
      std::fprintf(stderr,
                   "hamr: warning: Graphviz dot %s: the RBD was not rendered to SVG (the other outputs, "
                   "the DOT file among them, are written)\n",
                   w.dot_timed_out.c_str());
    }
    if (!opt->quiet) {
      std::cout << codegen::summary(c);
      for (const auto& p : w.files) std::cout << "  wrote " << printable(p.string()) << "\n";
    }
  });
}

}  // namespace hamr::cli
