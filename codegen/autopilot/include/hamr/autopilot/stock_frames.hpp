#pragma once
/// @file stock_frames.hpp
/// The autopilots' own standard frames, and the decision whether an airframe
/// is one of them (docs/export.md, "Stock frames and motor order").
///
/// A stock frame is the autopilot's table of motors in its own motor order:
/// per motor the arm angle (degrees clockwise from the nose seen from above,
/// ArduPilot's add_motor convention), the spin seen from above, the level
/// (upper or lower rotor of a coaxial pair, else single) and ArduPilot's
/// testing order. The tables are read from the autopilots' sources (cited per
/// table in stock_frames.cpp; the tests compare them with the literal
/// tables): PX4's multirotor geometries (src/lib/mixer/MultirotorMixer/
/// geometries/*.toml, the motor order of its airframes 4001 ... 12001),
/// ArduPilot's AP_MotorsMatrix.cpp setup_*_matrix, Betaflight's
/// mixer_init.c tables.
///
/// The decision, per autopilot, for an airframe with n rotors:
///  1. every rotor vertical (|horizontal part of the unit axis| <= tol),
///     equal rated thrust and equal momentConstant (|x / mean - 1| <= tol);
///  2. the horizontal positions about the centre of mass, divided by the mean
///     arm length L, each within tol of a stock motor's unit position (the
///     nearest; stock motors are at least 0.76 apart, so the nearest is
///     unique), the same stock position for no two rotors except a coaxial
///     pair; a coaxial pair takes the stock pair's two motors by spin;
///  3. spins: each rotor's spin the stock motor's (a match), or every spin
///     the opposite (mirrored: refused by the export unless asked); a mix of
///     both is no match. Coaxial frames are matched by spin, so a pair whose
///     upper and lower rotors are swapped relative to the stock diagram is
///     still the stock frame (its mix does not see z) and is reported.
/// The deviation is the largest of the relative quantities in 1 and 2 (max
/// over rotors, so symmetric inputs give symmetric answers). tol =
/// kStockTolerance. A deviation within kStockPrecision (the file's six
/// significant digits, the verdict rule's delta, docs/verdict_rule.md) is
/// reported as an exact match; one within kStockPrecision of tol is on the
/// tolerance boundary and not a match (as the verdict rule's boundary is not
/// controllable), reported as such.

#include <optional>
#include <string>
#include <vector>

#include "hamr/airframe/airframe.hpp"
#include "hamr/autopilot/autopilot_frames.hpp"

