#include "hamr/autopilot/px4_log.hpp"

#include <cmath>
#include <cstdio>
#include <set>

#include "hamr/autopilot/failure_handling.hpp"
#include "hamr/autopilot/px4_import.hpp"
#include "hamr/autopilot/px4_parameters.hpp"
#include "hamr/core/error.hpp"

namespace hamr::autopilot {

std::vector<std::pair<std::string, flightlog::ParamValue>> px4_log_parameters(const CompiledAirframe& c) {
  const std::string text = px4_parameters(c);
  std::set<std::string> integers;
  const Px4ParameterSet values = parse_qgc_parameters(text, c.airframe.source_file, &integers);
  std::vector<std::pair<std::string, flightlog::ParamValue>> out;
  for (const auto& [name, v] : values) {
    if (integers.count(name)) {
      out.emplace_back(name, static_cast<std::int32_t>(v));
    } else {
      out.emplace_back(name, static_cast<float>(v));
    }
  }
  if (const std::optional<double> h = px4_hover_thrust(c.airframe))
    out.emplace_back("MPC_THR_HOVER", static_cast<float>(*h));
  return out;
}

std::optional<double> px4_hover_thrust(const Airframe& a) {
  double lift = 0.0;
  for (const Rotor& r : a.rotors) lift += r.u_max * r.axis.normalized().z();
  if (!(lift > 0.0)) return std::nullopt;
  const auto h = static_cast<double>(static_cast<float>(a.mass * a.gravity / lift));
  if (!(h >= kPx4MinHoverThrust && h <= kPx4MaxHoverThrust)) return std::nullopt;
  return h;
}

assess::LogAirframe log_airframe(const flightlog::FlightLog& log, const std::optional<std::string>& urdf,
                                 double gravity) {
  const Px4ParameterSet params = assess::parameter_numbers(log);
  assess::LogAirframe out;
  if (const auto it = params.find("CA_FAILURE_MODE"); it != params.end()) {
    out.px4.log_failure_mode = static_cast<int>(it->second);
  }
  if (urdf) {
    LoadOptions load;
    load.gravity = gravity;
    out.compiled = compile_airframe_file(*urdf, load);
    out.source = {false, *urdf, ""};
  } else {
    const std::vector<std::string> missing = px4_missing_parameters(params);
    if (!missing.empty()) {
      std::string problem = "missing from the log";
      if (missing.size() > 1) problem += " (and " + std::to_string(missing.size() - 1) + " more)";
      throw InputError(log.file, missing.front(),
                       problem +
                           ": the airframe comes from the log's CA_ROTOR_COUNT, CA_ROTORn_PX .. _KM and "
                           "MPC_THR_HOVER, or from --airframe FILE.urdf");
    }
    Px4ImportOptions o;
    o.gravity = gravity;
    const ImportedAirframe a = import_px4_airframe(params, log.file, o);
    char note[96];
    std::snprintf(note, sizeof note, "mass %.6g kg from MPC_THR_HOVER %.6g", a.airframe.mass,
                  params.at("MPC_THR_HOVER"));
    out.source = {true, log.file, std::string(note) + (a.inertia_estimated ? ", inertia estimated" : "")};
    out.compiled = compile_airframe(a.airframe);
  }
  for (const SingleFailure& f : single_failures(out.compiled, Autopilot::PX4)) {
    out.px4.survives.push_back(f.autopilot_survives);
  }
  return out;
}

}  // namespace hamr::autopilot
