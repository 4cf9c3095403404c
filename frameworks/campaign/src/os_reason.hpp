#pragma once
// The operating system's reason for an errno value, for the "PATH: cannot
// ...: REASON" messages of the campaign's file handling (private).

#include <string>
#include <system_error>

namespace hamr::campaign::detail {

inline std::string os_reason(int err) { return std::generic_category().message(err); }

}  // namespace hamr::campaign::detail
