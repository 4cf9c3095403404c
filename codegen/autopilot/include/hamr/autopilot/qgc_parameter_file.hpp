#pragma once
/// @file qgc_parameter_file.hpp
/// Reading a QGroundControl parameter file (.params), the format
/// px4_parameters() writes and QGroundControl saves (src/FactSystem/
/// ParameterManager.cc, writeParametersToStream / readParametersFromStream),
/// into a PX4 parameter set name -> value: the input of the PX4 import
/// (px4_import.hpp). A flight log's parameters (ULog) give the same map.
///
/// The format, line by line (a line ends with LF or CR LF):
///   - a line starting with '#' is a comment; an empty line is skipped;
///   - every other line is VEHICLE_ID<TAB>COMPONENT_ID<TAB>NAME<TAB>VALUE<TAB>TYPE:
///       VEHICLE_ID    the MAVLink system id, a whole number in [1, 255], the
///                     same on every line (one file is one vehicle;
///                     QGroundControl refuses a file of another system id);
///       COMPONENT_ID  a whole number in [0, 255] (1: the autopilot);
///       NAME          1 to 16 characters A-Z a-z 0-9 _ (MAVLink's param_id
///                     holds 16), each name once in the file;
///       VALUE         in hamr's one number syntax (hamr/core/number.hpp):
///                     for TYPE 6 (MAV_PARAM_TYPE_INT32) a whole number in
///                     [-2^31, 2^31 - 1], for TYPE 9 (MAV_PARAM_TYPE_REAL32)
///                     a real of float32 range (|v| <= 3.4028235e38);
///       TYPE          6 or 9, the two types PX4 uses.
/// The file is read through hamr::read_input_file (a regular file of at most
/// limits::kParameterFile.max_bytes). Every bad line is one
/// hamr::InputError(file, "line N", problem); a file without a parameter line
/// is refused too.

#include <map>
#include <set>
#include <string>
#include <string_view>

namespace hamr::autopilot {

/// A PX4 parameter set: parameter name -> value (INT32 values as whole
/// doubles, REAL32 values as read).
using Px4ParameterSet = std::map<std::string, double>;

/// The longest parameter name of MAVLink (PARAM_VALUE.param_id, char[16]).
inline constexpr std::size_t kMaxParameterName = 16;

/// The parameters of a parameter file's text; `source` names the file in
/// messages. Throws hamr::InputError as described above. With `integers`,
/// the names of the INT32 (TYPE 6) parameters are added to it.
Px4ParameterSet parse_qgc_parameters(std::string_view text, const std::string& source,
                                     std::set<std::string>* integers = nullptr);

/// The same for the file at `path` (read by hamr::read_input_file).
Px4ParameterSet read_qgc_parameter_file(const std::string& path);

}  // namespace hamr::autopilot
