#include "hamr/sim/motor_dynamics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace hamr::sim {

MotorBank::MotorBank(const Airframe& airframe, double max_acceleration) : max_acceleration_(max_acceleration) {
  const int n = airframe.rotor_count();
  if (n < 1) throw std::invalid_argument("MotorBank: airframe '" + airframe.name + "' has no rotors");
  if (!(max_acceleration > 0.0)) throw std::invalid_argument("MotorBank: max_acceleration must be > 0");
  k_b_.resize(n);
  u_max_.resize(n);
  tau_up_.resize(n);
  tau_down_.resize(n);
  for (int i = 0; i < n; ++i) {
    const Rotor& r = airframe.rotors[static_cast<std::size_t>(i)];
    const std::string where = "MotorBank: rotor " + std::to_string(i + 1) + ": ";
    for (const double v : {r.k_b, r.u_max, r.time_constant_up, r.time_constant_down}) {
      if (!(std::isfinite(v) && v > 0.0)) {
        throw std::invalid_argument(where + "k_b, u_max and the time constants must be positive and finite");
      }
    }
    k_b_(i) = r.k_b;
    u_max_(i) = r.u_max;
    tau_up_(i) = r.time_constant_up;
    tau_down_(i) = r.time_constant_down;
  }
  omega_ = Eigen::VectorXd::Zero(n);
  omega_ref_ = Eigen::VectorXd::Zero(n);
}

void MotorBank::initialize(const Eigen::Ref<const Eigen::VectorXd>& u_cmd) {
  command(u_cmd);
  omega_ = omega_ref_;
  initialized_ = true;
}

void MotorBank::command(const Eigen::Ref<const Eigen::VectorXd>& u_cmd) {
  if (u_cmd.size() != rotor_count()) {
    throw std::invalid_argument("MotorBank: command has " + std::to_string(u_cmd.size()) + " entries, expected " +
                                std::to_string(rotor_count()));
  }
  for (int i = 0; i < rotor_count(); ++i) {
    if (!std::isfinite(u_cmd(i))) {
      throw std::invalid_argument("MotorBank: command of rotor " + std::to_string(i + 1) + " is not finite");
    }
    omega_ref_(i) = std::sqrt(std::clamp(u_cmd(i), 0.0, u_max_(i)) / k_b_(i));
  }
  if (!initialized_) {
    omega_ = omega_ref_;
    initialized_ = true;
  }
}

MotorBank::Profile MotorBank::profile(int i) const {
  Profile p;
  p.omega0 = omega_(i);
  p.omega_ref = omega_ref_(i);
  const double e0 = p.omega_ref - p.omega0;
  p.tau = e0 > 0.0 ? tau_up_(i) : tau_down_(i);
  if (std::abs(e0) > max_acceleration_ * p.tau) {
    p.rate = e0 > 0.0 ? max_acceleration_ : -max_acceleration_;
    p.ramp_end = (std::abs(e0) - max_acceleration_ * p.tau) / max_acceleration_;
  }
  return p;
}

double MotorBank::speed_at(int i, double s) const {
  const Profile p = profile(i);
  if (p.rate == 0.0) return p.omega_ref - (p.omega_ref - p.omega0) * std::exp(-s / p.tau);
  if (s <= p.ramp_end) return p.omega0 + p.rate * s;
  return p.omega_ref - p.rate * p.tau * std::exp(-(s - p.ramp_end) / p.tau);
}

void MotorBank::thrust_at(double s, const Eigen::Ref<const Eigen::VectorXd>& xi,
                          Eigen::Ref<Eigen::VectorXd> out) const {
  for (int i = 0; i < rotor_count(); ++i) {
    const double w = speed_at(i, s);
    out(i) = xi(i) * k_b_(i) * w * w;
  }
}

void MotorBank::mean_thrust(double T, const Eigen::Ref<const Eigen::VectorXd>& xi,
                            Eigen::Ref<Eigen::VectorXd> out) const {
  if (!(T > 0.0)) throw std::invalid_argument("MotorBank::mean_thrust: T must be > 0");
  for (int i = 0; i < rotor_count(); ++i) {
    const Profile p = profile(i);
    double integral = 0.0;  // int_0^T Omega^2
    double start = 0.0;     // where the exponential part starts
    if (p.rate != 0.0) {
      const double t1 = std::min(p.ramp_end, T);
      const double w1 = p.omega0 + p.rate * t1;
      integral += (w1 * w1 * w1 - p.omega0 * p.omega0 * p.omega0) / (3.0 * p.rate);
      start = t1;
    }
    if (T > start) {
      // Omega = Omega_ref - c e^{-sigma / tau} for sigma in [0, L].
      const double c = p.rate != 0.0 ? p.rate * p.tau : p.omega_ref - p.omega0;
      const double L = T - start;
      const double e1 = -std::expm1(-L / p.tau), e2 = -std::expm1(-2.0 * L / p.tau);
      integral += p.omega_ref * p.omega_ref * L - 2.0 * p.omega_ref * c * p.tau * e1 + c * c * 0.5 * p.tau * e2;
    }
    out(i) = xi(i) * k_b_(i) * integral / T;
  }
}

void MotorBank::finish(double dt) {
  for (int i = 0; i < rotor_count(); ++i) omega_(i) = std::max(0.0, speed_at(i, dt));
}

}  // namespace hamr::sim
