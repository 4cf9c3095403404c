#pragma once
/// @file codegen_test_util.hpp
/// Helpers shared by the compiler / report / CLI tests: airframe paths, a
/// set-list checks on JSON
/// reports (files and processes: tests/support/test_files.hpp).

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

#include "test_files.hpp"  // TempDir, read_text, write_text, listing, run_command

namespace hamr::test {

namespace fs = std::filesystem;

/// The hamr command of this build.
inline const std::string kHamr = HAMR_BINARY_DIR "/bin/hamr";

/// Runs `env hamr args...` (each argument shell-quoted; `env` a command
/// prefix such as "env PATH=... "), output captured in scratch.
inline CommandResult hamr_cli(const std::vector<std::string>& args, const TempDir& scratch,
                              const std::string& env = "") {
  std::string cmd = env + shell_quote(kHamr);
  for (const auto& a : args) cmd.append(" ").append(shell_quote(a));
  return run_shell(cmd, scratch.path());
}

/// A run of hamr on bad input: exit status 2, exactly one line "hamr: error: ..."
/// on stderr (equal to `message` unless that is empty), nothing on stdout, and
/// the output directory `out` not created.
inline void expect_bad_input(const CommandResult& r, const std::string& message, const fs::path& out) {
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  EXPECT_EQ(r.err.rfind("hamr: error: ", 0), 0u) << r.err;
  if (!message.empty()) {
    EXPECT_EQ(r.err, message);
  }
  EXPECT_EQ(r.out, "");
  EXPECT_FALSE(fs::exists(out));
}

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
