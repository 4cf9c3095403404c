#include "hamr/airframe/airframe.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <string>

#include "hamr/core/error.hpp"

namespace hamr {

const char* to_string(Spin s) { return s == Spin::CW ? "cw" : "ccw"; }

Eigen::VectorXd Airframe::u_max() const {
  Eigen::VectorXd u(rotor_count());
  for (int i = 0; i < rotor_count(); ++i) u(i) = rotors[static_cast<std::size_t>(i)].u_max;
  return u;
}

Eigen::Matrix<double, 6, 1> wrench_column(const Rotor& r, const Eigen::Vector3d& c) {
  Eigen::Matrix<double, 6, 1> w;
  w.head<3>() = r.axis;
  // Torque about c per newton: moment arm plus the reaction (drag) torque of
  // the spinning rotor along its axis, s * kappa (docs/conventions.md "The effectiveness matrix B_str", eq. (29)).
  w.tail<3>() = (r.position - c).cross(r.axis) + r.reaction_sign() * r.yaw_ratio * r.axis;
  return w;
}

void Airframe::finalize() {
  const std::string file = source_file;
  if (rotor_count() < 4) {
    throw InputError(file, "robot '" + name + "'",
                     "has " + std::to_string(rotor_count()) + " rotors; at least 4 are needed");
  }
  if (!(std::isfinite(mass) && mass > 0.0)) {
    throw InputError(file, "robot '" + name + "'", "composite mass must be positive and finite");
  }
  wrench.resize(6, rotor_count());
  for (int i = 0; i < rotor_count(); ++i) {
    const Rotor& r = rotors[static_cast<std::size_t>(i)];
    const std::string where = "rotor " + std::to_string(r.number) + " (joint '" + r.joint + "')";
    if (!r.axis.allFinite() || std::abs(r.axis.norm() - 1.0) > 1e-9) {
      throw InputError(file, where, "thrust axis is not a unit vector");
    }
    if (!r.position.allFinite()) throw InputError(file, where, "position is not finite");
    if (!(std::isfinite(r.k_b) && r.k_b > 0.0)) throw InputError(file, where, "motorConstant must be positive");
    if (!(std::isfinite(r.yaw_ratio) && r.yaw_ratio >= 0.0)) {
      throw InputError(file, where, "momentConstant must be non-negative");
    }
    if (!(std::isfinite(r.u_max) && r.u_max > 0.0)) throw InputError(file, where, "thrust limit must be positive");
    wrench.col(i) = wrench_column(r, com);
  }
  B_str = wrench.bottomRows<4>();
}

}  // namespace hamr
