#pragma once
/// @file process_group.hpp
/// The processes that fly one campaign together: this process alone, or the
/// ranks of an MPI job (`mpirun -np N hamr campaign ...`). The interface is
/// plain C++; MPI appears only in src/process_group.cpp (like CGAL in
/// hamr::exact), which is built with MPI when the CMake option HAMR_MPI is on.
///
/// ProcessGroup::world() calls MPI_Init_thread only when the process was
/// started by an MPI launcher (OMPI_COMM_WORLD_SIZE or PMIX_RANK in the
/// environment), so a plain `hamr campaign` never initialises MPI. A build
/// without MPI that is launched as several processes refuses to run (it would
/// fly every run once per process).
///
/// Every collective below must be called by every rank in the same order,
/// from the thread that created the group (MPI_THREAD_FUNNELED). They wait by
/// polling with short sleeps, never by spinning, so a waiting rank leaves its
/// core to the flights of the other threads.

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace hamr::campaign {

/// What ended a phase on one rank.
struct PhaseError {
  int rank = 0;
  bool input_error = false;  ///< a hamr::InputError: file, element and message (= its problem)
  std::string file, element;
  std::string message;  ///< the problem (input errors) or what() of any other exception
};

/// Thrown by ProcessGroup::run_phase() on every rank of a group of several
/// when the phase failed on any rank. what(): the message of the lowest
/// failing rank, prefixed "rank R: " unless it is an input error or R = 0.
class GroupFailure : public std::runtime_error {
 public:
  explicit GroupFailure(PhaseError e);
  const PhaseError& error() const { return error_; }
  /// The command-line exit status for it: 2 for bad input, 1 otherwise.
  int exit_status() const { return error_.input_error ? 2 : 1; }

 private:
  PhaseError error_;
};

class ProcessGroup {
 public:
  /// This process alone (rank 0 of 1); never touches MPI.
  ProcessGroup();
  ~ProcessGroup();
  ProcessGroup(const ProcessGroup&) = delete;
  ProcessGroup& operator=(const ProcessGroup&) = delete;

  /// The group this process was launched in, created on the first call:
  /// MPI_COMM_WORLD when started by an MPI launcher (MPI is finalised at
  /// exit), otherwise this process alone. Throws std::runtime_error when the
  /// environment says several processes were launched but this build has no
  /// MPI, or when MPI cannot be initialised.
  static ProcessGroup& world();

  /// The rank the launcher's environment gives this process (0 when none);
  /// usable before and without world(), e.g. to print an error only once.
  static int launched_rank();

  /// Whether this build can join MPI jobs (HAMR_MPI).
  static bool mpi_available();

  int rank() const;
  int size() const;
  /// Ranks on this node (MPI_Comm_split_type MPI_COMM_TYPE_SHARED); 1 alone.
  int node_size() const;
  /// Worker threads per rank by default: max(1, hardware_concurrency /
  /// node_size()), and no more than the CPUs this process may run on (the
  /// launcher may bind a rank to one core).
  int default_threads() const;

  /// Collective: the element-wise sum of every rank's `mine` (same length on
  /// every rank).
  std::vector<std::uint64_t> sum(const std::vector<std::uint64_t>& mine);
  /// Collective: whether every rank passed the same value.
  bool same_everywhere(std::uint64_t value);
  /// Collective: the error of the lowest rank that passed one (every rank
  /// gets the same answer), or nullopt when no rank did.
  std::optional<PhaseError> first_error(const std::optional<PhaseError>& mine);

  /// Runs `phase` on this rank, then agrees with the others (first_error):
  /// alone, an exception of `phase` propagates unchanged; in a group of
  /// several, when `phase` threw on any rank, every rank throws the same
  /// GroupFailure. So no rank is ever left waiting for another in a later
  /// collective.
  void run_phase(const std::function<void()>& phase);

 private:
  struct Impl;
  explicit ProcessGroup(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;  ///< null: this process alone
};

}  // namespace hamr::campaign
