#pragma once
/// @file browser.hpp
/// A page of hamr's HTML reports loaded in a real browser: Debian's headless
/// Chromium (package chromium-headless-shell, binary chromium-headless-shell;
/// or chromium --headless), started by argument vector (hamr::run_process,
/// no shell) with a timeout, a fresh profile directory and, as root,
/// --no-sandbox. One load gives the DOM as the browser built it
/// (--dump-dom), every console message (--enable-logging=stderr: the
/// browser logs each one as a line with "CONSOLE"; a Content-Security-Policy
/// violation, a blocked load or a script error is one) and a screenshot.
/// Header-only; links hamr::core (process.hpp).

#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hamr/core/process.hpp"

namespace hamr::test {

/// The headless browser on PATH, or nullopt: chromium-headless-shell, else
/// chromium (which then gets --headless).
inline std::optional<std::filesystem::path> find_browser() {
  if (auto p = find_program("chromium-headless-shell")) return p;
  return find_program("chromium");
}

struct LoadedPage {
  bool ok = false;                   ///< the browser exited with status 0
  std::string reason;                ///< ProcessResult::reason() otherwise
  std::string dom;                   ///< the serialised DOM
  std::vector<std::string> console;  ///< the console messages (whole log lines)
  std::string screenshot;            ///< the PNG bytes (empty when none was written)
};

/// Loads `page` (an absolute path) at a window of width x height into
/// scratch (its profile and screenshot.png).
inline LoadedPage load_page(const std::filesystem::path& browser, const std::filesystem::path& page,
                            const std::filesystem::path& scratch, int width = 1280, int height = 2000) {
  namespace fs = std::filesystem;
  const fs::path shot = scratch / "screenshot.png";
  std::error_code ec;
  fs::remove(shot, ec);
  ProcessSpec spec;
  spec.argv = {browser.string()};
  if (browser.filename() == "chromium") spec.argv.push_back("--headless");
  if (::geteuid() == 0) spec.argv.push_back("--no-sandbox");  // Chromium refuses to run as root with its sandbox
  for (const std::string& a :
       {std::string("--disable-gpu"), std::string("--no-first-run"), std::string("--enable-logging=stderr"),
        std::string("--v=0"), "--user-data-dir=" + (scratch / "profile").string(), "--screenshot=" + shot.string(),
        "--window-size=" + std::to_string(width) + "," + std::to_string(height), std::string("--dump-dom"),
        "file://" + page.string()}) {
    spec.argv.push_back(a);
  }
  spec.cwd = scratch;
  spec.capture_output = true;
  spec.timeout = std::chrono::seconds(120);
  const ProcessResult r = run_process(spec);
  LoadedPage out;
  out.ok = r.ok();
  out.reason = r.reason();
  out.dom = r.out;
  std::istringstream err(r.err);
  for (std::string line; std::getline(err, line);) {
    if (line.find("CONSOLE") != std::string::npos) out.console.push_back(line);
  }
  std::ifstream in(shot, std::ios::binary);
  out.screenshot.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return out;
}

/// The values of every href, then every src attribute of the serialised DOM,
/// each in document order (the browser writes attributes double-quoted, '&' as &amp;). A plain
/// scan: std::regex recurses per character and overflows the stack on a
/// data: URI of megabytes.
/// How many times `what` occurs in `text` (overlapping occurrences counted).
inline std::size_t occurrences(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

inline std::vector<std::string> link_targets(const std::string& dom) {
  std::vector<std::string> out;
  for (const std::string name : {" href=\"", " src=\""}) {
    for (std::size_t at = dom.find(name); at != std::string::npos; at = dom.find(name, at + 1)) {
      const std::size_t begin = at + name.size(), end = dom.find('"', begin);
      if (end == std::string::npos) break;
      std::string v;
      for (std::size_t i = begin; i < end; ++i) {
        v += dom[i];
        if (dom.compare(i, 5, "&amp;") == 0) i += 4;
      }
      out.push_back(std::move(v));
    }
  }
  return out;
}

/// A relative URL's path with its %XX escapes decoded.
inline std::string url_decoded(const std::string& url) {
  std::string out;
  for (std::size_t i = 0; i < url.size(); ++i) {
    if (url[i] == '%' && i + 2 < url.size()) {
      out += static_cast<char>(std::stoi(url.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      out += url[i];
    }
  }
  return out;
}

/// Width and height from a PNG's IHDR chunk (nullopt when `png` is not a PNG).
inline std::optional<std::pair<std::uint32_t, std::uint32_t>> png_size(const std::string& png) {
  if (png.size() < 24 || png.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0 || png.compare(12, 4, "IHDR") != 0) {
    return std::nullopt;
  }
  const auto be32 = [&](std::size_t at) {
    std::uint32_t v = 0;
    for (int k = 0; k < 4; ++k) v = v << 8 | static_cast<unsigned char>(png[at + static_cast<std::size_t>(k)]);
    return v;
  };
  return std::make_pair(be32(16), be32(20));
}

/// Loads `index` (an absolute path) in `browser` and checks what every
/// report page must satisfy: the browser ends well, no console message (the
/// page has no script: any message is a blocked load, a policy violation or
/// an error), every link target is a data: image (checked to be base64 SVG)
/// or a relative path without ".." of a file that exists beside the page, and
/// the screenshot is a PNG of the window's size, larger than four times a
/// blank page's (one with nothing drawn compresses to a few kB). Returns the
/// page as loaded; `files` gets the linked files (relative, decoded).
inline LoadedPage expect_page_loads(const std::filesystem::path& browser, const std::filesystem::path& index,
                                    const std::filesystem::path& scratch, std::vector<std::string>* files = nullptr) {
  namespace fs = std::filesystem;
  const LoadedPage page = load_page(browser, index, scratch);
  EXPECT_TRUE(page.ok) << page.reason;
  EXPECT_TRUE(page.console.empty()) << page.console.front();
  EXPECT_NE(page.dom.find("</html>"), std::string::npos) << "no document";
  for (const std::string& target : link_targets(page.dom)) {
    const std::string data = "data:image/svg+xml;base64,";
    if (target.rfind(data, 0) == 0) {
      EXPECT_GT(target.size(), data.size() + 100) << "an empty figure";
      EXPECT_EQ(
          target.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/=", data.size()),
          std::string::npos);
      continue;
    }
    EXPECT_EQ(target.find(':'), std::string::npos) << "not a relative link: " << target;
    EXPECT_EQ(target.find(".."), std::string::npos) << target;
    EXPECT_FALSE(target.empty());
    EXPECT_FALSE(!target.empty() && target[0] == '/') << target;
    const std::string file = url_decoded(target);
    EXPECT_TRUE(fs::is_regular_file(index.parent_path() / file)) << "link to a missing file: " << target;
    if (files) files->push_back(file);
  }
  const auto size = png_size(page.screenshot);
  EXPECT_TRUE(size) << "no screenshot";
  if (size) {
    EXPECT_EQ(*size, std::make_pair(std::uint32_t{1280}, std::uint32_t{2000}));
  }
  const fs::path blank_dir = scratch / "blank";
  fs::create_directories(blank_dir);
  {
    std::ofstream blank(blank_dir / "blank.html");
    blank << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>blank</title></head><body></body></html>\n";
  }
  const LoadedPage blank = load_page(browser, blank_dir / "blank.html", blank_dir);
  EXPECT_TRUE(png_size(blank.screenshot)) << blank.reason;
  EXPECT_GT(page.screenshot.size(), 4 * blank.screenshot.size()) << "the screenshot shows next to nothing";
  return page;
}

}  // namespace hamr::test
