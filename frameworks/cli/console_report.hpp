#pragma once
/// @file console_report.hpp
/// What the commands print about their progress and their outputs: a
/// duration for an ETA, and the list of the files a command wrote (every
/// command prints what it wrote; a directory of many files as one line).

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "hamr/core/escape.hpp"

namespace hamr::cli {

/// "42 s", "3 min 05 s", "2 h 07 min".
inline std::string duration_text(double s) {
  char buf[48];
  if (s < 90.0) {
    std::snprintf(buf, sizeof buf, "%.0f s", s);
  } else if (s < 5400.0) {
    std::snprintf(buf, sizeof buf, "%.0f min %02.0f s", std::floor(s / 60.0), std::fmod(s, 60.0));
  } else {
    std::snprintf(buf, sizeof buf, "%.0f h %02.0f min", std::floor(s / 3600.0), std::fmod(s, 3600.0) / 60.0);
  }
  return buf;
}

/// Prints "wrote FILE" for every file of `files` directly in `root` and one
/// line "wrote N files in DIR (K .ext, ...)" per directory below it, in the
/// order of first appearance.
inline void print_written(const std::vector<std::filesystem::path>& files, const std::filesystem::path& root) {
  std::vector<std::filesystem::path> dirs;
  std::map<std::filesystem::path, std::map<std::string, std::size_t>> by_extension;
  for (const auto& f : files) {
    const std::filesystem::path dir = f.parent_path();
    if (dir == root || dir.empty()) {
      std::printf("wrote %s\n", printable(f.string()).c_str());
      continue;
    }
    if (!by_extension.count(dir)) dirs.push_back(dir);
    ++by_extension[dir][f.extension().string()];
  }
  for (const auto& dir : dirs) {
    std::size_t total = 0;
    std::string kinds;
    for (const auto& [ext, n] : by_extension[dir]) {
      total += n;
      kinds += (kinds.empty() ? "" : ", ") + std::to_string(n) + " " + (ext.empty() ? "without extension" : ext);
    }
    std::printf("wrote %zu files in %s (%s)\n", total, printable(dir.string()).c_str(), kinds.c_str());
  }
}

}  // namespace hamr::cli
