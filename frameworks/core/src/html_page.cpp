#include "hamr/core/html_page.hpp"

#include <cstdio>

#include "hamr/core/escape.hpp"

namespace hamr::html {
namespace {

/// The style sheet: tables, figures and the colours of the campaign grid
/// (classes kept, lost, kept-uncontrollable, blind, delay, policy, recovery,
/// unexplained, error).
constexpr std::string_view kStyle = R"(body{font-family:sans-serif;margin:1.5em;color:#222;max-width:1400px}
table{border-collapse:collapse;margin:0.5em 0 1.5em}th,td{border:1px solid #bbb;padding:2px 6px;text-align:right}
th{background:#eee}td.name,th.name{text-align:left}figure{margin:1em 0}figure img{max-width:100%;height:auto;border:1px solid #ddd}
figcaption{font-size:90%;color:#444}.grid td{text-align:center;min-width:3em}
.kept{background:#b9e4b0}.lost{background:#c9c9c9}.kept-uncontrollable{background:#f6d27a}.blind{background:#f08a80}
.delay{background:#f5b06b}.policy{background:#c8a2e0}.recovery{background:#e86fa6}.unexplained{background:#ff4d4d}
.error{background:#222;color:#fff}
.legend span{display:inline-block;padding:2px 8px;margin:2px;border:1px solid #bbb}
)";

}  // namespace

std::string base64(std::string_view bytes) {
  static constexpr char kDigits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 3 <= bytes.size(); i += 3) {
    const unsigned v = static_cast<unsigned char>(bytes[i]) << 16 | static_cast<unsigned char>(bytes[i + 1]) << 8 |
                       static_cast<unsigned char>(bytes[i + 2]);
    out += kDigits[v >> 18 & 63];
    out += kDigits[v >> 12 & 63];
    out += kDigits[v >> 6 & 63];
    out += kDigits[v & 63];
  }
  if (const std::size_t left = bytes.size() - i; left > 0) {
    unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    if (left == 2) v |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    out += kDigits[v >> 18 & 63];
    out += kDigits[v >> 12 & 63];
    out += left == 2 ? kDigits[v >> 6 & 63] : '=';
    out += '=';
  }
  return out;
}

std::string url_path(std::string_view path) {
  std::string out;
  for (const char ch : path) {
    const auto c = static_cast<unsigned char>(ch);
    if ((c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' || c == '_' ||
        c == '.' || c == '~' || c == '/') {
      out += ch;
    } else {
      char buf[4];
      std::snprintf(buf, sizeof buf, "%%%02X", c);
      out += buf;
    }
  }
  return out;
}

std::string document(std::string_view title, std::string_view body) {
  std::string out =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; img-src data:; "
      "style-src 'unsafe-inline'\">\n<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>";
  out += html_text(title);
  out += "</title>\n<style>\n";
  out += kStyle;
  out += "</style>\n</head>\n<body>\n<h1>";
  out += html_text(title);
  out += "</h1>\n";
  out += body;
  out += "</body>\n</html>\n";
  return out;
}

std::string link(std::string_view path, std::string_view text) {
  return "<a href=\"" + html_text(url_path(path)) + "\">" + html_text(text) + "</a>";
}

std::string svg_image(std::string_view svg, std::string_view alt) {
  return "<img src=\"data:image/svg+xml;base64," + base64(svg) + "\" alt=\"" + html_text(alt) + "\">";
}

std::string table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows) {
  std::string out = "<table>\n<tr>";
  for (std::size_t k = 0; k < header.size(); ++k) {
    out += k == 0 ? "<th class=\"name\">" : "<th>";
    out += html_text(header[k]) + "</th>";
  }
  out += "</tr>\n";
  for (const auto& row : rows) {
    out += "<tr>";
    for (std::size_t k = 0; k < row.size(); ++k) out += (k == 0 ? "<td class=\"name\">" : "<td>") + row[k] + "</td>";
    out += "</tr>\n";
  }
  return out + "</table>\n";
}

}  // namespace hamr::html
