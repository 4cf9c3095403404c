// libFuzzer target: the mission reports path, names -> files and scripts.
// The input is split (FuzzedDataProvider) into the robot name and the
// scenario and case names of up to 3 x 4 synthetic runs. Expected outcome:
// run_file_names throws hamr::InputError (two names sharing a file, an empty
// or overlong name), or
//  - every file name is portable ([A-Za-z0-9_-], the fixed extensions) and
//    the names are distinct up to ASCII case;
//  - every gnuplot script has the structure of the same script with
//    placeholder names: with every string constant replaced by one token and
//    chains of concatenated constants by one, the text is the same, so no
//    name added a command, a line or a data row;
//  - table2.md has one line per run plus the fixed lines, table2.json dumps;
//  - dot_string, gnuplot_string and printable give one valid UTF-8 line, and
//    a name the one name rule accepts (hamr::valid_name) is one already.
// Anything else (another exception, a crash, a sanitizer report) is a bug.

#include <fuzzer/FuzzedDataProvider.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "fuzz_support.hpp"
#include "hamr/core/escape.hpp"
#include "hamr/core/names.hpp"
#include "hamr/mission/reports.hpp"

namespace {

using hamr::mission::RunResult;

[[noreturn]] void fail(const char* what, const std::string& detail) {
  std::fprintf(stderr, "fuzz_reports: %s: %s\n", what, hamr::printable(detail).c_str());
  std::abort();
}

/// A run with three samples of an 8-rotor airframe; `faulty` adds a detection.
RunResult synthetic_run(const std::string& scenario, const std::string& case_name, bool faulty) {
  RunResult r;
  r.scenario = scenario;
  r.case_name = case_name;
  for (int k = 0; k < 3; ++k) {
    hamr::mission::Sample s;
    s.t = 0.25 * k;
    s.u = Eigen::VectorXd::Constant(8, 3.0 + k);
    s.R = Eigen::VectorXd::Constant(8, 0.9 - 0.1 * k);
    s.R_S = 0.8;
    r.samples.push_back(s);
  }
  r.t_m.assign(8, std::nullopt);
  r.final_time = 0.5;
  if (faulty) r.detection_time = 0.25;
  return r;
}

/// The script with every string constant ('...' or "...") replaced by S,
/// chains S.S.S by one S, and comment lines left out.
std::string structure(const std::string& script) {
  std::string out;
  bool line_start = true, in_comment = false;
  for (std::size_t i = 0; i < script.size(); ++i) {
    const char c = script[i];
    if (line_start && c == '#') in_comment = true;
    line_start = c == '\n';
    if (in_comment) {
      if (c == '\n') in_comment = false;
      continue;
    }
    if (c == '\'' || c == '"') {
      const std::size_t end = script.find(c, i + 1);
      if (end == std::string::npos) fail("unterminated string constant", script.substr(i, 80));
      const std::string inner = script.substr(i + 1, end - i - 1);
      if (inner.find('\n') != std::string::npos) fail("line break in a string constant", inner);
      if (c == '"' && (inner.find('`') != std::string::npos || inner.find('\\') != std::string::npos)) {
        fail("backquote or backslash in a double-quoted constant", inner);
      }
      if (out.size() >= 2 && out.compare(out.size() - 2, 2, "S.") == 0) {
        out.pop_back();  // S.S -> S
      } else {
        out += 'S';
      }
      i = end;
      continue;
    }
    out += c;
  }
  return out;
}

/// A mission model the reports read (the configuration's file and keys, the
/// airframe's name), assembled directly: the runs are synthetic, nothing flies.
struct Fixture {
  hamr::mission::MissionModel model{
      {}, {}, hamr::sim::Trajectory{}, hamr::control::CascadeController(1.0, 9.81, {0.1, 0.1, 0.2}), {}};
  Fixture() { model.config.file = "fuzz.yaml"; }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static Fixture fixture;
  FuzzedDataProvider in(data, size);
  const std::string robot = in.ConsumeRandomLengthString(80);
  std::vector<std::pair<std::string, std::string>> names;
  std::vector<bool> faulty;
  const int scenarios = in.ConsumeIntegralInRange(1, 3);
  for (int s = 0; s < scenarios; ++s) {
    const std::string scenario = in.ConsumeRandomLengthString(80);
    const int cases = in.ConsumeIntegralInRange(1, 4);
    const bool with_fault = in.ConsumeBool();
    for (int c = 0; c < cases; ++c) {
      names.emplace_back(scenario, in.ConsumeRandomLengthString(80));
      faulty.push_back(with_fault);
    }
  }

