#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "console_report.hpp"
#include "hamr/core/input_limits.hpp"
#include "option_checks.hpp"
#include "hamr/autopilot/px4_log.hpp"
#include "hamr/compiler/compiled_airframe.hpp"
#include "hamr/core/atomic_output.hpp"
#include "hamr/core/escape.hpp"
#include "hamr/core/parallel.hpp"
#include "hamr/mission/flights.hpp"
#include "hamr/mission/mission_config.hpp"
#include "hamr/mission/reports.hpp"
#include "hamr/mission/run.hpp"
#include "hamr/mission/run_ulog.hpp"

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
    bool ulog = false;
    int threads = 0;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("mission",
                                     "Fly every scenario and case of a mission file and write the "
                                     "time series, table2 and the figures");
  cmd->add_option("mission", opt->file, "Mission file (YAML)")->required();
  cmd->add_option("-o,--output", opt->out, "Output directory (created if needed; written all at once at the end)")
      ->capture_default_str();
  cmd->add_option("-j,--threads", opt->threads, "Flights and gnuplot processes at once (0 = hardware concurrency)")
      ->capture_default_str()
      ->transform(whole_in(0, limits::kMaxThreads));
  cmd->add_flag("!--no-plots", opt->plots, "Do not render the figures with gnuplot");
  cmd->add_flag("--ulog", opt->ulog,
                "Write every run also as a PX4 ULog flight log, runs/SCENARIO_CASE.ulg (docs/assess.md)");
  cmd->add_flag("-q,--quiet", opt->quiet, "Print only errors");
  cmd->callback([opt] {
    using clock = std::chrono::steady_clock;
    // Read and check everything, the output names included, before flying.
    const mission::MissionModel model = mission::load_mission_model(opt->file);
    const mission::MissionConfig& m = model.config;
    const CompiledAirframe& compiled = model.airframe;
    const std::vector<std::string>& run_names = model.run_names;
    mission::FlyOptions fly_options;
    mission::RunUlogOptions ulog;
    if (opt->ulog) {
      mission::check_ulog(m, compiled.rotor_count());
      // The project version and the airframe's parameters as `hamr export --format px4` writes them.
      ulog = {HAMR_VERSION, autopilot::px4_log_parameters(compiled)};
      fly_options.record_trace = true;
    }
    if (const auto slow = mission::slow_run_warning(compiled))
      std::fprintf(stderr, "hamr: warning: %s\n", slow->c_str());
    // Then the output directory: created and writable, before the flights.
    AtomicOutput out(opt->out);

    const auto plan = mission::mission_runs(m);
    const std::size_t total = plan.size();
    const int threads = worker_count(opt->threads, total);
    if (!opt->quiet) {
      std::printf("mission %s: airframe %s (%d rotors), t_f %.0f s, %zu runs on %d threads\n",
                  printable(m.file).c_str(), printable(compiled.airframe.name).c_str(), compiled.rotor_count(),
                  m.trajectory.duration, total, threads);
      std::fflush(stdout);
    }
    // Progress in plan order: a finished run's line waits for the runs before
    // it; the ETA from the runs finished so far.
    std::size_t finished = 0, printed = 0;
    std::vector<std::string> lines(total);
    std::vector<char> done(total, 0);
    const auto t0 = clock::now();
    const std::vector<mission::RunResult> runs = mission::fly_mission(
        model, threads,
        [&](std::size_t i, mission::RunResult& r, double secs) {
          ++finished;
          if (opt->ulog) {  // written as each run ends, its trace released
            out.write(mission::ulog_file_name(run_names[i]), mission::run_ulog(r, model, ulog));
            r.trace = {};
          }
          if (opt->quiet) return;
          char lost[160] = "";
          if (r.lost_control_at) {
            std::snprintf(lost, sizeof lost, "  LOST CONTROL at %.6g s (%s)", *r.lost_control_at,
                          r.lost_control_reason.c_str());
          }
          char line[512];
          std::snprintf(line, sizeof line, "%-10s %-8s R_S(t_f) %.3f  t_m%s  rms err %.3f m%s  (%.2f s)",
                        printable(r.scenario).c_str(), printable(r.case_name).c_str(), r.R_s_tf, t_m_text(r).c_str(),
                        r.rms_position_error, lost, secs);
          lines[i] = line;
          done[i] = 1;
          const double elapsed = std::chrono::duration<double>(clock::now() - t0).count();
          const std::string eta = finished < total ? "  ETA " + duration_text(elapsed / static_cast<double>(finished) *
                                                                              static_cast<double>(total - finished))
                                                   : "";
          for (; printed < total && done[printed]; ++printed) {
            std::printf("[%2zu/%zu] %s%s\n", printed + 1, total, lines[printed].c_str(),
                        printed + 1 < total ? eta.c_str() : "");
          }
          std::fflush(stdout);
        },
        fly_options);
    const double sim_secs = std::chrono::duration<double>(clock::now() - t0).count();

    const auto t2 = clock::now();
    mission::ReportOptions ro;
    ro.render = opt->plots;
    ro.threads = threads;
    const mission::ReportSummary reports = mission::write_reports(out, runs, model, ro);
    const std::vector<std::filesystem::path> written = out.commit();
    const double report_secs = std::chrono::duration<double>(clock::now() - t2).count();
    if (reports.gnuplot_missing) {
      std::fprintf(stderr,
                   "hamr: warning: gnuplot is not on PATH: figures not rendered (their scripts are in %s; "
                   "install gnuplot, or pass --no-plots)\n",
                   printable((out.root() / "plots").string()).c_str());
    }
    if (!opt->quiet) {
      std::printf("flew %zu runs in %.2f s%s; reports in %.2f s (%d figures) -> %s\n", total, sim_secs,
                  opt->ulog ? " (and their ULogs)" : "", report_secs, reports.figures,
                  printable(out.root().string()).c_str());
      print_written(written, out.root());
    }
  });
}

}  // namespace hamr::cli
