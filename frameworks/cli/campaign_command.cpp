#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "commands.hpp"
#include "console_report.hpp"
#include "hamr/mission/flights.hpp"
#include "hamr/campaign/campaign.hpp"
#include "hamr/campaign/campaign_runner.hpp"
#include "hamr/campaign/process_group.hpp"
#include "hamr/core/error.hpp"
#include "hamr/core/input_limits.hpp"
#include "option_checks.hpp"

namespace hamr::cli {
namespace {

/// One line of the summary's detection block (docs/campaigns.md "Detection").
void print_detection(const campaign::DetectionSummary& d) {
  const campaign::DetectionSummary::Latency t = d.latency();
  const auto seconds = [](const std::optional<double>& v) {
    if (!v) return std::string("-");
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", *v);
    return std::string(buf);
  };
  std::printf(
      "detection over %zu flown runs: %zu false alarms, %zu missed, %zu wrong rotor, %zu correct; detection "
      "time min / median / max %s / %s / %s s\n",
      d.runs, d.false_alarms, d.missed, d.wrong_rotor, d.correct, seconds(t.min).c_str(), seconds(t.median).c_str(),
      seconds(t.max).c_str());
}

std::atomic<bool> g_interrupted{false};
extern "C" void on_interrupt(int) { g_interrupted = true; }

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

struct CampaignOptions {
  std::string file;
  std::string out = "hamr-campaign";
  int threads = 0;
  std::size_t max_runs = 0;
  bool quiet = false;
  bool force = false;
};

/// The command, on every rank of `group` (alone: the one process).
void run(const CampaignOptions& opt, campaign::ProcessGroup& group) {
  const bool lead = group.rank() == 0;
  const bool talk = lead && !opt.quiet;
  // Read and check everything before writing anything.
  std::optional<campaign::Campaign> loaded;
  group.run_phase([&] { loaded = campaign::load_campaign(opt.file); });
  const campaign::Campaign& c = *loaded;
  const campaign::RunPlan& p = c.plan;
  const int threads = opt.threads > 0 ? opt.threads : group.default_threads();
  const int ranks = group.size();
  const std::string workers = ranks > 1 ? std::to_string(ranks) + " ranks x " + std::to_string(threads) + " threads"
                                        : std::to_string(threads) + " threads";
  if (const auto slow = mission::slow_run_warning(c.model.airframe); slow && lead) {
    std::fprintf(stderr, "hamr: warning: %s\n", slow->c_str());
  }
  if (talk) {
    std::printf("campaign %s: mission %s, airframe %s (%d rotors), t_f %.0f s\n", c.config.file.c_str(),
                c.model.config.file.c_str(), c.model.airframe.airframe.name.c_str(), p.rotor_count,
                c.model.config.trajectory.duration);
    const std::size_t fault_free = static_cast<std::size_t>(p.fault_free.runs);
    std::printf(
        "  %zu fault sets x %zu fault times x %zu detection delays x %zu R0 samples x %zu flight settings x "
        "%zu cases",
        p.listed_fault_sets, p.fault_times.size(), p.detection_delays.size(), p.initial_reliabilities.size(),
        p.settings.size(), p.cases.size());
    if (fault_free > 0) std::printf(" + %zu fault-free runs x the same R0 samples, settings and cases", fault_free);
    std::printf(" = %zu runs, %s\n", p.size(), workers.c_str());
    std::fflush(stdout);
  }

  campaign::RunOptions ro;
  ro.threads = threads;
  ro.max_runs = opt.max_runs;
  ro.cancel = &g_interrupted;
  ro.group = &group;
  ro.force = opt.force;
  ro.warning = [](const std::string& w) {  // rank 0 only; even with -q
    std::fprintf(stderr, "hamr: warning: %s\n", w.c_str());
    std::fflush(stderr);
  };
  const bool tty = ::isatty(STDERR_FILENO);
  double last_print = -1.0;
  if (talk) {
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
  const campaign::CampaignStatus st = campaign::run_campaign(c, opt.out, ro);
  std::signal(SIGINT, previous);

  if (!st.complete) {
    if (talk) {
      std::printf("%zu of %zu runs finished (%zu earlier, %zu now)%s; run the same command again to resume -> %s\n",
                  st.resumed + st.flown, st.total, st.resumed, st.flown, g_interrupted ? ", interrupted" : "",
                  opt.out.c_str());
    }
    if (g_interrupted) throw CLI::RuntimeError(130);
    return;
  }
  if (!talk) return;
  if (st.flown > 0) {
    const int cores = std::min<int>(ranks * threads, static_cast<int>(st.flown));
    const double per_s = st.flown / std::max(st.seconds, 1e-9);
    std::printf("flew %zu runs in %.2f s on %s: %.2f runs/s, %.2f runs/s per %s (%zu resumed)\n", st.flown, st.seconds,
                ranks > 1 ? workers.c_str() : (std::to_string(cores) + " threads").c_str(), per_s, per_s / cores,
                ranks > 1 ? "core" : "thread", st.resumed);
  } else {
    std::printf("all %zu runs were finished earlier\n", st.total);
  }
  const campaign::CampaignSummary& summary = st.summary;
  const campaign::ConfusionMatrix& m = summary.matrix.all;
  std::printf("confusion matrix (rows: prediction at rated thrust; columns: outcome)\n");
  std::printf("                  kept control  lost control  error\n");
  const char* rows[2] = {"controllable", "uncontrollable"};
  for (std::size_t i = 0; i < 2; ++i) {
    std::printf("  %-15s %12zu  %12zu  %5zu\n", rows[i], m.counts[i][0], m.counts[i][1], m.counts[i][2]);
  }
  print_detection(summary.detection.all);
  // The disagreeing runs with the causes the summary attributed (explain_disagreements), the first 20.
  constexpr std::size_t kShown = 20;
  for (std::size_t k = 0; k < std::min(kShown, summary.disagreeing.size()); ++k) {
    const campaign::RunRecord& r = st.records[summary.disagreeing[k].record];
    std::printf("  run %zu: faults %s at %.6g s, %s: predicted %s (ACAI %.3g), %s; cause: %s\n", r.index,
                to_string(r.fault_set).c_str(), r.fault_time, r.case_name.c_str(),
                r.prediction.controllable ? "controllable" : "uncontrollable", r.prediction.acai,
                outcome_text(r).c_str(), to_string(summary.disagreeing[k].explanation.cause));
  }
  if (summary.disagreeing.size() > kShown) {
    std::printf("  ... %zu more in summary.json\n", summary.disagreeing.size() - kShown);
  }
  if (!summary.disagreeing.empty()) {  // in the summary's order of causes, those with a run
    std::printf("disagreements by cause:");
    for (const campaign::DisagreementCause cause : campaign::kDisagreementCauses) {
      if (summary.count(cause) > 0) std::printf(" %s %zu;", to_string(cause), summary.count(cause));
    }
    std::printf("\n");
  }
  for (const std::size_t k : summary.error_records) {
    const campaign::RunRecord& r = st.records[k];
    std::printf("  run %zu: faults %s, %s: %s\n", r.index, to_string(r.fault_set).c_str(), r.case_name.c_str(),
                outcome_text(r).c_str());
  }
  std::printf("%zu disagreements, %zu errors -> %s\n", summary.disagreeing.size(), summary.error_records.size(),
              printable(opt.out).c_str());
  const std::filesystem::path dir = opt.out;
  print_written({dir / "results.csv", dir / "summary.json", dir / "index.html"}, dir);
}

}  // namespace

void add_campaign_command(CLI::App& app) {
  auto opt = std::make_shared<CampaignOptions>();
  CLI::App* cmd = app.add_subcommand("campaign",
                                     "Fly every fault set x fault time x detection delay x R0 sample x "
                                     "case of a campaign file; compare with the compiler's prediction");
  cmd->add_option("campaign", opt->file, "Campaign file (YAML)")->required();
  cmd->add_option("-o,--output", opt->out,
                  "Output directory (created if needed; resumed when it holds this "
                  "campaign's results.partial*.csv; locked while running)")
      ->capture_default_str();
  cmd->add_option("-j,--threads", opt->threads,
                  "Worker threads per process (0 = hardware concurrency / ranks on "
                  "this node)")
      ->capture_default_str()
      ->transform(whole_in(0, limits::kMaxThreads));
  cmd->add_option("--max-runs", opt->max_runs,
                  "Fly at most this many new runs (on all ranks), then stop (resume "
                  "later; 0 = all)")
      ->capture_default_str()
      ->transform(whole_in(0, static_cast<long long>(limits::kMaxCampaignRuns)));
  cmd->add_flag("-q,--quiet", opt->quiet, "Print only errors (no progress)");
  cmd->add_flag("--force", opt->force,
                "Replace what another campaign left in the output directory (its finished "
                "results.csv and summary.json, its partial files) instead of refusing");
  cmd->callback([opt] {
    // Under mpirun every rank runs this; only rank 0 prints (errors too: the
    // other ranks exit with the same status and no message).
    campaign::ProcessGroup* joined = nullptr;
    try {
      joined = &campaign::ProcessGroup::world();
    } catch (const std::exception&) {
      if (campaign::ProcessGroup::launched_rank() != 0) throw CLI::RuntimeError(1);
      throw;
    }
    campaign::ProcessGroup& group = *joined;
    try {
      run(*opt, group);
    } catch (const campaign::GroupFailure& e) {
      if (group.rank() != 0) throw CLI::RuntimeError(e.exit_status());
      if (e.error().input_error) throw InputError(e.error().file, e.error().element, e.error().message);
      throw std::runtime_error(e.what());
    }
  });
}

}  // namespace hamr::cli
