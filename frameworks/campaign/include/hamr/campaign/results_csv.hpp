#pragma once
/// @file results_csv.hpp
/// results.csv: one line per RunRecord, in a stable column order with
/// numbers in shortest round-trip form, so that a line read back and written
/// again is byte-identical (the partial files of a resumable campaign hold
/// the same lines).

#include <optional>
#include <string>
#include <vector>

#include "hamr/campaign/results.hpp"

namespace hamr::campaign {

/// The CSV columns for n rotors, in their fixed order.
std::vector<std::string> csv_columns(int rotor_count);
/// The header line (no newline).
std::string csv_header(int rotor_count);
/// One CSV line (no newline). Fields with ',', '"' or line breaks are quoted;
/// line breaks inside messages become spaces.
std::string csv_line(const RunRecord& r);
/// The fields of csv_line(r) before quoting, one per csv_columns() column
/// (blank: empty): for readers of the columns (hamr.campaign's arrays).
std::vector<std::string> csv_fields(const RunRecord& r);
/// Parses a line written by csv_line for n rotors; nullopt when it is not one
/// (wrong field count, malformed numbers or names, truncated).
std::optional<RunRecord> parse_csv_line(const std::string& line, int rotor_count);

}  // namespace hamr::campaign
