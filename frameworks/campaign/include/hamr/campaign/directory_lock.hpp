#pragma once
/// @file directory_lock.hpp
/// The advisory lock that keeps two campaigns out of one output directory:
/// flock(2) (LOCK_EX | LOCK_NB) on DIR/campaign.lock, held for the object's
/// lifetime. Under MPI only rank 0 takes it (run_campaign: before any rank
/// reads or writes in DIR), so the ranks of one job share the directory and a
/// second job, or a second process, is refused at once.
///
/// - Taken: the file is created if needed (O_NOFOLLOW: never through a
///   symbolic link) and locked; the lock then belongs to the open file, so
///   the kernel releases it when the process ends, however it ends (a file
///   left behind by a SIGKILL is not a lock). Released: the file is removed
///   while still locked, then closed; a process that opened it before the
///   removal finds, once it holds the lock, that the path no longer names
///   its file and tries again on the new one, so two holders never coexist.
/// - Busy (EWOULDBLOCK): std::runtime_error "DIR: another hamr campaign is
///   running in this directory ...".
/// - Not supported by the file system (ENOLCK, ENOSYS, EOPNOTSUPP, EINVAL:
///   e.g. NFS without a lock daemon, Lustre mounted without -o flock): the
///   object is made without a lock (held() false, why_not_held() the
///   reason); the caller warns. File systems where flock succeeds but is
///   local to one client (NFS mounted with local_lock=flock or nolock) cannot
///   be told apart from here: there two campaigns on two machines both run.
/// Other failures (the directory cannot be written, ...) throw
/// std::runtime_error with the OS reason.

#include <filesystem>
#include <string>

namespace hamr::campaign {

class DirectoryLock {
 public:
  /// Takes the lock of `dir` (which must exist). Throws as described above.
  explicit DirectoryLock(const std::filesystem::path& dir);
  ~DirectoryLock();
  DirectoryLock(const DirectoryLock&) = delete;
  DirectoryLock& operator=(const DirectoryLock&) = delete;

  /// The lock file of `dir`.
  static std::filesystem::path file_of(const std::filesystem::path& dir);

  bool held() const { return held_; }
  /// Why the file system gave no lock (empty when held).
  const std::string& why_not_held() const { return why_not_; }

 private:
  std::filesystem::path file_;
  int fd_ = -1;
  bool held_ = false;
  std::string why_not_;
};

}  // namespace hamr::campaign
