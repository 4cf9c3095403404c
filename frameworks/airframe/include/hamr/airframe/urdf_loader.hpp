#pragma once
/// @file urdf_loader.hpp
/// Reads an airframe from a URDF file whose rotors are described the RotorS
/// way: one `<gazebo><plugin filename="librotors_gazebo_motor_model.so">` block
/// per rotor with jointName, turningDirection (cw|ccw), motorConstant (k_b),
/// momentConstant (k_d/k_b), maxRotVelocity and optional motorNumber.
///
/// Rotor position and thrust axis come from the rotor joint's origin and axis
/// composed through the kinematic tree into the base-link frame. Mass, centre
/// of mass and inertia are the composite of all links. J_p is the rotor link's
/// inertia about the rotor axis.

#include <string>

#include "hamr/airframe/airframe.hpp"

namespace hamr {

struct LoadOptions {
  double gravity = 9.81;   ///< [m/s^2], stored in Airframe::gravity
};

/// Loads and validates an airframe. Throws hamr::InputError naming the file,
/// the element and the problem for every malformed input (not XML, not URDF,
/// a motor block naming a missing joint, duplicate rotors, missing, negative,
/// NaN or infinite constants, unknown turningDirection, fewer than 4 rotors,
/// an airframe whose rotors cannot lift it at full speed).
Airframe load_airframe(const std::string& path, const LoadOptions& options = {});

/// The same from a string (path is used only in error messages).
Airframe load_airframe_from_string(const std::string& urdf_xml, const std::string& path,
                                   const LoadOptions& options = {});

}  // namespace hamr
