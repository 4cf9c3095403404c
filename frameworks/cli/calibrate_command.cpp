#include <cstdio>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "commands.hpp"
#include "hamr/compiler/compiled_airframe.hpp"
#include "hamr/core/error.hpp"
#include "hamr/mission/calibration_fit.hpp"
#include "hamr/mission/calibration_report.hpp"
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
    std::string file, fit;
    std::vector<std::string> observed;
    std::string table2 = "all";
    bool check = false;
    bool quiet = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "calibrate",
      "Fit one set of free constants of the prognostics reading (34)-(37) to the given rows of Table 2 "
      "(nominal, fault-free and faulty) and to your own observed maintenance times, all at once");
  cmd->add_option("mission", opt->file, "Mission file (YAML)")->required();
  cmd->add_option("--fit", opt->fit,
                  "Constants to fit, comma-separated: c, beta, gamma (time_average) or tau_u, tau_du, beta, gamma "
                  "(time_constant); default: the reading's free constants (c | tau_u,tau_du)");
  cmd->add_option("--observed", opt->observed,
                  "Observed R_s(t_f) and maintenance times (YAML or CSV, docs/prognostics.md), added to Table 2's "
                  "rows; repeatable");
  cmd->add_option(
         "--table2", opt->table2,
         "Which given rows of Table 2 to fit: all (default), fault_free, faulty or none (then --observed only)")
      ->check(CLI::IsMember({"all", "fault_free", "faulty", "none"}));
  cmd->add_flag("--check", opt->check, "Evaluate the constants of the mission file without fitting");
  cmd->add_flag("-q,--quiet", opt->quiet, "No progress on stderr");
  cmd->callback([opt] {
    const auto progress = [opt](const std::string& s) {
      if (!opt->quiet) std::cerr << "hamr calibrate: " << s << "\n";
    };
    // Read and check everything before flying.
    const mission::MissionModel model = mission::load_mission_model(opt->file);
    const mission::MissionConfig& m = model.config;
    if (opt->check && !opt->fit.empty())
      throw InputError("command line", "--check", "evaluates without fitting: drop --fit");
    if (opt->table2 == "none" && opt->observed.empty()) {
      throw InputError("command line", "--table2", "none needs at least one --observed FILE");
    }
    std::vector<mission::FreeConstant> free;
    try {
      free = opt->fit.empty() ? mission::default_free_constants(m.reliability.reading)
                              : mission::parse_free_constants(opt->fit, m.reliability.reading);
    } catch (const std::invalid_argument& e) {
      throw InputError("command line", "--fit", e.what());
    }
    const int n = model.airframe.rotor_count();
    std::vector<mission::Observation> observations;
    for (const std::string& path : opt->observed) {
      observations.push_back(mission::load_observation(path, n, m.trajectory.duration));
      mission::check_observation(m, observations.back());  // before any flight or output
    }
    std::vector<mission::CalibrationPoint> points;
    if (opt->table2 != "none") {
      if (n != 8) {
        throw InputError(m.file, "airframe",
                         "has " + std::to_string(n) +
                             " rotors; Table 2's rows are for 8: give --observed FILE "
                             "--table2 none");
      }
      std::vector<mission::Observation> rows;
      if (opt->table2 != "faulty") rows.push_back(mission::table2_nominal_fault_free());
      if (opt->table2 != "fault_free") rows.push_back(mission::table2_nominal_faulty());
      for (const mission::Observation& o : rows) {
        try {
          progress("flying the Nominal case for " + o.source);
          points.push_back({o, mission::nominal_flight(model, o)});
        } catch (const InputError& e) {
          // A mission without the faulty scenario is calibrated on the rows it has.
          std::printf("note: %s not used (%s)\n", o.source.c_str(), e.what());
        }
      }
      if (points.empty()) throw InputError(m.file, "scenarios", "matches none of Table 2's rows: give --observed FILE");
    }
    for (const mission::Observation& o : observations) {
      progress("flying the Nominal case for " + o.source);
      points.push_back({o, mission::nominal_flight(model, o)});
    }
    std::printf(
        "mission %s: reading %s, rate signal (cutoff %g Hz, gate %g u_max), corners %s; %zu calibration "
        "flight%s:\n",
        m.file.c_str(), reliability::to_string(m.reliability.reading), m.reliability.rate_cutoff,
        m.reliability.rate_gate, mission::to_string(m.trajectory.corners), points.size(),
        points.size() == 1 ? "" : "s");
    for (const mission::CalibrationPoint& pt : points) {
      std::printf("  %s: case %s of scenario %s, %ld samples of %g s\n", pt.observation.source.c_str(),
                  pt.flight.case_name.c_str(), pt.flight.scenario.c_str(), static_cast<long>(pt.flight.u.cols()),
                  pt.flight.dt);
    }
    reliability::ReliabilityParameters p = m.reliability;
    if (opt->check) {
      std::printf("constants of the mission file: %s\n\n", constants_text(p, free).c_str());
    } else {
      const mission::FitResult fit = mission::fit(model.airframe, points, p, free, progress);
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
    double total = 0.0;
    for (const mission::CalibrationPoint& pt : points) {
      const mission::Replay r = mission::replay(model.airframe, pt.flight, p);
      std::printf("## %s\n\n", pt.observation.source.c_str());
      std::fputs(mission::calibration_report(r, pt.observation, pt.flight.t_f).c_str(), stdout);
      std::printf("\n");
      total += mission::cost(mission::residuals(r, pt.observation, pt.flight.t_f));
    }
    std::printf("total cost over %zu observation%s = %.4g\n", points.size(), points.size() == 1 ? "" : "s", total);
    std::fflush(stdout);
  });
}

}  // namespace hamr::cli
