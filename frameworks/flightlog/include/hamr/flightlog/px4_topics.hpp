#pragma once
/// @file px4_topics.hpp
/// PX4's uORB topics as PX4 logs them, for writing hamr runs as ULog files
/// that PX4's tools (Flight Review, PlotJuggler, pyulog) show like a PX4
/// flight. The layouts are copied from the format messages of a real PX4 log
/// (tests/flightlog/data/sample_px4_events.ulg: SITL, PX4 v1.15 development,
/// commit cb09dde6), not from the .msg files: PX4's message generator sorts
/// the fields by size and adds _padding fields, and the log holds the result
/// (so actuator_motors has control[12] before reversible_flags).
///
///   actuator_motors          timestamp, timestamp_sample, control[12] (thrust per
///                            motor in [-1, 1]; NaN: stopped or unused), reversible_flags
///   actuator_outputs         timestamp, noutputs, output[16] (in output units, PWM us)
///   vehicle_attitude         timestamp, timestamp_sample, q[4] (Hamilton, w first,
///                            body FRD to NED), delta_q_reset[4], quat_reset_counter
///   vehicle_local_position   timestamp, ..., x y z (NED, m), vx vy vz (m/s),
///                            ax ay az (m/s^2), heading (rad), validity flags, ...
///   esc_report, esc_status   ESC telemetry: esc_status holds esc_report[8] esc
///                            (esc_rpm, esc_voltage, esc_current, failures, ...)
///   failure_detector_status  PX4's failure detector: motor_failure_mask (bit i:
///                            motor i + 1 failed), fd_motor, fd_roll, fd_pitch, ...
///   actuator_armed           armed, prearmed, ready_to_arm, lockdown, ...
///   vehicle_land_detected    landed, maybe_landed, ground_contact, freefall, ...
///                            (the land detector: landed false = in the air)
///
/// Use: w.add_format(px4::actuator_motors()) (esc_report before esc_status),
/// msg = w.subscribe("actuator_motors"), then fill a Row by field name
/// (row.set("control[0]", u)) or append(msg, t, values) in the column order
/// of UlogWriter::value_columns(msg). hamr's frames are not PX4's: the
/// caller converts (PX4: NED world, FRD body).

#include <vector>

#include "hamr/flightlog/ulog_format.hpp"

namespace hamr::flightlog::px4 {

Format actuator_motors();
Format actuator_outputs();
Format vehicle_attitude();
Format vehicle_local_position();
Format esc_report();
Format esc_status();  ///< nests esc_report: add that first
Format failure_detector_status();
Format actuator_armed();
Format vehicle_land_detected();

/// All of the above, nested formats first (ready for UlogWriter::add_format).
std::vector<Format> all_formats();

}  // namespace hamr::flightlog::px4
