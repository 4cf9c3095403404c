// The band of the verdict rule (see verdict_band.hpp for its derivation).
#include "hamr/controllability/verdict_band.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace hamr::controllability {

double force_scale(const Airframe& airframe) {
  const int n = airframe.rotor_count();
  if (airframe.B_str.cols() != n) {
    throw std::invalid_argument("hamr::controllability::force_scale: airframe '" + airframe.name +
                                "' is not finalized");
  }
  double F = std::abs(airframe.mass * airframe.gravity);
  for (int k = 0; k < n; ++k) F += airframe.B_str.col(k).norm() * airframe.rotors[static_cast<std::size_t>(k)].u_max;
  if (!(std::isfinite(F) && F > 0.0)) {
    throw std::invalid_argument("hamr::controllability::force_scale: airframe '" + airframe.name +
                                "' has no finite positive force scale");
  }
  return F;
}

VerdictBand default_band(const Airframe& airframe) {
  return {kMarginPerPrecision * kDataPrecision * force_scale(airframe), kVolumePerPrecision * kDataPrecision};
}

VerdictBand band_with_margin(const Airframe& airframe, double margin) {
  const double F = force_scale(airframe);
  if (!(std::isfinite(margin) && margin >= 0.0 && margin < 0.25 * F)) {
    throw std::invalid_argument("margin " + std::to_string(margin) + " N must lie in [0, F/4) = [0, " +
                                std::to_string(0.25 * F) + ") for airframe '" + airframe.name + "'");
  }
  // The precision delta_eff = margin / (6 F) that margin stands for, applied to the volumes too.
  return {margin, kVolumePerPrecision * margin / (kMarginPerPrecision * F)};
}

}  // namespace hamr::controllability