namespace hamr::autopilot {

/// Positions, axes, thrusts and moment constants within 1% (relative) of the stock frame.
inline constexpr double kStockTolerance = 0.01;
/// What the data's precision decides: six significant digits (5e-6) rounded per coordinate, doubled.
inline constexpr double kStockPrecision = 1e-5;

enum class MotorOrder { Stock, Urdf };

/// "stock", "urdf" (the --motor-order names).
const char* to_string(MotorOrder o);

/// The inverse; throws hamr::InputError("", "--motor-order NAME", ...) for any other name.
MotorOrder parse_motor_order(const std::string& name);

/// Level of a rotor in a coaxial pair.
enum class Level { Single, Upper, Lower };

struct StockMotor {
  double angle_deg;   ///< arm angle, clockwise from the nose seen from above
  Spin spin;          ///< seen from above (RotorS 'cw' = clockwise seen from above for a vertical rotor)
  Level level;        ///< Upper/Lower for coaxial frames
  int testing_order;  ///< ArduPilot's testing order (1-based), 0 for the others
};

struct StockFrame {
  Autopilot autopilot;
  const char* name;        ///< "quad X", "hexa +", "coaxial X8", "Y6", ...
  const char* builtin;     ///< how the autopilot selects it, e.g. "FRAME_CLASS 1 (QUAD), FRAME_TYPE 1 (X)"
  const char* source;      ///< where the table is, e.g. "AP_MotorsMatrix.cpp setup_quad_matrix"
  int frame_class = -1;    ///< ArduPilot FRAME_CLASS, -1 for the others
  int frame_type = -1;     ///< ArduPilot FRAME_TYPE, -1 for the others
  const char* mixer = "";  ///< Betaflight `mixer` name ("" for the others)
  bool builtin_mix_equals_geometry = true;  ///< false: Betaflight's Y6 (MultiWii's roll and pitch scaled apart)
  bool reversed = false;           ///< ArduPilot's variant of another frame with every spin reversed (H, PLUSREV)
  std::vector<StockMotor> motors;  ///< in the autopilot's motor order (motor 1 first)
};

/// The stock frames of an autopilot, preferred first (ArduPilot's X before BF_X, ...).
const std::vector<StockFrame>& stock_frames(Autopilot autopilot);

/// The unit position of a stock motor in hamr's frame (x forward, y left).
Eigen::Vector2d stock_position(const StockMotor& m);

/// The outcome for one autopilot.
struct StockMatch {
  const StockFrame* frame = nullptr;    ///< the matched frame; nullptr: custom
  bool mirrored = false;                ///< every spin opposite to the frame's (frame is set)
  std::vector<int> motor_of_rotor;      ///< rotor index -> motor index (0-based), when frame is set
  std::vector<int> rotor_of_motor;      ///< motor index -> rotor index
  std::vector<int> level_swapped;       ///< motors (0-based) whose rotor's level differs from the stock diagram's
  double deviation = 0.0;               ///< of the matched frame, or of the closest frame
  bool exact = false;                   ///< deviation <= kStockPrecision
  bool boundary = false;                ///< the closest frame is within kStockPrecision of the tolerance
  const StockFrame* closest = nullptr;  ///< the closest frame of the right rotor count (when frame is null)
  std::string why_not;                  ///< for a custom airframe: what differs from the closest frame
};

/// The decision above for the autopilot's frames. A mirrored match is
/// returned only when no frame matches directly; ArduPilot's reversed
/// variants (QUAD H, PLUSREV, OCTAQUAD H) are the match of a mirrored
/// airframe when `allow_mirrored`, else the plain frame with mirrored = true.
StockMatch match_stock_frame(const Airframe& a, Autopilot autopilot, bool allow_mirrored = false);

/// ArduPilot's testing order for any airframe: clockwise from the nose seen
/// from above, starting at the front (angle 0 first, then increasing
/// clockwise angle), the upper rotor of a coaxial pair before the lower one;
/// 1-based, one per rotor. Angles within kStockPrecision rad are one arm.
std::vector<int> clockwise_testing_order(const Airframe& a);

/// The motor plan of an export: which rotor drives which motor/output.
struct MotorPlan {
  MotorOrder order = MotorOrder::Urdf;
  StockMatch match;                 ///< always computed
  std::vector<int> rotor_of_motor;  ///< motor index -> rotor index (identity for URDF order)
  bool stock() const { return order == MotorOrder::Stock && match.frame != nullptr; }
};

/// The options of `hamr export` that the writers take.
struct ExportOptions {
  /// The library's default is the URDF's numbering (rotor i = motor i), which
  /// the PX4 import's round trip relies on; `hamr export` defaults to Stock.
  MotorOrder motor_order = MotorOrder::Urdf;
  /// Accept an airframe whose spins are the mirror of a stock frame's
  /// (--mirrored-spins); refused otherwise with Stock order.
  bool allow_mirrored = false;
};

/// The plan for the autopilot. Throws hamr::InputError(airframe file,
/// "--motor-order stock", ...) for a mirrored airframe without allow_mirrored.
MotorPlan plan_motors(const Airframe& a, Autopilot autopilot, const ExportOptions& options);

/// Header-comment lines (each starting with `prefix`): the frame decision
/// and the table "URDF rotor -> autopilot motor -> output" (with ArduPilot's
/// testing order for ArduPilot).
std::string motor_table_comment(const Airframe& a, Autopilot autopilot, const MotorPlan& plan,
                                const std::string& prefix);

/// The airframe with its rotors in the plan's motor order (rotor k of the
/// result is motor k): what the writers export.
Airframe in_motor_order(const Airframe& a, const MotorPlan& plan);

}  // namespace hamr::autopilot
