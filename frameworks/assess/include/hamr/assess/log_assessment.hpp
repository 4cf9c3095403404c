#pragma once
/// @file log_assessment.hpp
/// One `hamr assess` from the file to the report, shared by the hamr tool and
/// the Python module (hamr.assess): read the log, get its airframe (from the
/// caller: a URDF, or the log's parameters through the PX4 import of
/// codegen/autopilot, which frameworks do not see), read the thrusts of the
/// flight, replay the reliability model.

#include <functional>
#include <optional>
#include <string>

#include "hamr/assess/assessment.hpp"
#include "hamr/assess/assessment_report.hpp"
#include "hamr/assess/flight_thrusts.hpp"
#include "hamr/flightlog/ulog_reader.hpp"

namespace hamr::assess {

/// The airframe a log is assessed on, with what the report says of it.
struct LogAirframe {
  CompiledAirframe compiled;
  AirframeSource source;
  Px4Handling px4;
};

/// Where the reliability parameters come from.
struct ReliabilitySource {
  std::string mission_file;                       ///< the mission file
  reliability::ReliabilityParameters parameters;  ///< its `reliability` section
};

/// The mission file given, else the reference mission: examples/
/// octorotor_reference/mission.yaml of the source tree hamr was built from,
/// else of the installed data (CMAKE_INSTALL_PREFIX/share/hamr/examples/
/// octorotor_reference/mission.yaml, the prefix of the configure step). Throws InputError(log_file,
/// "--mission", ...) when none is given and neither exists.
std::string mission_file_or_default(const std::optional<std::string>& given, const std::string& log_file);

struct LogAssessment {
  std::string log_file;
  LogAirframe airframe;
  ReliabilitySource reliability;
  FlightThrusts thrusts;  ///< as read from the log
  Assessment result;
  std::optional<double> resample_hz;
  /// The report of this assessment (pointing into *this).
  AssessmentReport report() const;
};

/// Reads `log_file` (flightlog::read_ulog_file), `airframe(log)` gives its
/// airframe, then flight_thrusts and assess. Every refusal is an InputError
/// naming the file (or the option) before any output exists.
LogAssessment assess_log(const std::string& log_file,
                         const std::function<LogAirframe(const flightlog::FlightLog&)>& airframe,
                         const ReliabilitySource& reliability, const ThrustOptions& thrusts,
                         const AssessOptions& options);

}  // namespace hamr::assess
