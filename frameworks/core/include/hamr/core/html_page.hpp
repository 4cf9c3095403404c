#pragma once
/// @file html_page.hpp
/// The pieces of hamr's offline HTML reports (index.html of `hamr mission`
/// and `hamr campaign`): one self-contained document, readable without
/// JavaScript and without a network.
///  - No script and no external resource: a Content-Security-Policy meta
///    element allows only the inline style sheet and data: images, so a
///    browser refuses anything else even if it were there.
///  - Figures are the SVG files gnuplot wrote, embedded as data: URIs of
///    <img> elements (base64). An SVG image is rendered in the browser's
///    secure static mode (no script, no external load, no access to the
///    page), so nothing inside a drawing can reach the page, and the element
///    ids of several drawings never clash, as they would inline.
///  - Text from input files reaches the page only through html_text
///    (hamr/core/escape.hpp); the functions here take plain text and escape
///    it. Links are relative paths below the page, percent-encoded.

#include <string>
#include <string_view>
#include <vector>

namespace hamr::html {

/// RFC 4648 base64 of `bytes` (with '=' padding).
std::string base64(std::string_view bytes);

/// `path` ("runs/a_b.csv") with every byte but A-Z a-z 0-9 - _ . ~ / as %XX:
/// a relative URL naming the same file.
std::string url_path(std::string_view path);

/// The whole document: doctype, UTF-8, the policy, the style sheet, <h1>
/// `title` (plain text) and `body` (HTML).
std::string document(std::string_view title, std::string_view body);

/// <a href="PATH">TEXT</a> for the relative path `path` and plain `text`.
std::string link(std::string_view path, std::string_view text);

/// <img> of the SVG document `svg` as a data: URI, with plain `alt` text.
std::string svg_image(std::string_view svg, std::string_view alt);

/// A <table> with the plain-text header cells `header` and rows of cells
/// given as HTML (each a <td> element's content).
std::string table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows);

}  // namespace hamr::html
