#pragma once
/// @file test_files.hpp
/// Files and processes for the tests: a self-removing temporary directory,
/// whole-file reads and writes, and running a shell command with its output
/// captured. Header-only (target hamr_test_files).

#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace hamr::test {

namespace fs = std::filesystem;

/// A fresh, empty, uniquely named directory under the system temp directory
/// (mkdtemp), removed with its contents by the destructor.
class TempDir {
 public:
  explicit TempDir(const std::string& tag = "test") {
    std::string templ = (fs::temp_directory_path() / ("hamr-" + tag + "-XXXXXX")).string();
    if (::mkdtemp(templ.data()) == nullptr) throw std::runtime_error("mkdtemp failed for " + templ);
    path_ = templ;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const fs::path& path() const { return path_; }
  fs::path operator/(const std::string& s) const { return path_ / s; }

 private:
  fs::path path_;
};

inline std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline void write_text(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << text;
}

/// File names (not paths) of the entries of dir, sorted.
inline std::vector<std::string> listing(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

/// s in single quotes for /bin/sh.
inline std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char ch : s) out += (ch == '\'') ? std::string("'\\''") : std::string(1, ch);
  return out + "'";
}

struct CommandResult {
  int status = -1;  ///< exit status, -1 when the process did not exit normally
  std::string out, err;
};

/// Runs a shell command with stdin from /dev/null and stdout, stderr captured
/// into files in `scratch`.
inline CommandResult run_shell(const std::string& command, const fs::path& scratch) {
  const fs::path out = scratch / "stdout.txt", err = scratch / "stderr.txt";
  const std::string cmd =
      "{ " + command + "; } >" + shell_quote(out.string()) + " 2>" + shell_quote(err.string()) + " </dev/null";
  const int raw = std::system(cmd.c_str());
  CommandResult r;
  r.status = (raw != -1 && WIFEXITED(raw)) ? WEXITSTATUS(raw) : -1;
  r.out = read_text(out);
  r.err = read_text(err);
  return r;
}

/// Number of line ends in s.
inline int count_lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

/// A directory dir/bin holding a program `name` that reads its standard
/// input, prints `message` on stderr and exits with `status`; returns the
/// command prefix "env PATH=dir/bin:$PATH " that puts it first on PATH.
inline std::string fake_program(const fs::path& dir, const std::string& name, const std::string& message, int status) {
  const fs::path bin = dir / "bin";
  fs::create_directories(bin);
  write_text(bin / name,
             "#!/bin/sh\ncat >/dev/null\necho " + shell_quote(message) + " >&2\nexit " + std::to_string(status) + "\n");
  fs::permissions(bin / name, fs::perms::owner_all);
  return "env PATH=" + shell_quote(bin.string()) + ":\"$PATH\" ";
}

/// Runs `args`, each shell-quoted, as run_shell does.
inline CommandResult run_command(const std::vector<std::string>& args, const fs::path& scratch) {
  std::string cmd;
  for (const auto& a : args) cmd += shell_quote(a) + " ";
  return run_shell(cmd, scratch);
}

}  // namespace hamr::test
