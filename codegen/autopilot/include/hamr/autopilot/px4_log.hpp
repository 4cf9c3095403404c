#pragma once
/// @file px4_log.hpp
/// The airframe in PX4 flight logs, both ways: the parameters `hamr mission
/// --ulog` writes into a run's log, and the airframe `hamr assess` reads
/// from a log (docs/assess.md). The application layer (the hamr tool, the
/// Python module) joins these to the frameworks' ULog writer and assessment.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "hamr/assess/log_assessment.hpp"
#include "hamr/compiler/compiled_airframe.hpp"
#include "hamr/flightlog/ulog_reader.hpp"

namespace hamr::autopilot {

/// The airframe's parameters exactly as `hamr export --format px4` writes
/// them (px4_parameters(), its text read back in its order: CA_AIRFRAME,
/// CA_FAILURE_MODE, CA_ROTOR_COUNT, CA_ROTOR{i}_PX .. _KM; INT32 as int32_t,
/// REAL32 as the float its shortest round-trip text stands for), then
/// MPC_THR_HOVER (px4_hover_thrust) when it lies in PX4's range: the initial
/// parameters of a run's ULog (hamr mission --ulog). Throws hamr::InputError
/// as px4_parameters() does.
std::vector<std::pair<std::string, flightlog::ParamValue>> px4_log_parameters(const CompiledAirframe& c);

/// MPC_THR_HOVER of an airframe: the collective thrust that hovers as a
/// fraction of full thrust, h = m g / sum_i u_max,i a_z,i (a_z,i the upward
/// share of rotor i's unit axis), the inverse of the import's mass rule
/// (px4_import.hpp), rounded to float32; nullopt outside [kPx4MinHoverThrust,
/// kPx4MaxHoverThrust] or when the rotors give no upward thrust.
std::optional<double> px4_hover_thrust(const Airframe& a);

/// The airframe a flight log is assessed on (`hamr assess`, hamr.assess):
/// from `urdf` when given (compile_airframe_file at `gravity`), else from the
/// log's parameters (import_px4_airframe of its initial parameters, source
/// the log file, mass from MPC_THR_HOVER). A log without the parameters the
/// import needs is one hamr::InputError(log file, the first missing, "...
/// or from --airframe FILE.urdf"); the import's refusals pass through. The
/// PX4 handling is single_failures(..., Autopilot::PX4) of the compiled
/// airframe, with the log's CA_FAILURE_MODE.
assess::LogAirframe log_airframe(const flightlog::FlightLog& log, const std::optional<std::string>& urdf,
                                 double gravity = 9.81);

}  // namespace hamr::autopilot
