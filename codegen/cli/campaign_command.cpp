#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>

#include "commands.hpp"
#include "hamr/campaign/campaign.hpp"
#include "hamr/campaign/campaign_runner.hpp"

namespace hamr::cli {
namespace {

std::atomic<bool> g_interrupted{false};
extern "C" void on_interrupt(int) { g_interrupted = true; }

std::string duration_text(double s) {
  char buf[32];
  if (s < 90.0) {
    std::snprintf(buf, sizeof buf, "%.0f s", s);
  } else if (s < 5400.0) {
    std::snprintf(buf, sizeof buf, "%.0f min %02.0f s", std::floor(s / 60.0), std::fmod(s, 60.0));
  } else {
    std::snprintf(buf, sizeof buf, "%.0f h %02.0f min", std::floor(s / 3600.0), std::fmod(s, 3600.0) / 60.0);
  }
  return buf;
}

std::string outcome_text(const campaign::RunRecord& r) {
  char buf[96];
  switch (r.outcome) {
    case campaign::Outcome::KeptControl: return "kept control to the end";
    case campaign::Outcome::LostControl:
      std::snprintf(buf, sizeof buf, "lost control at %.2f s", *r.lost_control_at);
      return buf + (" (" + r.lost_control_reason + ")");
    case campaign::Outcome::Error: return "error: " + r.error;
  }
  return "";
}

}  // namespace

void add_campaign_command(CLI::App& app) {
  struct Options {
    std::string file;
    std::string out = "hamr-campaign";
    int threads = 0;
    std::size_t max_runs = 0;
    bool quiet = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("campaign", "Fly every fault set x fault time x detection delay x R0 sample x "
                                                 "case of a campaign file; compare with the compiler's prediction");
  cmd->add_option("campaign", opt->file, "Campaign file (YAML)")->required();
  cmd->add_option("-o,--output", opt->out, "Output directory (created if needed; resumed when it holds "
                                           "results.partial.csv)")
      ->capture_default_str();
  cmd->add_option("-j,--threads", opt->threads, "Worker threads (0 = hardware concurrency)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--max-runs", opt->max_runs, "Fly at most this many new runs, then stop (resume later; 0 = all)")
      ->capture_default_str();
  cmd->add_flag("-q,--quiet", opt->quiet, "Print only errors (no progress)");
  cmd->callback([opt] {
    // Read and check everything before writing anything.
    const campaign::Campaign c = campaign::load_campaign(opt->file);
    const campaign::RunPlan& p = c.plan;
    const int threads = opt->threads > 0 ? opt->threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    if (!opt->quiet) {
      std::printf("campaign %s: mission %s, airframe %s (%d rotors), t_f %.0f s\n", c.config.file.c_str(),
                  c.mission.file.c_str(), c.airframe.airframe.name.c_str(), p.rotor_count, c.mission.trajectory.duration);
      std::printf("  %zu fault sets x %zu fault times x %zu detection delays x %zu R0 samples x %zu cases = %zu runs, "
                  "%d threads\n",
                  p.fault_sets.size(), p.fault_times.size(), p.detection_delays.size(), p.initial_reliabilities.size(),
                  p.cases.size(), p.size(), threads);
      std::fflush(stdout);
    }

    campaign::RunOptions ro;
    ro.threads = threads;
    ro.max_runs = opt->max_runs;
    ro.cancel = &g_interrupted;
    const bool tty = ::isatty(STDERR_FILENO);
    double last_print = -1.0;
    if (!opt->quiet) {
      ro.progress = [&](const campaign::Progress& pr) {
        const bool last = pr.flown == pr.to_fly;
        if (!last && pr.elapsed - last_print < (tty ? 0.5 : 5.0)) return;
        last_print = pr.elapsed;
        const double rate = pr.flown / std::max(pr.elapsed, 1e-9);
        const double eta = (pr.to_fly - pr.flown) / std::max(rate, 1e-9);
        std::fprintf(stderr, "%s[%zu/%zu] %5.1f %%  %.1f runs/s  elapsed %s  ETA %s%s", tty ? "\r" : "", pr.finished,
                     pr.total, 100.0 * pr.finished / pr.total, rate, duration_text(pr.elapsed).c_str(),
                     duration_text(eta).c_str(), tty ? (last ? "\n" : "   ") : "\n");
        std::fflush(stderr);
      };
    }
    auto previous = std::signal(SIGINT, on_interrupt);
    const campaign::CampaignStatus st = campaign::run_campaign(c, opt->out, ro);
    std::signal(SIGINT, previous);

    if (!st.complete) {
      if (!opt->quiet) {
        std::printf("%zu of %zu runs finished (%zu earlier, %zu now)%s; run the same command again to resume -> %s\n",
                    st.records.size(), st.total, st.resumed, st.flown, g_interrupted ? ", interrupted" : "",
                    (std::filesystem::path(opt->out) / "results.partial.csv").string().c_str());
      }
      if (g_interrupted) throw CLI::RuntimeError(130);
      return;
    }
    if (opt->quiet) return;
    if (st.flown > 0) {
      const double per_s = st.flown / std::max(st.seconds, 1e-9);
      std::printf("flew %zu runs in %.2f s on %d threads: %.2f runs/s, %.2f runs/s per thread (%zu resumed)\n",
                  st.flown, st.seconds, std::min<int>(threads, static_cast<int>(st.flown)), per_s,
                  per_s / std::min<int>(threads, static_cast<int>(st.flown)), st.resumed);
    } else {
      std::printf("all %zu runs were finished earlier\n", st.total);
    }
    const auto& m = st.summary["confusion_matrix"];
    std::printf("confusion matrix (rows: prediction at rated thrust; columns: outcome)\n");
    std::printf("                  kept control  lost control  error\n");
    for (const char* row : {"controllable", "uncontrollable"}) {
      std::printf("  %-15s %12zu  %12zu  %5zu\n", row, m[row]["kept_control"].get<std::size_t>(),
                  m[row]["lost_control"].get<std::size_t>(), m[row]["error"].get<std::size_t>());
    }
    std::size_t shown = 0, disagreeing = 0;
    for (const auto& r : st.records) {
      if (r.outcome == campaign::Outcome::Error || r.agrees()) continue;
      ++disagreeing;
      if (shown++ >= 20) continue;
      std::printf("  run %zu: faults %s at %.6g s, %s: predicted %s (ACAI %.3g), %s\n", r.index,
                  to_string(r.fault_set).c_str(), r.fault_time, r.case_name.c_str(),
                  r.prediction.controllable ? "controllable" : "uncontrollable", r.prediction.acai,
                  outcome_text(r).c_str());
    }
    for (const auto& r : st.records) {
      if (r.outcome == campaign::Outcome::Error) {
        std::printf("  run %zu: faults %s, %s: %s\n", r.index, to_string(r.fault_set).c_str(), r.case_name.c_str(),
                    outcome_text(r).c_str());
      }
    }
    std::printf("%zu disagreements, %zu errors -> %s/results.csv, %s/summary.json\n", disagreeing,
                st.summary["errors"].get<std::size_t>(), opt->out.c_str(), opt->out.c_str());
  });
}

}  // namespace hamr::cli
