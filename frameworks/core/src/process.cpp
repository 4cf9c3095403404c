#include "hamr/core/process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <system_error>
#include <thread>

#include "hamr/core/escape.hpp"

extern char** environ;  // NOLINT: POSIX

namespace hamr {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr std::size_t kMaxStderr = 64 * 1024;

std::string os_message(int err) { return std::generic_category().message(err); }

/// A pipe whose ends close with it.
struct Pipe {
  int read = -1, write = -1;
  Pipe() {
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error("cannot create a pipe: " + os_message(errno));
    read = fds[0];
    write = fds[1];
  }
  ~Pipe() {
    close_read();
    close_write();
  }
  Pipe(const Pipe&) = delete;
  Pipe& operator=(const Pipe&) = delete;
  void close_read() {
    if (read >= 0) ::close(read);
    read = -1;
  }
  void close_write() {
    if (write >= 0) ::close(write);
    write = -1;
  }
};

bool executable_file(const fs::path& p) {
  struct stat st {};
  return ::stat(p.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(p.c_str(), X_OK) == 0;
}

/// posix_spawn's attribute and file-action objects, destroyed with it.
struct SpawnSetup {
  posix_spawn_file_actions_t actions;
  posix_spawnattr_t attr;
  SpawnSetup() {
    posix_spawn_file_actions_init(&actions);
    posix_spawnattr_init(&attr);
  }
  ~SpawnSetup() {
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attr);
  }
  SpawnSetup(const SpawnSetup&) = delete;
  SpawnSetup& operator=(const SpawnSetup&) = delete;
};

void check_spawn_call(int rc, const char* what) {
  if (rc != 0) throw std::runtime_error(std::string("cannot prepare a process (") + what + "): " + os_message(rc));
}

/// SIGPIPE blocked in this thread while writing to the child's standard input
/// (a child that exits without reading gives EPIPE, not a dead hamr); a
/// SIGPIPE raised meanwhile is consumed before the mask is restored.
class SigpipeBlocked {
 public:
  SigpipeBlocked() {
    sigemptyset(&pipe_);
    sigaddset(&pipe_, SIGPIPE);
    pthread_sigmask(SIG_BLOCK, &pipe_, &old_);
  }
  ~SigpipeBlocked() {
    sigset_t pending;
    sigpending(&pending);
    if (sigismember(&pending, SIGPIPE) == 1 && sigismember(&old_, SIGPIPE) == 0) {
      const timespec zero{0, 0};
      sigtimedwait(&pipe_, nullptr, &zero);
    }
    pthread_sigmask(SIG_SETMASK, &old_, nullptr);
  }
  SigpipeBlocked(const SigpipeBlocked&) = delete;
  SigpipeBlocked& operator=(const SigpipeBlocked&) = delete;

 private:
  sigset_t pipe_{}, old_{};
};

}  // namespace

std::string ProcessResult::reason() const {
  if (timed_out) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "timed out after %.0f s (killed)", seconds);
    return buf;
  }
  if (signal != 0) {
    const char* name = ::strsignal(signal);
    return "killed by signal " + std::to_string(signal) + (name ? std::string(" (") + name + ")" : std::string());
  }
  std::string out = "exit status " + std::to_string(exit_status);
  // The last non-empty line of standard error: where gnuplot and dot say why.
  std::size_t end = err.size();
  while (end > 0) {
    while (end > 0 && (err[end - 1] == '\n' || err[end - 1] == '\r' || err[end - 1] == ' ')) --end;
    if (end == 0) break;
    const std::size_t begin = err.rfind('\n', end - 1);
    const std::size_t from = begin == std::string::npos ? 0 : begin + 1;
    std::string line = err.substr(from, std::min<std::size_t>(end - from, 300));
    out += ": " + printable(line);
    break;
  }
  return out;
}

std::optional<fs::path> find_program(std::string_view name) {
  if (name.empty()) return std::nullopt;
  if (name.find('/') != std::string_view::npos) {
    const fs::path p(name);
    return executable_file(p) ? std::optional<fs::path>(p) : std::nullopt;
  }
  const char* env = std::getenv("PATH");
  const std::string path = env ? env : "/usr/local/bin:/usr/bin:/bin";
  std::size_t start = 0;
  while (start <= path.size()) {
    const std::size_t colon = std::min(path.find(':', start), path.size());
    const std::string dir = path.substr(start, colon - start);
    start = colon + 1;
    if (dir.empty()) continue;  // an empty entry would mean the working directory: never searched
    const fs::path candidate = fs::path(dir) / std::string(name);
    if (executable_file(candidate)) return candidate;
  }
  return std::nullopt;
}

