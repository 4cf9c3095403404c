#pragma once
/// @file calibration_report.hpp
/// The printed result of a calibration (hamr calibrate): the residuals of a
/// replay against its observation and where each rotor's Lambda comes from.

#include <string>

#include "hamr/mission/calibration.hpp"

namespace hamr::mission {

/// Markdown tables: the residuals and cost line, then per rotor Lambda(t_f),
/// each term's share of it and G_u, G_du at t_f; for a flight with a fault
/// also the shares of Lambda before the fault and of its growth after it.
std::string calibration_report(const Replay& r, const Observation& obs, double t_f);

}  // namespace hamr::mission
