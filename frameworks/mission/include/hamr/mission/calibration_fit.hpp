#pragma once
/// @file calibration_fit.hpp
/// Step 4 of calibration (calibration.hpp): the constants that may be fitted,
/// their search ranges, and the fit of one set of constants to every
/// observation at once: a grid over the log10 of the fitted constants inside
/// their ranges (at most about 1600 points in all), then a pattern search in
/// log10 space inside the same box (steps halved from the grid spacing down to
/// 1e-6 decades) from the three best grid points; the best result wins. A
/// constant that ends on the edge of its range is reported (at_bound).

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "hamr/core/enum_names.hpp"
#include "hamr/mission/calibration.hpp"

namespace hamr::mission {

/// A constant calibration may fit.
enum class FreeConstant { c, beta, gamma, tau_u, tau_du };
/// Their names on the command line (`hamr calibrate --fit c,beta`).
inline constexpr EnumNames<FreeConstant, 5> kFreeConstantNames{"constant",
                                                               {{{FreeConstant::c, "c"},
                                                                 {FreeConstant::beta, "beta"},
                                                                 {FreeConstant::gamma, "gamma"},
                                                                 {FreeConstant::tau_u, "tau_u"},
                                                                 {FreeConstant::tau_du, "tau_du"}}}};
inline const char* to_string(FreeConstant k) { return name_of(kFreeConstantNames, k).data(); }
/// The constants a reading leaves free: time_average {c}, time_constant {tau_u, tau_du}.
std::vector<FreeConstant> default_free_constants(reliability::LoadReading reading);
/// "c,beta" -> {c, beta}. Throws std::invalid_argument for an unknown or
/// repeated name, or one the reading does not use (tau_u, tau_du under
/// time_average; c under time_constant, where only c tau_du matters).
std::vector<FreeConstant> parse_free_constants(const std::string& list, reliability::LoadReading reading);
double get(const reliability::ReliabilityParameters& p, FreeConstant k);
void set(reliability::ReliabilityParameters& p, FreeConstant k, double v);

struct FitResult {
  reliability::ReliabilityParameters parameters;
  double cost = 0.0;
  int evaluations = 0;
  std::vector<FreeConstant> at_bound;  ///< constants that ended on the edge of their search range
};

/// The search range of a constant, [10^lo, 10^hi]: c [1e-3, 1e4] 1/s, beta
/// [1e-2, 1e2], gamma [1, 1e5], tau_u and tau_du [0.1, 1e8] s.
std::pair<double, double> log10_range(FreeConstant k);

/// One observation and the flight it is compared with.
struct CalibrationPoint {
  Observation observation;
  NominalFlight flight;
};

/// Total cost of the constants p over the points.
double total_cost(const CompiledAirframe& airframe, const std::vector<CalibrationPoint>& points,
                  const reliability::ReliabilityParameters& p);

/// Fits `free` to every point at once (see the file comment); progress lines
/// go to `progress` (may be empty). Throws std::invalid_argument without points.
FitResult fit(const CompiledAirframe& airframe, const std::vector<CalibrationPoint>& points,
              const reliability::ReliabilityParameters& start, const std::vector<FreeConstant>& free,
              const std::function<void(const std::string&)>& progress = {});

}  // namespace hamr::mission
