// hamr.assess and hamr.Assessment: the reliability assessment of a PX4 flight
// log, as `hamr assess` makes it (hamr::assess, docs/assess.md). See
// bindings.hpp for the conventions.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <optional>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "hamr/assess/log_assessment.hpp"
#include "hamr/autopilot/px4_log.hpp"
#include "hamr/mission/mission_config.hpp"

namespace hamr::python {
namespace {

/// The C++ side of hamr.Assessment: empty, its data are Python attributes (py::dynamic_attr).
struct AssessmentRecord {};

/// An optional path argument (None: not given), as path_argument takes it.
std::optional<std::string> optional_path(const char* name, const py::object& path) {
  if (path.is_none()) return std::nullopt;
  return path_argument(name, path);
}

py::object assessment_object(const assess::LogAssessment& a) {
  const assess::Assessment& r = a.result;
  py::object out = py::cast(AssessmentRecord{});
  out.attr("t") = Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(r.t.data(), static_cast<Eigen::Index>(r.t.size())));
  out.attr("R") = r.R;
  out.attr("R_S") = r.R_S;
  out.attr("thrusts") = r.u;
  out.attr("R_S_tf") = r.R_S_tf;
  out.attr("R_tf") = r.R_tf;
  out.attr("R0") = r.R0;
  py::list t_m;
  for (const auto& tm : r.t_m) t_m.append(tm ? py::object(py::float_(*tm)) : py::object(py::none()));
  out.attr("t_m") = t_m;
  out.attr("rotors") = r.rotors;
  out.attr("faulty") = rotor_tuple(r.faulty);
  const assess::AssessmentReport report = a.report();
  out.attr("report") = to_python(assess::assessment_json(report));
  out.attr("summary") = assess::assessment_summary(report);
  return out;
}

}  // namespace

void bind_assess(py::module_& m) {
  py::class_<AssessmentRecord>(m, "Assessment", py::dynamic_attr(),
                               "A flight log's reliability assessment: t [s from the start of the flight], R (N x n), "
                               "R_S (N), thrusts (N x n, [N]) at every assessed sample; R_S_tf, R_tf, R0, t_m (per "
                               "rotor, None when R_th is not reached), rotors, faulty; report (assessment.json as a "
                               "dict) and summary (the printed text).");
  m.def(
      "assess",
      [](const py::object& path, const py::object& airframe, const py::object& mission,
         const std::optional<std::vector<double>>& initial, const std::optional<std::vector<int>>& motors,
         const std::optional<double>& resample) {
        const std::string log_file = path_argument("path", path);
        const std::optional<std::string> urdf = optional_path("airframe", airframe);
        const std::string mission_file = assess::mission_file_or_default(optional_path("mission", mission), log_file);
        assess::AssessOptions o;
        o.initial = initial.value_or(std::vector<double>{});
        o.resample_hz = resample;
        std::optional<assess::LogAssessment> a;
        {
          py::gil_scoped_release release;
          const assess::ReliabilitySource reliability{mission_file, mission::load_mission(mission_file).reliability};
          a = assess::assess_log(
              log_file, [&](const flightlog::FlightLog& log) { return autopilot::log_airframe(log, urdf); },
              reliability, assess::ThrustOptions{motors.value_or(std::vector<int>{})}, o);
        }
        return assessment_object(*a);
      },
      py::arg("path"), py::arg("airframe") = py::none(), py::arg("mission") = py::none(),
      py::arg("initial") = py::none(), py::arg("motors") = py::none(), py::arg("resample") = py::none(),
      "Assesses a PX4 flight log (str or os.PathLike) as `hamr assess` does: airframe (URDF; default from the log's "
      "CA_* parameters), mission (its reliability section; default the reference mission), initial (R_i^0 per "
      "rotor; default 1), motors (1-based channel per rotor), resample (Hz). Returns a hamr.Assessment. Raises "
      "hamr.InputError for bad input.");
}

}  // namespace hamr::python
