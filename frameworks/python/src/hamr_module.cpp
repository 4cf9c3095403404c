// The Python module `hamr`: see bindings.hpp.
#include <pybind11/pybind11.h>

#include <cmath>
#include <string>

#include "bindings.hpp"
#include "hamr/core/error.hpp"
#include "hamr/core/escape.hpp"

namespace hamr::python {

py::tuple rotor_tuple(RotorSet s) {
  const std::vector<int> rotors = numbers(s);
  py::tuple t(rotors.size());
  for (std::size_t k = 0; k < rotors.size(); ++k) t[k] = py::int_(rotors[k]);
  return t;
}

py::list rotor_sets(std::vector<RotorSet> sets) {
  sort_lexicographic(sets);
  py::list out;
  for (RotorSet s : sets) out.append(rotor_tuple(s));
  return out;
}

double argument_within(const char* name, double v, const Bounds& b) { return argument_within("hamr", name, v, b); }

double argument_within(const char* where, const char* name, double v, const Bounds& b) {
  if (!std::isfinite(v)) {
    throw InputError(where, name,
                     std::string(std::isnan(v) ? "nan"
                                 : v > 0       ? "inf"
                                               : "-inf") +
                         " is not a finite number");
  }
  if (!b.contains(v)) throw InputError(where, name, b.violation(v));
  return v;
}

long long whole_argument(const char* where, const char* name, const py::handle& v, long long lo, long long hi) {
  if (py::isinstance<py::float_>(v)) {
    throw InputError(where, name, py::repr(v).cast<std::string>() + " is not a whole number");
  }
  if (!py::isinstance<py::int_>(v) || py::isinstance<py::bool_>(v)) {
    throw py::type_error(std::string(name) + ": expected an int, got " + py::repr(py::type::of(v)).cast<std::string>());
  }
  // Compared as Python ints: 10**12 and -10**30 are values, not overflows.
  const py::int_ i = py::reinterpret_borrow<py::int_>(v);
  if (i < py::int_(lo) || i > py::int_(hi)) {
    const std::string text = py::str(static_cast<const py::handle&>(i)).cast<std::string>();
    throw InputError(where, name,
                     "must lie in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
                         (text.size() <= 32 ? text : quote(text)));
  }
  return i.cast<long long>();
}

std::string path_argument(const char* name, const py::handle& path) {
  const py::module_ os = py::module_::import("os");
  const py::bytes encoded = os.attr("fsencode")(os.attr("fspath")(path));  // TypeError for other types
  const std::string p = encoded;
  if (const std::size_t nul = p.find('\0'); nul != std::string::npos) {
    throw InputError(printable(p), name,
                     "the path holds a NUL byte (at byte " + std::to_string(nul) + "), which no file name can hold");
  }
  return p;
}

py::object to_python(const nlohmann::json& j) {
  switch (j.type()) {
    case nlohmann::json::value_t::null: return py::none();
    case nlohmann::json::value_t::boolean: return py::bool_(j.get<bool>());
    case nlohmann::json::value_t::number_integer: return py::int_(j.get<std::int64_t>());
    case nlohmann::json::value_t::number_unsigned: return py::int_(j.get<std::uint64_t>());
    case nlohmann::json::value_t::number_float: return py::float_(j.get<double>());
    case nlohmann::json::value_t::string: return py::str(j.get<std::string>());
    case nlohmann::json::value_t::array: {
      py::list l;
      for (const auto& v : j) l.append(to_python(v));
      return l;
    }
    case nlohmann::json::value_t::object: {
      py::dict d;
      for (const auto& [k, v] : j.items()) d[py::str(k)] = to_python(v);
      return d;
    }
    default: return py::none();  // binary, discarded: never produced by hamr
  }
}

}  // namespace hamr::python

PYBIND11_MODULE(hamr, m) {
  namespace hp = hamr::python;
  m.attr("__version__") = HAMR_VERSION;  // CMake's project(VERSION), as `hamr --version`
  m.doc() =
      "hamr: health-aware multirotor control. Airframe compiler (controllability, path and cut sets, "
      "reliability block diagram), closed-loop flights of mission files, fault campaigns, PX4 ULog flight "
      "logs and their reliability assessment; the libraries of the hamr tool, with rotor sets as tuples of "
      "1-based rotor numbers and numpy arrays.";
  // Bad input: the CLI's one-line "FILE: ELEMENT: PROBLEM" message, a ValueError.
  // Held for the life of the process (never destroyed: the interpreter may be gone by then).
  static auto* input_error = new pybind11::exception<hamr::InputError>(m, "InputError", PyExc_ValueError);
  static auto* numerical_error = new pybind11::exception<hamr::NumericalError>(m, "NumericalError", PyExc_RuntimeError);
  pybind11::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const hamr::InputError& e) {
      // str(e) is the message; e.file, e.element, e.problem its parts.
      pybind11::object type = pybind11::reinterpret_borrow<pybind11::object>(input_error->ptr());
      pybind11::object exc = type(e.what());
      exc.attr("file") = e.file();
      exc.attr("element") = e.element();
      exc.attr("problem") = e.problem();
      PyErr_SetObject(input_error->ptr(), exc.ptr());
    } catch (const hamr::NumericalError& e) {
      PyErr_SetString(numerical_error->ptr(), e.what());
    }
  });
  hp::bind_airframe(m);
  hp::bind_mission(m);
  hp::bind_campaign(m);
  hp::bind_flightlog(m);
  hp::bind_assess(m);
}
