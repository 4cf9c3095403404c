// hamr.compile and hamr.Airframe: the compiled airframe (hamr::compiler),
// its controllability verdicts (hamr::controllability), its structure
// function (hamr::reliability), its report (hamr::codegen) and exports
// (hamr::autopilot). See bindings.hpp for the conventions.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "hamr/autopilot/export.hpp"
#include "hamr/codegen/report.hpp"
#include "hamr/compiler/compiled_airframe.hpp"
#include "hamr/controllability/acai.hpp"
#include "hamr/core/input_limits.hpp"

namespace hamr::python {
namespace {

controllability::ThrustLimit thrust_limit(const std::string& limit) {
  if (limit == "rated") return controllability::ThrustLimit::Rated;
  if (limit == "unbounded") return controllability::ThrustLimit::Unbounded;
  throw py::value_error("limit must be 'rated' or 'unbounded', not '" + limit + "'");
}

const controllability::StructureSets& structure_sets(const CompiledAirframe& c, const std::string& limit) {
  return thrust_limit(limit) == controllability::ThrustLimit::Rated ? c.rated : c.unbounded;
}

RotorSet rotor_set_of(const CompiledAirframe& c, const std::vector<int>& rotors) {
  const int n = c.rotor_count();
  RotorSet s = 0;
  for (int r : rotors) {
    if (r < 1 || r > n) {
      throw py::value_error("rotor " + std::to_string(r) + " is not a rotor of " + c.airframe.name + " (1.." +
                            std::to_string(n) + ")");
    }
    s |= RotorSet{1} << (r - 1);
  }
  return s;
}

/// The verdict on the healthy rotors under the airframe's band (the one its
/// compilation used, CompileOptions::margin included).
controllability::Assessment assessment(const CompiledAirframe& c, const std::vector<int>& healthy_rotors,
                                       const std::string& limit) {
  return controllability::assess(c.airframe, rotor_set_of(c, healthy_rotors), thrust_limit(limit), c.band);
}

/// R as a vector of the airframe's size (the structure function checks the values).
std::vector<double> reliabilities_of(const CompiledAirframe& c, const Eigen::VectorXd& R) {
  if (R.size() != c.rotor_count()) {
    throw py::value_error("R has " + std::to_string(R.size()) + " values, " + c.airframe.name + " has " +
                          std::to_string(c.rotor_count()) + " rotors");
  }
  return {R.data(), R.data() + R.size()};
}

/// The files of `hamr export --format FORMAT --motor-order MOTOR_ORDER [--mirrored-spins]`.
std::vector<autopilot::ExportedFile> export_files(const CompiledAirframe& c, const std::string& format,
                                                  const std::string& motor_order, bool mirrored) {
  autopilot::ExportOptions options;
  options.motor_order = autopilot::parse_motor_order(motor_order);
  options.allow_mirrored = mirrored;
  return autopilot::export_airframe(c, autopilot::parse_autopilot(format), options);
}

}  // namespace

void bind_airframe(py::module_& m) {
  py::class_<CompiledAirframe, std::shared_ptr<CompiledAirframe>> a(
      m, "Airframe", "A compiled airframe (read-only): what `hamr compile` computes, see hamr.compile.");
  a.def_property_readonly("name", [](const CompiledAirframe& c) { return c.airframe.name; })
      .def_property_readonly("source", [](const CompiledAirframe& c) { return c.airframe.source_file; })
      .def_property_readonly("rotor_count", &CompiledAirframe::rotor_count)
      .def_property_readonly(
          "mass", [](const CompiledAirframe& c) { return c.airframe.mass; }, "[kg]")
      .def_property_readonly(
          "gravity", [](const CompiledAirframe& c) { return c.airframe.gravity; }, "[m/s^2]")
      .def_property_readonly(
          "hover_thrust", [](const CompiledAirframe& c) { return c.airframe.mass * c.airframe.gravity; }, "m g [N]")
      .def_property_readonly(
          "center_of_mass", [](const CompiledAirframe& c) { return Eigen::Vector3d(c.airframe.com); },
          "[m], body frame x forward, y left, z up")
      .def_property_readonly(
          "inertia", [](const CompiledAirframe& c) { return Eigen::Matrix3d(c.airframe.inertia); },
          "about the centre of mass [kg m^2]")
      .def_property_readonly(
          "B_str", [](const CompiledAirframe& c) { return EffectivenessMatrix(c.airframe.B_str); },
          "4 x n: thrust T, torques tau_x, tau_y, tau_z per newton of each rotor (eq. (29))")
      .def_property_readonly(
          "wrench", [](const CompiledAirframe& c) { return WrenchMatrix(c.airframe.wrench); },
          "6 x n: forces F_x, F_y, F_z and torques per newton")
      .def_property_readonly(
          "u_max", [](const CompiledAirframe& c) { return c.airframe.u_max(); }, "rated thrust per rotor [N]")
      .def_property_readonly("acai_healthy", [](const CompiledAirframe& c) { return c.healthy.acai; })
      .def_property_readonly("healthy_controllable", [](const CompiledAirframe& c) { return c.healthy.controllable; })
      .def_property_readonly(
          "acai_single_failure",
          [](const CompiledAirframe& c) {
            Eigen::VectorXd v(c.rotor_count());
            for (int i = 0; i < c.rotor_count(); ++i) v(i) = c.single_failure[static_cast<std::size_t>(i)].acai;
            return v;
          },
          "ACAI of the other rotors after the loss of rotor i + 1 (rated thrust)")
      .def_property_readonly("single_failure_controllable",
                             [](const CompiledAirframe& c) {
                               std::vector<bool> v;
                               for (const auto& s : c.single_failure) v.push_back(s.controllable);
                               return v;
                             })
      .def_property_readonly("healthy_boundary", [](const CompiledAirframe& c) { return c.healthy.boundary; })
      .def_property_readonly("single_failure_boundary",
                             [](const CompiledAirframe& c) {
                               std::vector<bool> v;
                               for (const auto& s : c.single_failure) v.push_back(s.boundary);
                               return v;
                             })
      .def_property_readonly(
          "margin", [](const CompiledAirframe& c) { return c.band.margin; },
          "epsilon [N] of the verdict rule: controllable iff rank 4 and ACAI > epsilon (docs/verdict_rule.md)")
      .def_property_readonly("volume_tolerance", [](const CompiledAirframe& c) { return c.band.volume; })
      .def_property_readonly(
          "boundary_quadrotors", [](const CompiledAirframe& c) { return rotor_sets(c.boundary_quadrotors); },
          "4-rotor sets on the boundary (|ACAI| <= margin)")
      .def_property_readonly(
          "controllable_quadrotors", [](const CompiledAirframe& c) { return rotor_sets(c.controllable_quadrotors); },
          "controllable 4-rotor sets at rated thrust (eq. (38) for the reference)")
      .def(
          "min_path_sets",
          [](const CompiledAirframe& c, const std::string& limit) {
            return rotor_sets(structure_sets(c, limit).min_path_sets);
          },
          py::arg("limit") = "rated", "minimal controllable rotor sets; limit 'rated' or 'unbounded'")
      .def(
          "min_cut_sets",
          [](const CompiledAirframe& c, const std::string& limit) {
            return rotor_sets(structure_sets(c, limit).min_cut_sets);
          },
          py::arg("limit") = "rated", "minimal rotor sets whose loss leaves the rest uncontrollable (eq. (47))")
      .def(
          "min_path_sets_boundary",
          [](const CompiledAirframe& c, const std::string& limit) {
            return structure_sets(c, limit).min_path_set_boundary;
          },
          py::arg("limit") = "rated",
          "per set of min_path_sets(limit), in that order: its minimality rests on a boundary decision")
      .def(
          "min_cut_sets_boundary",
          [](const CompiledAirframe& c, const std::string& limit) {
            return structure_sets(c, limit).min_cut_set_boundary;
          },
          py::arg("limit") = "rated",
          "per set of min_cut_sets(limit), in that order: the rotors left after losing it are on the boundary")
      .def_property_readonly("rbd_source",
                             [](const CompiledAirframe& c) { return std::string(to_string(c.rbd_source)); })
      .def_property_readonly(
          "rbd_path_sets",
          [](const CompiledAirframe& c) { return c.structure ? rotor_sets(c.structure->min_path_sets()) : py::list(); },
          "path sets of the reliability block diagram (39)")
      .def_property_readonly(
          "rbd_min_cut_sets",
          [](const CompiledAirframe& c) { return c.structure ? rotor_sets(c.structure->min_cut_sets()) : py::list(); })
      .def_property_readonly(
          "meshes",
          [](const CompiledAirframe& c) {
            std::vector<RotorSet> sets;
            for (const auto& mesh : c.meshes) sets.push_back(mesh.rotors);
            return rotor_sets(sets);
          },
          "series modules of the reliability block diagram (Algorithm 2)")
      .def(
          "structure_function",
          [](const CompiledAirframe& c, const Eigen::VectorXd& R) {
            return c.system_reliability(reliabilities_of(c, R));
          },
          py::arg("R"), "R_S for component reliabilities R (n values in [0, 1]), eqs. (39)-(40); 0 without RBD")
      .def(
          "birnbaum",
          [](const CompiledAirframe& c, const Eigen::VectorXd& R) {
            const std::vector<double> r = reliabilities_of(c, R);
            Eigen::VectorXd I = Eigen::VectorXd::Zero(c.rotor_count());
            if (c.structure) c.structure->birnbaum(r, std::span<double>(I.data(), static_cast<std::size_t>(I.size())));
            return I;
          },
          py::arg("R"), "Birnbaum importance dR_S/dR_i, eq. (41)")
      .def(
          "assess",
          [](const CompiledAirframe& c, const std::vector<int>& healthy_rotors, const std::string& limit) {
            const controllability::Assessment v = assessment(c, healthy_rotors, limit);
            return py::make_tuple(v.controllable, v.acai, v.rank);
          },
          py::arg("healthy_rotors"), py::arg("limit") = "rated",
          "(controllable, acai, rank) of the healthy rotors (1-based numbers), the others removed, under the "
          "airframe's verdict rule (margin)")
      .def(
          "on_boundary",
          [](const CompiledAirframe& c, const std::vector<int>& healthy_rotors, const std::string& limit) {
            return assessment(c, healthy_rotors, limit).boundary;
          },
          py::arg("healthy_rotors"), py::arg("limit") = "rated",
          "True when the verdict on those rotors is a boundary decision (|ACAI| <= margin: not controllable)")
      .def(
          "report", [](const CompiledAirframe& c) { return to_python(codegen::report_json(c)); },
          "the JSON report of `hamr compile` as a dict")
      .def(
          "export",
          [](const CompiledAirframe& c, const std::string& format, const std::string& motor_order, bool mirrored) {
            const autopilot::ExportedFile f = export_files(c, format, motor_order, mirrored).front();
            return py::make_tuple(f.file_name, f.text);
          },
          py::arg("format"), py::arg("motor_order") = "stock", py::arg("mirrored_spins") = false,
          "(file name, text) of the main file of `hamr export --format px4|ardupilot|betaflight` (ArduPilot: the "
          ".parm; export_files gives the script too)")
      .def(
          "export_files",
          [](const CompiledAirframe& c, const std::string& format, const std::string& motor_order, bool mirrored) {
            py::list files;
            for (const autopilot::ExportedFile& f : export_files(c, format, motor_order, mirrored)) {
              files.append(py::make_tuple(f.file_name, f.text));
            }
            return files;
          },
          py::arg("format"), py::arg("motor_order") = "stock", py::arg("mirrored_spins") = false,
          "[(file name, text), ...]: every file of `hamr export`")
      .def("__repr__", [](const CompiledAirframe& c) {
        return "<hamr.Airframe '" + c.airframe.name + "': " + std::to_string(c.rotor_count()) + " rotors>";
      });

  m.def(
      "compile",
      [](const py::object& path, double gravity, std::optional<double> margin) {
        LoadOptions load;
        load.gravity = argument_within("hamr.compile", "gravity", gravity, limits::kGravity);
        CompileOptions compile;
        if (margin) compile.margin = argument_within("hamr.compile", "margin", *margin, limits::kNonNegative);
        return std::make_shared<CompiledAirframe>(compile_airframe_file(path_argument("path", path), load, compile));
      },
      py::arg("path"), py::arg("gravity") = 9.81, py::arg("margin") = py::none(),
      "Compiles an airframe file (URDF with RotorS motor blocks; str or os.PathLike), as `hamr compile` (margin: "
      "epsilon [N] of the "
      "verdict rule, as --margin; None: the default). Raises hamr.InputError.");
}

}  // namespace hamr::python
