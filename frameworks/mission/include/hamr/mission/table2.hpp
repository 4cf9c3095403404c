#pragma once
/// @file table2.hpp
/// The paper's Table 2 (Salazar et al. 2020, Section 7: R_S(t_f) and the
/// maintenance times t_m of every rotor per case) for a mission's runs, plus
/// the tracking errors: as table2.json, as table2.md and as the cells both
/// that Markdown and the HTML report are made of.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "hamr/mission/mission_model.hpp"
#include "hamr/mission/run.hpp"

namespace hamr::mission {

/// {"fault_free": {CASE: RUN, ...}, "faulty": {...}}, RUN = {"R_s_tf", "t_m"
/// (seconds, null when after t_f, or "faulty"), "lost_control_at",
/// "rms_position_error", ...}.
nlohmann::json table2_json(const std::vector<RunResult>& runs);

/// The table of one scenario as plain text: the header (Case, R_s(t_f),
/// t_m r1..rn, lost control at, RMS and max position and yaw errors) and one
/// row per case in run order, the case name as the mission file spells it
/// (the caller escapes it for its format). t_m: whole seconds, '-' after the
/// end of the run, 'faulty' for a rotor the FDD declared faulty.
struct Table2Scenario {
  std::string scenario;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};
std::vector<Table2Scenario> table2_tables(const std::vector<RunResult>& runs);

/// The title line of Table 2: "Table 2: policy results (AIRFRAME, t_f = ... s,
/// R_th = ...)", the airframe's name as the file spells it.
std::string table2_title(const MissionModel& model);

/// Markdown version of table2_tables with tracking errors per run.
std::string table2_markdown(const std::vector<RunResult>& runs, const MissionModel& model);

}  // namespace hamr::mission
