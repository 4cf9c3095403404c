#pragma once
/// @file airframe_test_paths.hpp
/// The directories the airframe tests read: the shipped airframes and the
/// test data (malformed and foreign URDF files).

#include <string>

namespace hamr::test {

inline const std::string kAirframes = std::string(HAMR_SOURCE_DIR) + "/airframes/";
inline const std::string kData = std::string(HAMR_SOURCE_DIR) + "/tests/airframe/data/";
inline constexpr double kPi = 3.14159265358979323846;

}  // namespace hamr::test
