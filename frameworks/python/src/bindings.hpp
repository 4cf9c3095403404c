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
///    RuntimeError (pybind11's defaults).
/// Long computations (fly, campaign, assess) release the GIL.

#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>
#include <vector>

#include "hamr/core/number.hpp"
#include "hamr/core/rotor_set.hpp"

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
/// option (hamr/core/input_limits.hpp): returns v, or raises ValueError
/// "NAME: must lie in [...], got V" ("NAME: nan is not a finite number").
double argument_within(const char* name, double v, const Bounds& b);

/// A JSON document as Python objects (dict, list, str, int, float, bool, None).
py::object to_python(const nlohmann::json& j);

}  // namespace hamr::python
