#pragma once
// UTF-8 decoding and the control characters, shared by escape.cpp (how text
// is written into messages and scripts) and names.cpp (which names are
// accepted). Private to hamr::core.

#include <cstddef>
#include <string_view>

namespace hamr::detail {

inline bool utf8_continuation(unsigned char c) { return (c & 0xC0) == 0x80; }

/// Length of the valid UTF-8 sequence starting at s[i], 0 when invalid
/// (RFC 3629: no overlong forms, no surrogates, at most U+10FFFF).
inline std::size_t utf8_sequence_length(std::string_view s, std::size_t i) {
  const auto at = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = at(i);
  const std::size_t left = s.size() - i;
  if (c < 0x80) return 1;
  if (c >= 0xC2 && c <= 0xDF) return left >= 2 && utf8_continuation(at(i + 1)) ? 2 : 0;
  if (c >= 0xE0 && c <= 0xEF) {
    if (left < 3 || !utf8_continuation(at(i + 1)) || !utf8_continuation(at(i + 2))) return 0;
    if (c == 0xE0 && at(i + 1) < 0xA0) return 0;  // overlong
    if (c == 0xED && at(i + 1) > 0x9F) return 0;  // surrogates
    return 3;
  }
  if (c >= 0xF0 && c <= 0xF4) {
    if (left < 4 || !utf8_continuation(at(i + 1)) || !utf8_continuation(at(i + 2)) || !utf8_continuation(at(i + 3))) {
      return 0;
    }
    if (c == 0xF0 && at(i + 1) < 0x90) return 0;  // overlong
    if (c == 0xF4 && at(i + 1) > 0x8F) return 0;  // above U+10FFFF
    return 4;
  }
  return 0;
}

/// The code point of a valid sequence.
inline char32_t utf8_code_point(std::string_view seq) {
  const auto b = [&](std::size_t k) { return static_cast<char32_t>(static_cast<unsigned char>(seq[k])); };
  switch (seq.size()) {
    case 1: return b(0);
    case 2: return ((b(0) & 0x1F) << 6) | (b(1) & 0x3F);
    case 3: return ((b(0) & 0x0F) << 12) | ((b(1) & 0x3F) << 6) | (b(2) & 0x3F);
    default: return ((b(0) & 0x07) << 18) | ((b(1) & 0x3F) << 12) | ((b(2) & 0x3F) << 6) | (b(3) & 0x3F);
  }
}

/// Calls valid(sequence, offset) for every valid UTF-8 sequence of `text` and
/// invalid(byte, offset) for every byte that starts none.
template <class Valid, class Invalid>
void walk_utf8(std::string_view text, Valid&& valid, Invalid&& invalid) {
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t n = utf8_sequence_length(text, i);
    if (n == 0) {
      invalid(static_cast<unsigned char>(text[i]), i);
      ++i;
    } else {
      valid(text.substr(i, n), i);
      i += n;
    }
  }
}

/// A code point that must not reach a line of text raw: the C0 controls,
/// DEL and the C1 controls U+0080-U+009F (terminal escapes), the line and
/// paragraph separators U+2028, U+2029 (line breaks to many viewers) and the
/// bidirectional formatting characters U+061C, U+200E, U+200F,
/// U+202A-U+202E, U+2066-U+2069 (they reorder the text around them, so a
/// message or a file could read other than it is).
inline bool control_code_point(char32_t c) {
  return c < 0x20 || (c >= 0x7F && c <= 0x9F) || c == 0x061C || c == 0x200E || c == 0x200F ||
         (c >= 0x2028 && c <= 0x202E) || (c >= 0x2066 && c <= 0x2069);
}

}  // namespace hamr::detail
