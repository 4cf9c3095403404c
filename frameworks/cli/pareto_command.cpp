#include <chrono>
#include <cstdio>
#include <memory>
#include <string>

#include "commands.hpp"
#include "hamr/compiler/compiled_airframe.hpp"
#include "hamr/core/atomic_output.hpp"
#include "hamr/core/escape.hpp"
#include "hamr/core/gnuplot_figures.hpp"
#include "hamr/core/input_limits.hpp"
#include "hamr/core/parallel.hpp"
#include "hamr/mission/flights.hpp"
#include "hamr/mission/mission_config.hpp"
#include "hamr/mission/mission_model.hpp"
#include "hamr/mission/pareto.hpp"
#include "hamr/mission/run.hpp"
#include "option_checks.hpp"

namespace hamr::cli {

void add_pareto_command(CLI::App& app) {
  struct Options {
    std::string file;
    std::string out = "hamr-pareto";
    int points = 11;
    int threads = 0;
    bool plots = true;
    bool quiet = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("pareto",
                                     "Sweep the trade-off weight of the mission's `policy: optimal` cases "
                                     "and write the Pareto front of R_S(t_f) against t_m of the weakest "
                                     "rotor, with the mission's other cases as labelled points");
  cmd->add_option("mission", opt->file, "Mission file (YAML)")->required();
  cmd->add_option("-o,--output", opt->out, "Output directory (created if needed; written all at once at the end)")
      ->capture_default_str();
  cmd->add_option("--points", opt->points, "Weights w = 0, 1/(N-1), ..., 1 per optimal case")
      ->capture_default_str()
      ->transform(whole_in(mission::kMinParetoPoints, mission::kMaxParetoPoints));
  cmd->add_option("-j,--threads", opt->threads, "Flights and gnuplot processes at once (0 = hardware concurrency)")
      ->capture_default_str()
      ->transform(whole_in(0, limits::kMaxThreads));
  cmd->add_flag("!--no-plots", opt->plots, "Do not render the figures with gnuplot");
  cmd->add_flag("-q,--quiet", opt->quiet, "Print only errors");
  cmd->callback([opt] {
    using clock = std::chrono::steady_clock;
    const mission::MissionConfig m = mission::load_mission(opt->file);
    LoadOptions load;
    load.gravity = m.gravity;
    // The sweep's mission, checked before any flight as `hamr mission` checks its own.
    const mission::MissionModel model =
        mission::make_mission_model(mission::pareto_mission(m, opt->points), compile_airframe_file(m.airframe, load));
    const mission::MissionConfig& sweep = model.config;
    AtomicOutput out(opt->out);
    const std::size_t total = mission::mission_runs(sweep).size();
    const int threads = worker_count(opt->threads, total);
    if (!opt->quiet) {
      std::printf("pareto %s: %zu runs (%d weights per optimal case) on %d threads\n", printable(m.file).c_str(), total,
                  opt->points, threads);
      std::fflush(stdout);
    }
    const auto t0 = clock::now();
    mission::FlyOptions fly_options;
    fly_options.recording = mission::Recording::None;  // the front needs the outcomes only
    const std::vector<mission::RunResult> runs = mission::fly_mission(model, threads, {}, fly_options);
    const double secs = std::chrono::duration<double>(clock::now() - t0).count();
    const std::vector<mission::ParetoPoint> points = mission::pareto_points(runs, sweep);
    out.write("pareto.csv", mission::pareto_csv(points));
    const std::string md = mission::pareto_markdown(points, sweep);
    out.write("pareto.md", md);
    FigureOptions figures;
    figures.render = opt->plots;
    figures.threads = threads;
    const FigureSummary f = write_figures(out, "plots", mission::pareto_scripts(points, sweep), figures);
    out.commit();
    if (f.gnuplot_missing) {
      std::fprintf(stderr, "hamr: warning: gnuplot is not on PATH: figures not rendered (their scripts are in %s)\n",
                   printable((out.root() / "plots").string()).c_str());
    }
    if (!opt->quiet) {
      std::printf("%s\nflew %zu runs in %.2f s (%d figures) -> %s\n", md.c_str(), total, secs, f.figures,
                  printable(out.root().string()).c_str());
    }
  });
}

}  // namespace hamr::cli
