#include "hamr/sim/esc_telemetry.hpp"

#include <algorithm>
#include <boost/random/normal_distribution.hpp>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace hamr::sim {

namespace {

constexpr int kMantissaMax = 511;
constexpr int kShiftMax = 7;

/// P(omega) [us] of one electrical revolution.
double period_us(double omega, int pole_pairs) { return 2.0 * std::numbers::pi * 1e6 / (pole_pairs * omega); }

}  // namespace

void validate(const EscTelemetryParameters& p) {
  if (p.pole_pairs < 1 || p.pole_pairs > 50)
    throw std::invalid_argument("ESC telemetry: pole_pairs must lie in [1, 50]");
  if (!(p.relative_noise >= 0.0 && p.relative_noise < 0.5)) {
    throw std::invalid_argument("ESC telemetry: relative_noise must lie in [0, 0.5)");
  }
}

double dshot_speed(double omega, int pole_pairs) {
  if (!(omega > 0.0) || !std::isfinite(omega)) return 0.0;
  const double P = period_us(omega, pole_pairs);
  for (int e = 0; e <= kShiftMax; ++e) {
    const double scale = std::ldexp(1.0, e);
    const double m = std::round(P / scale);
    if (m <= kMantissaMax) return m > 0.0 ? 2.0 * std::numbers::pi * 1e6 / (pole_pairs * m * scale) : 0.0;
  }
  return 0.0;  // beyond the longest period: reads as stopped
}

double relative_resolution(double omega_max, int pole_pairs) {
  if (!(omega_max > 0.0)) throw std::invalid_argument("relative_resolution: omega_max must be > 0");
  const double e = std::max(1.0 / kMantissaMax, 0.5 / period_us(omega_max, pole_pairs));
  return e / (1.0 - e);
}

EscTelemetry::EscTelemetry(int rotor_count, const EscTelemetryParameters& p, std::uint64_t seed)
    : n_(rotor_count), p_(p), engine_(seed ^ kStreamSalt) {
  if (rotor_count < 1) throw std::invalid_argument("ESC telemetry: rotor count must be >= 1");
  validate(p);
}

void EscTelemetry::measure(const Eigen::Ref<const Eigen::VectorXd>& speed, Eigen::Ref<Eigen::VectorXd> measured) {
  if (speed.size() != n_ || measured.size() != n_) {
    throw std::invalid_argument("ESC telemetry: " + std::to_string(n_) + " rotors expected");
  }
  boost::random::normal_distribution<double> standard(0.0, 1.0);
  for (int i = 0; i < n_; ++i) {
    const double w = std::max(0.0, speed(i) * (1.0 + p_.relative_noise * standard(engine_)));
    measured(i) = p_.quantise ? dshot_speed(w, p_.pole_pairs) : w;
  }
}

}  // namespace hamr::sim
