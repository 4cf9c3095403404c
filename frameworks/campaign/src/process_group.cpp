// The only translation unit of hamr that includes MPI (compiled with
// HAMR_WITH_MPI=1 when the CMake option HAMR_MPI is on). Without MPI it still
// provides the single-process group and refuses to run when launched as
// several processes.
#include "hamr/campaign/process_group.hpp"

#include <sched.h>

#include <algorithm>
#include <chrono>
#include <climits>
#include <cstdlib>
#include <exception>
#include <string>
#include <thread>

#include "hamr/core/error.hpp"

#ifndef HAMR_WITH_MPI
#define HAMR_WITH_MPI 0
#endif
#if HAMR_WITH_MPI
#define OMPI_SKIP_MPICXX 1  // the C API only
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>
#endif

namespace hamr::campaign {
namespace {

/// A non-negative integer environment variable; -1 when unset or malformed.
long env_count(const char* name) {
  const char* v = std::getenv(name);
  if (v == nullptr || *v == '\0') return -1;
  char* end = nullptr;
  const long n = std::strtol(v, &end, 10);
  return (*end == '\0' && n >= 0) ? n : -1;
}

/// The number of processes the launcher says it started (Open MPI, PMI/MPICH,
/// PMIx ranks > 0 imply several); 1 when the environment says nothing.
long launched_size() {
  long n = std::max({env_count("OMPI_COMM_WORLD_SIZE"), env_count("PMI_SIZE"), 1L});
  if (env_count("PMIX_RANK") > 0 || env_count("PMI_RANK") > 0) n = std::max(n, 2L);
  return n;
}

/// Started by Open MPI's mpirun (or a PMIx launcher such as srun --mpi=pmix).
[[maybe_unused]] bool launched_by_open_mpi() {
  return std::getenv("OMPI_COMM_WORLD_SIZE") != nullptr || std::getenv("PMIX_RANK") != nullptr;
}

std::string compose_input_error(const PhaseError& e) { return InputError(e.file, e.element, e.message).what(); }

std::string failure_text(const PhaseError& e) {
  if (e.input_error) return compose_input_error(e);
  return e.rank == 0 ? e.message : "rank " + std::to_string(e.rank) + ": " + e.message;
}

#if HAMR_WITH_MPI
/// Waits for a nonblocking operation by polling with short sleeps: Open MPI's
/// blocking calls spin, which would take a core from this rank's flights.
void wait_politely(MPI_Request& request) {
  for (int k = 0;; ++k) {
    int done = 0;
    MPI_Test(&request, &done, MPI_STATUS_IGNORE);
    if (done) return;
    std::this_thread::sleep_for(std::chrono::microseconds(k < 10 ? 20 : 1000));
  }
}
#endif

}  // namespace

GroupFailure::GroupFailure(PhaseError e) : std::runtime_error(failure_text(e)), error_(std::move(e)) {}

struct ProcessGroup::Impl {
  int rank = 0, size = 1, node_size = 1;
#if HAMR_WITH_MPI
  MPI_Comm comm = MPI_COMM_WORLD;
  bool finalize = false;  ///< this object called MPI_Init_thread

