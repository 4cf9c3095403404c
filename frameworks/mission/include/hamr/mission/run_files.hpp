#pragma once
/// @file run_files.hpp
/// The output file names of a mission's runs. Names from the mission file
/// reach files only through file_name_part (hamr/core/file_names.hpp).

#include <string>
#include <utility>
#include <vector>

#include "hamr/mission/run.hpp"

namespace hamr::mission {

/// The output file names of a mission's runs, in run order (scenario by
/// scenario, cases in file order): "runs/<scenario>_<case>.csv" from the
/// file-name parts of the names. Throws InputError(file, "scenarios...", ...)
/// naming both when two scenarios, or two runs, share a file name (equal up to
/// ASCII case), or when a name is empty or too long.
std::vector<std::string> run_file_names(const std::vector<std::pair<std::string, std::string>>& runs,
                                        const std::string& file);

/// run_file_names of every (scenario, case) of the mission file: the check
/// the `hamr mission` command makes before it flies.
std::vector<std::string> run_file_names(const MissionConfig& m);

/// run_file_names of the runs (their scenario and case names), `file` the
/// mission file.
std::vector<std::string> run_file_names(const std::vector<RunResult>& runs, const std::string& file);

/// File-name stem of a run: "<scenario>_<case>" of the file-name parts ('*'
/// spelled "star").
std::string run_stem(const RunResult& r);

}  // namespace hamr::mission
