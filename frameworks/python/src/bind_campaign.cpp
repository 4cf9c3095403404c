// hamr.campaign: a fault campaign (hamr::campaign), as `hamr campaign` flies
// it in one process. See bindings.hpp.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "hamr/campaign/campaign.hpp"
#include "hamr/campaign/campaign_runner.hpp"
#include "hamr/campaign/results_csv.hpp"
#include "hamr/core/input_limits.hpp"
#include "hamr/core/number.hpp"
#include "hamr/mission/flights.hpp"

namespace hamr::python {
namespace {

namespace fs = std::filesystem;
using namespace pybind11::literals;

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

/// A column of results.csv as a numpy array: str for the rotor lists
/// (fault_set, isolated: "1+2") and the maintenance times t_m_i ("F": declared
/// faulty), whatever this campaign's values; otherwise int64 when every field
/// is a whole number of at most 2^53 (none blank), float64 when every field
/// is a number or blank (NaN), str otherwise (names, outcomes).
py::object column_array(const std::string& name, const std::vector<std::string>& fields) {
  bool numbers = name != "fault_set" && name != "isolated" && name.rfind("t_m_", 0) != 0, whole = true;
  std::vector<double> values;
  values.reserve(fields.size());
  for (const std::string& f : fields) {
    if (!numbers) break;
    if (f.empty()) {
      whole = false;
      values.push_back(std::numeric_limits<double>::quiet_NaN());
      continue;
    }
    const RealLiteral r = parse_real(f);
    if (!r.ok()) {
      numbers = false;
      break;
    }
    whole = whole && f.find_first_of(".eE") == std::string::npos && std::fabs(r.value) <= 9007199254740992.0;
    values.push_back(r.value);
  }
  const py::module_ np = py::module_::import("numpy");
  if (!numbers) return np.attr("array")(py::cast(fields), "dtype"_a = "str");
  if (whole) {
    py::array_t<std::int64_t> a(static_cast<py::ssize_t>(values.size()));
    auto v = a.mutable_unchecked<1>();
    for (std::size_t i = 0; i < values.size(); ++i)
      v(static_cast<py::ssize_t>(i)) = static_cast<std::int64_t>(values[i]);
    return a;
  }
  py::array_t<double> a(static_cast<py::ssize_t>(values.size()));
  auto v = a.mutable_unchecked<1>();
  for (std::size_t i = 0; i < values.size(); ++i) v(static_cast<py::ssize_t>(i)) = values[i];
  return a;
}

/// Every run of the campaign as arrays: {column of results.csv: array, one
/// entry per run in index order}.
py::dict results_arrays(const std::vector<campaign::RunRecord>& records, int rotor_count) {
  const std::vector<std::string> columns = campaign::csv_columns(rotor_count);
  std::vector<std::vector<std::string>> fields(columns.size());
  for (const campaign::RunRecord& r : records) {
    const std::vector<std::string> f = campaign::csv_fields(r);
    for (std::size_t k = 0; k < columns.size(); ++k) fields[k].push_back(f.at(k));
  }
  py::dict out;
  for (std::size_t k = 0; k < columns.size(); ++k) out[py::str(columns[k])] = column_array(columns[k], fields[k]);
  return out;
}

}  // namespace

void bind_campaign(py::module_& m) {
  m.def(
      "campaign",
      [](const py::object& path_arg, const py::object& threads_arg, const py::object& output_arg,
         const py::object& max_runs_arg, bool force) {
        // The CLI's options and limits: -j [0, 1024], --max-runs [0, 1e7].
        const int threads =
            static_cast<int>(whole_argument("hamr.campaign", "threads", threads_arg, 0, limits::kMaxThreads));
        const auto max_runs = static_cast<std::size_t>(whole_argument(
            "hamr.campaign", "max_runs", max_runs_arg, 0, static_cast<long long>(limits::kMaxCampaignRuns)));
        const std::string path = path_argument("path", path_arg);
        const std::optional<std::string> output =
            output_arg.is_none() ? std::nullopt : std::optional<std::string>(path_argument("output", output_arg));
        const campaign::Campaign c = campaign::load_campaign(path);
        if (const auto slow = mission::slow_run_warning(c.model.airframe)) {
          if (PyErr_WarnEx(PyExc_RuntimeWarning, slow->c_str(), 1) != 0) throw py::error_already_set();
        }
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
        if (status.complete) {
          py::object summary = to_python(campaign::summary_document(c, status.summary, status.records));
          summary["results"] = results_arrays(status.records, c.plan.rotor_count);
          return summary;
        }
        py::dict partial;
        partial["complete"] = false;
        partial["total"] = status.total;
        partial["finished"] = status.resumed + status.flown;
        return py::object(std::move(partial));
      },
      py::arg("path"), py::arg("threads") = 0, py::arg("output") = py::none(), py::arg("max_runs") = 0,
      py::arg("force") = false,
      "Flies a campaign file (str or os.PathLike) as `hamr campaign` does and returns summary.json as a dict, "
      "with every run as numpy arrays under 'results': {column of results.csv: array in run order} (int64, "
      "float64 with NaN for a blank, or str). "
      "threads and max_runs as -j and --max-runs (the same limits). output: directory for index.html, "
      "results.csv and summary.json (resumed when it holds partial results); None: a temporary directory, "
      "removed afterwards; force: replace what another campaign left in `output` (as --force) instead of raising. "
      "max_runs > 0 stops after that many new runs and returns {'complete': False, 'total', "
      "'finished'}. Ctrl-C stops after the runs in flight (KeyboardInterrupt; resumable from `output`). A directory "
      "that cannot be locked, and an airframe whose runs will be far slower than the reference octorotor's, are "
      "RuntimeWarnings. Raises hamr.InputError for bad input, bad argument values included.");
}

}  // namespace hamr::python
