#pragma once
/// @file process.hpp
/// Running an external program (gnuplot, Graphviz dot) without a shell: the
/// program and its arguments are an argument vector handed to posix_spawn, so
/// no text is ever interpreted by /bin/sh (no quoting, no `$(...)`, no globs).
///
/// The child gets: the working directory `cwd` (posix_spawn's chdir action),
/// standard input from `input` (or /dev/null), standard output captured or
/// sent to /dev/null, standard error captured (the first 64 KiB kept), every
/// signal at its default disposition and an empty signal mask, and no other
/// descriptor of this process (every pipe is O_CLOEXEC, so programs started
/// at the same time from several threads do not inherit each other's pipes).
/// A program still running at `timeout` is killed (SIGKILL) and reported as
/// timed out. Safe to call from several threads at once.

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hamr {

struct ProcessSpec {
  std::vector<std::string> argv{};       ///< argv[0]: the program, an absolute path or a name looked up on PATH
  std::filesystem::path cwd{};           ///< working directory of the child; empty: this process's
  std::string input{};                   ///< written to the child's standard input, which is then closed
  bool capture_output = false;           ///< keep standard output in ProcessResult::out (else /dev/null)
  std::chrono::milliseconds timeout{0};  ///< 0: none
};

struct ProcessResult {
  int exit_status = -1;  ///< the exit status when the program exited, else -1
  int signal = 0;        ///< the signal that ended it, else 0
  bool timed_out = false;
  std::string out;       ///< standard output (capture_output)
  std::string err;       ///< standard error, at most the first 64 KiB
  double seconds = 0.0;  ///< wall time from start to exit
  bool ok() const { return exit_status == 0; }
  /// One printable line: "exit status 1: <last line of stderr>", "killed by
  /// signal 11 (Segmentation fault)", "timed out after 60 s (killed)".
  std::string reason() const;
};

/// The executable file `name` on PATH (no shell: POSIX `command -v` for a
/// program name), or nullopt. A name with a '/' is checked as given.
std::optional<std::filesystem::path> find_program(std::string_view name);

/// Runs the program. Throws std::runtime_error with the OS reason when it
/// cannot be started (program not found, not executable, cwd missing, ...).
ProcessResult run_process(const ProcessSpec& spec);

}  // namespace hamr
