/// Property test: control allocation on random controllable airframes.
///
/// For every seed a random airframe (random_airframe.hpp) with 4..12 rotors is
/// drawn. If assess(all rotors, Rated) says the hover point G = [m g 0 0 0] is
/// strictly inside the attainable set Omega = B_str [0, u_max]^n, then every
/// u_v with |u_v - G| <= 0.5 ACAI is in Omega too (ACAI is the Euclidean
/// distance from G to the boundary of Omega, acai.hpp), i.e. (26)
/// B_CA u_T = u_v has a solution with 0 <= u_T <= u_max. The allocator is run
/// with xi = 1 (B_CA = B_str, eq. (28)) on G and on random points of that ball.
///
/// What is asserted, and why it must hold:
///  - Always (every policy, every stage): u_T finite and 0 <= u_T <= u_max
///    exactly, and result.unallocated = u_v - B_CA u_T (algorithm1.hpp,
///    "Guarantees for every stage").
///  - Status Exact or RedefinedWeights: |B_CA u_T - u_v| <= 1e-8 |u_v|. Those
///    statuses mean (27) / (31)-(32) was regular (M = B W B^T invertible) and
///    its solution met (33), and (27) satisfies B u_T = u_v by construction.
///  - Nominal (W_inv = I, no redefinition: the clamped generalized inverse
///    (27)): only the above. A feasible u_v does not make the minimum-norm
///    solution (27) satisfy (33); clamping then leaves a residual, which is
///    the documented behaviour of the unstarred cases.
///  - B* (partition (44), weights (43)/(46) from random R in [0.6, 1], and
///    Algorithm 1's redefinition W = I when (33) is violated, then the
///    bounded least-squares fallback): the unallocated part must be ~0
///    (1e-8 |u_v|) for every feasible u_v, whatever the stage. The paper
///    (Section 4, after (33)) claims W = I gives a feasible solution whenever
///    (26) has one; that claim is false in general (the minimum-norm solution
///    of (26) may leave [0, u_max] although another solution stays inside:
///    seed 1223, n = 10, is such an airframe), which is why stage 4 is an
///    exact bounded solver. The test counts how often stage 4 was needed and
///    requires it at least once, so that the fallback is really exercised.
///    A residual is cross-checked against an independent witness
///    (alternating projections) so that a failure says whether u_v was
///    attainable.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "hamr/allocation/control_allocator.hpp"
#include "hamr/allocation/policies.hpp"
#include "hamr/controllability/acai.hpp"
#include "random_airframe.hpp"

