// index.html of `hamr campaign` (frameworks/campaign/include/hamr/campaign/
// campaign_page.hpp): written with results.csv and summary.json, it shows
// the confusion matrix and one grid cell per fault set x case whose class is
// the run's outcome (agreeing) or its disagreement cause, from the same
// summary; names only escaped; and it loads in a real browser (headless
// Chromium) with no console message, every link resolving and a screenshot
// that shows something.

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "browser.hpp"
#include "campaign_test_support.hpp"
#include "hamr/campaign/campaign_page.hpp"
#include "hamr/campaign/disagreement.hpp"
#include "hamr/core/escape.hpp"

namespace hamr::campaign::test {
using hamr::test::occurrences;
namespace {

TEST(CampaignPage, GridCellsFollowTheSummaryAndThePageLoadsInABrowser) {
  TempDir dir("page");
  // Two cases (one named with HTML's special characters), the single and
  // double failures of rotors 1 and 2: {1,2} is a minimal cut pair of (47),
  // predicted uncontrollable; one fault time, one delay: one run per cell.
  const std::string name = "<i>B</i> & 'co'";
  const fs::path file = dir.path() / "c.yaml";
  // The case list of the short mission, plus the named copy of B.
  YAML::Node root = YAML::LoadFile(kShortMission);
  root["airframe"] = HAMR_SOURCE_DIR "/airframes/octo_ppnnppnn.urdf";
  root["cases"][name]["policy"] = "B";
  const fs::path mission = dir.path() / "m.yaml";
  YAML::Emitter e;
  e << root;
  write_text(mission, std::string(e.c_str()) + "\n");
  write_text(file, "mission: " + mission.string() +
                       "\nfault_sets: [[1], [2], [1, 2]]\nfault_times: [120]\n"
                       "policies: [Nominal, \"<i>B</i> & 'co'\"]\n");
  const fs::path out = dir.path() / "out";
  const auto r =
      hamr::test::run_shell(hamr::test::shell_quote(HAMR_CLI) + " campaign " + hamr::test::shell_quote(file.string()) +
                                " -q -o " + hamr::test::shell_quote(out.string()),
                            dir.path());
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json summary = nlohmann::json::parse(read_text(out / "summary.json"));
  const std::string page = read_text(out / "index.html");
  ASSERT_EQ(summary["runs"], 6);

  // The name only escaped: in the grid's head and the per-case table.
  EXPECT_EQ(page.find("<i>"), std::string::npos);
  EXPECT_EQ(occurrences(page, html_text(name)), 2u);
  EXPECT_EQ(page.find("<script"), std::string::npos);

  // One cell per run, of the class its outcome and cause give.
  std::map<std::string, std::size_t> expected;
  const auto& m = summary["confusion_matrix"];
  expected["kept"] = m["controllable"]["kept_control"].get<std::size_t>();
  expected["lost"] = m["uncontrollable"]["lost_control"].get<std::size_t>();
  expected["error"] = m["controllable"]["error"].get<std::size_t>() + m["uncontrollable"]["error"].get<std::size_t>();
  for (const DisagreementCause c : kDisagreementCauses) {
    expected[cause_class(to_string(c))] += summary["disagreement_causes"][to_string(c)].get<std::size_t>();
  }
  EXPECT_EQ(expected["lost"], 2u);  // {1,2} under both cases
  std::size_t cells = 0;
  for (const auto& [cls, n] : expected) {
    EXPECT_EQ(occurrences(page, "<td class=\"" + cls + "\" title="), n) << cls;
    cells += n;
  }
  EXPECT_EQ(cells, 6u);
  // The rows: the fault sets with their prediction and ACAI.
  for (const auto& s : summary["plan"]["fault_sets"]) {
    std::string set = "{";
    for (const auto& k : s["rotors"]) {
      if (set.size() > 1) set += ',';
      set += std::to_string(k.get<int>());
    }
    EXPECT_NE(page.find("<tr><td class=\"name\">" + set + "}</td><td>" + s["predicted"].get<std::string>() + "</td>"),
              std::string::npos)
        << set;
  }

  const auto browser = hamr::test::find_browser();
  if (!browser) {
    GTEST_SKIP() << "no headless Chromium on PATH (Debian: chromium-headless-shell, which examples/setup-debian.sh "
                    "installs): the page was not loaded in a browser";
  }
  TempDir scratch("browser");
  std::vector<std::string> linked;
  const hamr::test::LoadedPage loaded =
      hamr::test::expect_page_loads(*browser, out / "index.html", scratch.path(), &linked);
  EXPECT_EQ(linked, (std::vector<std::string>{"results.csv", "summary.json"}));
  EXPECT_EQ(loaded.dom.find("<i>B</i>"), std::string::npos);
  EXPECT_NE(loaded.dom.find("&lt;i&gt;B&lt;/i&gt; &amp;"), std::string::npos);
}

// A forced replacement of another campaign's results removes its page too:
// the directory never shows a page of other results than its summary.json.
TEST(CampaignPage, AnotherCampaignsPageGoesWithItsSummary) {
  TempDir dir("page");
  const std::string first =
      write_campaign(dir, "a.yaml", "fault_sets: [[1]]\nfault_times: [120]\npolicies: [Nominal]\n");
  const std::string second =
      write_campaign(dir, "b.yaml", "fault_sets: [[2]]\nfault_times: [120]\npolicies: [Nominal]\n");
  const fs::path out = dir.path() / "out";
  const auto run = [&](const std::string& f, const std::string& extra) {
    return hamr::test::run_shell(hamr::test::shell_quote(HAMR_CLI) + " campaign " + hamr::test::shell_quote(f) +
                                     " -q " + extra + " -o " + hamr::test::shell_quote(out.string()),
                                 dir.path());
  };
  ASSERT_EQ(run(first, "").status, 0);
  EXPECT_NE(read_text(out / "index.html").find("<td class=\"name\">{1}</td>"), std::string::npos);
  const auto refused = run(second, "");
  EXPECT_EQ(refused.status, 2) << refused.err;
  ASSERT_EQ(run(second, "--force").status, 0);
  const std::string page = read_text(out / "index.html");
  EXPECT_EQ(page.find("<td class=\"name\">{1}</td>"), std::string::npos);
  EXPECT_NE(page.find("<td class=\"name\">{2}</td>"), std::string::npos);
}

}  // namespace
}  // namespace hamr::campaign::test
