#include "hamr/core/atomic_output.hpp"

#include "hamr/core/escape.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdlib>
#include <ctime>
#include <stdexcept>
#include <system_error>

namespace hamr {
namespace {

namespace fs = std::filesystem;

/// A path in a message: one printable line.
std::string shown(const fs::path& p) { return printable(p.string()); }

[[noreturn]] void fail(const fs::path& path, const std::string& problem) {
  throw std::runtime_error(shown(path) + ": " + problem);
}

[[noreturn]] void fail_os(const fs::path& path, const std::string& what, int err) {
  fail(path, what + ": " + std::generic_category().message(err));
}

/// Closes a descriptor at scope exit.
class ScopedFd {
 public:
  explicit ScopedFd(int fd = -1) : fd_(fd) {}
  ~ScopedFd() {
    if (fd_ >= 0) ::close(fd_);
  }
  ScopedFd(const ScopedFd&) = delete;
  ScopedFd& operator=(const ScopedFd&) = delete;
  int get() const { return fd_; }
  void reset(int fd) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = fd;
  }

 private:
  int fd_;
};

/// Opens the directory `name` inside `parent` without following a symbolic
/// link, creating it (with `mode`) when `create` and missing. `made` is set
/// when this call created it. `where` names it in errors.
int open_directory_at(int parent, const std::string& name, bool create, mode_t mode, const fs::path& where,
                      bool* made = nullptr) {
  if (made) *made = false;
  for (int attempt = 0; attempt < 8; ++attempt) {
    const int fd = ::openat(parent, name.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (fd >= 0) return fd;
    const int err = errno;
    if (err == ENOENT && create) {
      if (::mkdirat(parent, name.c_str(), mode) == 0) {
        if (made) *made = true;
      } else if (errno != EEXIST) {
        fail_os(where, "cannot create directory", errno);
      }
      continue;
    }
    struct stat st {};
    if ((err == ELOOP || err == ENOTDIR) && ::fstatat(parent, name.c_str(), &st, AT_SYMLINK_NOFOLLOW) == 0) {
      if (S_ISLNK(st.st_mode)) {
        fail(where, "is a symbolic link; outputs are never written through one");
      }
      fail(where, "is not a directory");
    }
    fail_os(where, "cannot open directory", err);
  }
  fail(where, "cannot create directory: it keeps disappearing");
}

void write_all(int fd, std::string_view content, const fs::path& where) {
  const char* p = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail_os(where, "cannot write", errno);
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
}

/// The staging directories' prefix (their documented name) and the marker
/// an owner creates in its staging directory once it holds its lock.
constexpr std::string_view kStagingPrefix = ".hamr-staging-";
constexpr const char* kOwnerMarker = ".owner";
/// An unmarked staging directory (an older hamr's, or one whose owner died
/// between mkdtemp and its lock) counts as stale this long after it changed.
constexpr int kUnmarkedStaleSeconds = 60;

/// flock() retried on EINTR; true when the lock is held.
bool lock_file(int fd, int operation) {
  for (;;) {
    if (::flock(fd, operation) == 0) return true;
    if (errno != EINTR) return false;
  }
}

std::string ascii_lower(std::string s) {
  for (char& c : s) {
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  }
  return s;
}

}  // namespace

const fs::path& AtomicOutput::checked_relative(const fs::path& relative) {
  auto refuse = [&](const std::string& why) -> void {
    throw std::runtime_error("output path '" + shown(relative) + "' " + why +
                             " (outputs are relative paths inside the output directory)");
  };
  if (relative.empty()) refuse("is empty");
  if (relative.is_absolute() || relative.has_root_name() || relative.has_root_directory()) refuse("is absolute");
  if (relative.string().find('\0') != std::string::npos) refuse("holds a NUL byte");
  if (relative.native() != relative.lexically_normal().native()) refuse("is not in normal form");
  for (const fs::path& part : relative) {
    const std::string s = part.string();
    if (s.empty() || s == "." || s == "..") refuse("leaves the output directory");
    if (s.front() == '.') refuse("has a component starting with '.'");
    if (s.size() > NAME_MAX) refuse("has a component longer than " + std::to_string(NAME_MAX) + " bytes");
  }
  return relative;
}

std::size_t remove_stale_staging(const fs::path& dir) {
  ScopedFd dir_fd(::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
  if (dir_fd.get() < 0) return 0;
  std::vector<std::string> names;
  {
    std::error_code ec;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
      const std::string name = it->path().filename().string();
      if (name.size() > kStagingPrefix.size() && name.compare(0, kStagingPrefix.size(), kStagingPrefix) == 0) {
        names.push_back(name);
      }
    }
  }
  std::size_t removed = 0;
  for (const std::string& name : names) {
    // Never through a symbolic link: a link of that name is not ours.
    ScopedFd fd(::openat(dir_fd.get(), name.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC));
    if (fd.get() < 0) continue;
    // A live owner holds the lock for the directory's life (the kernel drops
    // it when the process ends, however it ends): not ours to touch.
    if (!lock_file(fd.get(), LOCK_EX | LOCK_NB)) continue;
    struct stat marker {
    }, st{};
    const bool marked = ::fstatat(fd.get(), kOwnerMarker, &marker, AT_SYMLINK_NOFOLLOW) == 0;
    const bool old = ::fstat(fd.get(), &st) == 0 && std::time(nullptr) - st.st_mtime > kUnmarkedStaleSeconds;
    if (!marked && !old) continue;  // its owner may be between mkdtemp and its lock: leave it
    std::error_code ec;
    fs::remove_all(dir / name, ec);  // while holding its lock
    if (!ec) ++removed;
  }
  return removed;
}

AtomicOutput::AtomicOutput(fs::path root) {
  if (root.empty()) throw std::runtime_error("the output directory is an empty path");
  root = root.lexically_normal();
  while (root.has_relative_path() && !root.has_filename()) root = root.parent_path();  // "out/" -> "out"
  root_ = root;

  // The missing ancestors, deepest first; created shallowest first.
  std::vector<fs::path> missing;
  for (fs::path q = root_;; q = q.parent_path()) {
    struct stat st {};
    if (::stat(q.c_str(), &st) == 0) {
      if (!S_ISDIR(st.st_mode)) fail(q, "is not a directory");
      break;
    }
    if (errno != ENOENT) fail_os(q, "cannot use as the output directory", errno);
    missing.push_back(q);
    if (!q.has_parent_path() || q.parent_path() == q) break;
  }
  for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
    if (::mkdir(it->c_str(), 0777) == 0) {
      created_.push_back(*it);
    } else if (errno != EEXIST) {
      const int err = errno;
      discard();
      fail_os(*it, "cannot create the output directory", err);
    }
  }
  root_fd_ = ::open(root_.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (root_fd_ < 0) {
    const int err = errno;
    discard();
    fail_os(root_, "cannot open the output directory", err);
  }
  // What an interrupted or killed command left here first (only stale ones).
  if (created_.empty()) remove_stale_staging(root_);
  std::string templ = (root_ / (std::string(kStagingPrefix) + "XXXXXX")).string();
  if (::mkdtemp(templ.data()) == nullptr) {
    const int err = errno;
    discard();
    fail_os(root_, "cannot write into the output directory", err);
  }
  staging_ = templ;
  staging_fd_ = ::openat(root_fd_, staging_.filename().c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (staging_fd_ < 0) {
    const int err = errno;
    discard();
    fail_os(staging_, "cannot open the staging directory", err);
  }
  // Owned while the lock is held (until the descriptor closes, also at a
  // kill); the marker says so once the lock is taken. Where the file system
  // has no locks there is no marker, and no other run can take the lock to
  // find the directory stale: it stays (remove_stale_staging).
  if (lock_file(staging_fd_, LOCK_EX)) {
    const int marker = ::openat(staging_fd_, kOwnerMarker, O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0600);
    if (marker >= 0) {
      const std::string pid = std::to_string(::getpid()) + "\n";
      (void)!::write(marker, pid.data(), pid.size());
      ::close(marker);
    }
  }
}

AtomicOutput::~AtomicOutput() {
  if (!committed_) discard();
  for (const auto& [dir, fd] : staging_dirs_) ::close(fd);
  if (staging_fd_ >= 0) ::close(staging_fd_);
  if (root_fd_ >= 0) ::close(root_fd_);
}

void AtomicOutput::discard() noexcept {
  std::error_code ec;
  if (!staging_.empty()) fs::remove_all(staging_, ec);
  if (!committed_) {
    for (auto it = created_.rbegin(); it != created_.rend(); ++it) ::rmdir(it->c_str());  // only when empty
  }
}

void AtomicOutput::claim(const fs::path& relative) {
  checked_relative(relative);
  const fs::path target = root_ / relative;
  if (target.native().size() >= PATH_MAX) fail(target, "path longer than " + std::to_string(PATH_MAX - 1) + " bytes");
  const std::string key = ascii_lower(relative.generic_string());
  const auto [it, fresh] = folded_.emplace(key, relative);
  if (!fresh) {
    if (it->second.native() == relative.native()) fail(target, "output written twice");
    fail(target, "outputs '" + shown(it->second) + "' and '" + shown(relative) +
                     "' differ only in case (one file on a case-insensitive file system)");
  }
  files_.push_back(relative);
}

void AtomicOutput::unclaim(const fs::path& relative) noexcept {
  std::lock_guard lock(mutex_);
  folded_.erase(ascii_lower(relative.generic_string()));
  std::erase_if(files_, [&](const fs::path& f) { return f.native() == relative.native(); });
}

int AtomicOutput::staging_subdir_fd(const fs::path& relative_dir) {
  if (relative_dir.empty()) return staging_fd_;
  const std::string key = relative_dir.generic_string();
  if (const auto it = staging_dirs_.find(key); it != staging_dirs_.end()) return it->second;
  const int parent = staging_subdir_fd(relative_dir.parent_path());
  const int fd = open_directory_at(parent, relative_dir.filename().string(), true, 0700, root_ / relative_dir);
  staging_dirs_.emplace(key, fd);
  return fd;
}

fs::path AtomicOutput::staging_dir(const fs::path& relative_dir) {
  if (!relative_dir.empty()) checked_relative(relative_dir);
  std::lock_guard lock(mutex_);
  staging_subdir_fd(relative_dir);
  return relative_dir.empty() ? staging_ : staging_ / relative_dir;
}

int AtomicOutput::claim_in_staging(const fs::path& relative) {
  std::lock_guard lock(mutex_);
  claim(relative);
  try {
    return staging_subdir_fd(relative.parent_path());
  } catch (...) {
    folded_.erase(ascii_lower(relative.generic_string()));
    files_.pop_back();
    throw;
  }
}

void AtomicOutput::write(const fs::path& relative, std::string_view content) {
  const int dir = claim_in_staging(relative);
  const fs::path target = root_ / relative;
  try {
    ScopedFd fd(::openat(dir, relative.filename().c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666));
    if (fd.get() < 0) fail_os(target, "cannot create", errno);
    write_all(fd.get(), content, target);
    if (::fdatasync(fd.get()) != 0) fail_os(target, "cannot write", errno);
  } catch (...) {
    unclaim(relative);
    throw;
  }
}

void AtomicOutput::adopt(const fs::path& relative) {
  const int dir = claim_in_staging(relative);
  const fs::path target = root_ / relative;
  try {
    ScopedFd fd(::openat(dir, relative.filename().c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC));
    if (fd.get() < 0) fail_os(target, "was not produced", errno);
    struct stat st {};
    if (::fstat(fd.get(), &st) != 0) fail_os(target, "cannot read", errno);
    if (!S_ISREG(st.st_mode)) fail(target, "was not produced as a regular file");
    if (::fdatasync(fd.get()) != 0) fail_os(target, "cannot write", errno);
  } catch (...) {
    unclaim(relative);
    throw;
  }
}

bool AtomicOutput::has(const fs::path& relative) const {
  std::lock_guard lock(mutex_);
  const auto it = folded_.find(ascii_lower(relative.generic_string()));
  return it != folded_.end() && it->second.native() == relative.native();
}

std::vector<fs::path> AtomicOutput::commit() {
  if (committed_) throw std::logic_error("AtomicOutput::commit called twice");
  std::lock_guard lock(mutex_);
  // Phase 1: open (create) every target directory without following links and
  // check every target; nothing is moved yet.
  std::map<std::string, int> target_dirs;         // relative directory -> fd (owned, except "")
  std::vector<std::pair<int, std::string>> made;  // directories created here: (parent fd, name)
  struct CloseAll {
    std::map<std::string, int>& dirs;
    ~CloseAll() {
      for (const auto& [key, fd] : dirs) {
        if (!key.empty()) ::close(fd);
      }
    }
  } close_all{target_dirs};
  target_dirs[""] = root_fd_;
  auto target_dir = [&](const fs::path& relative_dir, auto&& self) -> int {
    const std::string key = relative_dir.generic_string();
    if (const auto it = target_dirs.find(key); it != target_dirs.end()) return it->second;
    const int parent = self(relative_dir.parent_path(), self);
    bool was_made = false;
    const int fd =
        open_directory_at(parent, relative_dir.filename().string(), true, 0777, root_ / relative_dir, &was_made);
    if (was_made) made.emplace_back(parent, relative_dir.filename().string());
    target_dirs.emplace(key, fd);
    return fd;
  };
  struct Move {
    int from = -1, to = -1;
    std::string name;
    bool replaces = false;
  };
  std::vector<Move> moves;
  auto remove_made = [&] {
    for (auto it = made.rbegin(); it != made.rend(); ++it) ::unlinkat(it->first, it->second.c_str(), AT_REMOVEDIR);
  };
  try {
    for (const fs::path& rel : files_) {
      Move m;
      m.from = staging_subdir_fd(rel.parent_path());
      m.to = target_dir(rel.parent_path(), target_dir);
      m.name = rel.filename().string();
      struct stat st {};
      if (::fstatat(m.to, m.name.c_str(), &st, AT_SYMLINK_NOFOLLOW) == 0) {
        if (S_ISDIR(st.st_mode)) fail(root_ / rel, "cannot replace it: is a directory");
        m.replaces = true;  // a file or a symbolic link: replaced itself, never followed
      } else if (errno != ENOENT) {
        fail_os(root_ / rel, "cannot replace it", errno);
      }
      moves.push_back(std::move(m));
    }
  } catch (...) {
    remove_made();
    throw;
  }
  // The replaced files are kept in the staging directory until the end.
  ScopedFd backup_fd;
  for (const Move& m : moves) {
    if (!m.replaces) continue;
    if (::mkdirat(staging_fd_, ".previous", 0700) != 0) {
      const int err = errno;
      remove_made();
      fail_os(staging_, "cannot prepare the replacement", err);
    }
    backup_fd.reset(::openat(staging_fd_, ".previous", O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC));
    if (backup_fd.get() < 0) {
      const int err = errno;
      remove_made();
      fail_os(staging_, "cannot prepare the replacement", err);
    }
    break;
  }
  const int backup = backup_fd.get();

  // Phase 2: the renames; on failure everything moved so far is put back.
  for (std::size_t k = 0; k < moves.size(); ++k) {
    const Move& m = moves[k];
    const std::string saved = std::to_string(k);
    int err = 0;
    bool old_saved = false;
    if (m.replaces && ::renameat(m.to, m.name.c_str(), backup, saved.c_str()) != 0) {
      err = errno;
    } else {
      old_saved = m.replaces;
      if (::renameat(m.from, m.name.c_str(), m.to, m.name.c_str()) != 0) err = errno;
    }
    if (err == 0) continue;
    if (old_saved) ::renameat(backup, saved.c_str(), m.to, m.name.c_str());
    for (std::size_t j = k; j-- > 0;) {
      const Move& b = moves[j];
      ::renameat(b.to, b.name.c_str(), b.from, b.name.c_str());
      if (b.replaces) ::renameat(backup, std::to_string(j).c_str(), b.to, b.name.c_str());
    }
    remove_made();
    fail_os(root_ / files_[k], "cannot move into place", err);
  }
  // Phase 3: the directory entries to disk, the staging directory away.
  for (const auto& [key, fd] : target_dirs) ::fsync(fd);
  committed_ = true;
  discard();
  std::vector<fs::path> out;
  out.reserve(files_.size());
  for (const fs::path& rel : files_) out.push_back(root_ / rel);
  return out;
}

}  // namespace hamr
