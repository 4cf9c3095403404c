#pragma once
/// @file ardupilot_script.hpp
/// The airframe as an ArduPilot scripted motor matrix: a Lua script for
/// FRAME_CLASS 15 (MOTOR_FRAME_SCRIPTING_MATRIX: AP_MotorsMatrix::init does
/// nothing and waits for the script) in the form of ArduPilot's own examples
/// (libraries/AP_Scripting/examples/MotorMatrix_setup.lua,
/// MotorMatrix_fault_tolerant_hex.lua), through the bindings of
/// libraries/AP_Scripting/generator/description/bindings.desc:
///     MotorsMatrix:add_motor_raw(motor, roll, pitch, yaw, testing_order)
///     MotorsMatrix:set_throttle_factor(motor, throttle)   (when not 1)
///     assert(MotorsMatrix:init(n), ...)
/// motor = the plan's motor number - 1 (stock_frames.hpp: ArduPilot's own
/// numbering for a stock frame with MotorOrder::Stock, else the URDF's),
/// output function Motor<motor+1>; testing order = the stock frame's, else
/// clockwise from the front (clockwise_testing_order), as ArduPilot's frames.
/// Beside it a .parm file (ardupilot_parameters): FRAME_CLASS 15 and
/// SCR_ENABLE 1, or for a stock frame FRAME_CLASS / FRAME_TYPE of
/// ArduPilot's own frame and no script; SERVOn_FUNCTION = Motor n. The factors are autopilot_mix(c, ArduPilot):
/// the decoupled mix in ArduPilot's axes [throttle, roll, pitch, yaw] =
/// [T, tau_x, -tau_y, -tau_z] (roll right, nose up, nose right positive),
/// normalised as AP_MotorsMatrix::normalise_rpy_factors does it (so
/// ArduPilot's own normalisation in init() leaves them unchanged). Values are
/// float32 in shortest round-trip form.
///
/// What the matrix cannot hold: lateral force. For tilted rotors the header
/// lists the horizontal force each unit command produces (horizontal_force),
/// which ArduPilot neither models nor compensates; torques and vertical
/// thrust include the tilt. More than AP_MOTORS_MAX_NUM_MOTORS = 32 motors
/// (libraries/AP_Motors/AP_Motors_config.h with scripting) is refused.

#include <string>

#include "hamr/autopilot/stock_frames.hpp"
#include "hamr/compiler/compiled_airframe.hpp"

namespace hamr::autopilot {

/// AP_MOTORS_MAX_NUM_MOTORS with scripting enabled (AP_Motors_config.h).
inline constexpr int kArduPilotMaxMotors = 32;

/// SERVOn_FUNCTION of motor k (1-based): Motor1..8 = 33..40, Motor9..12 =
/// 82..85, Motor13..32 = 160..179 (libraries/SRV_Channel/SRV_Channel.h).
int ardupilot_motor_function(int motor);

/// Whether the export needs the script: false for a stock frame in stock order.
bool ardupilot_needs_script(const CompiledAirframe& c, const ExportOptions& options = {});

/// The Lua script in the plan's motor order. Throws hamr::InputError (the
/// airframe file, "--format ardupilot", the problem) for more than 32 rotors
/// or an airframe without a decoupled mix (autopilot_mix); plan_motors'
/// refusal of mirrored spins.
std::string ardupilot_script(const CompiledAirframe& c, const ExportOptions& options = {});

/// The .parm file: FRAME_CLASS (15, or the stock class and FRAME_TYPE),
/// SCR_ENABLE 1 for the script, SERVOn_FUNCTION = Motor n for n = 1 .. rotors.
std::string ardupilot_parameters(const CompiledAirframe& c, const ExportOptions& options = {});

}  // namespace hamr::autopilot
