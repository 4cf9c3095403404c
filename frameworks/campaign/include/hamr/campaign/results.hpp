#pragma once
/// @file results.hpp
/// The result of a fault campaign's run: its record (the plan's parameters
/// with the compiler's prediction, RunParameters, and the flight's outcome)
/// and how its detection is classified. Its CSV line: results_csv.hpp; the
/// statistics over many records: campaign_summary.hpp.

#include <cstdint>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "hamr/campaign/run_plan.hpp"
#include "hamr/core/rotor_set.hpp"

namespace hamr::campaign {

/// What happened to a run.
enum class Outcome {
  KeptControl,  ///< flew to t_f
  LostControl,  ///< the mission's loss-of-control criterion ended the run
  Error,        ///< the run threw (message in RunRecord::error)
};
const char* to_string(Outcome o);

/// What the flight of a run gave (blank in the CSV when outcome is Error).
struct FlightOutcome {
  Outcome outcome = Outcome::Error;
  std::optional<double> lost_control_at;
  std::string lost_control_reason;
  std::optional<double> detection_time, recovered_at;
  double final_time = 0.0;
  double R_s_tf = 0.0;                     ///< R_S at the end of the run (40)
  RotorSet declared_faulty = 0;            ///< rotors the FDD reported (t_m "F")
  std::vector<std::optional<double>> t_m;  ///< maintenance times (R_i <= R_th), one per rotor
  double rms_position_error = 0.0, max_position_error = 0.0, max_unallocated = 0.0;
  int steps = 0, steps_saturated = 0, steps_singular = 0, steps_redefined = 0;
  std::string error;  ///< what() of the exception, Error only

  bool operator==(const FlightOutcome&) const = default;
};

/// One finished run: its identity from the plan (RunParameters, run_plan.hpp)
/// and what its flight gave.
struct RunRecord : RunParameters, FlightOutcome {
  const RunParameters& parameters() const { return *this; }
  const FlightOutcome& flight() const { return *this; }

  /// Prediction and outcome agree: controllable and kept control, or
  /// uncontrollable and lost control. False for Error.
  bool agrees() const;
  /// Time from the fault to the first declaration, detection_time -
  /// fault_time [s] rounded to the nanosecond like every reported time
  /// (mission::grid_time; negative: declared before the fault); unset
  /// without a declaration, for the empty fault set and for Error.
  std::optional<double> detection_latency() const;
};

/// How a flown run's FDD did (docs/campaigns.md "Detection"). In this order:
/// a declaration without a fault or before it is a false alarm; a fault never
/// declared is missed; a declared set (at the end) other than the fault set
/// is a wrong rotor; otherwise the run is correct (a fault-free run without a
/// declaration, or the fault set declared at or after the fault).
enum class Detection { NotFlown, FalseAlarm, Missed, WrongRotor, Correct };
Detection classify_detection(const RunRecord& r);

}  // namespace hamr::campaign
