#pragma once
/// @file run_csv.hpp
/// The time series of one run as CSV (runs/<scenario>_<case>.csv).

#include <array>
#include <string>

#include "hamr/mission/run.hpp"

namespace hamr::mission {

/// The names of the 12 states, in the order of the state vector
/// x = [x y z phi theta psi vx vy vz p q r] (hamr/sim/multirotor_model.hpp):
/// the CSV's columns 2-13 and hamr.STATE_COLUMNS.
inline constexpr std::array<const char*, 12> kStateColumns = {"x",  "y",  "z",  "phi", "theta", "psi",
                                                              "vx", "vy", "vz", "p",   "q",     "r"};

/// CSV text of a run: t, the 12 states, references, thrusts u1..un, R1..Rn, R_S,
/// position error, unallocated virtual control.
std::string run_csv(const RunResult& r);

}  // namespace hamr::mission
