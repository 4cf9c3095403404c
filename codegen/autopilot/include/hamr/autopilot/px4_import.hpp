#pragma once
/// @file px4_import.hpp
/// The inverse of px4_parameters.hpp: a hamr airframe (URDF with RotorS motor
/// blocks, docs/airframes.md) from PX4's control-allocation parameters, as a
/// QGroundControl parameter file (qgc_parameter_file.hpp) or a flight log
/// gives them. `hamr import --format px4` (docs/export.md, "Import from PX4").
///
/// Per rotor i = 0 .. CA_ROTOR_COUNT-1 (hamr rotor i + 1), inverting the
/// export's conventions exactly:
///   position  r = from_frd(CA_ROTOR{i}_PX/PY/PZ) = (PX, -PY, -PZ), about the
///             centre of mass (the URDF's origin, where all the mass is);
///   axis      a = from_frd(AX, AY, AZ) (the loader normalises it, as PX4
///             does: "only the direction is considered");
///   u_max     = CT [N] (PX4's thrust at full command), written as
///             motorConstant = CT / w^2 and maxRotVelocity = w
///             (Px4ImportOptions::max_rot_velocity; PX4 has no rotor speed);
///   spin      px4_spin(KM): ccw for KM > 0, cw for KM < 0;
///   kappa     momentConstant = |KM| [m].
/// So the imported airframe's B_str is the exported one (up to PX4's float32
/// storage of the numbers) and so are its verdicts, for the same mass.
///
/// What PX4's parameters do not hold:
///   mass      Px4ImportOptions::mass, else from MPC_THR_HOVER h, the
///             collective thrust that hovers as a fraction of full thrust:
///             m g = h sum_i CT_i a_z,i (a_z,i the upward share of rotor i's
///             unit axis; sum_i CT_i for vertical rotors). This holds when
///             PX4's thrust model is right: PX4 allocates normalised thrust
///             linearly (each motor of equal vertical rotors gets h,
///             ControlAllocationPseudoInverse::updateControlAllocationMatrixScale)
///             and THR_MDL_FAC f maps that thrust fraction to the motor
///             signal s by f s^2 + (1 - f) s = h (the output driver,
///             src/lib/mixer_module/motor_params.c). With f describing the
///             motors, h is a thrust fraction; with f = 0 on motors whose
///             real thrust curve is quadratic-ish (f_true > 0), h is a signal
///             fraction, the true thrust fraction is f_true h^2 + (1 - f_true) h
///             < h, and the mass comes out too large by the ratio. Unequal
///             rotors make PX4's command differ per motor; the formula is
///             then an approximation. MPC_THR_HOVER within [0.1, 0.8]
///             (PX4's multicopter_position_control_params.yaml).
///   inertia   Px4ImportOptions::inertia (principal moments, body axes), else
///             estimated: the mass as n equal point masses at the rotor hubs,
///             I = (m/n) sum_i (|r_i|^2 E - r_i r_i^T). It changes neither
///             B_str nor any controllability verdict (they depend on the
///             geometry, u_max, kappa and m g only), only the flight.
///   J_p       0 (no propeller inertia: the rotor links carry no mass and no
///             inertia, so the gyroscopic torque of eq. (19) is left out).
///   time constants: RotorS's defaults (Rotor::time_constant_up/down).
///
/// Refused, each with hamr::InputError(source, element, problem), element the
/// parameter name (or the option): CA_AIRFRAME other than 0 (Multirotor)
/// where given; CA_ROTOR_COUNT missing, not a whole number in [1, 12]
/// (kPx4MaxRotors), or below 4 (hamr's airframes have at least 4 rotors); a
/// rotor parameter missing, not finite or outside module.yaml's range
/// (px4_parameters.hpp); a zero axis (length below limits::kMinAxisLength);
/// CT <= 0 (or below what motorConstant can hold); KM = 0 (no reaction
/// torque, no spin direction); no mass (neither the option nor
/// MPC_THR_HOVER), MPC_THR_HOVER outside its range, a mass outside
/// limits::kAirframeMass or too heavy to hover; THR_MDL_FAC, where given, not
/// within [0, 1]; an inertia outside limits::kInertia; a name that cannot be
/// a file name.
///
/// Names: the robot name is the file-name part (hamr::file_name_part,
/// [A-Za-z0-9_-]) of Px4ImportOptions::name, else of the source file's stem,
/// so nothing from the file reaches the URDF but that name and numbers.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "hamr/airframe/airframe.hpp"
#include "hamr/autopilot/qgc_parameter_file.hpp"

namespace hamr::autopilot {

/// MPC_THR_HOVER's range (PX4 src/modules/mc_pos_control/
/// multicopter_position_control_params.yaml).
inline constexpr double kPx4MinHoverThrust = 0.1;
inline constexpr double kPx4MaxHoverThrust = 0.8;

struct Px4ImportOptions {
  /// The robot name (--name), through hamr::file_name_part (an empty name is
  /// refused); not given: the stem of the source file name ("px4_airframe"
  /// for an empty source).
  std::optional<std::string> name;
  /// The composite mass [kg] (--mass); empty: from MPC_THR_HOVER.
  std::optional<double> mass;
  /// Principal moments of inertia about the centre of mass, body axes
  /// [kg m^2] (--inertia); empty: the point-mass estimate.
  std::optional<Eigen::Vector3d> inertia;
  /// [m/s^2]: the mass from MPC_THR_HOVER, the hover check and the loaded
  /// airframe's gravity; within limits::kGravity (std::invalid_argument).
  double gravity = 9.81;
  /// maxRotVelocity [rad/s] of every rotor (motorConstant = CT / it^2); within
  /// limits::kMaxRotVelocity (std::invalid_argument). 1000 rad/s: the rotor
  /// speed of PX4's Gazebo x500 model.
  double max_rot_velocity = 1000.0;
};

struct ImportedAirframe {
  std::string name;                     ///< robot name, [A-Za-z0-9_-], 1 to 64 characters
  std::string file_name;                ///< name + ".urdf"
  std::string urdf;                     ///< the URDF text (what `hamr import` writes)
  Airframe airframe;                    ///< the URDF loaded (load_airframe_from_string, source_file = source)
  bool mass_from_hover_thrust = false;  ///< the mass came from MPC_THR_HOVER (not the option)
  bool inertia_estimated = false;       ///< the inertia is the point-mass estimate (not the option)
};

/// The names of the parameters the import needs that `params` lacks, in the
/// order the import reads them: CA_ROTOR_COUNT; when it is a whole number in
/// [1, 12], CA_ROTOR{i}_PX, _PY, _PZ, _AX, _AY, _AZ, _CT, _KM for every
/// rotor i; MPC_THR_HOVER unless options.mass is given. Empty when every
/// required parameter is present (their values may still be refused). For
/// callers that can offer another source ("the log has no CA_ROTOR_COUNT:
/// pass --airframe").
std::vector<std::string> px4_missing_parameters(const Px4ParameterSet& params, const Px4ImportOptions& options = {});

/// The airframe of a PX4 parameter set; `source` (a file name) names it in
/// messages and in Airframe::source_file. Throws hamr::InputError for every
/// refusal above; std::invalid_argument for options.gravity or
/// options.max_rot_velocity outside their limits.
ImportedAirframe import_px4_airframe(const Px4ParameterSet& params, const std::string& source,
                                     const Px4ImportOptions& options = {});

}  // namespace hamr::autopilot
