#include "hamr/reliability/load_rate_signal.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace hamr::reliability {
namespace {

/// One first-order stage x' = omega (u - x) over dt, u linear from u0 to u1.
double first_order(double x0, double u0, double u1, double omega, double dt) {
  const double a = std::exp(-omega * dt);
  const double lag = (u1 - u0) / (dt * omega);  // r / omega
  return u1 - lag + (x0 - u0 + lag) * a;
}

}  // namespace

LoadRateSignal::LoadRateSignal(const LoadRateSignalParameters& p)
    : omega_(2.0 * std::numbers::pi * p.cutoff_hz), half_gate_(0.5 * p.gate) {
  if (!(std::isfinite(p.cutoff_hz) && p.cutoff_hz >= 0.0)) {
    throw std::invalid_argument("LoadRateSignal: cutoff must be finite and >= 0");
  }
  if (!(std::isfinite(p.gate) && p.gate >= 0.0))
    throw std::invalid_argument("LoadRateSignal: gate must be finite and >= 0");
}

void LoadRateSignal::reset(double u) { u_ = x1_ = x2_ = v_ = u; }

double LoadRateSignal::step(double dt, double u) {
  double y = u;
  if (omega_ > 0.0) {
    const double x1 = first_order(x1_, u_, u, omega_, dt);
    x2_ = first_order(x2_, x1_, x1, omega_, dt);
    x1_ = x1;
    y = x2_;
  }
  u_ = u;
  const double v = half_gate_ > 0.0 ? std::clamp(v_, y - half_gate_, y + half_gate_) : y;
  const double dv = std::abs(v - v_);
  v_ = v;
  return dv;
}

}  // namespace hamr::reliability
