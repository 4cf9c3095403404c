#pragma once
/// @file flight_thrusts.hpp
/// The rotor thrusts of a PX4 flight log's flight: what `hamr assess`
/// replays the reliability model (34)-(37) on (docs/assess.md).
///
/// Thrusts, rotor i (0-based) read from channel c_i (ThrustOptions::motors,
/// 1-based; default c_i = i + 1, PX4's "Motor i+1", which is CA_ROTOR{i}):
///  - actuator_motors (instance 0), when the log has rows of it: PX4's
///    normalised thrust (the allocation's output, before the thrust model),
///      u_i = clamp(control[c_i - 1], 0, 1) u_max,i,
///    u_max,i the rotor's thrust at full command (CA_ROTOR{i}_CT);
///  - else actuator_outputs (instance 0), the output signal in PWM us, through
///    PX4's thrust model (src/lib/mixer_module/motor_params.c, THR_MDL_FAC:
///    "rel_thrust = factor * rel_signal^2 + (1-factor) * rel_signal"):
///      s = clamp((pwm - min_c) / (max_c - min_c), 0, 1),
///      u_i = (f s^2 + (1 - f) s) u_max,i,   f = THR_MDL_FAC (0 when absent),
///    min_c, max_c the first of PWM_MAIN_MIN{c} / PWM_MAIN_MAX{c} when >= 0
///    (older PX4 writes -1 there for "the global one"), PWM_MAIN_MIN /
///    PWM_MAIN_MAX, PWM_MIN / PWM_MAX (older PX4), 1000 / 2000 us (PX4's
///    defaults). A disarmed output (PWM_MAIN_DIS, 900 us) reads as 0.
/// A NaN in a channel read (PX4: a stopped or unused motor) is thrust 0;
/// values outside [0, 1] are clamped; both counted per rotor.
///
/// The flight interval: armed (actuator_armed.armed) and in the air
/// (vehicle_land_detected.landed false), each as its latest row says (before
/// its first row: disarmed, landed); a topic the log lacks is left out of the
/// rule, and without both the whole log is the flight. The interval runs from
/// the first moment of flight to the last (a landing and take-off in between
/// is kept, its time on the ground counted and reported); the samples are the
/// thrust rows inside it, ends included.
///
/// Timestamps: rows whose timestamp does not increase are dropped and
/// counted. The periods between samples give the rate statistics; a period
/// longer than kGapFactor times the median is a gap (reported: count, longest,
/// total). The model is integrated across a gap like across any sample
/// interval: the thrust linear between the samples on either side. The log's
/// dropouts ('O') inside the interval are counted too.
///
/// Failures: failure_detector_status.motor_failure_mask (bit b: PX4's motor b
/// + 1): a rotor is failed from the first row that sets its bit (R_i = 0 from
/// then on, as hamr's prognostics do for a diagnosed rotor); with
/// actuator_motors bit b is the rotor read from channel b + 1, with
/// actuator_outputs rotor b + 1. A bit set before the interval counts from its
/// start.
///
/// Bad input, hamr::InputError(log file, element, problem): no thrust topic,
/// no flight, --motors of the wrong length, with a channel repeated or past
/// the topic's channels (12 motors; the outputs' largest noutputs), a rotor
/// whose channel is NaN in every sample of the flight, fewer than 2 samples,
/// more than limits::kMaxAssessSamples, PWM_MAIN_MAX not above PWM_MAIN_MIN,
/// THR_MDL_FAC outside [0, 1].

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "hamr/core/rotor_set.hpp"
#include "hamr/flightlog/ulog_reader.hpp"

namespace hamr::assess {

/// A sample period longer than this many median periods is a gap.
inline constexpr double kGapFactor = 10.0;

struct ThrustOptions {
  /// Channel (1-based) of each rotor; empty: rotor i reads channel i.
  std::vector<int> motors;
};

/// Where the thrusts came from and how they were read.
struct ThrustSource {
  std::string topic;          ///< "actuator_motors" | "actuator_outputs"
  std::vector<int> channels;  ///< 1-based channel of each rotor
  // actuator_outputs only:
  std::vector<double> pwm_min, pwm_max;                 ///< per rotor [us]
  std::vector<std::string> pwm_min_from, pwm_max_from;  ///< the parameter each came from, or "default"
  double thrust_model_factor = 0.0;                     ///< THR_MDL_FAC
  bool thrust_model_factor_given = false;
};

struct FlightInterval {
  std::uint64_t log_start_us = 0;          ///< the log header's start time
  std::uint64_t start_us = 0, end_us = 0;  ///< log timestamps
  std::string rule;                        ///< what decided it (a sentence)
  int segments = 0;                        ///< stretches of flight inside it
  double on_ground = 0.0;                  ///< time inside it not in flight [s]
  double duration() const { return 1e-6 * static_cast<double>(end_us - start_us); }
};

struct SampleStatistics {
  std::size_t topic_rows = 0;                                      ///< rows of the thrust topic in the log
  std::size_t interval_rows = 0;                                   ///< of them inside the interval
  std::size_t non_increasing = 0;                                  ///< dropped: timestamp not after the previous row's
  std::vector<std::size_t> nan;                                    ///< per rotor: NaN read as thrust 0
  std::vector<std::size_t> clamped;                                ///< per rotor: normalised value outside [0, 1]
  double median_period = 0.0, min_period = 0.0, max_period = 0.0;  ///< [s]
  double mean_rate = 0.0;                                          ///< (samples - 1) / their time span [Hz]
  double gap_limit = 0.0;                                          ///< kGapFactor x median period [s]
  std::size_t gaps = 0;
  double longest_gap = 0.0, gap_time = 0.0;  ///< [s]
  std::size_t dropouts = 0;                  ///< the log's dropouts inside the interval
  double dropout_time = 0.0;                 ///< their total [s]
};

struct RotorFailure {
  int rotor = 0;   ///< 0-based
  double t = 0.0;  ///< [s] from the start of the interval
};

/// The thrust series of a flight.
struct FlightThrusts {
  int rotors = 0;
  std::vector<double> t;  ///< sample times [s] from the start of the interval, increasing
  std::vector<double> u;  ///< thrusts [N], `rotors` per sample (row-major)
  ThrustSource source;
  FlightInterval interval;
  SampleStatistics stats;
  std::vector<RotorFailure> failures;  ///< in time order, each rotor once
  std::size_t samples() const { return t.size(); }
};

/// The thrusts of `log` for rotors of thrust u_max (at full command), as the
/// file comment says. Throws hamr::InputError(log.file, ...).
FlightThrusts flight_thrusts(const flightlog::FlightLog& log, const Eigen::VectorXd& u_max,
                             const ThrustOptions& options = {});

/// The log's initial parameters as numbers (int32 values exactly): the
/// parameter set of the PX4 import.
std::map<std::string, double> parameter_numbers(const flightlog::FlightLog& log);

}  // namespace hamr::assess
