#pragma once
/// @file atomic_output.hpp
/// All-or-nothing output of one command into its output directory ROOT (-o).
///
/// Contract:
///  - The constructor checks ROOT before any work is done: it is created with
///    its missing parents, must be a directory, and a private staging
///    directory ROOT/.hamr-staging-XXXXXX is made in it (mkdtemp: an
///    unpredictable name, mode 0700). Failing that is an error now, not after
///    the flights.
///  - write() stages a file in that directory (openat with
///    O_CREAT|O_EXCL|O_NOFOLLOW: a fresh file, never a planted symbolic link);
///    external programs write into staging_dir() and adopt() takes their files.
///  - commit() first checks every target (its directories below ROOT are
///    opened with O_NOFOLLOW, so a symbolic link inside ROOT is never followed;
///    an existing target must not be a directory), then renames the staged
///    files into place (rename(2), each file atomically); when a rename fails
///    the files already moved are put back, so the directory holds the old
///    output or the new one. Files are flushed to disk (fdatasync) before they
///    are renamed, so a crash does not leave empty files under final names.
///  - Without commit() (an exception, a failed render) the destructor removes
///    the staging directory and the directories the constructor created, so a
///    failure leaves no half output. A process interrupted (Ctrl-C, SIGTERM)
///    or killed (SIGKILL) leaves only its .hamr-staging-* directory, and the
///    next AtomicOutput in the same ROOT removes it (remove_stale_staging).
///  - Ownership of a staging directory: its owner holds an exclusive flock()
///    on the directory for its whole life (the kernel releases it when the
///    process ends, however it ends) and, once it holds it, creates the marker
///    file .owner in it (with its pid, for people).
///  - Output paths are relative paths inside ROOT whose components are not
///    empty, not "." or "..", do not start with '.', hold no NUL and are at
///    most NAME_MAX bytes; two outputs whose paths differ only in ASCII case
///    are refused (they would be one file on a case-insensitive file system).
///  - Errors are std::runtime_error "PATH: cannot ...: <OS reason>".
/// Not thread-safe for commit(); write(), adopt() and staging_dir() may be
/// called from several threads.

#include <filesystem>
#include <map>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

namespace hamr {

/// Removes the staging directories in `dir` that no live process owns: for
/// each entry .hamr-staging-* that is a directory (never a symbolic link),
/// a non-blocking flock(): held by another process, it is in use and left
/// alone; taken, the directory is stale when it holds the marker .owner
/// (its owner locked it and has ended) or, unmarked, when it has not changed
/// for 60 s (an older hamr's, or an owner that died between mkdtemp and its
/// lock; a live owner marks its directory microseconds after making it).
/// Removed while the lock is held. Best effort (errors are ignored); returns
/// how many were removed. Nothing else in `dir` is looked at.
std::size_t remove_stale_staging(const std::filesystem::path& dir);

class AtomicOutput {
 public:
  /// Checks and prepares `root` (see the file comment). Throws std::runtime_error.
  explicit AtomicOutput(std::filesystem::path root);
  ~AtomicOutput();
  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;

  /// The output directory as given.
  const std::filesystem::path& root() const { return root_; }

  /// Stages `content` as the output file `relative` (e.g. "runs/a.csv").
  void write(const std::filesystem::path& relative, std::string_view content);

  /// The staging directory that becomes ROOT/relative_dir ("" = ROOT), created
  /// if needed: the working directory for external programs writing outputs.
  std::filesystem::path staging_dir(const std::filesystem::path& relative_dir = {});

  /// Takes the file that an external program wrote as staging_dir()/relative
  /// as the output `relative`: it must be a regular file (not a symbolic link).
  void adopt(const std::filesystem::path& relative);

  /// True when `relative` was staged (written or adopted).
  bool has(const std::filesystem::path& relative) const;

  /// Moves every staged file into place (see the file comment) and returns
  /// their final paths ROOT/relative, in the order they were staged.
  std::vector<std::filesystem::path> commit();

  /// Checks an output path (see the file comment); returns it unchanged or
  /// throws std::runtime_error naming it.
  static const std::filesystem::path& checked_relative(const std::filesystem::path& relative);

 private:
  int staging_subdir_fd(const std::filesystem::path& relative_dir);  // caller holds mutex_
  void claim(const std::filesystem::path& relative);                 // caller holds mutex_
  void unclaim(const std::filesystem::path& relative) noexcept;      // takes mutex_
  int claim_in_staging(const std::filesystem::path& relative);       // takes mutex_: claim, staging dir fd
  void discard() noexcept;

  std::filesystem::path root_, staging_;
  int root_fd_ = -1, staging_fd_ = -1;
  std::vector<std::filesystem::path> created_;           ///< directories made by the constructor, deepest last
  std::vector<std::filesystem::path> files_;             ///< staged outputs, in order
  std::map<std::string, std::filesystem::path> folded_;  ///< ASCII-lower-cased path -> the output
  std::map<std::string, int> staging_dirs_;              ///< relative directory -> fd inside staging
  mutable std::mutex mutex_;
  bool committed_ = false;
};

}  // namespace hamr
