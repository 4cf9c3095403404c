#include "hamr/control/cascade_controller.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "hamr/control/discretize.hpp"
#include "hamr/control/lqr.hpp"
#include "hamr/core/error.hpp"

namespace hamr::control {
namespace {

bool positive_finite(double v) { return std::isfinite(v) && v > 0.0; }

// dlqr with the loop's name prefixed to any precondition message.
DiscreteLqr design(const char* loop, const DiscreteModel& d, const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R) {
  try {
    return dlqr(d.Ad, d.Bd, Q, R);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("CascadeController ") + loop + " loop: " + e.what());
  } catch (const NumericalError& e) {
    throw NumericalError(std::string("CascadeController ") + loop + " loop: " + e.what());
  }
}

}  // namespace

double wrap_to_pi(double angle) {
  if (!std::isfinite(angle)) throw std::invalid_argument("wrap_to_pi: non-finite angle");
  constexpr double pi = std::numbers::pi;
  double r = std::remainder(angle, 2.0 * pi);  // in [-pi, pi]
  if (r <= -pi) r += 2.0 * pi;
  return r;
}

Eigen::Matrix<double, 8, 8> table3_Q_in() {
  Eigen::Matrix<double, 8, 1> d;
  d << 100.0, 820.7, 820.7, 131.3, 25.0, 8.2, 8.2, 3.6;
  return d.asDiagonal();
}

ContinuousModel inner_loop_model(double mass, const Eigen::Vector3d& inertia_diag) {
  if (!positive_finite(mass)) throw std::invalid_argument("inner_loop_model: mass must be positive and finite");
  for (int i = 0; i < 3; ++i) {
    if (!positive_finite(inertia_diag[i])) {
      throw std::invalid_argument("inner_loop_model: inertia_diag entries must be positive and finite");
    }
  }
  ContinuousModel m{Eigen::MatrixXd::Zero(8, 8), Eigen::MatrixXd::Zero(8, 4)};
  m.A.topRightCorner(4, 4).setIdentity();
  m.B(4, 0) = 1.0 / mass;
  m.B(5, 1) = 1.0 / inertia_diag[0];
  m.B(6, 2) = 1.0 / inertia_diag[1];
  m.B(7, 3) = 1.0 / inertia_diag[2];
  return m;
}

ContinuousModel outer_loop_model(double gravity) {
  if (!positive_finite(gravity)) throw std::invalid_argument("outer_loop_model: gravity must be positive and finite");
  ContinuousModel m{Eigen::MatrixXd::Zero(4, 4), Eigen::MatrixXd::Zero(4, 2)};
  m.A.topRightCorner(2, 2).setIdentity();
  m.B(2, 1) = gravity;   // a_x =  g theta
  m.B(3, 0) = -gravity;  // a_y = -g phi
  return m;
}

CascadeController::CascadeController(double mass, double gravity, const Eigen::Vector3d& inertia_diag,
                                     const CascadeGains& gains)
    : mass_(mass), gravity_(gravity), inertia_diag_(inertia_diag), gains_(gains) {
  if (!positive_finite(mass)) throw std::invalid_argument("CascadeController: mass must be positive and finite");
  if (!positive_finite(gravity)) throw std::invalid_argument("CascadeController: gravity must be positive and finite");
  if (!positive_finite(gains.t_s_in))
    throw std::invalid_argument("CascadeController: t_s_in must be positive and finite");
  if (!positive_finite(gains.t_s_o))
    throw std::invalid_argument("CascadeController: t_s_o must be positive and finite");
  if (!std::isfinite(gains.max_tilt) || !(gains.max_tilt > 0.0) || !(gains.max_tilt < std::numbers::pi / 2)) {
    throw std::invalid_argument("CascadeController: max_tilt must lie in (0, pi/2)");
  }

  const ContinuousModel in = inner_loop_model(mass, inertia_diag);
  const DiscreteModel din = discretize_zoh(in.A, in.B, gains.t_s_in);
  const DiscreteLqr lin = design("inner", din, gains.Q_in, gains.R_in);

  const ContinuousModel out = outer_loop_model(gravity);
  const DiscreteModel dout = discretize_zoh(out.A, out.B, gains.t_s_o);
  const DiscreteLqr lout = design("outer", dout, gains.Q_o, gains.R_o);

  Ad_in_ = din.Ad;
  Bd_in_ = din.Bd;
  K_in_ = lin.K;
  P_in_ = lin.P;
  Ad_o_ = dout.Ad;
  Bd_o_ = dout.Bd;
  K_o_ = lout.K;
  P_o_ = lout.P;
  u_v_ff_ << mass * gravity, 0.0, 0.0, 0.0;
}

Eigen::Vector2d CascadeController::outer(const State& x, const PositionReference& ref) const {
  if (!x.allFinite()) throw std::invalid_argument("CascadeController::outer: non-finite state");
  if (!std::isfinite(ref.x) || !std::isfinite(ref.y) || !std::isfinite(ref.vx) || !std::isfinite(ref.vy)) {
    throw std::invalid_argument("CascadeController::outer: non-finite reference");
  }
  const Eigen::Vector4d e_o(ref.x - x[0], ref.y - x[1], ref.vx - x[6], ref.vy - x[7]);  // (24)
  const Eigen::Vector2d w = K_o_ * e_o;  // [phi_w, theta_w]: world-frame design (23), (25)
  const double c = std::cos(x[5]);
  const double s = std::sin(x[5]);
  Eigen::Vector2d tilt(w[1] * s + w[0] * c,   // phi_ref
                       w[1] * c - w[0] * s);  // theta_ref
  const double norm = tilt.norm();
  if (norm > gains_.max_tilt) tilt *= gains_.max_tilt / norm;
  return tilt;
}

Eigen::Vector4d CascadeController::inner(const State& x, const AttitudeReference& ref) const {
  if (!x.allFinite()) throw std::invalid_argument("CascadeController::inner: non-finite state");
  if (!std::isfinite(ref.z) || !std::isfinite(ref.phi) || !std::isfinite(ref.theta) || !std::isfinite(ref.psi) ||
      !std::isfinite(ref.vz)) {
    throw std::invalid_argument("CascadeController::inner: non-finite reference");
  }
  Eigen::Matrix<double, 8, 1> e_in;  // (21)
  e_in << ref.z - x[2], ref.phi - x[3], ref.theta - x[4], wrap_to_pi(ref.psi - x[5]), ref.vz - x[8], -x[9], -x[10],
      -x[11];
  return u_v_ff_ + K_in_ * e_in;  // (22): u_v = u_v_ff + Delta u_v
}

}  // namespace hamr::control
