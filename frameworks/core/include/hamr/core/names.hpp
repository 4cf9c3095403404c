#pragma once
/// @file names.hpp
/// The one rule for names read from input files: the robot name and every
/// link and joint name of a URDF, the scenario and case names of a mission
/// file, the case names a campaign file lists. Every loader checks each name
/// with check_name() when it reads it, so a name that passes is one line of
/// printable text everywhere it goes later; each place it goes then has its
/// one mapping (file names: file_name_part, file_names.hpp; CSV fields:
/// quoted by the campaign's results writer; JSON: as text; C++: the
/// generated header's identifier(); messages and consoles: printable(),
/// escape.hpp; autopilot scripts and parameter comments: the exporters'
/// comment text).
///
/// A name is
///  - not empty and at most kMaxNameLength bytes;
///  - valid UTF-8 (no overlong forms, surrogates or code points above
///    U+10FFFF);
///  - free of control characters: the C0 controls U+0000-U+001F (NUL, tab,
///    line feed, carriage return, escape, ...), DEL, the C1 controls
///    U+0080-U+009F, the line and paragraph separators U+2028 and U+2029,
///    and the bidirectional formatting characters U+061C, U+200E, U+200F,
///    U+202A-U+202E and U+2066-U+2069.
/// Everything else is allowed: spaces, quotes, backslashes, '$', '`', '*',
/// '/', non-ASCII letters; those are the mappings' business.

#include <cstddef>
#include <string>
#include <string_view>

namespace hamr {

/// The longest name [bytes] (the longest YAML key, limits::kMaxKeyLength).
inline constexpr std::size_t kMaxNameLength = 200;

/// Throws hamr::InputError(file, element, problem) unless `name` follows the
/// rule above; the problem quotes the name (printable, abbreviated) and says
/// what is wrong and where ("the name 'a\nb' holds a line feed (U+000A) at
/// byte 1: a name is one line of printable text").
void check_name(std::string_view name, const std::string& file, const std::string& element);

/// True when check_name would accept `name`.
bool valid_name(std::string_view name);

}  // namespace hamr
