#pragma once
/// @file airframe.hpp
/// The airframe model: the data that does not change during a flight, as read
/// from an airframe description (URDF + RotorS motor blocks) and composed into
/// the base-link frame.
///
/// Frames and signs (paper Section 2, docs/conventions.md): body frame x forward, y left,
/// z up. Per newton of thrust a rotor at r = p - c (c the centre of mass) with
/// unit thrust axis a produces the force a and the torque r x a + s kappa a,
/// where kappa = k_d/k_b (RotorS `momentConstant`, m) and s = +1 for a rotor
/// spinning clockwise seen from the tip of its axis (RotorS `cw`, the paper's
/// P rotors: the reaction torque is counter-clockwise), s = -1 for `ccw` (N).
/// For vertical rotors (a = +z) the torque column is [y, -x, s kappa], which is
/// eq. (29).

#include <Eigen/Core>
#include <string>
#include <vector>

namespace hamr {

/// Spin direction seen from the tip of the thrust axis (from above for a
/// vertical rotor). RotorS `turningDirection`.
enum class Spin { CW, CCW };

/// "cw" / "ccw".
const char* to_string(Spin s);

/// RotorS's defaults of the motor time constants (gazebo_motor_model.h) [s].
inline constexpr double kDefaultTimeConstantUp = 1.0 / 80.0;
inline constexpr double kDefaultTimeConstantDown = 1.0 / 40.0;

/// One rotor, in the base-link frame.
struct Rotor {
  int number = 0;                                      ///< 1-based rotor number (RotorS motorNumber + 1, or file order)
  std::string joint;                                   ///< URDF joint name carrying the rotor
  std::string link;                                    ///< URDF child link of that joint (the propeller)
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< hub position in the base frame [m]
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();     ///< unit thrust axis in the base frame
  Spin spin = Spin::CW;
  double k_b = 0.0;               ///< thrust factor, u_T = k_b Omega^2 [N s^2] (motorConstant)
  double yaw_ratio = 0.0;         ///< kappa = k_d / k_b [m] (momentConstant)
  double max_rot_velocity = 0.0;  ///< [rad/s] (maxRotVelocity)
  double u_max = 0.0;             ///< rated thrust limit k_b * maxRotVelocity^2 [N]
  double J_p = 0.0;               ///< rotating-part inertia about the axis [kg m^2]
  /// First-order rotor-speed response (RotorS timeConstantUp / timeConstantDown
  /// [s], optional in the motor block): the time constant while the speed
  /// rises / falls. Defaults are RotorS's own (gazebo_motor_model.h:
  /// kDefaultTimeConstantUp = 1/80 s, kDefaultTimeConstantDown = 1/40 s).
  /// Used only by the plant with motor dynamics (hamr::sim::MotorBank).
  double time_constant_up = kDefaultTimeConstantUp;
  double time_constant_down = kDefaultTimeConstantDown;

  /// +1 for CW (P rotors: positive reaction torque along the axis), -1 for CCW (N).
  double reaction_sign() const { return spin == Spin::CW ? 1.0 : -1.0; }
  /// Direction of the rotor's angular velocity along its axis: -1 for CW, +1 for CCW.
  /// Eq. (19): Omega_p = sum_i spin_sign_i * |Omega_i|.
  double spin_sign() const { return -reaction_sign(); }
};

/// Effectiveness matrix B_str (4 x n): rows T (force along body z), tau_x,
/// tau_y, tau_z per newton of rotor thrust. Eq. (29) for the reference airframe.
using EffectivenessMatrix = Eigen::Matrix<double, 4, Eigen::Dynamic>;
/// The full wrench map (6 x n): rows F_x, F_y, F_z, tau_x, tau_y, tau_z.
using WrenchMatrix = Eigen::Matrix<double, 6, Eigen::Dynamic>;

/// A loaded airframe. Immutable model data; built by load_airframe() or by
/// hand (then call finalize()).
struct Airframe {
  std::string name;                                   ///< URDF robot name
  std::string source_file;                            ///< file it was read from ("" when built in code)
  double mass = 0.0;                                  ///< composite mass of all links [kg]
  Eigen::Vector3d com = Eigen::Vector3d::Zero();      ///< composite centre of mass, base frame [m]
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  ///< composite inertia about the CoM, base axes [kg m^2]
  double gravity = 9.81;                              ///< [m/s^2]; not part of URDF, set by the caller
  std::vector<Rotor> rotors;                          ///< sorted by rotor number

  WrenchMatrix wrench;        ///< 6 x n, torques about the CoM (filled by finalize())
  EffectivenessMatrix B_str;  ///< 4 x n, rows 3..6 of wrench (filled by finalize())

  int rotor_count() const { return static_cast<int>(rotors.size()); }
  /// Hover point of the virtual control [m g, 0, 0, 0].
  Eigen::Vector4d hover_point() const { return {mass * gravity, 0.0, 0.0, 0.0}; }
  /// Rated thrust limits u_max per rotor [N].
  Eigen::VectorXd u_max() const;

  /// Recomputes wrench and B_str from rotors, com. Throws InputError when the
  /// data is impossible (non-unit axis, non-positive constants, < 4 rotors).
  void finalize();
};

/// The wrench column of one rotor about the point c (per newton of thrust).
Eigen::Matrix<double, 6, 1> wrench_column(const Rotor& r, const Eigen::Vector3d& c);

}  // namespace hamr
