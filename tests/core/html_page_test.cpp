// The pieces of the offline HTML reports (hamr/core/html_page.hpp): base64
// (the test vectors of RFC 4648, section 10), relative URLs, the document's
// policy (no script, no external resource) and escaping of plain text.

#include "hamr/core/html_page.hpp"

#include <gtest/gtest.h>

#include <string>

namespace hamr::html {
namespace {

TEST(HtmlPage, Base64MatchesRfc4648TestVectors) {
  EXPECT_EQ(base64(""), "");
  EXPECT_EQ(base64("f"), "Zg==");
  EXPECT_EQ(base64("fo"), "Zm8=");
  EXPECT_EQ(base64("foo"), "Zm9v");
  EXPECT_EQ(base64("foob"), "Zm9vYg==");
  EXPECT_EQ(base64("fooba"), "Zm9vYmE=");
  EXPECT_EQ(base64("foobar"), "Zm9vYmFy");
  EXPECT_EQ(base64(std::string("\x00\xff\xfe", 3)), "AP/+");
}

TEST(HtmlPage, UrlPathsKeepSafeBytesAndEscapeTheRest) {
  EXPECT_EQ(url_path("runs/fault_free_A-1.csv"), "runs/fault_free_A-1.csv");
  EXPECT_EQ(url_path("a b#c?d%e\"f"), "a%20b%23c%3Fd%25e%22f");
  EXPECT_EQ(url_path("\xc3\xa9"), "%C3%A9");
}

TEST(HtmlPage, DocumentForbidsScriptsAndExternalLoadsAndEscapesText) {
  const std::string page = document("<t>", "<p>body</p>\n");
  EXPECT_EQ(page.rfind("<!DOCTYPE html>\n", 0), 0u);
  EXPECT_NE(page.find("<meta charset=\"utf-8\">"), std::string::npos);
  EXPECT_NE(page.find("content=\"default-src 'none'; img-src data:; style-src 'unsafe-inline'\""), std::string::npos);
  EXPECT_NE(page.find("<title>&lt;t&gt;</title>"), std::string::npos);
  EXPECT_NE(page.find("<h1>&lt;t&gt;</h1>\n<p>body</p>\n</body>"), std::string::npos);
  EXPECT_EQ(page.find("<script"), std::string::npos);
  EXPECT_EQ(link("plots/a b.svg", "A&B"), "<a href=\"plots/a%20b.svg\">A&amp;B</a>");
  EXPECT_EQ(svg_image("<svg/>", "\"x\""), "<img src=\"data:image/svg+xml;base64,PHN2Zy8+\" alt=\"&quot;x&quot;\">");
  EXPECT_EQ(
      table({"a<", "b"}, {{"1", "<i>2</i>"}}),
      "<table>\n<tr><th class=\"name\">a&lt;</th><th>b</th></tr>\n<tr><td class=\"name\">1</td><td><i>2</i></td></tr>\n"
      "</table>\n");
}

}  // namespace
}  // namespace hamr::html
