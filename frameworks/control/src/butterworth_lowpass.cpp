#include "hamr/control/butterworth_lowpass.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace hamr::control {

ButterworthLowpass::ButterworthLowpass(int channels, double cutoff_hz, double sample_time)
    : cutoff_(cutoff_hz), T_(sample_time) {
  if (channels < 1) throw std::invalid_argument("ButterworthLowpass: channels must be >= 1");
  if (!std::isfinite(sample_time) || !(sample_time > 0.0)) {
    throw std::invalid_argument("ButterworthLowpass: sample time must be positive and finite");
  }
  if (!std::isfinite(cutoff_hz) || !(cutoff_hz > 0.0) || !(cutoff_hz * sample_time < 0.5)) {
    throw std::invalid_argument("ButterworthLowpass: cutoff must lie in (0, 1 / (2 sample time))");
  }
  const double K = std::tan(std::numbers::pi * cutoff_hz * sample_time);
  const double s2 = std::numbers::sqrt2;
  const double D = 1.0 + s2 * K + K * K;
  b0_ = K * K / D;
  b1_ = 2.0 * b0_;
  b2_ = b0_;
  a1_ = 2.0 * (K * K - 1.0) / D;
  a2_ = (1.0 - s2 * K + K * K) / D;
  z1_ = Eigen::VectorXd::Zero(channels);
  z2_ = Eigen::VectorXd::Zero(channels);
}

void ButterworthLowpass::step(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> y) {
  if (x.size() != z1_.size() || y.size() != z1_.size()) {
    throw std::invalid_argument("ButterworthLowpass::step: size mismatch");
  }
  for (Eigen::Index c = 0; c < z1_.size(); ++c) {
    const double xc = x(c);
    if (!primed_) {
      // At rest on xc: y = xc for ever, z2 = (b2 - a2) xc, z1 = (b1 - a1) xc + z2.
      z2_(c) = (b2_ - a2_) * xc;
      z1_(c) = (b1_ - a1_) * xc + z2_(c);
    }
    const double yc = b0_ * xc + z1_(c);
    z1_(c) = b1_ * xc - a1_ * yc + z2_(c);
    z2_(c) = b2_ * xc - a2_ * yc;
    y(c) = yc;
  }
  primed_ = true;
}

}  // namespace hamr::control
