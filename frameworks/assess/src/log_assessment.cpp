#include "hamr/assess/log_assessment.hpp"

#include <filesystem>

#include "hamr/core/error.hpp"

namespace hamr::assess {

std::string mission_file_or_default(const std::optional<std::string>& given, const std::string& log_file) {
  if (given) return *given;
  for (const char* candidate : {HAMR_REFERENCE_MISSION_SOURCE, HAMR_REFERENCE_MISSION_INSTALLED}) {
    std::error_code ec;
    if (std::filesystem::is_regular_file(candidate, ec)) return candidate;
  }
  throw InputError(log_file, "--mission",
                   "not given, and the reference mission is found neither in the source tree (" +
                       std::string(HAMR_REFERENCE_MISSION_SOURCE) + ") nor installed (" +
                       HAMR_REFERENCE_MISSION_INSTALLED +
                       "): pass --mission MISSION.yaml for the reliability parameters");
}

AssessmentReport LogAssessment::report() const {
  AssessmentReport r;
  r.log_file = log_file;
  r.flight = &thrusts;
  r.result = &result;
  r.airframe = &airframe.compiled;
  r.airframe_source = airframe.source;
  r.px4 = airframe.px4;
  r.reliability_file = reliability.mission_file;
  r.parameters = reliability.parameters;
  r.resample_hz = resample_hz;
  return r;
}

LogAssessment assess_log(const std::string& log_file,
                         const std::function<LogAirframe(const flightlog::FlightLog&)>& airframe,
                         const ReliabilitySource& reliability, const ThrustOptions& thrusts,
                         const AssessOptions& options) {
  LogAssessment out;
  out.log_file = log_file;
  out.reliability = reliability;
  out.resample_hz = options.resample_hz;
  {
    const flightlog::FlightLog log = flightlog::read_ulog_file(log_file);
    out.airframe = airframe(log);
    out.thrusts = flight_thrusts(log, out.airframe.compiled.airframe.u_max(), thrusts);
  }  // the log's memory is released before the replay
  AssessOptions o = options;
  o.parameters = reliability.parameters;
  out.result = assess(out.thrusts, out.airframe.compiled, o, log_file);
  return out;
}

}  // namespace hamr::assess
