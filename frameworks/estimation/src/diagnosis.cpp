#include "hamr/estimation/diagnosis.hpp"

#include <boost/math/special_functions/erf.hpp>
#include <cmath>
#include <stdexcept>
#include <string>

namespace hamr::estimation {

double normal_upper_quantile(double p) { return std::sqrt(2.0) * boost::math::erfc_inv(2.0 * p); }

void validate_confirmation(const char* detector, double false_alarm_rate, int confirmation_samples,
                           double sample_time) {
  const std::string who = std::string(detector) + ": ";
  if (!(std::isfinite(sample_time) && sample_time > 0.0)) {
    throw std::invalid_argument(who + "sample time must be finite and > 0");
  }
  if (!(false_alarm_rate > 0.0 && false_alarm_rate * sample_time / 3600.0 < 0.5)) {
    throw std::invalid_argument(who + "false_alarm_rate must be > 0 and below 1800 / sample time per hour");
  }
  if (confirmation_samples < 1 || confirmation_samples > 100) {
    throw std::invalid_argument(who + "confirmation_samples must lie in [1, 100]");
  }
}

}  // namespace hamr::estimation
