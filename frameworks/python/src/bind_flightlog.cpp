// hamr.read_ulog and hamr.FlightLog: a PX4 ULog file read by
// hamr::flightlog (docs/flightlog.md). Each topic comes back as a numpy
// structured array over a copy of its rows: one field per column, named as
// PX4 names them with arrays and nested formats flattened ("timestamp",
// "control[0]", "esc[3].esc_rpm", as pyulog names them), padding left out,
// little-endian numpy types at the ULog offsets (bool -> bool, char -> int8
// as in pyulog). See bindings.hpp for the conventions.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <memory>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "hamr/flightlog/ulog_reader.hpp"

namespace hamr::python {
namespace {

using flightlog::BasicType;
using flightlog::FlightLog;

const char* numpy_type(BasicType t) {
  switch (t) {
    case BasicType::Int8: return "<i1";
    case BasicType::UInt8: return "<u1";
    case BasicType::Int16: return "<i2";
    case BasicType::UInt16: return "<u2";
    case BasicType::Int32: return "<i4";
    case BasicType::UInt32: return "<u4";
    case BasicType::Int64: return "<i8";
    case BasicType::UInt64: return "<u8";
    case BasicType::Float: return "<f4";
    case BasicType::Double: return "<f8";
    case BasicType::Bool: return "?";
    case BasicType::Char: return "<i1";
  }
  return "<u1";
}

/// Text from the log as str (invalid UTF-8 replaced by U+FFFD).
py::str text(const std::string& s) {
  return py::reinterpret_steal<py::str>(PyUnicode_DecodeUTF8(s.data(), static_cast<Py_ssize_t>(s.size()), "replace"));
}

/// The rows of a topic as a numpy structured array (a copy).
py::array topic_array(const flightlog::Topic& topic) {
  py::list names, formats, offsets;
  for (const flightlog::Column& c : topic.columns()) {
    names.append(c.name);
    formats.append(numpy_type(c.field.type));
    offsets.append(c.field.offset);
  }
  py::dict spec;
  spec["names"] = names;
  spec["formats"] = formats;
  spec["offsets"] = offsets;
  spec["itemsize"] = topic.row_size();
  const py::dtype dtype = py::dtype::from_args(spec);
  // Given a data pointer and no base object, numpy copies the rows.
  return py::array(dtype, std::vector<py::ssize_t>{static_cast<py::ssize_t>(topic.size())},
                   topic.empty() ? nullptr : topic.data().data());
}

/// An info or multi-info value: str for char[N], int/float/bool for a
/// scalar, a numpy array for another array.
py::object info_value(const flightlog::InfoValue& v) {
  if (v.is_text()) return text(v.bytes);
  if (v.array_size) {
    return py::array(py::dtype(numpy_type(v.type)), std::vector<py::ssize_t>{static_cast<py::ssize_t>(v.count())},
                     v.bytes.empty() ? nullptr : v.bytes.data());
  }
  switch (v.type) {
    case BasicType::Float:
    case BasicType::Double: return py::float_(v.number());
    case BasicType::Bool: return py::bool_(v.integer() != 0);
    case BasicType::UInt64:
      return py::int_(flightlog::load<std::uint64_t>(reinterpret_cast<const std::uint8_t*>(v.bytes.data())));
    default: return py::int_(v.integer());
  }
}

py::object param_value(const flightlog::ParamValue& v) {
  if (std::holds_alternative<std::int32_t>(v)) return py::int_(std::get<std::int32_t>(v));
  return py::float_(std::get<float>(v));
}

template <class Map>
py::dict param_dict(const Map& m) {
  py::dict d;
  for (const auto& [name, value] : m) d[py::str(name)] = param_value(value);
  return d;
}

std::shared_ptr<FlightLog> read(const py::object& path) {
  const std::string file = path_argument("path", path);
  py::gil_scoped_release release;
  return std::make_shared<FlightLog>(flightlog::read_ulog_file(file));
}

}  // namespace

void bind_flightlog(py::module_& m) {
  py::class_<FlightLog, std::shared_ptr<FlightLog>> log(
      m, "FlightLog", "A PX4 ULog flight log read by hamr.read_ulog (read-only; docs/flightlog.md).");
  log.def_readonly("file", &FlightLog::file)
      .def_readonly("version", &FlightLog::version, "the header's file format version")
      .def_readonly("start_timestamp_us", &FlightLog::start_time_us, "the header's timestamp [us]")
      .def_readonly("last_timestamp_us", &FlightLog::last_time_us,
                    "the latest data timestamp, at least start_timestamp_us [us] (pyulog's last_timestamp)")
      .def_property_readonly(
          "topics",
          [](const FlightLog& l) {
            py::list out;
            for (const auto& t : l.topics()) out.append(py::make_tuple(t.name, t.multi_id, t.rows));
            return out;
          },
          "every subscription: (name, multi_id, rows), in the log's order")
      .def(
          "topic",
          [](const FlightLog& l, const std::string& name, int multi_id) {
            if (multi_id < 0 || multi_id > 255) throw py::value_error("multi_id must lie in [0, 255]");
            const auto* t = l.find_topic(name, static_cast<std::uint8_t>(multi_id));
            if (t == nullptr) {
              throw py::key_error("no topic '" + name + "' with multi_id " + std::to_string(multi_id) + " in " +
                                  l.file);
            }
            return topic_array(*t);
          },
          py::arg("name"), py::arg("multi_id") = 0,
          "the rows of a topic as a numpy structured array (a copy); fields named as PX4 names them, arrays "
          "and nested formats flattened ('control[0]', 'esc[3].esc_rpm'); KeyError for a missing topic")
      .def_property_readonly(
          "params", [](const FlightLog& l) { return param_dict(l.parameters); },
          "the initial parameters: name -> int (int32) or float")
      .def_property_readonly(
          "param_changes",
          [](const FlightLog& l) {
            py::list out;
            for (const auto& c : l.parameter_changes)
              out.append(py::make_tuple(c.time_us, c.name, param_value(c.value)));
            return out;
          },
          "parameter changes in the data section: (time_us, name, value), timed by the latest data timestamp")
      .def_property_readonly(
          "default_params",
          [](const FlightLog& l) {
            py::dict d;
            d["system"] = param_dict(l.default_parameters.system);
            d["configuration"] = param_dict(l.default_parameters.configuration);
            return d;
          },
          "default parameters ('Q'): {'system': {...}, 'configuration': {...}}")
      .def_property_readonly(
          "info",
          [](const FlightLog& l) {
            py::dict d;
            for (const auto& [key, value] : l.info) d[py::str(key)] = info_value(value);
            return d;
          },
          "info messages: key -> str (char[N]), int, float, bool or a numpy array")
      .def_property_readonly(
          "multi_info",
          [](const FlightLog& l) {
            py::dict d;
            for (const auto& [key, lists] : l.multi_info) {
              py::list entries;
              for (const auto& list : lists) {
                py::list values;
                for (const auto& v : list) values.append(info_value(v));
                entries.append(values);
              }
              d[py::str(key)] = entries;
            }
            return d;
          },
          "multi-info messages: key -> list of entries, each the list of its continued parts")
      .def_property_readonly(
          "messages",
          [](const FlightLog& l) {
            py::list out;
            for (const auto& msg : l.messages) {
              py::dict d;
              d["time_us"] = msg.time_us;
              d["level"] = std::string(flightlog::log_level_name(msg.level));
              d["tag"] = msg.tag ? py::object(py::int_(*msg.tag)) : py::none();
              d["text"] = text(msg.text);
              out.append(d);
            }
            return out;
          },
          "logged strings: dicts with time_us, level ('ERROR', 'WARNING', 'INFO', ...), tag (None untagged), text")
      .def_property_readonly(
          "dropouts",
          [](const FlightLog& l) {
            py::list out;
            for (const auto& d : l.dropouts) out.append(py::make_tuple(d.time_us, d.duration_ms));
            return out;
          },
          "(time_us, duration_ms) of each dropout")
      .def_property_readonly(
          "cut_end",
          [](const FlightLog& l) -> py::object {
            if (!l.cut_end) return py::none();
            return py::make_tuple(l.cut_end->offset, l.cut_end->missing);
          },
          "None, or (offset, missing bytes) of the last message when the file ends inside it (a cut log)")
      .def("__repr__", [](const FlightLog& l) {
        return "<hamr.FlightLog " + l.file + ": " + std::to_string(l.subscriptions.size()) + " topics>";
      });

  m.def("read_ulog", &read, py::arg("path"),
        "Reads a PX4 ULog file (str or os.PathLike): a hamr.FlightLog. Bad input raises hamr.InputError "
        "(docs/flightlog.md).");
}

}  // namespace hamr::python
