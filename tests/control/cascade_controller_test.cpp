// Tests of the cascade LQR (hamr/control/cascade_controller.hpp) of Salazar
// et al. 2020, Section 3.1, eqs. (20)-(25), with the Table 3 weights and the
// Table 1 reference vehicle.

#include "hamr/control/cascade_controller.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>

#include "hamr/control/dare.hpp"
#include "linalg.hpp"
#include "reference_vehicle.hpp"

namespace hamr::control {
namespace {

using State = CascadeController::State;
constexpr double kPi = std::numbers::pi;
using test::kG;
using test::kInertia;
using test::kMass;  // reference vehicle (paper Table 1)

template <typename M>
double spectral_radius(const M& m) {
  return hamr::test::spectral_radius(Eigen::MatrixXd(m));
}

// Linearised (10)-(11) at thrust T = m g and yaw psi: world horizontal acceleration.
Eigen::Vector2d linearised_world_acceleration(double g, double psi, const Eigen::Vector2d& tilt) {
  const double phi = tilt[0], theta = tilt[1];
  return {g * (theta * std::cos(psi) + phi * std::sin(psi)), g * (theta * std::sin(psi) - phi * std::cos(psi))};
}

const CascadeController& reference_controller() {
  static const CascadeController c(kMass, kG, kInertia);
  return c;
}

TEST(CascadeController, Table3Defaults) {
  const CascadeGains g;
  Eigen::Matrix<double, 8, 1> q;
  q << 100.0, 820.7, 820.7, 131.3, 25.0, 8.2, 8.2, 3.6;  // Table 3, Q_in
  const Eigen::Matrix<double, 8, 8> Q_expected = q.asDiagonal();
  EXPECT_EQ(g.Q_in, Q_expected);
  EXPECT_EQ(g.R_in, Eigen::Matrix4d::Identity());
  EXPECT_EQ(g.Q_o, Eigen::Matrix4d::Identity());
  EXPECT_EQ(g.R_o, Eigen::Matrix2d::Identity());
  EXPECT_EQ(g.t_s_in, 0.05);
  EXPECT_EQ(g.t_s_o, 0.25);
  EXPECT_EQ(g.max_tilt, 0.35);
}

TEST(CascadeController, DiscreteModelsAreZohOfEq20AndEq23) {
  const CascadeController& c = reference_controller();
  const double T = 0.05, To = 0.25;
  Eigen::Matrix<double, 8, 8> Ad = Eigen::Matrix<double, 8, 8>::Identity();
  Ad.topRightCorner<4, 4>() = T * Eigen::Matrix4d::Identity();
  Eigen::Vector4d beta(1 / kMass, 1 / kInertia[0], 1 / kInertia[1], 1 / kInertia[2]);
  Eigen::Matrix<double, 8, 4> Bd;
  Bd << Eigen::Matrix4d(beta.asDiagonal()) * T * T / 2, Eigen::Matrix4d(beta.asDiagonal()) * T;
  EXPECT_LE((c.Ad_in() - Ad).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_LE((c.Bd_in() - Bd).cwiseAbs().maxCoeff(), 1e-14);
  Eigen::Matrix4d Ado = Eigen::Matrix4d::Identity();
  Ado.topRightCorner<2, 2>() = To * Eigen::Matrix2d::Identity();
  Eigen::Matrix<double, 4, 2> Bdo;
  Bdo << 0, kG * To * To / 2, -kG * To * To / 2, 0, 0, kG * To, -kG * To, 0;
  EXPECT_LE((c.Ad_o() - Ado).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_LE((c.Bd_o() - Bdo).cwiseAbs().maxCoeff(), 1e-13);
}

TEST(CascadeController, Table3ClosedLoopsAreSchurStable) {
  const CascadeController& c = reference_controller();
  const double rho_in = spectral_radius(c.Ad_in() - c.Bd_in() * c.K_in());
  const double rho_o = spectral_radius(c.Ad_o() - c.Bd_o() * c.K_o());
  EXPECT_LT(rho_in, 1.0);
  EXPECT_LT(rho_o, 1.0);
  // P are the DARE solutions of the stored models (defining equation).
  const Eigen::MatrixXd res_in = dare_residual(c.Ad_in(), c.Bd_in(), c.gains().Q_in, c.gains().R_in, c.P_in());
  const Eigen::MatrixXd res_o = dare_residual(c.Ad_o(), c.Bd_o(), c.gains().Q_o, c.gains().R_o, c.P_o());
  EXPECT_LE(res_in.norm(), 1e-12 * c.P_in().norm());
  EXPECT_LE(res_o.norm(), 1e-12 * c.P_o().norm());
  RecordProperty("rho_inner", std::to_string(rho_in));
  RecordProperty("rho_outer", std::to_string(rho_o));
}

TEST(CascadeController, GainStructureAndSignsFollowEq20AndEq23) {
  // Diagonal weights on decoupled double integrators: T acts on (z, vz) only,
  // tau_x on (phi, p), tau_y on (theta, q), tau_z on (psi, r).
  const CascadeController& c = reference_controller();
  const auto& K = c.K_in();
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 8; ++j) {
      if (j == i || j == i + 4) {
        EXPECT_GT(K(i, j), 0.0) << "positive error must increase input " << i;
      } else {
        EXPECT_NEAR(K(i, j), 0.0, 1e-9 * K.cwiseAbs().maxCoeff()) << i << "," << j;
      }
    }
  }
  // Outer loop (23): a_x = g theta, a_y = -g phi. A target ahead in +x needs theta > 0,
  // a target in +y needs phi < 0.
  const auto& Ko = c.K_o();
  EXPECT_GT(Ko(1, 0), 0.0);
  EXPECT_GT(Ko(1, 2), 0.0);
  EXPECT_LT(Ko(0, 1), 0.0);
  EXPECT_LT(Ko(0, 3), 0.0);
  EXPECT_NEAR(Ko(0, 0), 0.0, 1e-9);
  EXPECT_NEAR(Ko(1, 1), 0.0, 1e-9);
  // Isotropic weights: both axes get the same gain magnitude.
  EXPECT_NEAR(Ko(1, 0), -Ko(0, 1), 1e-9);
  EXPECT_NEAR(Ko(1, 2), -Ko(0, 3), 1e-9);
}

TEST(CascadeController, HoverFeedForwardEq22) {
  const CascadeController& c = reference_controller();
  State x = State::Zero();
  x[0] = 3.0;  // horizontal position does not enter the inner loop
  x[1] = -4.0;
  const Eigen::Vector4d u = c.inner(x, AttitudeReference{});
  EXPECT_EQ(u, Eigen::Vector4d(kMass * kG, 0, 0, 0));
  EXPECT_EQ(c.u_v_ff(), Eigen::Vector4d(kMass * kG, 0, 0, 0));
}

TEST(CascadeController, InnerLoopIsKinTimesErrorEq21) {
  // Finite-difference check of the law u_v = u_v_ff + K_in e_in, e_in = ref - state.
  const CascadeController& c = reference_controller();
  State x = State::Zero();
  const AttitudeReference ref{};
  const int state_index[8] = {2, 3, 4, 5, 8, 9, 10, 11};
  for (int j = 0; j < 8; ++j) {
    State xp = x;
    xp[state_index[j]] = 0.01;
    const Eigen::Vector4d du = c.inner(xp, ref) - c.inner(x, ref);
    EXPECT_LE((du + 0.01 * c.K_in().col(j)).cwiseAbs().maxCoeff(), 1e-12) << "column " << j;
  }
}

TEST(CascadeController, WrapToPi) {
  EXPECT_DOUBLE_EQ(wrap_to_pi(0.3), 0.3);
  EXPECT_DOUBLE_EQ(wrap_to_pi(kPi), kPi);
  EXPECT_DOUBLE_EQ(wrap_to_pi(-kPi), kPi);  // (-pi, pi]
  EXPECT_NEAR(wrap_to_pi(1.5 * kPi), -0.5 * kPi, 1e-15);
  EXPECT_NEAR(wrap_to_pi(-1.5 * kPi), 0.5 * kPi, 1e-15);
  EXPECT_NEAR(wrap_to_pi(7 * kPi + 0.2), -kPi + 0.2, 1e-13);
  EXPECT_THROW(wrap_to_pi(std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
}

TEST(CascadeController, YawErrorIsWrapped) {
  // psi_ref = pi - 0.1, psi = -pi + 0.1: the short way is -0.2 rad, not +2 pi - 0.2.
  const CascadeController& c = reference_controller();
  State x = State::Zero();
  x[5] = -kPi + 0.1;
  AttitudeReference ref;
  ref.psi = kPi - 0.1;
  const double tau_z = c.inner(x, ref)[3];
  EXPECT_NEAR(tau_z, -0.2 * c.K_in()(3, 3), 1e-12);
  EXPECT_LT(tau_z, 0.0);
}

TEST(CascadeController, OuterLoopHeadingCompensationKeepsWorldAcceleration) {
  // For one world-frame position error, the tilt references at heading psi,
  // fed through (10)-(11) linearised at psi, give the acceleration of heading 0.
  const CascadeController& c = reference_controller();
  const PositionReference ref{0.3, -0.2, 0.1, 0.05};
  State x = State::Zero();
  const Eigen::Vector2d tilt0 = c.outer(x, ref);
  ASSERT_LT(tilt0.norm(), c.gains().max_tilt) << "test must stay unsaturated";
  const Eigen::Vector2d a0 = linearised_world_acceleration(kG, 0.0, tilt0);
  // At psi = 0 the design is (23) itself: a = Bd-direction [g theta, -g phi].
  EXPECT_NEAR(a0[0], kG * tilt0[1], 1e-15);
  EXPECT_NEAR(a0[1], -kG * tilt0[0], 1e-15);
  for (double psi : {0.4, kPi / 2, 2.0, kPi, -kPi / 2, -2.7, 5.0}) {
    x[5] = psi;
    const Eigen::Vector2d tilt = c.outer(x, ref);
    EXPECT_NEAR(tilt.norm(), tilt0.norm(), 1e-14) << "psi=" << psi;
    const Eigen::Vector2d a = linearised_world_acceleration(kG, psi, tilt);
    EXPECT_LE((a - a0).norm(), 1e-12) << "psi=" << psi;
  }
  // At psi = pi/2 the body x axis points along world +y and (10) reads a_x = g phi:
  // a world +x error is corrected by roll alone, with phi > 0.
  x[5] = kPi / 2;
  const Eigen::Vector2d t90 = c.outer(x, PositionReference{1e-3, 0, 0, 0});
  EXPECT_NEAR(t90[1], 0.0, 1e-15);  // no pitch
  EXPECT_GT(t90[0], 0.0);           // a_x = g phi sin(pi/2) > 0 needs phi > 0
}

TEST(CascadeController, TiltLimitKeepsDirection) {
  const CascadeController& c = reference_controller();
  const double max_tilt = c.gains().max_tilt;
  State x = State::Zero();
  x[5] = 0.7;
  const PositionReference small{0.01, 0.02, -0.003, 0.0};
  const PositionReference large{1000 * small.x, 1000 * small.y, 1000 * small.vx, 1000 * small.vy};
  const Eigen::Vector2d ts = c.outer(x, small);
  const Eigen::Vector2d tl = c.outer(x, large);
  ASSERT_LT(ts.norm(), max_tilt);
  EXPECT_NEAR(tl.norm(), max_tilt, 1e-14);
  EXPECT_LE((tl - max_tilt * ts.normalized()).norm(), 1e-12);

  std::mt19937 gen(42);
  std::uniform_real_distribution<double> ud(-50.0, 50.0);
  for (int i = 0; i < 200; ++i) {
    State xr = State::Zero();
    for (int k = 0; k < 12; ++k) xr[k] = ud(gen);
    const Eigen::Vector2d t = c.outer(xr, PositionReference{ud(gen), ud(gen), ud(gen), ud(gen)});
    EXPECT_LE(t.norm(), max_tilt * (1 + 1e-15));
  }
}

// Linear plant of the inner loop, eq. (20) in physical variables: z'' = (T - m g)/m,
// phi'' = tau_x/Jxx, theta'' = tau_y/Jyy, psi'' = tau_z/Jzz (hover linearisation of
// (12)-(18)). Integrated exactly over each hold interval (constant input).
void hold_inner_plant(State& x, const Eigen::Vector4d& u, double dt) {
  const Eigen::Vector4d acc((u[0] - kMass * kG) / kMass, u[1] / kInertia[0], u[2] / kInertia[1], u[3] / kInertia[2]);
  const int pos[4] = {2, 3, 4, 5}, vel[4] = {8, 9, 10, 11};
  for (int i = 0; i < 4; ++i) {
    x[pos[i]] += x[vel[i]] * dt + 0.5 * acc[i] * dt * dt;
    x[vel[i]] += acc[i] * dt;
  }
}

TEST(CascadeController, InnerLoopAltitudeStepSettles) {
  // Discrete inner loop at t_s_in = 0.05 s on the linearised plant (20): a 1 m
  // altitude step settles to < 1 % within 8 s (Table 3 weights: Q_z = 100,
  // Q_vz = 25, R_T = 1 with m = 8 kg) and the decoupled channels stay at rest.
  const CascadeController& c = reference_controller();
  const double ts = c.gains().t_s_in;
  State x = State::Zero();
  AttitudeReference ref;
  ref.z = 1.0;
  double last_outside = 0.0;
  for (int k = 0; k < static_cast<int>(20.0 / ts); ++k) {
    const double t = k * ts;
    if (std::abs(x[2] - 1.0) >= 0.01) last_outside = t;
    const Eigen::Vector4d u = c.inner(x, ref);
    hold_inner_plant(x, u, ts);
  }
  EXPECT_LT(last_outside, 8.0) << "altitude error stays above 1 % until t = " << last_outside;
  EXPECT_NEAR(x[2], 1.0, 1e-6);
  for (int i : {0, 1, 3, 4, 5, 9, 10, 11}) EXPECT_EQ(x[i], 0.0) << "channel " << i;
  RecordProperty("altitude_settling_1pct_s", std::to_string(last_outside + ts));
}

TEST(CascadeController, InnerLoopAttitudeAndYawStepsSettle) {
  const CascadeController& c = reference_controller();
  const double ts = c.gains().t_s_in;
  State x = State::Zero();
  x[5] = kPi - 0.05;  // yaw step across the +-pi seam
  AttitudeReference ref;
  ref.phi = 0.1;
  ref.theta = -0.1;
  ref.psi = -kPi + 0.05;
  for (int k = 0; k < static_cast<int>(10.0 / ts); ++k) hold_inner_plant(x, c.inner(x, ref), ts);
  EXPECT_NEAR(x[3], 0.1, 1e-3);
  EXPECT_NEAR(x[4], -0.1, 1e-3);
  EXPECT_NEAR(wrap_to_pi(x[5] - ref.psi), 0.0, 1e-3);
  EXPECT_GT(x[5], kPi - 0.05) << "yaw must go the short way (increasing through +pi)";
}

TEST(CascadeController, CascadePositionStepAtHeadingSettles) {
  // Full cascade on the hover-linearised 12-state plant, (10)-(11) linearised at
  // the current yaw: outer loop every t_s_o = 0.25 s, inner every t_s_in = 0.05 s.
  const CascadeController& c = reference_controller();
  const double ts = c.gains().t_s_in;
  const int ratio = static_cast<int>(std::lround(c.gains().t_s_o / ts));
  State x = State::Zero();
  x[5] = 0.8;
  const PositionReference pref{2.0, -1.0, 0.0, 0.0};
  AttitudeReference aref;
  aref.z = 0.0;
  aref.psi = 0.8;
  const int substeps = 10;
  for (int k = 0; k < static_cast<int>(40.0 / ts); ++k) {
    if (k % ratio == 0) {
      const Eigen::Vector2d tilt = c.outer(x, pref);
      aref.phi = tilt[0];
      aref.theta = tilt[1];
    }
    const Eigen::Vector4d u = c.inner(x, aref);
    for (int s = 0; s < substeps; ++s) {
      const double h = ts / substeps;
      const Eigen::Vector2d a = linearised_world_acceleration(kG, x[5], Eigen::Vector2d(x[3], x[4]));
      x[0] += x[6] * h + 0.5 * a[0] * h * h;
      x[1] += x[7] * h + 0.5 * a[1] * h * h;
      x[6] += a[0] * h;
      x[7] += a[1] * h;
      hold_inner_plant(x, u, h);
    }
  }
  EXPECT_NEAR(x[0], 2.0, 0.02);
  EXPECT_NEAR(x[1], -1.0, 0.01);
  EXPECT_NEAR(x[6], 0.0, 0.01);
  EXPECT_NEAR(x[7], 0.0, 0.01);
}

TEST(CascadeController, GenericOverVehicle) {
  // A 1.5 kg quadrotor-sized vehicle: the same design stays Schur stable.
  const CascadeController c(1.5, kG, Eigen::Vector3d(0.02, 0.025, 0.04));
  EXPECT_LT(spectral_radius(c.Ad_in() - c.Bd_in() * c.K_in()), 1.0);
  EXPECT_LT(spectral_radius(c.Ad_o() - c.Bd_o() * c.K_o()), 1.0);
  EXPECT_DOUBLE_EQ(c.u_v_ff()[0], 1.5 * kG);
  EXPECT_NEAR(c.Bd_in()(4 + 1, 1), 0.05 / 0.02, 1e-14);
}

TEST(CascadeController, RejectsBadParameters) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(CascadeController(0.0, kG, kInertia), std::invalid_argument);
  EXPECT_THROW(CascadeController(nan, kG, kInertia), std::invalid_argument);
  EXPECT_THROW(CascadeController(kMass, -kG, kInertia), std::invalid_argument);
  EXPECT_THROW(CascadeController(kMass, kG, Eigen::Vector3d(0.15, 0.0, 0.4)), std::invalid_argument);
  CascadeGains g;
  g.t_s_in = 0.0;
  EXPECT_THROW(CascadeController(kMass, kG, kInertia, g), std::invalid_argument);
  g = CascadeGains{};
  g.max_tilt = 2.0;
  EXPECT_THROW(CascadeController(kMass, kG, kInertia, g), std::invalid_argument);
  g = CascadeGains{};
  g.Q_in(0, 0) = -1.0;
  try {
    CascadeController bad(kMass, kG, kInertia, g);
    ADD_FAILURE() << "indefinite Q_in accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("inner loop"), std::string::npos) << e.what();
  }
  g = CascadeGains{};
  g.Q_o(0, 0) = 0.0;  // x position unweighted: the integrator mode of e_x is undetectable
  EXPECT_THROW(CascadeController(kMass, kG, kInertia, g), std::invalid_argument);

  const CascadeController& c = reference_controller();
  State x = State::Zero();
  x[4] = nan;
  EXPECT_THROW(c.inner(x, AttitudeReference{}), std::invalid_argument);
  EXPECT_THROW(c.outer(x, PositionReference{}), std::invalid_argument);
  EXPECT_THROW(c.outer(State::Zero(), PositionReference{nan, 0, 0, 0}), std::invalid_argument);
}

}  // namespace
}  // namespace hamr::control
