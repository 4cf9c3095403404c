#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "hamr/compiler/compiled_airframe.hpp"
#include "hamr/mission/mission_config.hpp"
#include "hamr/mission/reports.hpp"
#include "hamr/mission/run.hpp"

namespace hamr::cli {
namespace {

std::string t_m_text(const mission::RunResult& r) {
  std::string s;
  for (std::size_t i = 0; i < r.t_m.size(); ++i) {
    char buf[32];
    if (contains(r.faulty, static_cast<int>(i))) {
      std::snprintf(buf, sizeof buf, " F");
    } else if (r.t_m[i]) {
      std::snprintf(buf, sizeof buf, " %.0f", *r.t_m[i]);
    } else {
      std::snprintf(buf, sizeof buf, " -");
    }
    s += buf;
  }
  return s;
}

}  // namespace

void add_mission_command(CLI::App& app) {
  struct Options {
    std::string file;
    std::string out = "hamr-mission";
    bool plots = true;
    bool quiet = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("mission", "Fly every scenario and case of a mission file and write the "
                                                "time series, table2 and the figures");
  cmd->add_option("mission", opt->file, "Mission file (YAML)")->required();
  cmd->add_option("-o,--output", opt->out, "Output directory (created if needed)")->capture_default_str();
  cmd->add_flag("!--no-plots", opt->plots, "Do not render the figures with gnuplot");
  cmd->add_flag("-q,--quiet", opt->quiet, "Print only errors");
  cmd->callback([opt] {
    using clock = std::chrono::steady_clock;
    // Read and check everything before flying or writing anything.
    const mission::MissionConfig m = mission::load_mission(opt->file);
    LoadOptions load;
    load.gravity = m.gravity;
    const CompiledAirframe compiled = compile_airframe_file(m.airframe, load);
    mission::validate_for(m, compiled.rotor_count());
    mission::check_controller(m, compiled.airframe);
    mission::MissionContext ctx{&compiled, &m, mission::make_trajectory(m)};

    int total = 0;
    for (const auto& s : m.scenarios) total += static_cast<int>(s.cases.size());
    if (!opt->quiet) {
      std::printf("mission %s: airframe %s (%d rotors), t_f %.0f s, %d runs\n", m.file.c_str(),
                  compiled.airframe.name.c_str(), compiled.rotor_count(), m.trajectory.duration, total);
    }
    std::vector<mission::RunResult> runs;
    const auto t0 = clock::now();
    int k = 0;
    for (const auto& s : m.scenarios) {
      for (const auto& name : s.cases) {
        const auto t1 = clock::now();
        runs.push_back(mission::fly(ctx, s, m.case_named(name)));
        const auto& r = runs.back();
        ++k;
        if (!opt->quiet) {
          const double secs = std::chrono::duration<double>(clock::now() - t1).count();
          char lost[160] = "";
          if (r.lost_control_at) {
            std::snprintf(lost, sizeof lost, "  LOST CONTROL at %.6g s (%s)", *r.lost_control_at,
                          r.lost_control_reason.c_str());
          }
          std::printf("[%2d/%d] %-10s %-8s R_S(t_f) %.3f  t_m%s  rms err %.3f m%s  (%.2f s)\n", k, total,
                      s.name.c_str(), name.c_str(), r.R_s_tf, t_m_text(r).c_str(), r.rms_position_error, lost, secs);
          std::fflush(stdout);
        }
      }
    }
    const double sim_secs = std::chrono::duration<double>(clock::now() - t0).count();
    const auto t2 = clock::now();
    const int figures = mission::write_reports(opt->out, runs, ctx, opt->plots);
    const double report_secs = std::chrono::duration<double>(clock::now() - t2).count();
    if (!opt->quiet) {
      std::printf("flew %d runs in %.2f s; reports in %.2f s (%d figures) -> %s\n", total, sim_secs, report_secs,
                  figures, opt->out.c_str());
    }
  });
}

}  // namespace hamr::cli