ProcessResult run_process(const ProcessSpec& spec) {
  if (spec.argv.empty()) throw std::invalid_argument("run_process: empty argument vector");
  const std::optional<fs::path> program = find_program(spec.argv.front());
  if (!program) throw std::runtime_error(printable(spec.argv.front()) + ": program not found on PATH");

  Pipe err_pipe;
  std::optional<Pipe> in_pipe, out_pipe;
  if (!spec.input.empty()) in_pipe.emplace();
  if (spec.capture_output) out_pipe.emplace();

  SpawnSetup setup;
  if (in_pipe) {
    check_spawn_call(posix_spawn_file_actions_adddup2(&setup.actions, in_pipe->read, 0), "stdin");
  } else {
    check_spawn_call(posix_spawn_file_actions_addopen(&setup.actions, 0, "/dev/null", O_RDONLY, 0), "stdin");
  }
  if (out_pipe) {
    check_spawn_call(posix_spawn_file_actions_adddup2(&setup.actions, out_pipe->write, 1), "stdout");
  } else {
    check_spawn_call(posix_spawn_file_actions_addopen(&setup.actions, 1, "/dev/null", O_WRONLY, 0), "stdout");
  }
  check_spawn_call(posix_spawn_file_actions_adddup2(&setup.actions, err_pipe.write, 2), "stderr");
  if (!spec.cwd.empty()) {
    check_spawn_call(posix_spawn_file_actions_addchdir_np(&setup.actions, spec.cwd.c_str()), "cwd");
  }
  sigset_t none, defaults;
  sigemptyset(&none);
  sigemptyset(&defaults);
  for (int s : {SIGPIPE, SIGINT, SIGQUIT, SIGTERM, SIGHUP, SIGCHLD, SIGALRM, SIGUSR1, SIGUSR2}) sigaddset(&defaults, s);
  check_spawn_call(posix_spawnattr_setsigmask(&setup.attr, &none), "signal mask");
  check_spawn_call(posix_spawnattr_setsigdefault(&setup.attr, &defaults), "signals");
  check_spawn_call(posix_spawnattr_setflags(&setup.attr, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF), "flags");

  std::vector<char*> argv;
  argv.reserve(spec.argv.size() + 1);
  for (const std::string& a : spec.argv) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);

  const auto started = Clock::now();
  pid_t pid = -1;
  const int rc = ::posix_spawn(&pid, program->c_str(), &setup.actions, &setup.attr, argv.data(), environ);
  if (rc != 0) {
    std::string where = printable(program->string());
    if (!spec.cwd.empty()) where += " (in " + printable(spec.cwd.string()) + ")";
    throw std::runtime_error(where + ": cannot start: " + os_message(rc));
  }
  // The child's ends belong to the child now.
  err_pipe.close_write();
  if (in_pipe) in_pipe->close_read();
  if (out_pipe) out_pipe->close_write();

  ProcessResult result;
  const bool has_deadline = spec.timeout.count() > 0;
  const auto deadline = started + spec.timeout;
  bool killed = false;
  auto kill_child = [&] {
    if (!killed) ::kill(pid, SIGKILL);
    killed = true;
    result.timed_out = true;
  };
  {
    SigpipeBlocked no_sigpipe;
    for (int fd : {err_pipe.read, in_pipe ? in_pipe->write : -1, out_pipe ? out_pipe->read : -1}) {
      if (fd >= 0) ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK);
    }
    std::size_t written = 0;
    std::array<char, 65536> buf{};
    while (err_pipe.read >= 0 || (in_pipe && in_pipe->write >= 0) || (out_pipe && out_pipe->read >= 0)) {
      std::array<pollfd, 3> fds{};
      nfds_t n = 0;
      auto watch = [&](int fd, short events) {
        if (fd >= 0) fds[n++] = pollfd{fd, events, 0};
      };
      watch(err_pipe.read, POLLIN);
      watch(in_pipe ? in_pipe->write : -1, POLLOUT);
      watch(out_pipe ? out_pipe->read : -1, POLLIN);
      int wait_ms = -1;
      if (has_deadline) {
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
        if (left <= 0) {
          kill_child();
          break;
        }
        wait_ms = static_cast<int>(std::min<long long>(left, 1000));
      }
      const int ready = ::poll(fds.data(), n, wait_ms);
      if (ready < 0) {
        if (errno == EINTR) continue;
        const int err = errno;
        ::kill(pid, SIGKILL);
        ::waitpid(pid, nullptr, 0);
        throw std::runtime_error(printable(program->string()) + ": cannot watch its output: " + os_message(err));
      }
      for (nfds_t k = 0; k < n; ++k) {
        if (fds[k].revents == 0) continue;
        const int fd = fds[k].fd;
        if (in_pipe && fd == in_pipe->write) {
          const ssize_t w = ::write(fd, spec.input.data() + written, spec.input.size() - written);
          if (w > 0) written += static_cast<std::size_t>(w);
          if ((w < 0 && errno != EAGAIN && errno != EINTR) || written == spec.input.size()) in_pipe->close_write();
          continue;
        }
        const ssize_t r = ::read(fd, buf.data(), buf.size());
        if (r < 0 && (errno == EAGAIN || errno == EINTR)) continue;
        if (r <= 0) {  // end of file (or an error: nothing more to read)
          if (fd == err_pipe.read) err_pipe.close_read();
          if (out_pipe && fd == out_pipe->read) out_pipe->close_read();
          continue;
        }
        if (fd == err_pipe.read) {
          const std::size_t keep = std::min<std::size_t>(static_cast<std::size_t>(r), kMaxStderr - result.err.size());
          result.err.append(buf.data(), keep);
        } else {
          result.out.append(buf.data(), static_cast<std::size_t>(r));
        }
      }
    }
  }
  // The child may close its outputs and still run: wait, within the deadline.
  int status = 0;
  while (true) {
    const pid_t w = ::waitpid(pid, &status, (has_deadline && !killed) ? WNOHANG : 0);
    if (w == pid) break;
    if (w < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(printable(program->string()) + ": cannot wait for it: " + os_message(errno));
    }
    if (Clock::now() >= deadline) {
      kill_child();
    } else {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
  }
  if (WIFEXITED(status)) result.exit_status = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) result.signal = WTERMSIG(status);
  if (result.timed_out) result.exit_status = -1;
  result.seconds = std::chrono::duration<double>(Clock::now() - started).count();
  return result;
}

}  // namespace hamr
