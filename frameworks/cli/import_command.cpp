#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "commands.hpp"
#include "option_checks.hpp"
#include "hamr/autopilot/px4_import.hpp"
#include "hamr/autopilot/qgc_parameter_file.hpp"
#include "hamr/core/atomic_output.hpp"
#include "hamr/core/error.hpp"
#include "hamr/core/escape.hpp"
#include "hamr/core/input_limits.hpp"

namespace hamr::cli {

void add_import_command(CLI::App& app) {
  struct Options {
    std::string file;
    std::string format;
    std::string out = ".";
    std::optional<std::string> name;
    std::optional<double> mass;
    std::vector<double> inertia;
    double gravity = 9.81;
    bool quiet = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("import",
                                     "Import an airframe from an autopilot: PX4 control-allocation "
                                     "parameters (a QGroundControl .params file) -> NAME.urdf");
  cmd->add_option("params", opt->file, "PX4 parameter file (QGroundControl .params)")->required();
  cmd->add_option("-f,--format", opt->format, "px4")->required();
  cmd->add_option("-o,--output", opt->out, "Output directory (created if needed)")->capture_default_str();
  cmd->add_option("--name", opt->name, "Robot name (default: the parameter file's name), as a file name NAME.urdf");
  cmd->add_option("--mass", opt->mass, "Mass [kg] (default: from MPC_THR_HOVER)")
      ->transform(real_in(limits::kAirframeMass));
  cmd->add_option("--inertia", opt->inertia, "Principal moments IXX IYY IZZ [kg m^2] (default: estimated)")
      ->expected(3)
      ->transform(real_in(limits::kPrincipalInertia));
  cmd->add_option("-g,--gravity", opt->gravity, "Gravity [m/s^2] (the mass from MPC_THR_HOVER, the hover check)")
      ->capture_default_str()
      ->transform(real_in(limits::kGravity));
  cmd->add_flag("-q,--quiet", opt->quiet, "Print nothing on success");
  cmd->callback([opt] {
    if (opt->format != "px4") {
      throw InputError("", "--format " + opt->format, "unknown import format (px4)");
    }
    autopilot::Px4ImportOptions o;
    o.name = opt->name;
    o.mass = opt->mass;
    if (!opt->inertia.empty()) o.inertia = Eigen::Vector3d(opt->inertia[0], opt->inertia[1], opt->inertia[2]);
    o.gravity = opt->gravity;
    // The output directory first (created and writable, removed again on bad
    // input), then the airframe is made and loaded before the file is put in place.
    AtomicOutput out(opt->out);
    const autopilot::ImportedAirframe a =
        autopilot::import_px4_airframe(autopilot::read_qgc_parameter_file(opt->file), opt->file, o);
    out.write(a.file_name, a.urdf);
    const std::vector<std::filesystem::path> written = out.commit();
    if (!opt->quiet) {
      for (const auto& p : written) std::cout << "wrote " << printable(p.string()) << "\n";
    }
  });
}

}  // namespace hamr::cli