namespace {

using hamr::Airframe;
using hamr::all_rotors;
using namespace hamr::allocation;
namespace hc = hamr::controllability;

constexpr double kRelTol = 1e-8;
constexpr int kPerturbations = 25;

/// Uniform point of the 4-ball of radius r around c.
Eigen::Vector4d ball_point(std::mt19937_64& rng, const Eigen::Vector4d& c, double r) {
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Eigen::Vector4d d(normal(rng), normal(rng), normal(rng), normal(rng));
  d.normalize();
  return c + r * std::pow(unit(rng), 0.25) * d;
}

/// Independent witness that (26) has a bounded solution: alternating
/// projections between the affine set {u : B u = u_v} and the box
/// [0, u_max] (von Neumann; for two closed convex sets with a non-empty
/// intersection the iterates converge to a point of it). Returns the relative
/// residual |B u - u_v| / |u_v| of the final clamped iterate.
double witness_residual(const hamr::EffectivenessMatrix& B, const Eigen::VectorXd& u_max, const Eigen::Vector4d& u_v) {
  const Eigen::Matrix4d M = B * B.transpose();
  const Eigen::LDLT<Eigen::Matrix4d> ldlt(M);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(B.cols());
  for (int k = 0; k < 200000; ++k) {
    u += B.transpose() * ldlt.solve(u_v - B * u);
    u = u.cwiseMax(0.0).cwiseMin(u_max);
    if ((u_v - B * u).norm() <= 1e-10 * u_v.norm()) break;
  }
  return (u_v - B * u).norm() / u_v.norm();
}

/// Checks one allocation; returns the relative residual |B u_T - u_v| / |u_v|.
double check_allocation(const Airframe& af, const Eigen::Vector4d& u_v, const AllocationResult& r,
                        const std::string& what) {
  const Eigen::VectorXd u_max = af.u_max();
  EXPECT_EQ(r.u_T.size(), af.rotor_count()) << what;
  EXPECT_TRUE(r.u_T.allFinite()) << what;
  for (int i = 0; i < af.rotor_count(); ++i) {
    EXPECT_GE(r.u_T[i], 0.0) << what << " rotor " << i + 1;
    EXPECT_LE(r.u_T[i], u_max[i]) << what << " rotor " << i + 1;
  }
  const Eigen::Vector4d residual = u_v - af.B_str * r.u_T;
  EXPECT_LE((r.unallocated - residual).norm(), 1e-12 * u_v.norm()) << what;
  const double rel = residual.norm() / u_v.norm();
  if (r.status == AllocationStatus::Exact || r.status == AllocationStatus::RedefinedWeights) {
    EXPECT_LE(rel, kRelTol) << what << " status " << to_string(r.status);
  }
  return rel;
}

TEST(AllocationProperty, FeasibleVirtualControlsOnRandomAirframes_Eq26_27_33) {
  int controllable = 0;
  int starred_checked = 0;
  int nominal_exact = 0;
  int stage_count[4] = {0, 0, 0, 0};
  int stage4_with_bounds = 0;  ///< stage 4 was exact although W = I left the bounds
  for (std::uint64_t seed = 1000; seed < 1400; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const int n = hamr::test::random_rotor_count(seed, 4, 12);
    const Airframe af = hamr::test::random_property_airframe(n, seed);
    const hc::Assessment a = hc::assess(af, all_rotors(n), hc::ThrustLimit::Rated);
    if (!a.controllable) continue;
    ++controllable;
    ASSERT_GT(a.acai, 0.0);

    std::mt19937_64 rng(seed * 7919 + 1);
    std::uniform_real_distribution<double> reliability(0.6, 1.0);
    Eigen::VectorXd R(n);
    for (int i = 0; i < n; ++i) R[i] = reliability(rng);
    const Eigen::VectorXd I_B = Eigen::VectorXd::Zero(n);  // unused by Nominal and B*
    const AllocationWeights w_nominal = policy_weights(Policy::Nominal, I_B, R);
    const AllocationWeights w_bstar = policy_weights(Policy::BStar, I_B, R);
    ASSERT_TRUE(w_bstar.partitioned);

    ControlAllocator alloc(af.B_str, af.u_max());
    const Eigen::VectorXd xi = Eigen::VectorXd::Ones(n);
    const Eigen::Vector4d G = af.hover_point();
    for (int s = -1; s < kPerturbations; ++s) {
      const Eigen::Vector4d u_v = s < 0 ? G : ball_point(rng, G, 0.5 * a.acai);
      const std::string what = "n=" + std::to_string(n) + " sample " + std::to_string(s);

      const AllocationResult nominal = alloc.allocate(u_v, xi, w_nominal, default_options(Policy::Nominal));
      check_allocation(af, u_v, nominal, "nominal " + what);
      nominal_exact += nominal.status == AllocationStatus::Exact;

      const AllocationResult bstar = alloc.allocate(u_v, xi, w_bstar, default_options(Policy::BStar));
      const double rel = check_allocation(af, u_v, bstar, "B* " + what);
      ++starred_checked;
      ++stage_count[static_cast<int>(bstar.stage)];
      if (bstar.stage == AllocationStage::BoundedLeastSquares) {
        EXPECT_TRUE(bstar.bls_converged) << "B* " << what;
        stage4_with_bounds += rel <= kRelTol;
      }
      EXPECT_LE(rel, kRelTol) << "B* " << what << " stage " << to_string(bstar.stage)
                              << ": u_v inside 0.5 ACAI left unallocated; independent witness residual "
                              << witness_residual(af.B_str, af.u_max(), u_v);
    }
  }
  std::printf("controllable %d, starred checks %d, nominal exact %d, B* stages %d/%d/%d/%d\n", controllable,
              starred_checked, nominal_exact, stage_count[0], stage_count[1], stage_count[2], stage_count[3]);
  // Not vacuous: a reasonable share of the random airframes is controllable,
  // and the exact bounded fallback was needed (W = I left the bounds).
  EXPECT_GE(controllable, 20) << "too few controllable random airframes";
  EXPECT_GE(stage4_with_bounds, 1) << "the bounded least-squares stage was never exercised";
}

}  // namespace
