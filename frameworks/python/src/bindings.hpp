#pragma once
/// @file bindings.hpp
/// The Python module `hamr` (pybind11): thin bindings of the same libraries
/// the `hamr` tool uses, no numerical code of its own. Conventions:
///  - rotor sets are tuples of 1-based rotor numbers, ascending, and lists
///    of sets are sorted lexicographically, as in the JSON report;
///  - numbers come back as numpy arrays (copies), rows = samples or rows of
///    the matrix;
///  - hamr::InputError becomes hamr.InputError (a ValueError) whose message
///    is the CLI's "FILE: ELEMENT: PROBLEM" (the CLI prints it after
///    "hamr: error: "); hamr::NumericalError becomes hamr.NumericalError (a
///    RuntimeError); std::invalid_argument ValueError, std::runtime_error
///    RuntimeError (pybind11's defaults);
///  - arguments are checked as the CLI checks its options (the same limits;
///    a bad value is hamr.InputError, a wrong type TypeError), paths may be
///    str, bytes or os.PathLike and never hold a NUL byte;
///  - the CLI's warnings are RuntimeWarnings.
/// Long computations (fly, campaign, assess) release the GIL.

#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "hamr/core/number.hpp"
#include "hamr/core/rotor_set.hpp"
#include "hamr/mission/mission_model.hpp"

namespace hamr::python {

namespace py = pybind11;

/// hamr.compile and the Airframe class.
void bind_airframe(py::module_& m);
/// hamr.fly and the Run class.
void bind_mission(py::module_& m);
/// hamr.campaign.
void bind_campaign(py::module_& m);
/// hamr.read_ulog and the FlightLog class.
void bind_flightlog(py::module_& m);
/// hamr.assess and the Assessment class.
void bind_assess(py::module_& m);

/// A list of rotor sets as a Python list of tuples (1-based, ascending),
/// sorted lexicographically (hamr::sort_lexicographic, as the report).
py::list rotor_sets(std::vector<RotorSet> sets);

/// A rotor set as a tuple of 1-based rotor numbers, ascending.
py::tuple rotor_tuple(RotorSet s);

/// A keyword argument checked against the limit the CLI applies to its
/// option (hamr/core/input_limits.hpp): returns v, or raises
/// hamr.InputError (a ValueError) "WHERE: NAME: must lie in [...], got V"
/// ("hamr.compile: gravity: nan is not a finite number"; WHERE "hamr"
/// unless given).
double argument_within(const char* name, double v, const Bounds& b);
double argument_within(const char* where, const char* name, double v, const Bounds& b);

/// A whole-number argument in [lo, hi], as the CLI's option: any Python int
/// (10**12 included) out of range is hamr.InputError "WHERE: NAME: must lie
/// in [lo, hi], got V", a float is hamr.InputError "... is not a whole
/// number"; anything else (a bool, a str, None) is a TypeError.
long long whole_argument(const char* where, const char* name, const py::handle& v, long long lo, long long hi);

/// A path argument: str, bytes or os.PathLike (os.fspath), as the bytes the
/// OS gets (os.fsencode). A NUL byte is hamr.InputError naming the path (it
/// would cut the path short: open(2) reads up to the NUL), another type a
/// TypeError.
std::string path_argument(const char* name, const py::handle& path);

/// The mission of hamr.fly and hamr.controller: a mission file (a path as
/// path_argument takes it) or a dict with a mission file's content, written
/// as YAML text and read by mission::load_mission_text (named "hamr mission
/// dict" in messages; a relative airframe path relative to the current
/// directory). A dict key that is no str, or a value of another type than
/// dict, list, tuple, str, bool, int, float, None or one with tolist()
/// (numpy), is a TypeError; nesting deeper than limits::kMaxYamlDepth is
/// hamr.InputError. Returns the mission's model (load_mission_model: every
/// check `hamr mission` makes before its flights).
mission::MissionModel load_mission_argument(const py::handle& mission);

/// A JSON document as Python objects (dict, list, str, int, float, bool, None).
py::object to_python(const nlohmann::json& j);

}  // namespace hamr::python
