// hamr assess LOG.ulg: the reliability assessment of a PX4 flight log
// (docs/assess.md). Everything is read and checked (the log, the airframe,
// the mission's reliability section, the thrusts of the flight) before the
// output directory is touched; -o writes assessment.json, assessment.csv and
// plots/ atomically, without -o only the summary is printed.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "commands.hpp"
#include "option_checks.hpp"
#include "hamr/assess/assessment.hpp"
#include "hamr/assess/assessment_report.hpp"
#include "hamr/assess/flight_thrusts.hpp"
#include "hamr/assess/log_assessment.hpp"
#include "hamr/autopilot/px4_log.hpp"
#include "hamr/core/atomic_output.hpp"
#include "hamr/core/error.hpp"
#include "hamr/core/escape.hpp"
#include "hamr/core/input_limits.hpp"
#include "hamr/core/number.hpp"
#include "hamr/flightlog/ulog_reader.hpp"
#include "hamr/mission/mission_config.hpp"

namespace hamr::cli {
namespace {

/// "1,2,3" as numbers; each item through `read` (which throws InputError).
template <class Read>
auto comma_list(const std::string& text, Read read) {
  std::vector<decltype(read(std::string_view{}, 0))> out;
  std::size_t k = 0, start = 0;
  for (;;) {
    const std::size_t end = text.find(',', start);
    out.push_back(
        read(std::string_view(text).substr(start, end == std::string::npos ? std::string::npos : end - start), k++));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return out;
}

}  // namespace

void add_assess_command(CLI::App& app) {
  struct Options {
    std::string log;
    std::optional<std::string> airframe, mission, initial, motors, out;
    std::optional<double> resample;
    double gravity = 9.81;
    bool plots = true;
    bool quiet = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("assess",
                                     "Assess the rotor and system reliability of a PX4 flight log (ULog): "
                                     "the reliability model (34)-(37) replayed on the logged thrusts");
  cmd->add_option("log", opt->log, "PX4 flight log (.ulg)")->required();
  cmd->add_option("--airframe", opt->airframe,
                  "Airframe URDF (default: from the log's CA_ROTOR_COUNT, CA_ROTORn_* and MPC_THR_HOVER)");
  cmd->add_option("--mission", opt->mission,
                  "Mission file whose `reliability` section is used (default: the reference mission)");
  cmd->add_option("--initial", opt->initial, "Initial reliabilities R1,...,Rn (default: 1 for every rotor)");
  cmd->add_option("--motors", opt->motors,
                  "Channel of each rotor, 1-based, comma-separated: actuator_motors control or actuator_outputs "
                  "output (default: 1,2,...,n)");
  cmd->add_option("--resample", opt->resample, "Resample the thrusts onto a uniform grid of HZ before assessing")
      ->transform(real_in(limits::kResampleRate));
  cmd->add_option("-g,--gravity", opt->gravity, "Gravity [m/s^2] (the airframe's hover point and verdicts)")
      ->capture_default_str()
      ->transform(real_in(limits::kGravity));
  cmd->add_option("-o,--output", opt->out,
                  "Output directory: assessment.json, assessment.csv, plots/ (default: print only)");
  cmd->add_flag("!--no-plots", opt->plots, "Do not render the figures with gnuplot");
  cmd->add_flag("-q,--quiet", opt->quiet, "Print only errors");
  cmd->callback([opt] {
    using clock = std::chrono::steady_clock;
    const std::string& file = opt->log;
    const auto progress = [opt](const std::string& s) {
      if (!opt->quiet) std::cerr << "hamr assess: " << s << "\n";
    };
    std::vector<int> motors;
    if (opt->motors) {
      motors = comma_list(*opt->motors, [&](std::string_view item, std::size_t k) {
        return static_cast<int>(read_whole(item, 1, 1000, file, "--motors (item " + std::to_string(k + 1) + ")"));
      });
    }
    std::vector<double> initial;
    if (opt->initial) {
      initial = comma_list(*opt->initial, [&](std::string_view item, std::size_t k) {
        return read_real(item, closed(0.0, 1.0), file, "--initial (item " + std::to_string(k + 1) + ")");
      });
    }
    const std::string mission_file = assess::mission_file_or_default(opt->mission, file);
    const assess::ReliabilitySource reliability{mission_file, mission::load_mission(mission_file).reliability};

    const auto t0 = clock::now();
    if (std::error_code ec; std::filesystem::is_regular_file(file, ec) &&
                            std::filesystem::file_size(file, ec) > (std::uintmax_t{16} << 20) && !ec) {
      progress("reading " + printable(file));
    }
    assess::AssessOptions o;
    o.initial = initial;
    o.resample_hz = opt->resample;
    auto last = clock::now();
    o.progress = [&](std::size_t done, std::size_t total) {
      if (done == total || clock::now() - last < std::chrono::milliseconds(500)) return;
      last = clock::now();
      progress(std::to_string(done) + " of " + std::to_string(total) + " samples");
    };
    const assess::LogAssessment a = assess::assess_log(
        file,
        [&](const flightlog::FlightLog& log) { return autopilot::log_airframe(log, opt->airframe, opt->gravity); },
        reliability, assess::ThrustOptions{motors}, o);
    const double secs = std::chrono::duration<double>(clock::now() - t0).count();
    const assess::AssessmentReport report = a.report();
    if (!opt->quiet) {
      std::fputs(assessment_summary(report).c_str(), stdout);
      std::printf("assessed in %.3f s\n", secs);
      std::fflush(stdout);
    }
    if (opt->out) {
      AtomicOutput out(*opt->out);
      FigureOptions figures;
      figures.render = opt->plots;
      const FigureSummary f = assess::write_assessment(out, report, figures);
      const std::vector<std::filesystem::path> written = out.commit();
      if (f.gnuplot_missing) {
        std::fprintf(stderr, "hamr: warning: gnuplot is not on PATH: figures not rendered (their scripts are in %s)\n",
                     printable((out.root() / "plots").string()).c_str());
      }
      if (!opt->quiet) {
        for (const auto& p : written) std::cout << "wrote " << printable(p.string()) << "\n";
      }
    }
  });
}

}  // namespace hamr::cli
