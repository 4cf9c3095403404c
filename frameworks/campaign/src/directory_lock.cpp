#include "hamr/campaign/directory_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <stdexcept>
#include <system_error>

#include "os_reason.hpp"

namespace hamr::campaign {
namespace {

using detail::os_reason;

/// Whether flock's errno says the file system has no such locks.
bool lock_unsupported(int err) { return err == ENOLCK || err == ENOSYS || err == EOPNOTSUPP || err == EINVAL; }

}  // namespace

std::filesystem::path DirectoryLock::file_of(const std::filesystem::path& dir) { return dir / "campaign.lock"; }

DirectoryLock::DirectoryLock(const std::filesystem::path& dir) : file_(file_of(dir)) {
  for (int attempt = 0; attempt < 100; ++attempt) {
    const int fd = ::open(file_.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (fd < 0) throw std::runtime_error(file_.string() + ": cannot open the campaign lock: " + os_reason(errno));
    struct stat st {};
    if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
      ::close(fd);
      throw std::runtime_error(file_.string() + ": the campaign lock is not a regular file");
    }
    int rc = 0;
    while ((rc = ::flock(fd, LOCK_EX | LOCK_NB)) != 0 && errno == EINTR) {
    }
    if (rc != 0) {
      const int err = errno;
      if (lock_unsupported(err)) {
        fd_ = fd;
        why_not_ = "the file system does not lock files (flock: " + os_reason(err) + ")";
        return;
      }
      ::close(fd);
      if (err == EWOULDBLOCK) {
        throw std::runtime_error(dir.string() + ": another hamr campaign is running in this directory (it holds " +
                                 file_.string() + "); wait for it to end, or choose another output directory");
      }
      throw std::runtime_error(file_.string() + ": cannot lock: " + os_reason(err));
    }
    // Locked; still the file the path names (not one removed by a holder
    // that has just released it)?
    struct stat now {};
    if (::lstat(file_.c_str(), &now) == 0 && now.st_dev == st.st_dev && now.st_ino == st.st_ino) {
      fd_ = fd;
      held_ = true;
      return;
    }
    ::close(fd);
  }
  throw std::runtime_error(file_.string() + ": cannot lock: the file keeps being replaced");
}

DirectoryLock::~DirectoryLock() {
  if (fd_ < 0) return;
  ::unlink(file_.c_str());  // while still locked: see the file comment
  ::close(fd_);
}

}  // namespace hamr::campaign
