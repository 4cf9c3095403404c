// PX4 topic layouts: see px4_topics.hpp. Each text is the body of the
// format message of that topic in tests/flightlog/data/sample_px4_events.ulg
// (PX4 v1.15 development, SITL), byte for byte.
#include "hamr/flightlog/px4_topics.hpp"

namespace hamr::flightlog::px4 {

Format actuator_motors() {
  return parse_format(
      "actuator_motors:uint64_t timestamp;uint64_t timestamp_sample;float[12] control;"
      "uint16_t reversible_flags;uint8_t[6] _padding0;");
}

Format actuator_outputs() {
  return parse_format("actuator_outputs:uint64_t timestamp;uint32_t noutputs;float[16] output;uint8_t[4] _padding0;");
}

Format vehicle_attitude() {
  return parse_format(
      "vehicle_attitude:uint64_t timestamp;uint64_t timestamp_sample;float[4] q;float[4] delta_q_reset;"
      "uint8_t quat_reset_counter;uint8_t[7] _padding0;");
}

Format vehicle_local_position() {
  return parse_format(
      "vehicle_local_position:uint64_t timestamp;uint64_t timestamp_sample;uint64_t ref_timestamp;"
      "double ref_lat;double ref_lon;float x;float y;float z;float[2] delta_xy;float delta_z;float vx;"
      "float vy;float vz;float z_deriv;float[2] delta_vxy;float delta_vz;float ax;float ay;float az;"
      "float heading;float heading_var;float unaided_heading;float delta_heading;float tilt_var;"
      "float ref_alt;float dist_bottom;float eph;float epv;float evh;float evv;float vxy_max;"
      "float vz_max;float hagl_min;float hagl_max;bool xy_valid;bool z_valid;bool v_xy_valid;"
      "bool v_z_valid;uint8_t xy_reset_counter;uint8_t z_reset_counter;uint8_t vxy_reset_counter;"
      "uint8_t vz_reset_counter;uint8_t heading_reset_counter;bool heading_good_for_control;"
      "bool xy_global;bool z_global;bool dist_bottom_valid;uint8_t dist_bottom_sensor_bitfield;"
      "bool dead_reckoning;uint8_t[5] _padding0;");
}

Format esc_report() {
  return parse_format(
      "esc_report:uint64_t timestamp;uint32_t esc_errorcount;int32_t esc_rpm;float esc_voltage;"
      "float esc_current;float esc_temperature;uint16_t failures;uint8_t esc_address;"
      "uint8_t esc_cmdcount;uint8_t esc_state;uint8_t actuator_function;int8_t esc_power;"
      "uint8_t[5] _padding0;");
}

Format esc_status() {
  return parse_format(
      "esc_status:uint64_t timestamp;uint16_t counter;uint8_t esc_count;uint8_t esc_connectiontype;"
      "uint8_t esc_online_flags;uint8_t esc_armed_flags;uint8_t[2] _padding0;esc_report[8] esc;");
}

Format failure_detector_status() {
  return parse_format(
      "failure_detector_status:uint64_t timestamp;float imbalanced_prop_metric;"
      "uint16_t motor_failure_mask;bool fd_roll;bool fd_pitch;bool fd_alt;bool fd_ext;bool fd_arm_escs;"
      "bool fd_battery;bool fd_imbalanced_prop;bool fd_motor;uint8_t[2] _padding0;");
}

Format actuator_armed() {
  return parse_format(
      "actuator_armed:uint64_t timestamp;bool armed;bool prearmed;bool ready_to_arm;bool lockdown;"
      "bool manual_lockdown;bool force_failsafe;bool in_esc_calibration_mode;uint8_t[1] _padding0;");
}

Format vehicle_land_detected() {
  return parse_format(
      "vehicle_land_detected:uint64_t timestamp;bool freefall;bool ground_contact;bool maybe_landed;bool landed;"
      "bool in_ground_effect;bool in_descend;bool has_low_throttle;bool vertical_movement;bool horizontal_movement;"
      "bool rotational_movement;bool close_to_ground_or_skipped_check;bool at_rest;uint8_t[4] _padding0;");
}

std::vector<Format> all_formats() {
  return {esc_report(),
          esc_status(),
          actuator_motors(),
          actuator_outputs(),
          vehicle_attitude(),
          vehicle_local_position(),
          failure_detector_status(),
          actuator_armed(),
          vehicle_land_detected()};
}

}  // namespace hamr::flightlog::px4
