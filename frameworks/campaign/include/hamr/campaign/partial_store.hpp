#pragma once
/// @file partial_store.hpp
/// The results of a campaign in its output directory DIR, as a store that
/// survives any interruption (the whole directory contract: docs/campaigns.md):
///   DIR/results.partial.csv    while one process flies, and
///   DIR/results.partial.R.csv  while rank R of an MPI job flies: a tag line
///                              "# hamr campaign partial results;
///                              fingerprint F; runs N", the CSV header plus
///                              ",row_checksum", then one row per finished
///                              run, in completion order, flushed as it
///                              finishes (Appender): its results.csv line, a
///                              comma and row_checksum(line);
///   DIR/results.csv            at the end: the CSV header and one line per
///                              run, sorted by run index;
///   DIR/summary.json           at the end: the summary document, whose
///                              "fingerprint" names the campaign.
/// Reading trusts nothing: a row is accepted only when its checksum matches,
/// it reads back and writes again byte-identically and it echoes the plan's
/// parameters of its index; any other complete line is an InputError naming
/// the file and the line (an edited outcome or R_s is caught by the
/// checksum). Only a truncated last line (a kill while writing it) is
/// dropped, and a run found twice with the same row counts once (twice with
/// different rows is an error). Merging (merge, read_all) gives each run
/// once, sorted by index, whatever the files and their order.
/// Files of another campaign (foreign_files) are for the caller to refuse or
/// remove. Every file is replaced atomically (hamr::AtomicOutput: a fresh
/// O_EXCL file in a private staging directory, renamed into place), no
/// symbolic link is followed, and every I/O error carries the OS reason.
/// The store never decides who writes what: run_campaign() does (one
/// appender per process, rank 0 alone rewrites and completes).

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "hamr/campaign/campaign.hpp"
#include "hamr/campaign/campaign_summary.hpp"
#include "hamr/campaign/results.hpp"
#include "hamr/core/error.hpp"

namespace hamr::campaign {

/// A file in a campaign directory that is not this campaign's: its path and,
/// as for an InputError, the element and the problem.
struct ForeignFile {
  std::filesystem::path file;
  std::string element, problem;
};

class PartialStore {
 public:
  /// The store of campaign `c` in `dir` (nothing is read or written yet).
  PartialStore(const Campaign& c, std::filesystem::path dir);

  const std::filesystem::path& dir() const { return dir_; }
  std::filesystem::path results_file() const { return dir_ / "results.csv"; }
  std::filesystem::path summary_file() const { return dir_ / "summary.json"; }
  /// The campaign's page (campaign_page.hpp), written with the other two.
  std::filesystem::path page_file() const { return dir_ / "index.html"; }
  /// The partial file of `rank` of `size` processes.
  std::filesystem::path partial_file(int rank, int size) const;
  /// Every partial file of the directory (results.partial.csv,
  /// results.partial.R.csv), by name; none when the directory does not exist.
  std::vector<std::filesystem::path> partial_files() const;

  /// A partial file's first line for this campaign.
  std::string tag() const;
  /// A partial file's second line: the CSV header and ",row_checksum".
  std::string row_header() const;
  /// The checksum of a run's results.csv line in this campaign's partial
  /// files: 16 hex digits of FNV-1a 64 of the fingerprint, a newline and the
  /// line (any change of one byte changes it).
  std::string row_checksum(const std::string& line) const;

  /// The files of `dir` that belong to another campaign (or to none): a
  /// summary.json of another fingerprint, or unreadable (and the results.csv
  /// and index.html beside it), a results.csv without summary.json, partial files of another campaign or format.
  std::vector<ForeignFile> foreign_files() const;
  /// The InputError that refuses to use the directory because of `f`.
  InputError refusal(const ForeignFile& f) const;
  /// Removes a file (std::runtime_error with the OS reason).
  static void remove_file(const std::filesystem::path& file);

  /// The finished runs of one partial file (validated, see above), in file
  /// order; none when it does not exist. Throws InputError for a file of
  /// another campaign or a line that is not a valid row, std::runtime_error
  /// when it cannot be read.
  std::vector<RunRecord> read(const std::filesystem::path& file) const;
  /// The finished runs of every partial file, merged (merge()); the same run
  /// in two files with different rows is an InputError.
  std::vector<RunRecord> read_all() const;
  /// Each run once (the first of a repeated index), sorted by index.
  static std::vector<RunRecord> merge(std::vector<RunRecord> runs);

  /// Writes the partial file `file` (in dir()) anew, atomically: the tag, the
  /// row header and `runs`.
  void rewrite(const std::filesystem::path& file, const std::vector<RunRecord>& runs) const;
  /// Removes every partial file except `keep`.
  void remove_partials_except(const std::filesystem::path& keep) const;
  /// Writes results.csv (`runs` in their order: merge() them first),
  /// summary.json (summary_document of `summary`, the summary of `runs`)
  /// and index.html (campaign_page), all or none (one
  /// AtomicOutput), then removes every partial file.
  void complete(const std::vector<RunRecord>& runs, const CampaignSummary& summary) const;

  /// One partial file of `store` opened for appending (it must exist:
  /// rewrite(); O_APPEND | O_NOFOLLOW), one row per run, each written by one
  /// write(2) (so a kill cuts at most the last row); closed by the destructor.
  class Appender {
   public:
    Appender(const PartialStore& store, const std::filesystem::path& file);
    ~Appender();
    Appender(const Appender&) = delete;
    Appender& operator=(const Appender&) = delete;
    /// Appends r's row (std::runtime_error with the OS reason when that
    /// fails). Not thread-safe: callers serialise (execute() does).
    void append(const RunRecord& r);

   private:
    const PartialStore& store_;
    std::filesystem::path file_;
    int fd_ = -1;
  };

 private:
  struct Row {
    RunRecord record;
    std::size_t line;  ///< 1-based line of its file
  };
  /// A run's row in a partial file (no newline).
  std::string row(const RunRecord& r) const;
  /// The problem of a partial file's first two lines, if any.
  std::optional<ForeignFile> foreign_partial(const std::filesystem::path& file, const std::string& first,
                                             const std::optional<std::string>& second) const;
  std::vector<Row> read_rows(const std::filesystem::path& file) const;

  const Campaign& c_;
  std::filesystem::path dir_;
};

}  // namespace hamr::campaign
