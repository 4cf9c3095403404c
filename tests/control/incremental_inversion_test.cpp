// Tests of the incremental inner loop (hamr/control/incremental_inversion.hpp)
// on a plant that is exactly the law's model, M y = B_true u + g over each
// interval (thrust along body z, J omega' = tau + g): (INDI-1)-(INDI-5) and
// the contraction (S-2) of hamr/control/indi_stability.hpp. The effectiveness
// is the reference octorotor's B_str, eq. (29) of Salazar et al. 2020
// (tests/allocation/reference_octorotor.hpp).

#include "hamr/control/incremental_inversion.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "../allocation/reference_octorotor.hpp"
#include "hamr/control/butterworth_lowpass.hpp"
#include "hamr/control/indi_stability.hpp"
#include "malloc_counter.hpp"
#include "reference_vehicle.hpp"

namespace hamr::control {
namespace {

using allocation::EffectivenessMatrix;
constexpr double kT = 0.05;  // the reference inner sample (Table 3)

IncrementalInversionParameters reference_parameters(double cutoff = 0.0, IncrementRows rows = kThrustAndTorqueRows) {
  return {test::kMass, Eigen::Matrix3d(test::kInertia.asDiagonal()), kT, cutoff, rows};
}

/// The plant of the file comment: one interval with the thrusts u held.
struct LinearPlant {
  EffectivenessMatrix B_true;
  Eigen::Matrix4d M;
  Eigen::Vector4d g = Eigen::Vector4d::Zero();  // unmodelled terms (gyroscopic), constant
  Eigen::Vector3d omega = Eigen::Vector3d::Zero();
  Eigen::Vector3d specific_force = Eigen::Vector3d::Zero();
  Eigen::Vector4d y = Eigen::Vector4d::Zero();  // [f_z, omega'] of the last interval
  void advance(const Eigen::VectorXd& u) {
    y = M.inverse() * (B_true * u + g);
    omega += kT * y.tail<3>();
    specific_force = Eigen::Vector3d(0.0, 0.0, y(0));
  }
};

LinearPlant reference_plant(const Eigen::VectorXd& xi_true) {
  LinearPlant p;
  p.B_true = allocation::test::reference_B_str() * xi_true.asDiagonal();
  p.M.setZero();
  p.M(0, 0) = test::kMass;
  p.M.bottomRightCorner<3, 3>() = test::kInertia.asDiagonal();
  return p;
}

TEST(IncrementalInversion, OneStepInvertsAKnownEffectivenessExactly) {
  // (INDI-4) with B_model = B_true and no filter: the interval after one
  // command delivers M nu exactly, whatever the constant unmodelled terms g.
  const EffectivenessMatrix B = allocation::test::reference_B_str();
  LinearPlant plant = reference_plant(Eigen::VectorXd::Ones(8));
  plant.g << 0.0, 0.03, -0.02, 0.05;
  plant.omega << 0.1, -0.2, 0.3;
  IncrementalInversion indi(reference_parameters(), 8);
  EXPECT_TRUE(indi.M().isApprox(plant.M));
  indi.start(plant.omega);
  std::mt19937 rng(7);
  const Eigen::Matrix<double, Eigen::Dynamic, 4> A =
      allocation_map(B, Eigen::VectorXd::Ones(8), Eigen::VectorXd::Ones(8), false);
  const Eigen::VectorXd W = allocation::test::uniform(rng, 8, 0.5, 2.0);
  const Eigen::Matrix<double, Eigen::Dynamic, 4> A_weighted = allocation_map(B, W, W, false);
  for (int k = 0; k < 5; ++k) {  // any thrusts before
    const Eigen::VectorXd u = allocation::test::uniform(rng, 8, 5.0, 15.0);
    plant.advance(u);
    indi.measure(plant.omega, plant.specific_force, u);
  }
  const Eigen::VectorXd u0 = allocation::test::uniform(rng, 8, 5.0, 15.0);
  plant.advance(u0);
  indi.measure(plant.omega, plant.specific_force, u0);
  EXPECT_TRUE(indi.measured_acceleration().isApprox(plant.y, 1e-12));
  EXPECT_TRUE(indi.wrench_deficit(B).isApprox(-plant.g, 1e-9));  // (INDI-5): (B - B_true) u0 - g = -g
  const Eigen::Vector4d nu(10.5, 0.4, -0.3, 0.2);
  const Eigen::Vector4d u_v = indi.command(nu, B);
  for (const auto* map : {&A, &A_weighted}) {
    LinearPlant next = plant;
    next.advance(*map * u_v);
    EXPECT_TRUE(next.y.isApprox(nu, 1e-12)) << next.y.transpose() << " vs " << nu.transpose();
  }
}

TEST(IncrementalInversion, WithAMismatchTheResidualContractsByIMinusLambda) {
  // Rotors 2 and 3 blocked, the model unaware (B_model = B_str): the wrench
  // residual r_k = M nu - B_true u_k follows r_k = (I - Lambda) r_{k-1}
  // exactly (indi_stability.hpp), Lambda = B_true A.
  const EffectivenessMatrix B = allocation::test::reference_B_str();
  Eigen::VectorXd xi = Eigen::VectorXd::Ones(8);
  xi(1) = xi(2) = 0.0;
  LinearPlant plant = reference_plant(xi);
  const Eigen::Matrix<double, Eigen::Dynamic, 4> A =
      allocation_map(B, Eigen::VectorXd::Ones(8), Eigen::VectorXd::Ones(8), false);
  const Eigen::Matrix4d Lambda = effectiveness_mismatch(B, xi, A);
  const IncrementContraction c = increment_contraction(Lambda, kThrustAndTorqueRows);
  ASSERT_TRUE(c.contracts()) << c.spectral_radius;
  IncrementalInversion indi(reference_parameters(), 8);
  indi.start(plant.omega);
  const Eigen::Vector4d nu(9.81, 0.5, -0.2, 0.1);
  Eigen::VectorXd u = A * indi.command(nu, B);  // not ready: M nu
  plant.advance(u);
  Eigen::Vector4d r = plant.M * nu - plant.B_true * u;
  const double r0 = r.norm();
  for (int k = 1; k <= 40; ++k) {
    indi.measure(plant.omega, plant.specific_force, u);
    u = A * indi.command(nu, B);
    plant.advance(u);
    const Eigen::Vector4d r_next = plant.M * nu - plant.B_true * u;
    EXPECT_LT((r_next - (Eigen::Matrix4d::Identity() - Lambda) * r).norm(), 1e-9 * r0) << k;
    r = r_next;
  }
  EXPECT_LT(r.norm(), std::pow(c.spectral_radius, 40) * r0 * 10.0 + 1e-9 * r0);
  EXPECT_TRUE(plant.y.isApprox(nu, 1e-6));  // the blocked rotors compensated without being known
}

TEST(IncrementalInversion, OneFilterOnBothSidesMatchesTheDelays) {
  // (INDI-3): with the same filter on y and u0, d_hat of a plant that is
  // exactly the model stays zero for any thrust history; the filter on y
  // alone (u0 unfiltered) leaves a deficit the size of the thrust's change.
  const EffectivenessMatrix B = allocation::test::reference_B_str();
  LinearPlant plant = reference_plant(Eigen::VectorXd::Ones(8));
  IncrementalInversion indi(reference_parameters(5.0), 8);
  ButterworthLowpass y_only(4, 5.0, kT);
  indi.start(plant.omega);
  double matched = 0.0, unmatched = 0.0;
  Eigen::VectorXd y_f(4);
  for (int k = 0; k < 200; ++k) {
    Eigen::VectorXd u = Eigen::VectorXd::Constant(8, 10.0);
    for (int i = 0; i < 8; ++i) u(i) += 3.0 * std::sin(0.3 * k + i) + (k % 40 < 20 ? 1.0 : -1.0) * (i % 3);
    plant.advance(u);
    indi.measure(plant.omega, plant.specific_force, u);
    y_only.step(plant.y, y_f);
    matched = std::max(matched, indi.wrench_deficit(B).norm());
    unmatched = std::max(unmatched, (B * u - plant.M * y_f).norm());
  }
  EXPECT_LT(matched, 1e-9);
  EXPECT_GT(unmatched, 1.0);
}

TEST(IncrementalInversion, NonIncrementalRowsAreThePlainInversion) {
  // kTorqueRows: the thrust row of (INDI-4) is m nu_T whatever is measured;
  // before the first interval every row is M nu.
  const EffectivenessMatrix B = allocation::test::reference_B_str();
  IncrementalInversion indi(reference_parameters(0.0, kTorqueRows), 8);
  indi.start(Eigen::Vector3d::Zero());
  const Eigen::Vector4d nu(9.0, 1.0, 2.0, 3.0);
  EXPECT_FALSE(indi.ready());
  EXPECT_TRUE(indi.command(nu, B).isApprox(indi.M() * nu, 1e-15));
  indi.measure(Eigen::Vector3d(0.1, 0.2, 0.3), Eigen::Vector3d(0.0, 0.0, 3.0), Eigen::VectorXd::Constant(8, 12.0));
  const Eigen::Vector4d u_v = indi.command(nu, B);
  EXPECT_DOUBLE_EQ(u_v(0), test::kMass * 9.0);
  EXPECT_NE(u_v(1), indi.M()(1, 1) * 1.0);
}

TEST(IncrementalInversion, RefusesBadInput) {
  EXPECT_THROW(IncrementalInversion(reference_parameters(), 0), std::invalid_argument);
  EXPECT_THROW(IncrementalInversion(reference_parameters(10.0), 8), std::invalid_argument);  // Nyquist
  IncrementalInversionParameters p = reference_parameters();
  p.inertia(0, 1) = 1.0;  // not symmetric
  EXPECT_THROW(IncrementalInversion(p, 8), std::invalid_argument);
  p = reference_parameters();
  p.mass = -1.0;
  EXPECT_THROW(IncrementalInversion(p, 8), std::invalid_argument);
  IncrementalInversion indi(reference_parameters(), 8);
  EXPECT_THROW(indi.measure(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::VectorXd::Zero(8)),
               std::invalid_argument);  // before start()
  indi.start(Eigen::Vector3d::Zero());
  EXPECT_THROW(indi.measure(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::VectorXd::Zero(7)),
               std::invalid_argument);
  EXPECT_THROW(indi.measure(Eigen::Vector3d::Constant(std::nan("")), Eigen::Vector3d::Zero(), Eigen::VectorXd::Zero(8)),
               std::invalid_argument);
  EXPECT_THROW(indi.command(Eigen::Vector4d::Zero(), EffectivenessMatrix::Zero(4, 7)), std::invalid_argument);
}

TEST(IncrementalInversion, MeasureAndCommandDoNotAllocate) {
  if (!hamr::test::malloc_counting_supported()) GTEST_SKIP() << "allocation counting needs glibc and no sanitizer";
  const EffectivenessMatrix B = allocation::test::reference_B_str();
  IncrementalInversion indi(reference_parameters(5.0), 8);
  indi.start(Eigen::Vector3d::Zero());
  const Eigen::VectorXd u = Eigen::VectorXd::Constant(8, 10.0);
  double sink = 0.0;
  long allocations = 0;
  {
    hamr::test::MallocCounter counter;
    for (int k = 0; k < 100; ++k) {
      indi.measure(Eigen::Vector3d(0.01 * k, 0.0, 0.0), Eigen::Vector3d(0.0, 0.0, 9.8), u);
      sink += indi.command(Eigen::Vector4d(9.8, 0.1, 0.0, 0.0), B).sum();
    }
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_TRUE(std::isfinite(sink));
}

}  // namespace
}  // namespace hamr::control
