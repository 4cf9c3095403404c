// hamr.campaign: a fault campaign (hamr::campaign), as `hamr campaign` flies
// it in one process. See bindings.hpp.
#include <pybind11/stl.h>

#include <atomic>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "hamr/campaign/campaign.hpp"
#include "hamr/campaign/campaign_runner.hpp"
#include "hamr/core/input_limits.hpp"

namespace hamr::python {
namespace {

namespace fs = std::filesystem;

std::atomic<bool> g_campaign_interrupted{false};
extern "C" void on_campaign_interrupt(int) { g_campaign_interrupted = true; }

/// While it lives (in Python's main thread), Ctrl-C stops the campaign after
/// the runs in flight, as in `hamr campaign`, instead of waiting for Python's
/// handler, which cannot run while the campaign holds the thread.
class InterruptScope {
 public:
  InterruptScope() {
    const py::module_ threading = py::module_::import("threading");
    if (!threading.attr("current_thread")().is(threading.attr("main_thread")())) return;
    g_campaign_interrupted = false;
    previous_ = std::signal(SIGINT, on_campaign_interrupt);
    active_ = true;
  }
  ~InterruptScope() {
    if (active_) std::signal(SIGINT, previous_);
  }
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;
  const std::atomic<bool>* flag() const { return active_ ? &g_campaign_interrupted : nullptr; }
  bool interrupted() const { return active_ && g_campaign_interrupted.load(); }

 private:
  bool active_ = false;
  void (*previous_)(int) = SIG_DFL;
};

/// A fresh directory under the system's temporary directory, removed with
/// its contents when the object goes (also when the campaign throws).
class ScratchDirectory {
 public:
  ScratchDirectory() {
    std::string templ = (fs::temp_directory_path() / "hamr-campaign-XXXXXX").string();
    if (::mkdtemp(templ.data()) == nullptr) throw std::runtime_error(templ + ": cannot create a temporary directory");
    path_ = templ;
  }
  ~ScratchDirectory() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  ScratchDirectory(const ScratchDirectory&) = delete;
  ScratchDirectory& operator=(const ScratchDirectory&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

}  // namespace

void bind_campaign(py::module_& m) {
  m.def(
      "campaign",
      [](const std::string& path, int threads, const std::optional<std::string>& output, std::size_t max_runs,
         bool force) {
        if (threads < 0 || threads > limits::kMaxThreads) {
          throw py::value_error("threads: must lie in [0, " + std::to_string(limits::kMaxThreads) + "] (0 = one per core), got " +
                                std::to_string(threads));
        }
        const campaign::Campaign c = campaign::load_campaign(path);
        campaign::RunOptions options;
        options.threads = threads;
        options.max_runs = max_runs;
        std::optional<ScratchDirectory> scratch;
        if (!output) scratch.emplace();
        const fs::path dir = output ? fs::path(*output) : scratch->path();
        options.force = force;
        std::vector<std::string> warnings;  // told while the GIL is released, warned after
        options.warning = [&warnings](const std::string& w) { warnings.push_back(w); };
        campaign::CampaignStatus status;
        bool interrupted = false;
        {
          InterruptScope interrupt;
          options.cancel = interrupt.flag();
          {
            py::gil_scoped_release release;
            status = campaign::run_campaign(c, dir, options);
          }
          interrupted = interrupt.interrupted();
        }
        for (const std::string& w : warnings) {
          if (PyErr_WarnEx(PyExc_RuntimeWarning, w.c_str(), 1) != 0) throw py::error_already_set();
        }
        if (interrupted) {
          PyErr_SetNone(PyExc_KeyboardInterrupt);  // the finished runs stay in `output`, resumable
          throw py::error_already_set();
        }
        if (status.complete) return to_python(status.summary);
        py::dict partial;
        partial["complete"] = false;
        partial["total"] = status.total;
        partial["finished"] = status.resumed + status.flown;
        return py::object(std::move(partial));
      },
      py::arg("path"), py::arg("threads") = 0, py::arg("output") = py::none(), py::arg("max_runs") = 0,
      py::arg("force") = false,
      "Flies a campaign file as `hamr campaign` does and returns summary.json as a dict. output: directory for "
      "results.csv and summary.json (resumed when it holds partial results); None: a temporary directory, "
      "removed afterwards; force: replace what another campaign left in `output` (as --force) instead of raising. "
      "max_runs > 0 stops after that many new runs and returns {'complete': False, 'total', "
      "'finished'}. Ctrl-C stops after the runs in flight (KeyboardInterrupt; resumable from `output`). A directory "
      "that cannot be locked is a RuntimeWarning. Raises hamr.InputError for bad input.");
}

}  // namespace hamr::python
