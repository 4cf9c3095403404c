#pragma once
/// @file observation.hpp
/// Observed outcomes of a flight that calibration compares the prognostics
/// with (calibration.hpp): the two given rows of the paper's Table 2, and a
/// user's own observations read from a YAML or CSV file (docs/prognostics.md
/// "Your own observations").

#include <optional>
#include <string>
#include <vector>

#include "hamr/mission/mission_config.hpp"

namespace hamr::mission {

/// What is known of one rotor's maintenance time.
struct ObservedMaintenance {
  bool observed = false;       ///< false: not part of the cost
  std::optional<double> time;  ///< t_m [s]; empty: after t_f (Table 2's "-")
};

/// Observed outcome of a flight under a Nominal case.
struct Observation {
  std::string source;  ///< for the printed table
  /// The scenario: by name, or (name empty) the first whose faults are
  /// exactly `faults` (empty: the first without faults).
  std::string scenario, case_name;  ///< case empty: the scenario's first Nominal case
  std::vector<FaultConfig> faults;
  std::optional<double> R_s_tf;          ///< R_S(t_f), when observed
  std::vector<ObservedMaintenance> t_m;  ///< one per rotor (a faulty rotor is not observed)
};

/// The given rows of the paper's Table 2: the nominal case in the fault-free
/// scenario, and in the faulty one (rotor 1 blocked at 120 s, Section 7.3).
Observation table2_nominal_fault_free();
Observation table2_nominal_faulty();
/// Both, in that order.
std::vector<Observation> table2_observations();

/// Reads a user's observation (docs/prognostics.md "Your own observations"):
/// YAML (.yaml, .yml) `{scenario, case, R_s_tf, t_m: [seconds | after | null, ...]}`
/// or CSV (.csv) rows `quantity,observed` with quantities R_s_tf, t_m_I
/// (1-based rotor I; value seconds or `after`), scenario, case. Throws
/// InputError naming the file and the element for anything else, a value out
/// of range (R_s_tf in (0, 1], t_m in [0, t_f]), a repeated quantity, a rotor
/// outside [1, rotor_count], or nothing observed.
Observation load_observation(const std::string& path, int rotor_count, double t_f);

}  // namespace hamr::mission