  ~Impl() {
    if (finalize) MPI_Finalize();
  }
#endif
};

ProcessGroup::ProcessGroup() = default;
ProcessGroup::ProcessGroup(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
ProcessGroup::~ProcessGroup() = default;

bool ProcessGroup::mpi_available() { return HAMR_WITH_MPI != 0; }

int ProcessGroup::launched_rank() {
  for (const char* name : {"OMPI_COMM_WORLD_RANK", "PMIX_RANK", "PMI_RANK"}) {
    const long r = env_count(name);
    if (r >= 0) return static_cast<int>(std::min<long>(r, INT_MAX));
  }
  return 0;
}

ProcessGroup& ProcessGroup::world() {
  static const std::unique_ptr<ProcessGroup> group = [] {
    const long expected = launched_size();
#if HAMR_WITH_MPI
    if (!launched_by_open_mpi()) {
      if (expected > 1) {
        throw std::runtime_error("launched as one of " + std::to_string(expected) +
                                 " processes by a launcher this hamr's MPI (Open MPI) does not know: every process "
                                 "would fly every run; use Open MPI's mpirun");
      }
      return std::unique_ptr<ProcessGroup>(new ProcessGroup());
    }
    auto impl = std::make_unique<Impl>();
    int initialised = 0;
    MPI_Initialized(&initialised);
    if (!initialised) {
      int provided = MPI_THREAD_SINGLE;
      if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS) {
        throw std::runtime_error("MPI_Init_thread failed");
      }
      impl->finalize = true;
      if (provided < MPI_THREAD_FUNNELED) {
        throw std::runtime_error("the MPI library does not support threads (MPI_THREAD_FUNNELED)");
      }
    }
    MPI_Comm_rank(impl->comm, &impl->rank);
    MPI_Comm_size(impl->comm, &impl->size);
    MPI_Comm node;
    MPI_Comm_split_type(impl->comm, MPI_COMM_TYPE_SHARED, impl->rank, MPI_INFO_NULL, &node);
    MPI_Comm_size(node, &impl->node_size);
    MPI_Comm_free(&node);
    if (expected > impl->size) {
      throw std::runtime_error("launched as one of " + std::to_string(expected) + " processes, but MPI sees " +
                               std::to_string(impl->size) +
                               ": every process would fly every run; use the mpirun "
                               "of the MPI this hamr was built with (Open MPI)");
    }
    return std::unique_ptr<ProcessGroup>(new ProcessGroup(std::move(impl)));
#else
    if (expected > 1) {
      throw std::runtime_error("launched as one of " + std::to_string(expected) +
                               " processes (mpirun?), but this hamr was built without MPI (CMake option "
                               "HAMR_MPI=OFF): every process would fly every run. Run it without mpirun, or "
                               "rebuild with Open MPI (Debian: libopenmpi-dev openmpi-bin)");
    }
    return std::unique_ptr<ProcessGroup>(new ProcessGroup());
#endif
  }();
  return *group;
}

int ProcessGroup::rank() const { return impl_ ? impl_->rank : 0; }
int ProcessGroup::size() const { return impl_ ? impl_->size : 1; }
int ProcessGroup::node_size() const { return impl_ ? impl_->node_size : 1; }

int ProcessGroup::default_threads() const {
  const int hw = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  int threads = std::max(1, hw / node_size());
  cpu_set_t cpus;
  CPU_ZERO(&cpus);
  if (::sched_getaffinity(0, sizeof cpus, &cpus) == 0 && CPU_COUNT(&cpus) > 0) {
    threads = std::min(threads, CPU_COUNT(&cpus));
  }
  return threads;
}

std::vector<std::uint64_t> ProcessGroup::sum(const std::vector<std::uint64_t>& mine) {
  if (size() == 1) return mine;
#if HAMR_WITH_MPI
  std::vector<std::uint64_t> out(mine.size(), 0);
  MPI_Request request;
  MPI_Iallreduce(mine.data(), out.data(), static_cast<int>(mine.size()), MPI_UINT64_T, MPI_SUM, impl_->comm, &request);
  wait_politely(request);
  return out;
#else
  return mine;
#endif
}

bool ProcessGroup::same_everywhere([[maybe_unused]] std::uint64_t value) {
  if (size() == 1) return true;
#if HAMR_WITH_MPI
  // max(v) == min(v), with min(v) = ~max(~v).
  const std::uint64_t mine[2] = {value, ~value};
  std::uint64_t out[2] = {0, 0};
  MPI_Request request;
  MPI_Iallreduce(mine, out, 2, MPI_UINT64_T, MPI_MAX, impl_->comm, &request);
  wait_politely(request);
  return out[0] == ~out[1];
#else
  return true;
#endif
}

std::optional<PhaseError> ProcessGroup::first_error(const std::optional<PhaseError>& mine) {
  if (size() == 1) {
    if (!mine) return std::nullopt;
    PhaseError e = *mine;
    e.rank = 0;
    return e;
  }
#if HAMR_WITH_MPI
  const int candidate = mine ? rank() : size();
  int root = size();
  MPI_Request request;
  MPI_Iallreduce(&candidate, &root, 1, MPI_INT, MPI_MIN, impl_->comm, &request);
  wait_politely(request);
  if (root == size()) return std::nullopt;
  // The root's error as one blob: kind, file, element, message ('\0'-separated).
  std::string blob;
  if (rank() == root)
    blob = std::string(mine->input_error ? "I" : "E") + '\0' + mine->file + '\0' + mine->element + '\0' + mine->message;
  std::uint64_t length = blob.size();
  MPI_Ibcast(&length, 1, MPI_UINT64_T, root, impl_->comm, &request);
  wait_politely(request);
  blob.resize(static_cast<std::size_t>(length));
  MPI_Ibcast(blob.data(), static_cast<int>(std::min<std::uint64_t>(length, INT_MAX)), MPI_CHAR, root, impl_->comm,
             &request);
  wait_politely(request);
  PhaseError e;
  e.rank = root;
  const std::size_t a = blob.find('\0'), b = blob.find('\0', a + 1), c = blob.find('\0', b + 1);
  e.input_error = blob.rfind("I", 0) == 0;
  e.file = blob.substr(a + 1, b - a - 1);
  e.element = blob.substr(b + 1, c - b - 1);
  e.message = blob.substr(c + 1);
  return e;
#else
  return mine;
#endif
}

void ProcessGroup::run_phase(const std::function<void()>& phase) {
  std::optional<PhaseError> mine;
  std::exception_ptr thrown;
  try {
    phase();
  } catch (const InputError& e) {
    thrown = std::current_exception();
    mine = PhaseError{rank(), true, e.file(), e.element(), e.problem()};
  } catch (const std::exception& e) {
    thrown = std::current_exception();
    mine = PhaseError{rank(), false, "", "", e.what()};
  } catch (...) {
    thrown = std::current_exception();
    mine = PhaseError{rank(), false, "", "", "unknown exception"};
  }
  if (size() == 1) {
    if (thrown) std::rethrow_exception(thrown);
    return;
  }
  if (auto first = first_error(mine)) throw GroupFailure(std::move(*first));
}

}  // namespace hamr::campaign
