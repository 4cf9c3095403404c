#pragma once
// Internal to hamr::flightlog: how names and texts from a log appear in
// messages (one place, so that every message escapes them the same way).

#include <string>
#include <string_view>

#include "hamr/core/escape.hpp"
#include "hamr/core/number.hpp"

namespace hamr::flightlog::detail {

/// A name from the file for a message: control characters and invalid UTF-8
/// escaped, a long name abbreviated, in single quotes (hamr::quote does all
/// three; printable() first would escape the escapes again).
inline std::string shown(std::string_view s) { return quote(s); }

}  // namespace hamr::flightlog::detail
