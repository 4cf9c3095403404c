#include "hamr/estimation/diagnosis.hpp"

#include <boost/math/special_functions/erf.hpp>
#include <cmath>

namespace hamr::estimation {

double normal_upper_quantile(double p) { return std::sqrt(2.0) * boost::math::erfc_inv(2.0 * p); }

}  // namespace hamr::estimation
