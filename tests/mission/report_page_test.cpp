// index.html of `hamr mission` (frameworks/mission/include/hamr/mission/
// mission_page.hpp): the offline page links every file the command wrote,
// embeds every rendered figure, shows names from the mission file only
// escaped, and loads in a real browser (headless Chromium) with no console
// message, every local link resolving and a screenshot that shows something.

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>
#include <vector>

#include "browser.hpp"
#include "hamr/core/escape.hpp"
#include "hamr/core/html_page.hpp"
#include "mission_test_support.hpp"

namespace hamr::mission::test {
using hamr::test::occurrences;
namespace {

/// A name with every character HTML gives a meaning to (a case of both scenarios).
const std::string kMarkupName = "<b>bold</b> & \"q\" 'a'";

/// The short mission with one more case, kMarkupName (policy B), in both scenarios.
std::string write_markup_mission(const TempDir& dir) {
  YAML::Node root = YAML::LoadFile(HAMR_MISSION_TEST_DATA "/short_mission.yaml");
  root["airframe"] = kReferenceAirframe;
  root["cases"][kMarkupName]["policy"] = "B";
  for (auto s : root["scenarios"]) s.second["cases"].push_back(kMarkupName);
  const fs::path p = dir.path() / "m.yaml";
  write_text(p, emit(root));
  return p.string();
}

TEST(MissionPage, LinksEveryFileEmbedsEveryFigureAndLoadsInABrowser) {
  TempDir dir("page");
  const std::string mission = write_markup_mission(dir);
  const fs::path out = dir.path() / "out";
  const auto r = run_hamr(
      dir, "mission " + hamr::test::shell_quote(mission) + " -q --ulog -o " + hamr::test::shell_quote(out.string()));
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string page = read_text(out / "index.html");
  // The name only escaped, once per table row, figure legend aside (the figures are images).
  EXPECT_EQ(page.find(kMarkupName), std::string::npos);
  EXPECT_EQ(page.find("<b>"), std::string::npos);
  EXPECT_EQ(occurrences(page, "<td class=\"name\">" + html_text(kMarkupName) + "</td>"), 2u);
  // Self-contained: no script, nothing fetched.
  EXPECT_EQ(page.find("<script"), std::string::npos);
  EXPECT_EQ(page.find("http://"), std::string::npos);
  EXPECT_EQ(page.find("https://"), std::string::npos);

  // Every file of the output is linked from the page (index.html itself aside),
  // every SVG once more as an embedded image.
  const std::vector<std::string> written = files_under(out);
  std::size_t svgs = 0;
  for (const std::string& f : written) {
    if (f == "index.html") continue;
    EXPECT_NE(page.find("href=\"" + html_text(html::url_path(f)) + "\""), std::string::npos) << f << " not linked";
    if (f.size() > 4 && f.compare(f.size() - 4, 4, ".svg") == 0) {
      ++svgs;
      EXPECT_NE(page.find(html::svg_image(read_text(out / f), "").substr(0, 200)), std::string::npos)
          << f << " not embedded";
    }
  }
  EXPECT_EQ(svgs, 13u);  // 6 figures of fault_free, 7 of faulty (Fig. 11: recovery)
  EXPECT_EQ(occurrences(page, "<img src=\"data:image/svg+xml;base64,"), svgs);

  const auto browser = hamr::test::find_browser();
  if (!browser) {
    GTEST_SKIP() << "no headless Chromium on PATH (Debian: chromium-headless-shell, which examples/setup-debian.sh "
                    "installs): the page was not loaded in a browser";
  }
  TempDir scratch("browser");
  std::vector<std::string> linked;
  const hamr::test::LoadedPage loaded =
      hamr::test::expect_page_loads(*browser, out / "index.html", scratch.path(), &linked);
  // The browser's DOM has the name as text, not as markup.
  EXPECT_EQ(loaded.dom.find("<b>bold</b>"), std::string::npos);
  EXPECT_NE(loaded.dom.find("&lt;b&gt;bold&lt;/b&gt; &amp;"), std::string::npos);
  std::set<std::string> expected(written.begin(), written.end());
  expected.erase("index.html");
  EXPECT_EQ(std::set<std::string>(linked.begin(), linked.end()), expected);
}

// Without figures (--no-plots) the page links the scripts and embeds nothing.
TEST(MissionPage, WithoutFiguresLinksTheScripts) {
  TempDir dir("page");
  const std::string mission = write_markup_mission(dir);
  const fs::path out = dir.path() / "out";
  const auto r = run_hamr(dir, "mission " + hamr::test::shell_quote(mission) + " -q --no-plots -o " +
                                   hamr::test::shell_quote(out.string()));
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string page = read_text(out / "index.html");
  EXPECT_EQ(page.find("<img"), std::string::npos);
  EXPECT_EQ(occurrences(page, "not rendered: <a href=\"plots/"), 13u);
  EXPECT_NE(page.find("href=\"plots/recovery_faulty.gp\""), std::string::npos);
}

}  // namespace
}  // namespace hamr::mission::test
