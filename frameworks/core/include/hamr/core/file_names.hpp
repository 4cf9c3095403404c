#pragma once
/// @file file_names.hpp
/// The one mapping from names read from input files (scenario names, case
/// names, robot names) to parts of output file names, and the check that two
/// names never share one output file.
///
/// file_name_part(name): bytes A-Z a-z 0-9 '_' '-' are kept, '*' is spelled
/// "star" (case "A*" -> "Astar"), every other byte (space, '.', '/', '\',
/// quotes, control characters, NUL, non-ASCII) becomes '_', and a leading
/// '-' becomes '_' (a file name never reads as a command-line option). The
/// result is 1 to kMaxFileNamePart bytes of [A-Za-z0-9_-]: never empty, ".",
/// ".." or hidden, no path separator, the same on every file system. An empty
/// name, or one whose part would be longer, is bad input.
///
/// The mapping is not injective ("a b", "a.b" and "a/b" all give "a_b"), so
/// every command claims each output file name for the names it comes from
/// (UniqueFileNames) and refuses a second claim of a name equal up to ASCII
/// case (equal names are one file on case-insensitive file systems): bad
/// input naming both owners, found before any work is done.

#include <cstddef>
#include <map>
#include <string>
#include <string_view>

namespace hamr {

/// The longest file-name part of one name [bytes].
inline constexpr std::size_t kMaxFileNamePart = 64;

/// The file-name part of `name`. Throws InputError(file, element, ...) when
/// `name` is empty or its part is longer than kMaxFileNamePart.
std::string file_name_part(std::string_view name, const std::string& file, const std::string& element);

/// The output file names of one command and who they belong to.
class UniqueFileNames {
 public:
  explicit UniqueFileNames(std::string file) : file_(std::move(file)) {}

  /// Claims the output file name `file_name` for `owner` (a printable
  /// description, e.g. "scenario 'faulty', case 'A*'"). Throws
  /// InputError(file, element, ...) naming both owners when an earlier claim
  /// equals it up to ASCII case.
  void claim(const std::string& file_name, const std::string& element, const std::string& owner);

 private:
  std::string file_;
  std::map<std::string, std::pair<std::string, std::string>> claims_;  ///< lower case -> (file name, owner)
};

}  // namespace hamr
