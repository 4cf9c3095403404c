#include "hamr/mission/table2.hpp"

#include <cmath>
#include <sstream>

#include "hamr/core/escape.hpp"
#include "report_runs.hpp"

namespace hamr::mission {
namespace {

using nlohmann::json;
using report_detail::fmt;

/// A name in a Markdown table cell: one printable line, '|' escaped.
std::string markdown_cell(const std::string& name) {
  std::string out;
  for (char c : printable(name)) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

/// "| a | b |" of the cells.
std::string markdown_row(const std::vector<std::string>& cells) {
  std::string out = "|";
  for (const std::string& c : cells) out += " " + c + " |";
  return out + "\n";
}

}  // namespace

json table2_json(const std::vector<RunResult>& runs) {
  json out = json::object();
  for (const auto& r : runs) {
    json t_m = json::array();
    for (std::size_t i = 0; i < r.t_m.size(); ++i) {
      if (contains(r.faulty, static_cast<int>(i))) {
        t_m.push_back("faulty");
      } else if (r.t_m[i]) {
        t_m.push_back(*r.t_m[i]);
      } else {
        t_m.push_back(nullptr);
      }
    }
    json run = {{"R_s_tf", r.R_s_tf},
                {"t_m", t_m},
                {"lost_control_at", r.lost_control_at ? json(*r.lost_control_at) : json(nullptr)},
                {"rms_position_error", r.rms_position_error},
                {"max_position_error", r.max_position_error},
                {"rms_yaw_error", r.rms_yaw_error},
                {"max_yaw_error", r.max_yaw_error},
                {"final_time", r.final_time},
                {"allocation",
                 {{"steps", r.steps},
                  {"weights_redefined", r.steps_redefined},
                  {"saturated", r.steps_saturated},
                  {"singular", r.steps_singular},
                  {"max_unallocated", r.max_unallocated}}}};
    if (r.lost_control_at) run["lost_control_reason"] = r.lost_control_reason;
    if (r.detection_time) {
      run["detection_time"] = *r.detection_time;
      run["recovered_at"] = r.recovered_at ? json(*r.recovered_at) : json(nullptr);
    }
    out[r.scenario][r.case_name] = run;
  }
  return out;
}

std::vector<Table2Scenario> table2_tables(const std::vector<RunResult>& runs) {
  const int n = report_detail::rotor_count(runs);
  std::vector<std::string> header = {"Case", "R_s(t_f)"};
  for (int i = 1; i <= n; ++i) header.push_back("t_m r" + std::to_string(i));
  for (const char* h :
       {"lost control at", "RMS pos. err. [m]", "max pos. err. [m]", "RMS yaw err. [rad]", "max yaw err. [rad]"}) {
    header.emplace_back(h);
  }
  std::vector<Table2Scenario> out;
  for (const std::string& s : report_detail::scenario_names(runs)) {
    Table2Scenario t{s, header, {}};
    for (const RunResult* r : report_detail::of_scenario(runs, s)) {
      std::vector<std::string> row = {r->case_name, fmt(r->R_s_tf, 3)};
      for (int i = 0; i < n; ++i) {
        const auto& t_m = r->t_m[static_cast<std::size_t>(i)];
        row.push_back(contains(r->faulty, i) ? "faulty" : t_m ? fmt(std::round(*t_m), 4) : "-");
      }
      row.push_back(r->lost_control_at ? fmt(*r->lost_control_at, 5) + " s (" + r->lost_control_reason + ")" : "-");
      for (double e : {r->rms_position_error, r->max_position_error, r->rms_yaw_error, r->max_yaw_error}) {
        row.push_back(fmt(e, 3));
      }
      t.rows.push_back(std::move(row));
    }
    out.push_back(std::move(t));
  }
  return out;
}

std::string table2_title(const MissionModel& model) {
  const auto& cfg = model.config;
  return "Table 2: policy results (" + model.airframe.airframe.name + ", t_f = " + fmt(cfg.trajectory.duration) +
         " s, R_th = " + fmt(cfg.reliability.R_th) + ")";
}

std::string table2_markdown(const std::vector<RunResult>& runs, const MissionModel& model) {
  std::ostringstream o;
  const auto& cfg = model.config;
  o << "# Table 2: policy results (" << markdown_cell(model.airframe.airframe.name)
    << ", t_f = " << fmt(cfg.trajectory.duration) << " s, R_th = " << fmt(cfg.reliability.R_th) << ")\n\n"
    << "t_m is the first time R_i reaches R_th; '-' means after the end of the run; 'faulty' marks a rotor "
       "declared faulty by the FDD.\n";
  for (Table2Scenario& t : table2_tables(runs)) {
    o << "\n## Scenario " << markdown_cell(t.scenario) << "\n\n" << markdown_row(t.header);
    o << "|";
    for (std::size_t k = 0; k < t.header.size(); ++k) o << "---|";
    o << "\n";
    for (auto& row : t.rows) {
      row[0] = markdown_cell(row[0]);
      o << markdown_row(row);
    }
  }
  return o.str();
}

}  // namespace hamr::mission
