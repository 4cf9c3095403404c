#include "hamr/core/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "hamr/core/error.hpp"
#include "hamr/core/escape.hpp"

namespace hamr {
namespace {

/// "a directory", "a FIFO (named pipe)", ... for a file that is not regular.
const char* kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

std::string os_reason(int err) { return std::string("(") + std::strerror(err) + ")"; }

/// Closes the descriptor on every path.
class Descriptor {
 public:
  explicit Descriptor(int fd) : fd_(fd) {}
  ~Descriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  int get() const { return fd_; }

 private:
  int fd_;
};

}  // namespace

namespace {

/// The gate of every input file: the checks of input_file.hpp, then at most
/// `keep` bytes of the content (all of it, up to the limit, when keep is
/// the limit).
std::string read_checked(const std::string& path, const FileLimit& limit, std::size_t keep) {
  // A path that no file can have: never truncated at its NUL by open(2).
  if (path.empty()) throw InputError("''", "file", "an empty path names no file");
  if (const std::size_t nul = path.find('\0'); nul != std::string::npos) {
    throw InputError(printable(path), "file",
                     "the path holds a NUL byte (at byte " + std::to_string(nul) + "), which no file name can hold");
  }
  const std::size_t max_bytes = limit.max_bytes;
  const Descriptor fd(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC));
  if (fd.get() < 0) {
    const int err = errno;
    // A socket cannot be opened (ENXIO): name its kind when stat() can.
    struct stat st {};
    if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
      throw InputError(path, "file", std::string("is ") + kind_of(st.st_mode) + ", not a regular file");
    }
    throw InputError(path, "file", "cannot be opened " + os_reason(err));
  }
  struct stat st {};
  if (::fstat(fd.get(), &st) != 0) throw InputError(path, "file", "cannot be examined " + os_reason(errno));
  if (!S_ISREG(st.st_mode)) {
    throw InputError(path, "file", std::string("is ") + kind_of(st.st_mode) + ", not a regular file");
  }
  const auto too_large = [&](const std::string& detail) {
    return InputError(path, "file",
                      "is larger than the limit of " + std::to_string(max_bytes) + " bytes for " + limit.kind + detail);
  };
  if (st.st_size > 0 && static_cast<unsigned long long>(st.st_size) > max_bytes) {
    throw too_large(" (it has " + std::to_string(static_cast<long long>(st.st_size)) + " bytes)");
  }
  // Read at most max_bytes + 1 bytes: the one more tells a longer file (one
  // that grew, or whose size fstat() does not report) from one at the limit.
  // A head (keep < max_bytes) stops after keep bytes.
  const bool head = keep < max_bytes;
  const std::size_t cap = head ? keep : max_bytes + 1;
  const std::size_t expected = st.st_size > 0 ? static_cast<std::size_t>(st.st_size) + 1 : 4096;
  std::string text(std::min(cap, expected), '\0');
  std::size_t have = 0;
  for (;;) {
    if (have == text.size()) {
      if (text.size() >= cap) break;
      text.resize(std::min(cap, 2 * text.size()));
    }
    const ssize_t got = ::read(fd.get(), text.data() + have, text.size() - have);
    if (got < 0) {
      if (errno == EINTR) continue;
      throw InputError(path, "file", "cannot be read " + os_reason(errno));
    }
    if (got == 0) break;
    have += static_cast<std::size_t>(got);
  }
  if (!head && have > max_bytes) throw too_large("");
  text.resize(have);
  return text;
}

}  // namespace

std::string read_input_file(const std::string& path, const FileLimit& limit) {
  return read_checked(path, limit, limit.max_bytes);
}

std::string read_input_head(const std::string& path, const FileLimit& limit, std::size_t bytes) {
  return read_checked(path, limit, std::min(bytes, limit.max_bytes));
}

}  // namespace hamr
