#include "hamr/autopilot/motor_mix.hpp"

#include <Eigen/Cholesky>
#include <Eigen/SVD>
#include <cmath>
#include <stdexcept>
#include <string>

#include "export_text.hpp"
#include "hamr/core/error.hpp"

namespace hamr::autopilot {
namespace {

/// Column c of M scaled so that max |M(:, c)| = target (unchanged when zero).
void scale_column_to(MotorMix& M, int c, double target) {
  const double m = M.col(c).cwiseAbs().maxCoeff();
  if (m > 0.0) M.col(c) *= target / m;
}

}  // namespace

MotorMix decoupled_mix(const EffectivenessRows& E) {
  if (E.cols() < 4) throw std::invalid_argument("decoupled_mix: fewer than 4 rotors");
  const Eigen::JacobiSVD<EffectivenessRows> svd(E);
  const Eigen::Vector4d sigma = svd.singularValues();
  if (!(sigma(3) > 1e-10 * sigma(0))) {
    throw std::invalid_argument("the effectiveness matrix has rank < 4 (singular values " + std::to_string(sigma(0)) +
                                " ... " + std::to_string(sigma(3)) + ")");
  }
  // E E^T is symmetric positive definite at rank 4: M^T = (E E^T)^-1 E.
  const Eigen::Matrix4d EEt = E * E.transpose();
  return EEt.llt().solve(E).transpose();
}

MotorMix ardupilot_normalised(MotorMix M) {
  const double thr = M.col(0).maxCoeff();
  if (thr > 0.0) M.col(0) = (M.col(0) / thr).cwiseMax(0.0);
  for (int c = 1; c < 4; ++c) scale_column_to(M, c, 0.5);
  return M;
}

MotorMix betaflight_normalised(MotorMix M) {
  const double thr = M.col(0).maxCoeff();
  if (thr > 0.0) M.col(0) /= thr;
  const double rp = std::max(M.col(1).cwiseAbs().maxCoeff(), M.col(2).cwiseAbs().maxCoeff());
  if (rp > 0.0) M.middleCols<2>(1) /= rp;
  scale_column_to(M, 3, 1.0);
  return M;
}

MotorMix autopilot_mix(const CompiledAirframe& c, Autopilot autopilot) {
  const std::string element = std::string("--format ") + to_string(autopilot);
  MotorMix raw;
  try {
    raw = decoupled_mix(mixer_axes_effectiveness(c.airframe, autopilot));
  } catch (const std::invalid_argument& e) {
    if (autopilot == Autopilot::PX4) throw;
    throw InputError(c.airframe.source_file, element,
                     std::string(e.what()) + ": no fixed mix can command thrust, roll, pitch and yaw independently");
  }
  for (Eigen::Index i = 0; i < raw.rows(); ++i) {
    if (!(raw(i, 0) > detail::kZeroFactor * raw.col(0).cwiseAbs().maxCoeff())) {
      throw InputError(c.airframe.source_file, element,
                       "rotor " + std::to_string(i + 1) +
                           ": the decoupled mix gives it a throttle factor <= 0, which the autopilot cannot take "
                           "(ArduPilot clamps it to 0, Betaflight ends the custom mix there)");
    }
  }
  MotorMix M = autopilot == Autopilot::ArduPilot ? ardupilot_normalised(raw) : betaflight_normalised(raw);
  M = M.unaryExpr([](double v) { return std::fabs(v) < detail::kZeroFactor ? 0.0 : v; });
  return M;
}

Eigen::Matrix<double, 2, 4> horizontal_force(const Airframe& a, const MotorMix& M) {
  return a.wrench.topRows<2>() * a.u_max().asDiagonal() * M;
}

}  // namespace hamr::autopilot
