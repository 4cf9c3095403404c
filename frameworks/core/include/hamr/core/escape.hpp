#pragma once
/// @file escape.hpp
/// Text from input files on its way into a script, a drawing or a message:
/// one function per language. Names are arbitrary bytes (quotes, backslashes,
/// newlines, NUL, `$(...)`, backquotes, `system("...")`, invalid UTF-8), so
/// every function first makes the text valid UTF-8 (an invalid byte becomes
/// U+FFFD) and then applies the rules of its language.
///
///  - gnuplot_string: a gnuplot string expression. gnuplot executes
///    backquoted text (`...`) inside "double-quoted" strings and interprets
///    backslash escapes there; in 'single-quoted' strings nothing is
///    substituted or executed (no backquotes, no @macros, no system()). Their
///    one escape, '' for a quote, fails in gnuplot 5.4 when the quote is the
///    first character ('''x' reads as '' followed by 'x'), so a quote is
///    written as the constant "'" (no backquote, no backslash in it) joined by
///    concatenation: it's -> 'it'."'".'s'. A line break ends a gnuplot command
///    even inside a string, so control characters (U+0000-U+001F,
///    U+007F-U+009F) become spaces. Strings holding names are shown with
///    `noenhanced` (enhanced text would read '_', '^', '\', '@' as markup).
///  - dot_string: a DOT quoted string (ID or label): '"' and '\' are escaped
///    with a backslash (so that label escapes such as \N or \G are shown as
///    written), control characters become spaces.
///  - html_text: HTML text or a double- or single-quoted attribute value:
///    '&', '<', '>', '"' and '\'' as character references, control characters
///    (and the separators and bidirectional controls printable() escapes)
///    as spaces. The one way a name reaches a page (the HTML reports).
///  - printable: one line for a message or a console: control characters
///    (C0, DEL, C1: no terminal escape sequence gets through), '\' and invalid
///    UTF-8 bytes as C-style escapes (\n, \t, \\, \x00, \xff).

#include <string>
#include <string_view>

namespace hamr {

/// `text` as a gnuplot string expression of single-quoted constants.
std::string gnuplot_string(std::string_view text);

/// `text` as a DOT double-quoted string, quotes included.
std::string dot_string(std::string_view text);

/// `text` as HTML text or attribute value (no quotes added).
std::string html_text(std::string_view text);

/// `text` escaped for a one-line message (no quotes added).
std::string printable(std::string_view text);

/// printable() without the escaping of '\\': for a whole message whose parts
/// may have been made printable already (they pass unchanged).
std::string one_line(std::string_view text);

/// `text` with every invalid UTF-8 byte replaced by U+FFFD (valid text is
/// returned unchanged). Overlong forms, surrogates and code points above
/// U+10FFFF are invalid.
std::string valid_utf8(std::string_view text);

}  // namespace hamr
