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
///
/// The model, precisely (frames as in airframe.hpp, docs/conventions.md):
///  - Base frame = the URDF root link's frame. A joint places its child frame
///    at T_parent * T(origin), T(origin) = (R, xyz), R = Rz(yaw) Ry(pitch)
///    Rx(roll). Unrotated origins (rpy = 0 0 0) are composed by additions only,
///    so symmetric decimal positions stay exactly symmetric.
///  - Rotors are the joints named by a plugin whose filename contains
///    "rotors_gazebo_motor_model" (never chosen by joint type). The joint must
///    be `continuous` or `revolute` (a fixed joint has no spin axis) and must
///    have an explicit `<axis>` (URDF's silent default 1 0 0 is refused).
///    position = the joint frame origin in the base frame; axis = the joint
///    axis rotated into the base frame, normalised. `linkName`, if given, must
///    be the joint's child link.
///  - u_max = motorConstant * maxRotVelocity^2 [N]; yaw_ratio = momentConstant.
///  - Numbers: every number the model uses (origins, axes, masses, inertias,
///    the RotorS constants, motorNumber) is read in the strict syntax of
///    hamr/core/number.hpp (the whole text one decimal number; nan, inf,
///    1e999, 0x10, 1.0abc are rejected) and must lie within its plausibility
///    limit of hamr/core/input_limits.hpp (e.g. coordinates within 1 km,
///    masses up to 1000 t), as must the derived values (link positions
///    composed through the tree, the composite mass, u_max), so that no
///    product of the later stages overflows. An element urdfdom reads once
///    (<origin>, <axis>, <inertial>, <mass>, <inertia>, <parent>, <child>)
///    may appear once.
///  - Size: the file is read by hamr::read_input_file (a regular file of at
///    most limits::kAirframeFile.max_bytes); at most LoadOptions::max_links
///    (limits::kMaxLinks) links and joints, at most kMaxRotors rotors. Loading is linear in the links
///    and joints, however deep the joint tree.
///  - J_p = a^T I a, I the rotor child link's inertia about its CoM (the link
///    must have an `<inertial>`), a the unit axis in the link frame.
///  - Composite: M = sum m_i, c = sum m_i c_i / M and
///    I = sum_i [R_i I_i R_i^T + m_i (|d_i|^2 E - d_i d_i^T)], d_i = c_i - c,
///    over every link with an `<inertial>` (its origin composed into the base
///    frame). The sums are exact (hamr::exact::exact_sum), rounded once.
///  - Numbering: rotor number = motorNumber + 1 when every block has one
///    (0..n-1, each once); file order of the plugin blocks when none has one.
///  - At least 4 rotors, and the rotors must be able to lift the airframe:
///    sum_i u_max,i a_z,i >= M g.
///
/// urdfdom's console_bridge output is captured while parsing (the handler is
/// process-global: loads are serialised by a mutex and restore the previous
/// handler and log level).

#include <cstddef>
#include <string>

#include "hamr/airframe/airframe.hpp"
#include "hamr/core/input_limits.hpp"

namespace hamr {

struct LoadOptions {
  double gravity = 9.81;  ///< [m/s^2], stored in Airframe::gravity; within limits::kGravity
  /// The most <link> and the most <joint> elements accepted (each).
  std::size_t max_links = limits::kMaxLinks;
};

/// Loads and validates an airframe. Throws hamr::InputError naming the file,
/// the element and the problem for every malformed input (not XML, not URDF,
/// a motor block naming a missing joint, duplicate rotors, missing, negative,
/// NaN or infinite constants, numbers outside their limits, unknown
/// turningDirection, fewer than 4 rotors, an airframe whose rotors cannot
/// lift it at full speed; for load_airframe also a file that is not a
/// regular file or is too large).
/// Throws std::invalid_argument for options.gravity outside limits::kGravity.
Airframe load_airframe(const std::string& path, const LoadOptions& options = {});

/// The same from a string (path is used only in error messages and stored in
/// Airframe::source_file).
Airframe load_airframe_from_string(const std::string& urdf_xml, const std::string& path,
                                   const LoadOptions& options = {});

}  // namespace hamr
