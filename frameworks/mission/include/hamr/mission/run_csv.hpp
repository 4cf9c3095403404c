#pragma once
/// @file run_csv.hpp
/// The time series of one run as CSV (runs/<scenario>_<case>.csv).

#include <string>

#include "hamr/mission/run.hpp"

namespace hamr::mission {

/// CSV text of a run: t, the 12 states, references, thrusts u1..un, R1..Rn, R_S,
/// position error, unallocated virtual control.
std::string run_csv(const RunResult& r);

}  // namespace hamr::mission
