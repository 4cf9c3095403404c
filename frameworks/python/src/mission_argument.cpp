// The `mission` argument of hamr.fly and hamr.controller: a mission file
// (str, bytes, os.PathLike) or the mission itself as a dict, written as YAML
// text and read by the loader of mission files (one reading path: the same
// checks and limits), made into its MissionModel (every pre-flight check). See bindings.hpp.
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <string>

#include "bindings.hpp"
#include "hamr/core/error.hpp"
#include "hamr/core/input_limits.hpp"
#include "hamr/mission/mission_model.hpp"

namespace hamr::python {
namespace {

constexpr const char* kDictName = "hamr mission dict";

/// Emits `v` (dict, list, tuple, str, bool, int, float, None, or anything
/// with tolist(), such as a numpy array or scalar) into `e`.
void emit(YAML::Emitter& e, const py::handle& v, std::size_t depth) {
  if (depth > limits::kMaxYamlDepth) {
    throw InputError(kDictName, "document",
                     "is nested deeper than " + std::to_string(limits::kMaxYamlDepth) + " levels");
  }
  if (py::isinstance<py::dict>(v)) {
    e << YAML::BeginMap;
    for (const auto& [key, value] : py::reinterpret_borrow<py::dict>(v)) {
      if (!py::isinstance<py::str>(key)) {
        throw py::type_error("hamr: mission: dict keys must be str, got " +
                             py::str(py::type::of(key).attr("__name__")).cast<std::string>());
      }
      e << YAML::Key << YAML::DoubleQuoted << key.cast<std::string>() << YAML::Value;
      emit(e, value, depth + 1);
    }
    e << YAML::EndMap;
  } else if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v)) {
    e << YAML::BeginSeq;
    for (const auto& item : v) emit(e, item, depth + 1);
    e << YAML::EndSeq;
  } else if (py::isinstance<py::str>(v)) {
    e << YAML::DoubleQuoted << v.cast<std::string>();  // quoted: "null", "true", "1" stay text
  } else if (py::isinstance<py::bool_>(v)) {
    e << (v.cast<bool>() ? "true" : "false");
  } else if (py::isinstance<py::int_>(v) || py::isinstance<py::float_>(v)) {
    e << py::repr(v).cast<std::string>();  // Python's shortest round-trip text (nan, inf: refused by the loader)
  } else if (v.is_none()) {
    e << YAML::Null;
  } else if (py::hasattr(v, "tolist")) {
    emit(e, v.attr("tolist")(), depth + 1);
  } else {
    throw py::type_error("hamr: mission: a value of type " +
                         py::str(py::type::of(v).attr("__name__")).cast<std::string>() + " is not part of a mission");
  }
}

}  // namespace

mission::MissionModel load_mission_argument(const py::handle& mission) {
  if (!py::isinstance<py::dict>(mission)) return mission::load_mission_model(path_argument("mission", mission));
  YAML::Emitter e;
  emit(e, mission, 1);
  if (!e.good()) throw InputError(kDictName, "document", "cannot be written as YAML: " + e.GetLastError());
  // A relative airframe path of a dict is relative to the current directory.
  return mission::load_mission_model(
      mission::load_mission_text(std::string(e.c_str()) + "\n", kDictName, std::filesystem::current_path()));
}

}  // namespace hamr::python
