// Tests of the nonlinear plant, paper Section 2, eqs. (1), (6), (7)-(19).

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>

#include "hamr/airframe/urdf_loader.hpp"
#include "hamr/sim/multirotor_model.hpp"
#include "malloc_counter.hpp"
#include "test_airframes.hpp"

namespace hamr::sim {
namespace {

using hamr::test::reference_octorotor;

// ---------------------------------------------------------------------------
// A literal transcription of eqs. (7)-(18) with Omega_p of (19), the Table 1
// parameters and B_str of (29) (written out as printed, both 4x4 halves).
State paper_model(const State& x, const Eigen::VectorXd& u) {
  namespace t1 = hamr::test::table1;
  const double m = t1::kMass, g = t1::kGravity, Jxx = t1::kJxx, Jyy = t1::kJxx, Jzz = t1::kJzz, Jp = t1::kJp;
  const double kb = t1::kKb, kd = t1::kKd, l = t1::kArm;
  const double s45 = std::sin(std::numbers::pi / 4.0), c45 = std::cos(std::numbers::pi / 4.0);
  const double k = kd / kb;
  Eigen::Matrix<double, 4, 8> B;
  B << 1, 1, 1, 1, 1, 1, 1, 1,                             //
      0, -l * s45, -l, -l * s45, 0, l * s45, l, l * s45,   //
      -l, -l * c45, 0, +l * c45, l, l * c45, 0, -l * c45,  //
      +k, +k, -k, -k, +k, +k, -k, -k;
  const Eigen::Vector4d uv = B * u;  // [T tau_x tau_y tau_z]
  const double T = uv(0), tx = uv(1), ty = uv(2), tz = uv(3);
  Eigen::Matrix<double, 8, 1> W;
  for (int i = 0; i < 8; ++i) W(i) = std::sqrt(u(i) / kb);                   // u_T,i = k_b Omega_i^2
  const double Wp = -W(0) - W(1) + W(2) + W(3) - W(4) - W(5) + W(6) + W(7);  // (19)

  const double phi = x(3), th = x(4), psi = x(5), vx = x(6), vy = x(7), vz = x(8);
  const double p = x(9), q = x(10), r = x(11);
  using std::cos, std::sin, std::tan;
  State d;
  d(0) = vx;                                                             // (7)
  d(1) = vy;                                                             // (8)
  d(2) = vz;                                                             // (9)
  d(6) = (cos(phi) * sin(th) * cos(psi) + sin(phi) * sin(psi)) * T / m;  // (10)
  d(7) = (cos(phi) * sin(th) * sin(psi) - sin(phi) * cos(psi)) * T / m;  // (11)
  d(8) = cos(phi) * cos(th) * T / m - g;                                 // (12)
  d(3) = p + sin(phi) * tan(th) * q + cos(phi) * tan(th) * r;            // (13)
  d(4) = cos(phi) * q - sin(phi) * r;                                    // (14)
  d(5) = sin(phi) / cos(th) * q + cos(phi) / cos(th) * r;                // (15)
  d(9) = (-(Jzz - Jyy) * q * r - Jp * q * Wp + tx) / Jxx;                // (16)
  d(10) = ((Jzz - Jxx) * p * r + Jp * p * Wp + ty) / Jyy;                // (17)
  d(11) = (-(Jyy - Jxx) * p * q + tz) / Jzz;                             // (18)
  return d;
}

State random_state(std::mt19937& rng) {
  std::uniform_real_distribution<double> pos(-50.0, 50.0), ang(-1.2, 1.2), yaw(-7.0, 7.0), vel(-8.0, 8.0),
      rate(-4.0, 4.0);
  State x;
  x << pos(rng), pos(rng), pos(rng), ang(rng), ang(rng), yaw(rng), vel(rng), vel(rng), vel(rng), rate(rng), rate(rng),
      rate(rng);
  return x;
}

Eigen::VectorXd random_thrust(std::mt19937& rng, int n, double u_max) {
  std::uniform_real_distribution<double> U(0.0, u_max);
  Eigen::VectorXd u(n);
  for (int i = 0; i < n; ++i) u(i) = U(rng);
  return u;
}

TEST(MultirotorModel, EqualsLiteralTranscriptionOfEqs7To19) {
  const MultirotorModel model(reference_octorotor());
  std::mt19937 rng(20200101);
  for (int trial = 0; trial < 500; ++trial) {
    const State x = random_state(rng);
    const Eigen::VectorXd u = random_thrust(rng, 8, model.u_max()(0));
    State d;
    model.derivative(x, u, d);
    const State ref = paper_model(x, u);
    for (int k = 0; k < 12; ++k) {
      EXPECT_NEAR(d(k), ref(k), 1e-11 * (1.0 + std::abs(ref(k)))) << "trial " << trial << " component " << k;
    }
  }
}

// The same check on the reference airframe file, when it is present (it is
// maintained by the airframe module; this test does not require it).
TEST(MultirotorModel, UrdfReferenceAirframeEqualsLiteralEqs7To19) {
  const std::string path = std::string(HAMR_SOURCE_DIR) + "/airframes/octo_ppnnppnn.urdf";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not present";
  const MultirotorModel model(load_airframe(path));
  ASSERT_EQ(model.rotor_count(), 8);
  std::mt19937 rng(42);
  for (int trial = 0; trial < 100; ++trial) {
    const State x = random_state(rng);
    const Eigen::VectorXd u = random_thrust(rng, 8, model.u_max()(0));
    State d;
    model.derivative(x, u, d);
    const State ref = paper_model(x, u);
    for (int k = 0; k < 12; ++k) {
      EXPECT_NEAR(d(k), ref(k), 1e-11 * (1.0 + std::abs(ref(k)))) << "trial " << trial << " component " << k;
    }
  }
}

TEST(MultirotorModel, RotationAndEulerRateMatricesAreEqs1And6) {
  const double phi = 0.3, th = -0.4, psi = 1.1;
  const Eigen::Matrix3d R = rotation_body_to_inertial(phi, th, psi);
  // (1) is the z-y-x sequence R_z(psi) R_y(theta) R_x(phi).
  const Eigen::Matrix3d Rzyx =
      (Eigen::AngleAxisd(psi, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(th, Eigen::Vector3d::UnitY()) *
       Eigen::AngleAxisd(phi, Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  EXPECT_LT((R - Rzyx).cwiseAbs().maxCoeff(), 1e-15);
  // (6) inverts omega = E(eta) eta_dot, E = [e_x, R_x^T e_y, R_x^T R_y^T e_z].
  const Eigen::Matrix3d Rx = Eigen::AngleAxisd(phi, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Eigen::Matrix3d Ry = Eigen::AngleAxisd(th, Eigen::Vector3d::UnitY()).toRotationMatrix();
  Eigen::Matrix3d E;
  E.col(0) = Eigen::Vector3d::UnitX();
  E.col(1) = Rx.transpose() * Eigen::Vector3d::UnitY();
  E.col(2) = Rx.transpose() * Ry.transpose() * Eigen::Vector3d::UnitZ();
  EXPECT_LT((euler_rate_matrix(phi, th) * E - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-14);
}

TEST(MultirotorModel, HoverEquilibriumOfSymmetricOctorotor) {
  const Airframe a = reference_octorotor();
  const MultirotorModel model(a);
  const Eigen::VectorXd u = Eigen::VectorXd::Constant(8, a.mass * a.gravity / 8.0);
  for (double psi : {0.0, 0.7, -2.5}) {
    State x = State::Zero();
    x(idx::x) = 3.0;
    x(idx::y) = -4.0;
    x(idx::z) = 10.0;
    x(idx::psi) = psi;
    State d;
    model.derivative(x, u, d);
    EXPECT_LT(d.cwiseAbs().maxCoeff(), 1e-13) << "psi = " << psi << ", dxdt = " << d.transpose();
  }
}

TEST(MultirotorModel, FreeFallWithZeroThrust) {
  const MultirotorModel model(reference_octorotor());
  State x = State::Zero();
  x(idx::phi) = 0.4;
  x(idx::theta) = -0.2;
  x(idx::vx) = 1.5;
  x(idx::vz) = -2.0;
  State d;
  model.derivative(x, Eigen::VectorXd::Zero(8), d);
  EXPECT_DOUBLE_EQ(d(idx::x), 1.5);
  EXPECT_DOUBLE_EQ(d(idx::z), -2.0);
  EXPECT_DOUBLE_EQ(d(idx::vx), 0.0);
  EXPECT_DOUBLE_EQ(d(idx::vy), 0.0);
  EXPECT_DOUBLE_EQ(d(idx::vz), -9.81);
  EXPECT_EQ(d.segment<3>(idx::phi), Eigen::Vector3d::Zero());
  EXPECT_EQ(d.segment<3>(idx::p), Eigen::Vector3d::Zero());
}

TEST(MultirotorModel, RotorSpeedsInvertThrustLaw) {
  const MultirotorModel model(reference_octorotor());
  Eigen::VectorXd u = model.u_max();
  u(3) = 0.0;
  const Eigen::VectorXd W = model.rotor_speeds(u);
  EXPECT_NEAR(W(0), hamr::test::kOmegaMax, 1e-10);  // u_max = k_b * 670^2
  EXPECT_EQ(W(3), 0.0);
  for (int i = 0; i < 8; ++i) EXPECT_NEAR(hamr::test::kKb * W(i) * W(i), u(i), 1e-12);
}

// Eq. (19): P rotors (cw seen from above) spin about -z, N rotors about +z;
// h_r = J_p Omega_p e_z.
TEST(MultirotorModel, RotorMomentumIsJpOmegaP_Eq19) {
  const MultirotorModel model(reference_octorotor());
  std::mt19937 rng(7);
  const Eigen::VectorXd u = random_thrust(rng, 8, model.u_max()(0));
  const Eigen::VectorXd W = model.rotor_speeds(u);
  const double Wp = -W(0) - W(1) + W(2) + W(3) - W(4) - W(5) + W(6) + W(7);
  const Eigen::Vector3d h = model.rotor_momentum(u);
  EXPECT_NEAR(h.x(), 0.0, 1e-15);
  EXPECT_NEAR(h.y(), 0.0, 1e-15);
  EXPECT_NEAR(h.z(), hamr::test::kJp * Wp, 1e-14);
  // Only the N (ccw) rotors 3, 4, 7, 8 turning: angular momentum along +z.
  Eigen::VectorXd uN = Eigen::VectorXd::Zero(8);
  uN(2) = uN(3) = uN(6) = uN(7) = 10.0;
  EXPECT_GT(model.rotor_momentum(uN).z(), 0.0);
}

// Gyroscopic terms of (16)-(17): switching J_p on changes p_dot by
// -J_p q Omega_p / Jxx and q_dot by +J_p p Omega_p / Jyy, and nothing else.
TEST(MultirotorModel, GyroscopicTermSign_Eqs16And17) {
  const Airframe a = reference_octorotor();
  Airframe a0 = a;
  for (Rotor& r : a0.rotors) r.J_p = 0.0;
  const MultirotorModel model(a), model0(a0);
  Eigen::VectorXd u = Eigen::VectorXd::Constant(8, 8.0);
  u(2) = u(3) = u(6) = u(7) = 14.0;  // N rotors faster: Omega_p > 0
  const Eigen::VectorXd W = model.rotor_speeds(u);
  const double Wp = -W(0) - W(1) + W(2) + W(3) - W(4) - W(5) + W(6) + W(7);
  ASSERT_GT(Wp, 0.0);
  State x = State::Zero();
  x(idx::p) = 0.7;
  x(idx::q) = 1.3;
  x(idx::r) = -0.4;
  State d, d0;
  model.derivative(x, u, d);
  model0.derivative(x, u, d0);
  EXPECT_NEAR(d(idx::p) - d0(idx::p), -hamr::test::kJp * 1.3 * Wp / 0.15, 1e-12);
  EXPECT_NEAR(d(idx::q) - d0(idx::q), +hamr::test::kJp * 0.7 * Wp / 0.15, 1e-12);
  EXPECT_NEAR(d(idx::r) - d0(idx::r), 0.0, 1e-15);
  EXPECT_LT(d(idx::p) - d0(idx::p), 0.0);  // positive pitch rate with +z rotor momentum rolls negative
  EXPECT_EQ(d.head<9>(), d0.head<9>());
}

// Tilted rotors (thrust axes not along body z) give a lateral force: the
// generic model v_dot = R F_B / m - g e_z with F_B = sum_i u_i a_i.
TEST(MultirotorModel, TiltedRotorsGiveLateralForce) {
  Airframe a = reference_octorotor();
  const double alpha = 0.2;
  for (Rotor& r : a.rotors) r.axis = Eigen::Vector3d(std::sin(alpha), 0.0, std::cos(alpha));
  a.finalize();
  const MultirotorModel model(a);
  const double ui = 12.0;
  const Eigen::VectorXd u = Eigen::VectorXd::Constant(8, ui);
  State x = State::Zero();
  State d;
  model.derivative(x, u, d);
  EXPECT_NEAR(d(idx::vx), 8.0 * ui * std::sin(alpha) / a.mass, 1e-12);
  EXPECT_NEAR(d(idx::vy), 0.0, 1e-12);
  EXPECT_NEAR(d(idx::vz), 8.0 * ui * std::cos(alpha) / a.mass - a.gravity, 1e-12);
  // Yawed by +90 deg the body +x force points along inertial +y.
  x(idx::psi) = std::numbers::pi / 2.0;
  model.derivative(x, u, d);
  EXPECT_NEAR(d(idx::vx), 0.0, 1e-12);
  EXPECT_NEAR(d(idx::vy), 8.0 * ui * std::sin(alpha) / a.mass, 1e-12);
  // The rotor momentum follows the tilted axes too.
  Eigen::VectorXd u2 = u;
  u2(2) = u2(3) = u2(6) = u2(7) = 20.0;  // unbalanced spins: net momentum along the common axis
  const Eigen::Vector3d h = model.rotor_momentum(u2);
  ASSERT_GT(h.norm(), 1e-6);
  EXPECT_NEAR(h.x() / h.z(), std::tan(alpha), 1e-12);
  EXPECT_NEAR(h.y(), 0.0, 1e-15);
}

// Full (non-diagonal) inertia: omega_dot solves J omega_dot = tau - omega x (J omega + h_r).
TEST(MultirotorModel, FullInertiaEulerEquationResidual) {
  Airframe a = reference_octorotor();
  a.inertia << 0.15, 0.01, -0.02, 0.01, 0.17, 0.005, -0.02, 0.005, 0.4;
  a.finalize();
  const MultirotorModel model(a);
  std::mt19937 rng(3);
  const State x = random_state(rng);
  const Eigen::VectorXd u = random_thrust(rng, 8, 20.0);
  State d;
  model.derivative(x, u, d);
  const Eigen::Vector3d w = x.segment<3>(idx::p);
  const Eigen::Vector3d tau = a.wrench.bottomRows<3>() * u;
  const Eigen::Vector3d residual =
      a.inertia * d.segment<3>(idx::p) - (tau - w.cross(a.inertia * w + model.rotor_momentum(u)));
  EXPECT_LT(residual.norm(), 1e-12);
}

TEST(MultirotorModel, DeliveredThrustClampsThenAppliesEffectiveness_Eq28) {
  const MultirotorModel model(reference_octorotor());
  const double umax = model.u_max()(0);
  Eigen::VectorXd u(8), xi(8);
  u << -3.0, 5.0, 30.0, umax, 0.0, 10.0, 10.0, 24.0;
  xi << 1.0, 0.5, 0.5, 1.0, 1.0, 0.0, 0.25, 1.0;
  const Eigen::VectorXd out = model.delivered_thrust(u, xi);
  EXPECT_EQ(out(0), 0.0);
  EXPECT_EQ(out(1), 2.5);
  EXPECT_EQ(out(2), 0.5 * umax);
  EXPECT_EQ(out(3), umax);
  EXPECT_EQ(out(5), 0.0);  // blocked rotor
  EXPECT_EQ(out(6), 2.5);
  EXPECT_EQ(out(7), 24.0);
  Eigen::VectorXd bad = xi;
  bad(2) = 1.5;
  EXPECT_THROW(model.delivered_thrust(u, bad), std::invalid_argument);
  bad(2) = -0.1;
  EXPECT_THROW(model.delivered_thrust(u, bad), std::invalid_argument);
  Eigen::VectorXd nan_u = u;
  nan_u(4) = std::nan("");
  EXPECT_THROW(model.delivered_thrust(nan_u, xi), std::invalid_argument);
  EXPECT_THROW(model.delivered_thrust(Eigen::VectorXd::Zero(7), Eigen::VectorXd::Ones(7)), std::invalid_argument);
}

TEST(MultirotorModel, HotPathsDoNotAllocate) {
  if (!hamr::test::malloc_counting_supported()) GTEST_SKIP() << "allocation counting needs glibc and no sanitizer";
  const MultirotorModel model(reference_octorotor());
  std::mt19937 rng(11);
  const State x = random_state(rng);
  const Eigen::VectorXd u = random_thrust(rng, 8, 20.0);
  const Eigen::VectorXd xi = Eigen::VectorXd::Ones(8);
  Eigen::VectorXd out(8), W(8);
  State d;
  long allocations = 0;
  {
    hamr::test::MallocCounter counter;
    model.derivative(x, u, d);
    model.delivered_thrust(u, xi, out);
    model.rotor_speeds(u, W);
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 0);
  // The counter itself works: a VectorXd allocates.
  {
    hamr::test::MallocCounter counter;
    Eigen::VectorXd v(100);
    v.setZero();
    allocations = counter.count();
  }
  EXPECT_GE(allocations, 1);
}

TEST(MultirotorModel, ConstructorValidatesAirframe) {
  Airframe a = reference_octorotor();
  a.wrench.resize(6, 0);  // as if finalize() was never called
  EXPECT_THROW(MultirotorModel{a}, std::invalid_argument);
  a = reference_octorotor();
  a.inertia(0, 1) = 0.05;  // not symmetric
  EXPECT_THROW(MultirotorModel{a}, std::invalid_argument);
  a = reference_octorotor();
  a.inertia(2, 2) = -0.4;  // not positive definite
  EXPECT_THROW(MultirotorModel{a}, std::invalid_argument);
  a = reference_octorotor();
  a.rotors[2].J_p = -1e-6;
  EXPECT_THROW(MultirotorModel{a}, std::invalid_argument);
  const MultirotorModel model(reference_octorotor());
  State d;
  EXPECT_THROW(model.derivative(State::Zero(), Eigen::VectorXd::Zero(6), d), std::invalid_argument);
}

}  // namespace
}  // namespace hamr::sim
