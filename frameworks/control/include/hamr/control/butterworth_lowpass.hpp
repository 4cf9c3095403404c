#pragma once
/// @file butterworth_lowpass.hpp
/// A second-order Butterworth low-pass filter, sampled, on several channels
/// at once: the filter of the incremental inner loop
/// (incremental_inversion.hpp), which applies one such filter to the
/// measured angular acceleration and specific force and to the actuator
/// state, so that both sides carry the same delay (Smeur, Chu and de Croon
/// 2016, Section IV: "the same filter is applied to the actuator
/// measurement"; Paparazzi's stabilization_indi uses this filter).
///
/// Continuous prototype, cutoff w_c = 2 pi f_c:
///   H(s) = w_c^2 / (s^2 + sqrt(2) w_c s + w_c^2),
/// discretised at the sample time T by the bilinear transform with the cutoff
/// prewarped (K = tan(pi f_c T)), so that |H(e^{j 2 pi f_c T})| = 1/sqrt(2)
/// exactly at any sample rate:
///   b0 = K^2 / D, b1 = 2 b0, b2 = b0,
///   a1 = 2 (K^2 - 1) / D, a2 = (1 - sqrt(2) K + K^2) / D,  D = 1 + sqrt(2) K + K^2,
///   y_k = b0 x_k + b1 x_{k-1} + b2 x_{k-2} - a1 y_{k-1} - a2 y_{k-2}
/// (direct form II transposed per channel). DC gain H(1) = 1; |H(e^{jw})| <= 1
/// at every frequency (a Butterworth response, preserved by the bilinear
/// map), which is what the stability condition of indi_stability.hpp needs.
/// Group delay at low frequency: sqrt(2) / w_c (continuous prototype;
/// 45 ms at f_c = 5 Hz).
///
/// The first sample primes the filter at rest on that sample (y = x, as if
/// the input had been constant before), so a filter switched on in flight
/// has no start transient.
///
/// Preconditions (checked, std::invalid_argument): channels >= 1, T > 0
/// finite, 0 < f_c < 1 / (2 T) (below the Nyquist frequency). step() checks
/// the sizes; it does no heap allocation.

#include <Eigen/Core>

namespace hamr::control {

class ButterworthLowpass {
 public:
  ButterworthLowpass(int channels, double cutoff_hz, double sample_time);

  int channels() const { return static_cast<int>(z1_.size()); }
  double cutoff() const { return cutoff_; }
  double sample_time() const { return T_; }
  /// Coefficients [b0 b1 b2] and [1 a1 a2] of the file comment.
  Eigen::Vector3d numerator() const { return {b0_, b1_, b2_}; }
  Eigen::Vector3d denominator() const { return {1.0, a1_, a2_}; }
  /// True once a sample has been filtered (the filter is primed).
  bool primed() const { return primed_; }

  /// Forgets the past: the next step() primes the filter again.
  void reset() { primed_ = false; }
  /// One sample x (size channels()) into y (same size; may alias x).
  void step(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> y);

 private:
  double cutoff_, T_;
  double b0_ = 0.0, b1_ = 0.0, b2_ = 0.0, a1_ = 0.0, a2_ = 0.0;
  Eigen::VectorXd z1_, z2_;
  bool primed_ = false;
};

}  // namespace hamr::control
