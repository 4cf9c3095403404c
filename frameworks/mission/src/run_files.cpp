#include "hamr/mission/run_files.hpp"

#include "hamr/core/escape.hpp"
#include "hamr/core/file_names.hpp"

namespace hamr::mission {
namespace {

/// "scenario 'S'" / "scenario 'S', case 'C'" for messages.
std::string owner_of(const std::string& scenario, const std::string* case_name = nullptr) {
  std::string out = "scenario '" + printable(scenario) + "'";
  if (case_name) out += ", case '" + printable(*case_name) + "'";
  return out;
}

}  // namespace

std::vector<std::string> run_file_names(const std::vector<std::pair<std::string, std::string>>& runs,
                                        const std::string& file) {
  UniqueFileNames scenario_parts(file), run_names(file);
  std::vector<std::string> out;
  out.reserve(runs.size());
  std::string current;
  std::string scenario_part;
  std::size_t k = 0;  // index of the case in its scenario's list
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const auto& [scenario, case_name] = runs[i];
    const std::string element = "scenarios." + printable(scenario);
    if (i == 0 || scenario != current) {
      current = scenario;
      k = 0;
      scenario_part = file_name_part(scenario, file, element);
      // The figures are named after the scenario alone.
      scenario_parts.claim("plots/*_" + scenario_part + ".*", element, owner_of(scenario));
    }
    const std::string case_element = element + ".cases[" + std::to_string(k++) + "]";
    std::string name = "runs/" + scenario_part + "_" + file_name_part(case_name, file, case_element) + ".csv";
    run_names.claim(name, case_element, owner_of(scenario, &case_name));
    out.push_back(std::move(name));
  }
  return out;
}

std::vector<std::string> run_file_names(const MissionConfig& m) {
  std::vector<std::pair<std::string, std::string>> runs;
  for (const ScenarioConfig& s : m.scenarios) {
    for (const std::string& c : s.cases) runs.emplace_back(s.name, c);
  }
  return run_file_names(runs, m.file);
}

std::vector<std::string> run_file_names(const std::vector<RunResult>& runs, const std::string& file) {
  std::vector<std::pair<std::string, std::string>> names;
  names.reserve(runs.size());
  for (const RunResult& r : runs) names.emplace_back(r.scenario, r.case_name);
  return run_file_names(names, file);
}

std::string run_stem(const RunResult& r) {
  const std::string element = "scenarios." + printable(r.scenario);
  return file_name_part(r.scenario, "", element) + "_" + file_name_part(r.case_name, "", element + ".cases");
}

}  // namespace hamr::mission
