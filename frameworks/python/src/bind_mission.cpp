// hamr.fly and hamr.Run: one closed-loop flight of a mission file
// (hamr::mission), as `hamr mission` flies it. See bindings.hpp.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <string>

#include "bindings.hpp"
#include "hamr/compiler/compiled_airframe.hpp"
#include "hamr/core/error.hpp"
#include "hamr/core/input_limits.hpp"
#include "hamr/mission/flights.hpp"
#include "hamr/mission/mission_config.hpp"
#include "hamr/mission/reports.hpp"
#include "hamr/mission/run.hpp"

namespace hamr::python {
namespace {

/// The C++ side of hamr.Run: empty, its data are Python attributes (py::dynamic_attr).
struct FlightRecord {};

/// A run of `hamr mission`: one case of one scenario of the mission model.
mission::RunResult fly_case(const mission::MissionModel& model, const std::string& scenario,
                            const std::string& case_name, double integration_step) {
  const mission::MissionConfig& m = model.config;
  const mission::ScenarioConfig* s = nullptr;
  for (const auto& candidate : m.scenarios) {
    if (candidate.name == scenario) s = &candidate;
  }
  if (s == nullptr) throw InputError(m.file, "scenarios", "no scenario named " + quote(scenario));
  const mission::CaseConfig& c = m.case_named(case_name);
  mission::FlyOptions options;
  options.integration_step = integration_step;
  py::gil_scoped_release release;
  return mission::fly(model, *s, c, options);
}

/// The Run object: time series as numpy arrays (one row per output sample) and
/// the run's entry of table2.json as `table2` and as attributes.
py::object run_object(const mission::RunResult& r, int n) {
  const auto N = static_cast<Eigen::Index>(r.samples.size());
  Eigen::VectorXd t(N), yaw_ref(N), R_S(N), position_error(N), unallocated(N);
  Eigen::MatrixXd state(N, 12), position_ref(N, 3), thrusts(N, n), R(N, n);
  for (Eigen::Index k = 0; k < N; ++k) {
    const mission::Sample& s = r.samples[static_cast<std::size_t>(k)];
    t(k) = s.t;
    state.row(k) = s.x.transpose();
    position_ref.row(k) = s.position_ref.transpose();
    yaw_ref(k) = s.yaw_ref;
    thrusts.row(k) = s.u.transpose();
    R.row(k) = s.R.transpose();
    R_S(k) = s.R_S;
    position_error(k) = s.position_error;
    unallocated(k) = s.unallocated;
  }
  py::object run = py::cast(FlightRecord{});
  run.attr("scenario") = r.scenario;
  run.attr("case") = r.case_name;
  run.attr("t") = t;
  run.attr("state") = state;
  run.attr("position_ref") = position_ref;
  run.attr("yaw_ref") = yaw_ref;
  run.attr("thrusts") = thrusts;
  run.attr("R") = R;
  run.attr("R_S") = R_S;
  run.attr("position_error") = position_error;
  run.attr("unallocated") = unallocated;
  run.attr("faulty") = rotor_tuple(r.faulty);
  const nlohmann::json entry = mission::table2_json({r}).at(r.scenario).at(r.case_name);
  py::dict table2 = to_python(entry);
  run.attr("table2") = table2;
  for (const auto& [key, value] : table2) run.attr(key) = value;
  return run;
}

}  // namespace

void bind_mission(py::module_& m) {
  py::class_<FlightRecord>(m, "Run", py::dynamic_attr(),
                                   "One flight: scenario, case; time series t [s], state (N x 12: x y z phi theta psi "
                                   "vx vy vz p q r), position_ref (N x 3), yaw_ref, thrusts (N x n, delivered [N]), "
                                   "R (N x n), R_S, position_error [m], unallocated; faulty (rotors declared faulty); "
                                   "table2 (its entry of table2.json) whose keys are also attributes (R_s_tf, t_m, "
                                   "lost_control_at, rms_position_error, ...).");
  m.def(
      "fly",
      [](const py::object& mission_arg, const std::string& scenario, const std::string& case_name,
          double integration_step) {
        // The model of `hamr mission`: every check before its flights.
        const mission::MissionModel model = mission::load_mission_model(path_argument("mission", mission_arg));
        const mission::MissionConfig& config = model.config;
        // The rules of the mission file's simulation.integration_step.
        if (integration_step != 0.0) {
          argument_within("hamr.fly", "integration_step", integration_step, limits::kTimeStep);
          mission::check_plant_step(config, integration_step, "hamr.fly", "integration_step");
        }
        if (const auto slow = mission::slow_run_warning(model.airframe)) {
          if (PyErr_WarnEx(PyExc_RuntimeWarning, slow->c_str(), 1) != 0) throw py::error_already_set();
        }
        const mission::RunResult r = fly_case(model, scenario, case_name, integration_step);
        return run_object(r, model.airframe.rotor_count());
      },
      py::arg("mission"), py::arg("scenario") = "fault_free", py::arg("case") = "Nominal",
      py::arg("integration_step") = 0.0,
      "Flies one case of one scenario of a mission file (str or os.PathLike), as `hamr mission` does (integration_step > 0 overrides "
      "the plant step, within the limits of simulation.integration_step). Returns a hamr.Run. Raises hamr.InputError for bad input.");
}

}  // namespace hamr::python