  const std::array<const std::string*, 3> texts{&robot, &names.front().first, &names.front().second};
  for (const std::string* text : texts) {
    for (const std::string& line : {hamr::printable(*text), hamr::gnuplot_string(*text), hamr::dot_string(*text)}) {
      if (hamr::valid_utf8(line) != line) fail("escaped text is not valid UTF-8", line);
      for (char c : line) {
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7F) fail("control character in escaped text", line);
      }
    }
    if (structure(hamr::gnuplot_string(*text)) != "S") fail("gnuplot_string is not one string expression", *text);
    // A name the one name rule accepts is already one printable line.
    if (hamr::valid_name(*text) && hamr::one_line(*text) != *text) fail("a valid name is changed by one_line", *text);
  }

  std::vector<std::string> files;
  hamr::fuzz::expect_success_or_input_error("fuzz_reports",
                                            [&] { files = hamr::mission::run_file_names(names, "fuzz.yaml"); });
  if (files.empty()) return 0;  // refused: the documented outcome

  static const std::regex portable_csv("runs/[A-Za-z0-9_][A-Za-z0-9_-]*_[A-Za-z0-9_][A-Za-z0-9_-]*\\.csv");
  std::set<std::string> folded;
  for (const std::string& f : files) {
    if (!std::regex_match(f, portable_csv)) fail("file name not portable", f);
    std::string lower = f;
    std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
    if (!folded.insert(lower).second) fail("two runs share a file name", f);
  }

  // The same runs under placeholder names: one per distinct name.
  std::map<std::string, std::string> placeholder;
  auto stand_in = [&](const std::string& n) {
    return placeholder.emplace(n, "p" + std::to_string(placeholder.size())).first->second;
  };
  std::vector<RunResult> runs, plain;
  for (std::size_t i = 0; i < names.size(); ++i) {
    runs.push_back(synthetic_run(names[i].first, names[i].second, faulty[i]));
    plain.push_back(synthetic_run(stand_in("s" + names[i].first), stand_in("c" + names[i].second), faulty[i]));
  }
  fixture.model.airframe.airframe.name = robot;
  const hamr::mission::MissionModel& ctx = fixture.model;
  const auto scripts = hamr::mission::plot_scripts(runs, ctx);
  const auto plain_scripts = hamr::mission::plot_scripts(plain, ctx);
  if (scripts.size() != plain_scripts.size()) fail("figure count depends on the names", robot);
  static const std::regex portable_gp("[a-z_]+_[A-Za-z0-9_][A-Za-z0-9_-]*\\.gp");
  for (std::size_t k = 0; k < scripts.size(); ++k) {
    if (!std::regex_match(scripts[k].first, portable_gp)) fail("script name not portable", scripts[k].first);
    if (structure(scripts[k].second) != structure(plain_scripts[k].second)) {
      fail("a name changed the structure of the script", scripts[k].first);
    }
  }

  const std::string md = hamr::mission::table2_markdown(runs, ctx);
  const std::string plain_md = hamr::mission::table2_markdown(plain, ctx);
  if (std::count(md.begin(), md.end(), '\n') != std::count(plain_md.begin(), plain_md.end(), '\n')) {
    fail("a name added lines to table2.md", md);
  }
  (void)hamr::mission::table2_json(runs).dump(2, ' ', false, nlohmann::json::error_handler_t::replace);

  // index.html: the names change its text, never its markup.
  hamr::mission::MissionPageFiles page_files, plain_files;
  page_files.run_csv = files;
  plain_files.run_csv = hamr::mission::run_file_names(plain, "fuzz.yaml");
  const std::string page = hamr::mission::mission_page(runs, ctx, page_files);
  const std::string plain_page = hamr::mission::mission_page(plain, ctx, plain_files);
  for (const char c : {'<', '>', '"', '\''}) {
    if (std::count(page.begin(), page.end(), c) != std::count(plain_page.begin(), plain_page.end(), c)) {
      fail("a name changed the markup of index.html", std::string(1, c));
    }
  }
  return 0;
}
