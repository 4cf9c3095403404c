#pragma once
/// @file codegen_test_util.hpp
/// Helpers shared by the compiler / report / CLI tests: airframe paths, a
/// self-deleting temporary directory, file I/O, set-list checks on JSON
/// reports and running a shell command with its stdout/stderr captured.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace hamr::test {

namespace fs = std::filesystem;

inline std::string airframe_path(const std::string& name) {
  return std::string(HAMR_SOURCE_DIR) + "/airframes/" + name + ".urdf";
}

/// Every airframes/*.urdf, sorted by file name.
inline std::vector<fs::path> all_airframe_files() {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(fs::path(HAMR_SOURCE_DIR) / "airframes")) {
    if (e.path().extension() == ".urdf") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

/// A fresh empty directory under the system temp dir, removed with its contents on destruction.
class TempDir {
 public:
  TempDir() {
    std::string templ = (fs::temp_directory_path() / "hamr-codegen-test-XXXXXX").string();
    if (::mkdtemp(templ.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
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

/// File names (not paths) of the regular files and directories in dir, sorted.
inline std::vector<std::string> listing(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

inline std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char ch : s) out += (ch == '\'') ? std::string("'\\''") : std::string(1, ch);
  return out + "'";
}

struct CommandResult {
  int status = -1;  ///< exit status, -1 when the process did not exit normally
  std::string out, err;
};

/// Runs `args` (each shell-quoted) with stdout and stderr captured into files in `scratch`.
inline CommandResult run_command(const std::vector<std::string>& args, const fs::path& scratch) {
  std::string cmd;
  for (const auto& a : args) cmd += shell_quote(a) + " ";
  const fs::path out = scratch / "stdout.txt", err = scratch / "stderr.txt";
  cmd.append(">").append(shell_quote(out.string()));
  cmd.append(" 2>").append(shell_quote(err.string()));
  cmd.append(" </dev/null");
  const int raw = std::system(cmd.c_str());
  CommandResult r;
  r.status = (raw != -1 && WIFEXITED(raw)) ? WEXITSTATUS(raw) : -1;
  r.out = read_text(out);
  r.err = read_text(err);
  return r;
}

/// A JSON rotor set: ascending rotor numbers, each in 1..n, no repeats.
inline void expect_valid_set(const nlohmann::json& set, int n, const std::string& where) {
  ASSERT_TRUE(set.is_array()) << where;
  int prev = 0;
  for (const auto& v : set) {
    ASSERT_TRUE(v.is_number_integer()) << where;
    const int r = v.get<int>();
    EXPECT_GT(r, prev) << where << ": set not strictly ascending: " << set.dump();
    EXPECT_GE(r, 1) << where;
    EXPECT_LE(r, n) << where;
    prev = r;
  }
}

/// A JSON list of rotor sets: each set valid, the list strictly lexicographic
/// (sorted, no duplicates) by the ascending 1-based rotor lists.
inline void expect_lexicographic_set_list(const nlohmann::json& list, int n, const std::string& where) {
  ASSERT_TRUE(list.is_array()) << where;
  std::vector<std::vector<int>> sets;
  for (const auto& s : list) {
    expect_valid_set(s, n, where);
    sets.push_back(s.get<std::vector<int>>());
  }
  for (std::size_t k = 1; k < sets.size(); ++k) {
    EXPECT_TRUE(sets[k - 1] < sets[k]) << where << ": not lexicographic at entry " << k << ": " << list.dump();
  }
}

/// A set of 1-based rotor numbers as a bit mask (bit i = rotor number i + 1).
inline std::uint32_t mask_of(const std::vector<int>& numbers) {
  std::uint32_t m = 0;
  for (int r : numbers) m |= std::uint32_t{1} << (r - 1);
  return m;
}

/// The minimal transversals (minimal hitting sets) of `sets` over n rotors, by
/// brute force over all 2^n subsets: the defining property of the minimal cut
/// sets of a structure given by its minimal path sets, written independently
/// of the library's enumeration. Result lexicographic by rotor lists.
inline std::vector<std::vector<int>> brute_force_minimal_transversals(const std::vector<std::vector<int>>& sets,
                                                                      int n) {
  std::vector<std::uint32_t> masks;
  for (const auto& s : sets) masks.push_back(mask_of(s));
  auto hits_all = [&](std::uint32_t c) {
    for (std::uint32_t m : masks) {
      if ((c & m) == 0) return false;
    }
    return true;
  };
  std::vector<std::vector<int>> out;
  for (std::uint32_t c = 0; c < (std::uint32_t{1} << n); ++c) {
    if (!hits_all(c)) continue;
    bool minimal = true;
    for (int i = 0; i < n && minimal; ++i) {
      if (((c >> i) & 1u) && hits_all(c & ~(std::uint32_t{1} << i))) minimal = false;
    }
    if (!minimal) continue;
    std::vector<int> numbers;
    for (int i = 0; i < n; ++i) {
      if ((c >> i) & 1u) numbers.push_back(i + 1);
    }
    out.push_back(numbers);
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace hamr::test
