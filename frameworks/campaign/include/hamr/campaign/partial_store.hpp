#pragma once
/// @file partial_store.hpp
/// The results of a campaign in its output directory DIR, as a store that
/// survives any interruption:
///   DIR/results.partial.csv    while one process flies, and
///   DIR/results.partial.R.csv  while rank R of an MPI job flies: a tag line
///                              "# hamr campaign partial results;
///                              fingerprint F; runs N", the CSV header, then
///                              one line per finished run, in completion
///                              order, flushed as it finishes (Appender);
///   DIR/results.csv            at the end: the CSV header and one line per
///                              run, sorted by run index;
///   DIR/summary.json           at the end: the summary document.
/// Reading validates: a partial file of another campaign (another tag) is an
/// InputError; a run line is accepted only when it reads back and writes
/// again byte-identically and echoes the plan's parameters of its index; a
/// truncated last line (a kill while writing it) is dropped; a run found
/// twice counts once. Merging (merge, read_all) gives each run once, sorted
/// by index, whatever the files and their order.
/// The store never decides who writes what: run_campaign() does (one
/// appender per process, rank 0 alone rewrites and completes).

#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "hamr/campaign/campaign.hpp"
#include "hamr/campaign/results.hpp"

namespace hamr::campaign {

class PartialStore {
 public:
  /// The store of campaign `c` in `dir` (nothing is read or written yet).
  PartialStore(const Campaign& c, std::filesystem::path dir);

  const std::filesystem::path& dir() const { return dir_; }
  std::filesystem::path results_file() const { return dir_ / "results.csv"; }
  std::filesystem::path summary_file() const { return dir_ / "summary.json"; }
  /// The partial file of `rank` of `size` processes.
  std::filesystem::path partial_file(int rank, int size) const;
  /// Every partial file of the directory (results.partial.csv,
  /// results.partial.R.csv), by name; none when the directory does not exist.
  std::vector<std::filesystem::path> partial_files() const;

  /// A partial file's first line for this campaign.
  std::string tag() const;

  /// The finished runs of one partial file (validated, see above), in file
  /// order; none when it does not exist. Throws InputError for a file of
  /// another campaign, std::runtime_error when it cannot be read.
  std::vector<RunRecord> read(const std::filesystem::path& file) const;
  /// The finished runs of every partial file, merged (merge()).
  std::vector<RunRecord> read_all() const;
  /// Each run once (the first of a repeated index), sorted by index.
  static std::vector<RunRecord> merge(std::vector<RunRecord> runs);

  /// Writes `file` anew, atomically: the tag, the CSV header and `runs`.
  void rewrite(const std::filesystem::path& file, const std::vector<RunRecord>& runs) const;
  /// Removes every partial file except `keep`.
  void remove_partials_except(const std::filesystem::path& keep) const;
  /// Writes results.csv (`runs` in their order: merge() them first) and
  /// summary.json atomically, then removes every partial file.
  void complete(const std::vector<RunRecord>& runs, const nlohmann::json& summary) const;

  /// One partial file of `store` opened for appending (it must exist:
  /// rewrite()), one flushed line per run; closed by the destructor.
  class Appender {
   public:
    Appender(const PartialStore& store, const std::filesystem::path& file);
    ~Appender();
    Appender(const Appender&) = delete;
    Appender& operator=(const Appender&) = delete;
    /// Appends r's line and flushes (std::runtime_error when that fails).
    /// Not thread-safe: callers serialise (execute() does).
    void append(const RunRecord& r);

   private:
    const PartialStore& store_;
    std::filesystem::path file_;
    std::FILE* out_ = nullptr;
  };

 private:
  /// A run's line in a partial file (no newline).
  std::string row(const RunRecord& r) const;

  const Campaign& c_;
  std::filesystem::path dir_;
};

}  // namespace hamr::campaign
