#include <cstdio>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>

#include "commands.hpp"
#include "hamr/compiler/compiled_airframe.hpp"
#include "hamr/core/error.hpp"
#include "hamr/mission/calibration.hpp"
#include "hamr/mission/mission_config.hpp"
#include "hamr/mission/run.hpp"

namespace hamr::cli {
namespace {

/// The mission-file key of a constant (for the line to paste).
std::string mission_key(mission::FreeConstant k) {
  return k == mission::FreeConstant::c ? "udot_ref_per_umax" : mission::to_string(k);
}

std::string constants_text(const reliability::ReliabilityParameters& p, const std::vector<mission::FreeConstant>& ks) {
  std::string s;
  for (const mission::FreeConstant k : ks) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "%s%s = %.6g", s.empty() ? "" : ", ", mission::to_string(k), mission::get(p, k));
    s += buf;
  }
  return s;
}

}  // namespace

void add_calibrate_command(CLI::App& app) {
  struct Options {
    std::string file, observed, fit;
    bool check = false;
    bool quiet = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "calibrate", "Fit the free constants of the prognostics reading (34)-(37) to the given row of Table 2 "
                   "(nominal, fault-free) or to your own observed maintenance times");
  cmd->add_option("mission", opt->file, "Mission file (YAML)")->required();
  cmd->add_option("--fit", opt->fit,
                  "Constants to fit, comma-separated: c, beta, gamma (time_average) or tau_u, tau_du, beta, gamma "
                  "(time_constant); default: the reading's free constants (c | tau_u,tau_du)");
  cmd->add_option("--observed", opt->observed,
                  "Observed R_s(t_f) and maintenance times (YAML or CSV, docs/prognostics.md); default: Table 2's "
                  "nominal fault-free row");
  cmd->add_flag("--check", opt->check, "Evaluate the constants of the mission file without fitting");
  cmd->add_flag("-q,--quiet", opt->quiet, "No progress on stderr");
  cmd->callback([opt] {
    const auto progress = [opt](const std::string& s) {
      if (!opt->quiet) std::cerr << "hamr calibrate: " << s << "\n";
    };
    // Read and check everything before flying.
    const mission::MissionConfig m = mission::load_mission(opt->file);
    if (opt->check && !opt->fit.empty()) throw InputError("command line", "--check", "evaluates without fitting: drop --fit");
    std::vector<mission::FreeConstant> free;
    try {
      free = opt->fit.empty() ? mission::default_free_constants(m.reliability.reading)
                              : mission::parse_free_constants(opt->fit, m.reliability.reading);
    } catch (const std::invalid_argument& e) {
      throw InputError("command line", "--fit", e.what());
    }
    LoadOptions load;
    load.gravity = m.gravity;
    const CompiledAirframe compiled = compile_airframe_file(m.airframe, load);
    mission::validate_for(m, compiled.rotor_count());
    const int n = compiled.rotor_count();
    mission::Observation obs;
    if (!opt->observed.empty()) {
      obs = mission::load_observation(opt->observed, n, m.trajectory.duration);
    } else {
      obs = mission::table2_nominal_fault_free();
      if (static_cast<int>(obs.t_m.size()) != n) {
        throw InputError(m.file, "airframe",
                         "has " + std::to_string(n) + " rotors; Table 2's row is for 8: give --observed FILE");
      }
    }
    const mission::MissionContext ctx{&compiled, &m, mission::make_trajectory(m)};

    progress("flying the Nominal case of a fault-free scenario once");
    const mission::NominalFlight flight = mission::nominal_flight(ctx, obs);
    std::printf("mission %s: reading %s, corners %s; calibration flight: case %s of scenario %s, %ld samples of %g s\n",
                m.file.c_str(), reliability::to_string(m.reliability.reading), mission::to_string(m.trajectory.corners),
                flight.case_name.c_str(), flight.scenario.c_str(), static_cast<long>(flight.u.cols()), flight.dt);
    reliability::ReliabilityParameters p = m.reliability;
    if (opt->check) {
      std::printf("constants of the mission file: %s\n\n", constants_text(p, free).c_str());
    } else {
      const mission::FitResult fit = mission::fit(compiled, flight, obs, p, free, progress);
      p = fit.parameters;
      std::printf("fitted (log10 grid, then pattern search; %d evaluations): %s\n", fit.evaluations,
                  constants_text(p, free).c_str());
      for (const mission::FreeConstant k : fit.at_bound) {
        const auto [lo, hi] = mission::log10_range(k);
        std::printf("note: %s ended on the edge of its search range [1e%g, 1e%g]\n", mission::to_string(k), lo, hi);
      }
      std::printf("store in the mission file (reliability):");
      for (const mission::FreeConstant k : free) std::printf(" %s: %.6g", mission_key(k).c_str(), mission::get(p, k));
      std::printf("\n\n");
    }
    const mission::Replay r = mission::replay(compiled, flight, p);
    std::fputs(mission::calibration_report(r, obs, flight.t_f).c_str(), stdout);
    std::fflush(stdout);
  });
}

}  // namespace hamr::cli
