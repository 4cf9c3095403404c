// Tests of the zero-order-hold discretisation (hamr/control/discretize.hpp)
// against closed forms, including the paper's loop models (20) and (23)
// sampled at the Table 3 sample times.

#include "hamr/control/discretize.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "hamr/control/cascade_controller.hpp"
#include "reference_vehicle.hpp"

namespace hamr::control {
namespace {

using Eigen::MatrixXd;

TEST(DiscretizeZoh, DoubleIntegratorClosedForm) {
  // x'' = u: Ad = [1 T; 0 1], Bd = [T^2/2; T].
  MatrixXd A(2, 2), B(2, 1);
  A << 0, 1, 0, 0;
  B << 0, 1;
  for (double T : {0.001, 0.05, 0.25, 3.0}) {
    const DiscreteModel d = discretize_zoh(A, B, T);
    MatrixXd Ad(2, 2), Bd(2, 1);
    Ad << 1, T, 0, 1;
    Bd << T * T / 2, T;
    EXPECT_LE((d.Ad - Ad).cwiseAbs().maxCoeff(), 1e-14 * std::max(1.0, T)) << "T=" << T;
    EXPECT_LE((d.Bd - Bd).cwiseAbs().maxCoeff(), 1e-14 * std::max(1.0, T * T)) << "T=" << T;
  }
}

TEST(DiscretizeZoh, FirstOrderLagClosedForm) {
  // x' = a x + b u: Ad = e^{aT}, Bd = (e^{aT} - 1) b / a.
  const double a = -2.0, b = 3.0, T = 0.3;
  const DiscreteModel d = discretize_zoh(MatrixXd::Constant(1, 1, a), MatrixXd::Constant(1, 1, b), T);
  EXPECT_NEAR(d.Ad(0, 0), std::exp(a * T), 1e-15);
  EXPECT_NEAR(d.Bd(0, 0), (std::exp(a * T) - 1.0) * b / a, 1e-15);
}

TEST(DiscretizeZoh, HarmonicOscillatorClosedForm) {
  // x' = [0 w; -w 0] x + [0; 1] u: Ad is a rotation by -wT,
  // Bd = [(1 - cos wT)/w; sin(wT)/w].
  const double w = 2.5, T = 0.4;
  MatrixXd A(2, 2), B(2, 1);
  A << 0, w, -w, 0;
  B << 0, 1;
  const DiscreteModel d = discretize_zoh(A, B, T);
  MatrixXd Ad(2, 2), Bd(2, 1);
  Ad << std::cos(w * T), std::sin(w * T), -std::sin(w * T), std::cos(w * T);
  Bd << (1 - std::cos(w * T)) / w, std::sin(w * T) / w;
  EXPECT_LE((d.Ad - Ad).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_LE((d.Bd - Bd).cwiseAbs().maxCoeff(), 1e-14);
}

TEST(DiscretizeZoh, PaperInnerLoopModelEq20) {
  // (20) is four decoupled double integrators: Ad = [[I, T I], [0, I]],
  // Bd = [T^2/2 beta_in; T beta_in] with beta_in = diag(1/m, 1/Jxx, 1/Jyy, 1/Jzz).
  const double m = 8.0, T = 0.05;
  const Eigen::Vector3d J = hamr::control::test::kInertia;
  const ContinuousModel c = inner_loop_model(m, J);
  const DiscreteModel d = discretize_zoh(c.A, c.B, T);
  const Eigen::Vector4d beta(1 / m, 1 / J[0], 1 / J[1], 1 / J[2]);
  MatrixXd Ad = MatrixXd::Identity(8, 8), Bd = MatrixXd::Zero(8, 4);
  Ad.topRightCorner(4, 4) = T * MatrixXd::Identity(4, 4);
  for (int i = 0; i < 4; ++i) {
    Bd(i, i) = T * T / 2 * beta[i];
    Bd(4 + i, i) = T * beta[i];
  }
  EXPECT_LE((d.Ad - Ad).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_LE((d.Bd - Bd).cwiseAbs().maxCoeff(), 1e-14);
}

TEST(DiscretizeZoh, PaperOuterLoopModelEq23) {
  const double g = 9.81, T = 0.25;
  const ContinuousModel c = outer_loop_model(g);
  const DiscreteModel d = discretize_zoh(c.A, c.B, T);
  MatrixXd Ad = MatrixXd::Identity(4, 4), Bd(4, 2);
  Ad.topRightCorner(2, 2) = T * MatrixXd::Identity(2, 2);
  Bd << 0, g * T * T / 2, -g * T * T / 2, 0, 0, g * T, -g * T, 0;
  EXPECT_LE((d.Ad - Ad).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_LE((d.Bd - Bd).cwiseAbs().maxCoeff(), 1e-13);
}

TEST(DiscretizeZoh, RejectsBadInput) {
  const MatrixXd A = MatrixXd::Zero(2, 2), B = MatrixXd::Ones(2, 1);
  EXPECT_THROW(discretize_zoh(A, B, 0.0), std::invalid_argument);
  EXPECT_THROW(discretize_zoh(A, B, -0.1), std::invalid_argument);
  EXPECT_THROW(discretize_zoh(A, B, std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
  EXPECT_THROW(discretize_zoh(A, B, std::numeric_limits<double>::infinity()), std::invalid_argument);
  EXPECT_THROW(discretize_zoh(MatrixXd::Zero(2, 3), B, 0.1), std::invalid_argument);
  EXPECT_THROW(discretize_zoh(A, MatrixXd::Ones(3, 1), 0.1), std::invalid_argument);
  EXPECT_THROW(discretize_zoh(A, MatrixXd::Ones(2, 0), 0.1), std::invalid_argument);
  MatrixXd An = A;
  An(1, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(discretize_zoh(An, B, 0.1), std::invalid_argument);
}

}  // namespace
}  // namespace hamr::control
