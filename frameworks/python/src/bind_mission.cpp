// hamr.fly and hamr.Run: one closed-loop flight of a mission file
// (hamr::mission), as `hamr mission` flies it. See bindings.hpp.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <array>
#include <cstdio>
#include <string>

#include "bindings.hpp"
#include "hamr/compiler/compiled_airframe.hpp"
#include "hamr/core/error.hpp"
#include "hamr/core/input_limits.hpp"
#include "hamr/control/cascade_controller.hpp"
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

/// hamr.STATE_COLUMNS: the names of the state vector's entries (Run.state's columns).
py::tuple state_columns() {
  py::tuple t(mission::kStateColumns.size());
  for (std::size_t k = 0; k < mission::kStateColumns.size(); ++k) t[k] = py::str(mission::kStateColumns[k]);
  return t;
}

/// names as a tuple of str.
template <std::size_t N>
py::tuple names(const std::array<const char*, N>& list) {
  py::tuple t(N);
  for (std::size_t k = 0; k < N; ++k) t[k] = py::str(list[k]);
  return t;
}

/// "<hamr.Run 'faulty' 'B*': 2737 samples over 684 s, R_S(t_f) 0.00377, RMS position error 0.1 m, kept control>".
std::string run_repr(const py::object& run) {
  const auto text = [&](const char* attr) { return py::repr(run.attr(attr)).cast<std::string>(); };
  const auto number = [&](const char* attr, const char* format) {
    char buf[64];
    std::snprintf(buf, sizeof buf, format, run.attr(attr).cast<double>());
    return std::string(buf);
  };
  std::string out = "<hamr.Run " + text("scenario") + " " + text("case") + ": " +
                    std::to_string(py::len(run.attr("t"))) + " samples over " + number("final_time", "%.6g") +
                    " s, R_S(t_f) " + number("R_s_tf", "%.3g") + ", RMS position error " +
                    number("rms_position_error", "%.3g") + " m, ";
  if (run.attr("lost_control_at").is_none()) return out + "kept control>";
  return out + "lost control at " + number("lost_control_at", "%.6g") + " s (" +
         run.attr("lost_control_reason").cast<std::string>() + ")>";
}

/// The cascade LQR the mission model designed for its airframe
/// (MissionModel::controller, Section 3.1): per loop the continuous
/// linearised model (A, B) of (20) and (23), its zero-order-hold
/// discretisation at the loop's sample, the weights, the DARE solution P and
/// the gain K.
py::dict controller_design(const mission::MissionModel& model) {
  const control::CascadeController& c = model.controller;
  const control::CascadeGains& gains = c.gains();
  const control::ContinuousModel inner = control::inner_loop_model(c.mass(), c.inertia_diag());
  const control::ContinuousModel outer = control::outer_loop_model(c.gravity());
  static constexpr std::array<const char*, 8> kInnerStates = {"z", "phi", "theta", "psi", "vz", "p", "q", "r"};
  static constexpr std::array<const char*, 4> kInnerInputs = {"T", "tau_x", "tau_y", "tau_z"};
  static constexpr std::array<const char*, 4> kOuterStates = {"x", "y", "vx", "vy"};
  static constexpr std::array<const char*, 2> kOuterInputs = {"phi_ref", "theta_ref"};
  // One loop's dict: its names, (A, B), sample, ZOH (Ad, Bd), weights, DARE solution and gain.
  const auto loop = [](const auto& states, const auto& inputs, const control::ContinuousModel& m, double sample,
                       const auto& Ad, const auto& Bd, const auto& Q, const auto& R, const auto& P, const auto& K) {
    py::dict l;
    l["states"] = names(states);
    l["inputs"] = names(inputs);
    l["A"] = Eigen::MatrixXd(m.A);
    l["B"] = Eigen::MatrixXd(m.B);
    l["sample"] = sample;
    l["Ad"] = Eigen::MatrixXd(Ad);
    l["Bd"] = Eigen::MatrixXd(Bd);
    l["Q"] = Eigen::MatrixXd(Q);
    l["R"] = Eigen::MatrixXd(R);
    l["P"] = Eigen::MatrixXd(P);
    l["K"] = Eigen::MatrixXd(K);
    return l;
  };
  py::dict d;
  d["inner"] = loop(kInnerStates, kInnerInputs, inner, gains.t_s_in, c.Ad_in(), c.Bd_in(), gains.Q_in, gains.R_in,
                    c.P_in(), c.K_in());
  d["outer"] =
      loop(kOuterStates, kOuterInputs, outer, gains.t_s_o, c.Ad_o(), c.Bd_o(), gains.Q_o, gains.R_o, c.P_o(), c.K_o());
  d["hover"] = Eigen::VectorXd(c.u_v_ff());
  d["mass"] = c.mass();
  d["gravity"] = c.gravity();
  d["inertia"] = Eigen::VectorXd(c.inertia_diag());
  d["max_tilt"] = gains.max_tilt;
  return d;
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
  run.attr("state_columns") = state_columns();
  const nlohmann::json entry = mission::table2_json({r}).at(r.scenario).at(r.case_name);
  py::dict table2 = to_python(entry);
  run.attr("table2") = table2;
  for (const auto& [key, value] : table2) run.attr(key) = value;
  return run;
}

}  // namespace

void bind_mission(py::module_& m) {
  m.attr("STATE_COLUMNS") = state_columns();
  py::class_<FlightRecord>(m, "Run", py::dynamic_attr(),
                           "One flight: scenario, case; time series t [s], state (N x 12: x y z phi theta psi "
                           "vx vy vz p q r), position_ref (N x 3), yaw_ref, thrusts (N x n, delivered [N]), "
                           "R (N x n), R_S, position_error [m], unallocated; faulty (rotors declared faulty); "
                           "table2 (its entry of table2.json) whose keys are also attributes (R_s_tf, t_m, "
                           "lost_control_at, rms_position_error, ...); state_columns (= hamr.STATE_COLUMNS).")
      .def("__repr__", [](const py::object& self) { return run_repr(self); });
  m.def(
      "controller", [](const py::object& mission_arg) { return controller_design(load_mission_argument(mission_arg)); },
      py::arg("mission"),
      "The cascade LQR a mission designs for its airframe (Section 3.1, as hamr.fly and `hamr mission` fly it): "
      "{'inner': {...}, 'outer': {...}, 'hover', 'mass', 'gravity', 'inertia', 'max_tilt'}; per loop 'states' "
      "and 'inputs' (names), the continuous linearised model 'A', 'B' ((20) inner: e = [z phi theta psi vz p q r], "
      "u = [T tau_x tau_y tau_z]; (23) outer: e = [x y vx vy], u = [phi_ref theta_ref]), 'sample' [s], its "
      "zero-order-hold discretisation 'Ad', 'Bd', the weights 'Q', 'R', the DARE solution 'P' and the gain 'K' "
      "(Delta u = K e). mission: as for hamr.fly.");
  m.def(
      "fly",
      [](const py::object& mission_arg, const std::string& scenario, const std::string& case_name,
         double integration_step) {
        // The model of `hamr mission`: every check before its flights.
        const mission::MissionModel model = load_mission_argument(mission_arg);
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
      "Flies one case of one scenario of a mission file (str or os.PathLike) or of a mission given as a dict (the "
      "content of a mission file; read as its YAML text, with the same checks and limits; a relative airframe path "
      "is relative to the current directory), as `hamr mission` does (integration_step > 0 overrides "
      "the plant step, within the limits of simulation.integration_step). Returns a hamr.Run. Raises hamr.InputError "
      "for bad input.");
}

}  // namespace hamr::python
