/// hamr::codegen::write_outputs, rbd_dot, summary and identifier: the files
/// the compiler writes, that no temporary file survives, and that the RBD
/// drawing of the reference is Fig. 3 (two meshes {1,2,5,6} and {3,4,7,8} in
/// series, each a parallel of two series chains, Algorithm 2).

#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "codegen_test_util.hpp"
#include "hamr/codegen/generated_header.hpp"
#include "hamr/codegen/report.hpp"
#include "hamr/compiler/compiled_airframe.hpp"
#include "hamr/core/atomic_output.hpp"
#include "hamr/core/error.hpp"

namespace hamr {
namespace {

namespace fs = std::filesystem;
using test::TempDir;

const CompiledAirframe& reference() {
  static const CompiledAirframe c = compile_airframe_file(test::airframe_path("octo_ppnnppnn"));
  return c;
}

bool dot_on_path() { return std::system("command -v dot >/dev/null 2>&1") == 0; }

void expect_no_temporaries(const fs::path& dir) {
  for (const auto& name : test::listing(dir)) EXPECT_EQ(name.find("tmp"), std::string::npos) << name;
}

TEST(WriteOutputs, WritesTheFourFilesAndNothingElse) {
  TempDir tmp;
  const fs::path dir = tmp / "out/nested";  // created with its parents
  const auto written = codegen::write_outputs(reference(), dir, /*svg=*/true);
  std::vector<std::string> expected = {"octo_ppnnppnn.hpp", "octo_ppnnppnn.json", "octo_ppnnppnn_rbd.dot"};
  if (dot_on_path()) expected.push_back("octo_ppnnppnn_rbd.svg");
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(test::listing(dir), expected);
  std::vector<std::string> returned;
  for (const auto& p : written) {
    EXPECT_EQ(p.parent_path(), dir);
    returned.push_back(p.filename().string());
  }
  std::sort(returned.begin(), returned.end());
  EXPECT_EQ(returned, expected);
  expect_no_temporaries(dir);

  // Contents are the backend's texts.
  EXPECT_EQ(nlohmann::json::parse(test::read_text(dir / "octo_ppnnppnn.json")), codegen::report_json(reference()));
  EXPECT_EQ(test::read_text(dir / "octo_ppnnppnn.hpp"), codegen::generate_header(reference()));
  EXPECT_EQ(test::read_text(dir / "octo_ppnnppnn_rbd.dot"), codegen::rbd_dot(reference()));
  if (dot_on_path()) {
    const std::string svg = test::read_text(dir / "octo_ppnnppnn_rbd.svg");
    EXPECT_NE(svg.find("<svg"), std::string::npos);
    EXPECT_NE(svg.find("mesh {1,2,5,6}"), std::string::npos);
  }
}

// A dot that runs out of time (here a fake one that sleeps, with a 1 s
// limit) costs only the SVG: the other outputs are staged and the reason is
// reported for the warning, not thrown.
TEST(WriteOutputs, ADotThatTimesOutLeavesOnlyTheSvgOut) {
  TempDir tmp;
  const fs::path bin = tmp / "bin";
  fs::create_directories(bin);
  test::write_text(bin / "dot", "#!/bin/sh\ncat >/dev/null\nexec sleep 30\n");
  fs::permissions(bin / "dot", fs::perms::owner_all);
  const char* old_path = std::getenv("PATH");
  const std::string saved = old_path ? old_path : "";
  ::setenv("PATH", (bin.string() + ":" + saved).c_str(), 1);
  codegen::WrittenOutputs w;
  {
    AtomicOutput out(tmp / "out");
    w = codegen::write_outputs(reference(), out, /*svg=*/true, std::chrono::milliseconds(1000));
    out.commit();
  }
  ::setenv("PATH", saved.c_str(), 1);
  EXPECT_EQ(w.dot_timed_out, "timed out after 1 s (killed)");
  EXPECT_FALSE(w.dot_missing);
  EXPECT_EQ(test::listing(tmp / "out"),
            (std::vector<std::string>{"octo_ppnnppnn.hpp", "octo_ppnnppnn.json", "octo_ppnnppnn_rbd.dot"}));
}

TEST(WriteOutputs, NoSvgWhenDisabledAndOverwrites) {
  TempDir tmp;
  codegen::write_outputs(reference(), tmp.path(), /*svg=*/false);
  EXPECT_EQ(test::listing(tmp.path()),
            (std::vector<std::string>{"octo_ppnnppnn.hpp", "octo_ppnnppnn.json", "octo_ppnnppnn_rbd.dot"}));
  test::write_text(tmp / "octo_ppnnppnn.json", "stale");
  codegen::write_outputs(reference(), tmp.path(), /*svg=*/false);
  EXPECT_EQ(nlohmann::json::parse(test::read_text(tmp / "octo_ppnnppnn.json")), codegen::report_json(reference()));
  expect_no_temporaries(tmp.path());
}

// A target that cannot be replaced (a directory in the way): an error naming the file, and no
// temporary file left behind.
TEST(WriteOutputs, FailureLeavesNoTemporaries) {
  TempDir tmp;
  fs::create_directories(tmp / "octo_ppnnppnn_rbd.dot/blocker");
  try {
    codegen::write_outputs(reference(), tmp.path(), /*svg=*/false);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("octo_ppnnppnn_rbd.dot"), std::string::npos) << e.what();
  }
  expect_no_temporaries(tmp.path());
  EXPECT_TRUE(fs::is_directory(tmp / "octo_ppnnppnn_rbd.dot/blocker"));
}

TEST(WriteOutputs, OutputDirectoryThatCannotBeCreated) {
  TempDir tmp;
  test::write_text(tmp / "a_file", "x");
  EXPECT_THROW(codegen::write_outputs(reference(), tmp / "a_file/sub", false), std::runtime_error);
  EXPECT_EQ(test::listing(tmp.path()), std::vector<std::string>{"a_file"});
}

// Fig. 3: "in" -- mesh 1 -- junction -- mesh 2 -- "out"; each mesh a parallel of series chains.
TEST(RbdDot, ReferenceHasTheTwoMeshesOfFigure3) {
  const std::string dot = codegen::rbd_dot(reference());
  ASSERT_EQ(dot.rfind("graph rbd {", 0), 0u) << dot;
  // Rotor boxes per cluster.
  std::map<int, std::set<int>> cluster_rotors;
  std::map<int, std::string> cluster_label;
  {
    // A cluster's body runs to its closing line "  }" (labels contain braces themselves).
    const std::regex box_re(R"re(\[label="r(\d+)"\])re");
    const std::regex label_re(R"re(label="(mesh [^"]*)")re");
    const std::string open = "subgraph cluster_mesh";
    for (std::size_t at = dot.find(open); at != std::string::npos; at = dot.find(open, at + 1)) {
      const int k = std::stoi(dot.substr(at + open.size()));
      const std::size_t close = dot.find("\n  }\n", at);
      ASSERT_NE(close, std::string::npos) << dot;
      const std::string body = dot.substr(at, close - at);
      for (std::sregex_iterator b(body.begin(), body.end(), box_re), end; b != end; ++b) {
        cluster_rotors[k].insert(std::stoi((*b)[1]));
      }
      std::smatch m;
      if (std::regex_search(body, m, label_re)) cluster_label[k] = m[1];
    }
  }
  ASSERT_EQ(cluster_rotors.size(), 2u) << dot;
  EXPECT_EQ(cluster_rotors[1], (std::set<int>{1, 2, 5, 6}));
  EXPECT_EQ(cluster_rotors[2], (std::set<int>{3, 4, 7, 8}));
  EXPECT_EQ(cluster_label[1], "mesh {1,2,5,6}");
  EXPECT_EQ(cluster_label[2], "mesh {3,4,7,8}");

  // Series chains: every edge line runs from a terminal/junction through the rotor boxes of one chain.
  std::set<std::tuple<std::string, std::vector<int>, std::string>> chains;
  std::istringstream lines(dot);
  for (std::string line; std::getline(lines, line);) {
    if (line.find(" -- ") == std::string::npos) continue;
    std::vector<std::string> nodes;
    std::size_t at = 0;
    while (true) {
      const std::size_t next = line.find(" -- ", at);
      nodes.push_back(line.substr(at, next == std::string::npos ? std::string::npos : next - at));
      if (next == std::string::npos) break;
      at = next + 4;
    }
    auto strip = [](std::string s) {
      const auto b = s.find_first_not_of(" \"");
      const auto e = s.find_last_not_of(" \";");
      return s.substr(b, e - b + 1);
    };
    std::vector<int> rotors;
    for (std::size_t k = 1; k + 1 < nodes.size(); ++k) {
      const std::string id = strip(nodes[k]);
      rotors.push_back(std::stoi(id.substr(id.rfind('r') + 1)));
    }
    chains.insert({strip(nodes.front()), rotors, strip(nodes.back())});
  }
  const std::set<std::tuple<std::string, std::vector<int>, std::string>> fig3 = {
      {"in", {1, 5}, "j1"}, {"in", {2, 6}, "j1"}, {"j1", {3, 7}, "out"}, {"j1", {4, 8}, "out"}};
  EXPECT_EQ(chains, fig3) << dot;
}

TEST(RbdDot, IsAcceptedByGraphviz) {
  if (!dot_on_path()) GTEST_SKIP() << "Graphviz dot not installed";
  TempDir tmp;
  test::write_text(tmp / "rbd.dot", codegen::rbd_dot(reference()));
  const auto r = test::run_command({"dot", "-Tplain", (tmp / "rbd.dot").string()}, tmp.path());
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
}

TEST(Summary, NamesTheAirframeAndItsVerdicts) {
  const std::string s = codegen::summary(reference());
  EXPECT_EQ(s.rfind("octo_ppnnppnn: 8 rotors", 0), 0u) << s;
  EXPECT_NE(s.find("thrust-to-weight 2.48"), std::string::npos) << s;  // 8 x 24.33 / (8 x 9.81)
  EXPECT_NE(s.find("single failures tolerated: 8 of 8"), std::string::npos) << s;
  EXPECT_NE(s.find("controllable quadrotors: 4"), std::string::npos) << s;
  EXPECT_NE(s.find("{1,2,5,6}"), std::string::npos) << s;
  EXPECT_NE(s.find("{3,4,7,8}"), std::string::npos) << s;
}

TEST(Identifier, MakesCppIdentifiers) {
  EXPECT_EQ(codegen::identifier("octo_ppnnppnn"), "octo_ppnnppnn");
  EXPECT_EQ(codegen::identifier("my-robot.v2"), "my_robot_v2");
  EXPECT_EQ(codegen::identifier("3dr_solo"), "a_3dr_solo");
  EXPECT_THROW((void)codegen::identifier(""), InputError);
  EXPECT_THROW((void)codegen::identifier("--"), InputError);
}

}  // namespace
}  // namespace hamr
