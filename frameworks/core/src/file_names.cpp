#include "hamr/core/file_names.hpp"

#include "hamr/core/error.hpp"

namespace hamr {

std::string file_name_part(std::string_view name, const std::string& file, const std::string& element) {
  if (name.empty()) throw InputError(file, element, "an empty name cannot name an output file");
  std::string out;
  out.reserve(name.size());
  for (char ch : name) {
    const bool keep =
        (ch >= 'A' && ch <= 'Z') || (ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9') || ch == '_' || ch == '-';
    if (ch == '*') {
      out += "star";
    } else {
      out += keep ? ch : '_';
    }
  }
  if (out.front() == '-') out.front() = '_';
  if (out.size() > kMaxFileNamePart) {
    throw InputError(file, element,
                     "the name is too long for a file name (" + std::to_string(out.size()) +
                         " characters as a file name; at most " + std::to_string(kMaxFileNamePart) + ")");
  }
  return out;
}

void UniqueFileNames::claim(const std::string& file_name, const std::string& element, const std::string& owner) {
  std::string key = file_name;
  for (char& c : key) {
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  }
  const auto [it, fresh] = claims_.emplace(key, std::make_pair(file_name, owner));
  if (fresh) return;
  const auto& [earlier_name, earlier_owner] = it->second;
  std::string problem = owner + " and " + earlier_owner + " map to the same output file " + file_name;
  if (earlier_name != file_name) problem += " (" + earlier_name + " on a case-insensitive file system)";
  throw InputError(file_, element, problem + "; rename one of them");
}

}  // namespace hamr
