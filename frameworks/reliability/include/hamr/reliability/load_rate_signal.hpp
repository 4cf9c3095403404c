#pragma once
/// @file load_rate_signal.hpp
/// The thrust signal whose variation the rate term of (36) counts, for one
/// rotor: the delivered thrust u_T,i band-limited to the manoeuvre band, then
/// passed through a hysteresis gate (docs/prognostics.md, "The load-rate
/// signal"):
///
///   y   = L(u),   L the critically damped second-order low-pass
///                 omega^2 / (s + omega)^2, omega = 2 pi f_c (two identical
///                 first-order stages), u linear between the samples;
///   v   = P_h(y), P_h the play (backlash) operator of width h:
///                 v_k = clamp(v_(k-1), y_k - h/2, y_k + h/2);
///   int |du_norm/dv| dv  is read as  (sum_k |v_k - v_(k-1)|) / udot_ref.
///
/// The total variation of v is the sum of the ranges of the load reversals
/// of y larger than h, each shortened by h (rainflow counting with a gate,
/// ASTM E1049, with damage linear in the range): a property of the load
/// history, the same for every sample rate that resolves the band f_c, and
/// blind to noise whose band-limited peak-to-peak stays below h.
/// f_c = 0 leaves u unfiltered and h = 0 makes v = y, so (0, 0) is the
/// sum of |u_k - u_(k-1)| of the paper's literal reading, bit for bit.
///
/// Discretisation (step dt, exact for u linear in the step): a first-order
/// stage x' = omega (u - x) gives
///   x1 = u1 - r/omega + (x0 - u0 + r/omega) a,  a = exp(-omega dt), r = (u1 - u0)/dt;
/// the second stage takes the first's output as linear in the step too
/// (second-order accurate). The first sample sets every state to u.

namespace hamr::reliability {

/// Band limit f_c [Hz] (>= 0, 0 = none) and gate h [N] (>= 0, 0 = none).
struct LoadRateSignalParameters {
  double cutoff_hz = 0.0;
  double gate = 0.0;
};

class LoadRateSignal {
 public:
  /// Throws std::invalid_argument unless cutoff_hz and gate are finite and >= 0.
  explicit LoadRateSignal(const LoadRateSignalParameters& p);
  /// Starts the signal at the thrust u (every state = u).
  void reset(double u);
  /// Advances by dt > 0 to the thrust u; returns |v_k - v_(k-1)| [N].
  double step(double dt, double u);
  /// The gated, band-limited thrust v [N].
  double value() const { return v_; }

 private:
  double omega_, half_gate_;
  double u_ = 0.0, x1_ = 0.0, x2_ = 0.0, v_ = 0.0;
};

}  // namespace hamr::reliability
