// ACAI and controllability verdicts (Du, Quan, Yang and Cai, "Controllability
// analysis for multirotor helicopter rotor degradation and failure", J. Guid.
// Control Dyn. 38(5), 2015; Salazar et al. 2020 for the reference octorotor).
#include "hamr/controllability/acai.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include "test_airframes.hpp"

namespace hamr::controllability {
namespace {

using test::du_hexarotor;
using test::reference_octorotor;

constexpr VerdictBand kExact = VerdictBand::exact();

constexpr RotorSet set_of(std::initializer_list<int> numbers_1based) {
  RotorSet s = 0;
  for (int k : numbers_1based) s |= RotorSet{1} << (k - 1);
  return s;
}

// Support function of Omega = {B u : u in [0, u_max]}: h(xi) = max_u xi.B u.
double support(const EffectivenessMatrix& B, const Eigen::VectorXd& u_max, const Eigen::Vector4d& xi) {
  double h = 0.0;
  for (int k = 0; k < B.cols(); ++k) h += std::max(0.0, xi.dot(B.col(k))) * u_max(k);
  return h;
}

Eigen::Vector4d random_unit(std::mt19937& rng) {
  std::normal_distribution<double> N(0.0, 1.0);
  Eigen::Vector4d v(N(rng), N(rng), N(rng), N(rng));
  return v.normalized();
}

// ---------------------------------------------------------------------------
// Du et al. 2015, Section V (hexarotor PNPNPN: m = 1.535 kg, g = 9.8, d =
// 0.275 m, K = 6.125 N, k_mu = 0.1): rho = 1.4861 with all rotors healthy.
TEST(DuHexarotor, HealthyPNPNPNAcaiIs1_4861) {
  const Airframe hexa = du_hexarotor("PNPNPN");
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(6);
  EXPECT_NEAR(acai(hexa.B_str, zero, hexa.u_max(), hexa.hover_point()), 1.4861, 1e-4);
  const Assessment a = assess(hexa, all_rotors(6), ThrustLimit::Rated);
  EXPECT_TRUE(a.controllable);
  EXPECT_EQ(a.rank, 4);
  EXPECT_NEAR(a.acai, 1.4861, 1e-4);
  EXPECT_TRUE(assess(hexa, all_rotors(6), ThrustLimit::Unbounded).controllable);
}

// Du et al. 2015: after the failure of any one rotor the PNPNPN hexarotor has
// rho = 0 and is uncontrollable (although rank(B) = 4). G is exactly on the
// boundary of the attainable set: the ACAI is reported as exactly 0 and the
// verdict is flagged as a boundary decision; under the zero band exact
// arithmetic reaches the same verdict on these exactly symmetric numbers.
TEST(DuHexarotor, PNPNPNAnySingleFailureAcaiZeroAndUncontrollable) {
  const Airframe hexa = du_hexarotor("PNPNPN");
  for (int i = 0; i < 6; ++i) {
    const RotorSet healthy = all_rotors(6) & ~(RotorSet{1} << i);
    const Assessment a = assess(hexa, healthy, ThrustLimit::Rated);
    EXPECT_EQ(a.acai, 0.0) << "rotor " << i + 1 << " failed";
    EXPECT_FALSE(a.controllable) << "rotor " << i + 1 << " failed";
    EXPECT_TRUE(a.boundary) << "rotor " << i + 1 << " failed";
    EXPECT_EQ(a.rank, 4);
    const Assessment e = assess(hexa, healthy, ThrustLimit::Rated, VerdictBand::exact());
    EXPECT_FALSE(e.controllable);
    EXPECT_TRUE(e.boundary);
    EXPECT_EQ(e.acai, 0.0);
    EXPECT_TRUE(e.exact) << "under the zero band G exactly on the boundary needs exact arithmetic";
    // Structural: more thrust does not help.
    const Assessment u = assess(hexa, healthy, ThrustLimit::Unbounded);
    EXPECT_FALSE(u.controllable);
    EXPECT_TRUE(u.boundary);
  }
}

// ---------------------------------------------------------------------------
// Salazar et al. 2020, eq. (38): the balanced quadrotor subsets hover with
// every rotor at m g / 4. With u_max = m g / 4 exactly, G is a vertex of
// Omega (not interior): on the boundary, NOT controllable. Near that limit the
// ACAI grows or falls linearly with the thrust limit; the verdict follows the
// rule: the boundary while |ACAI| <= epsilon (1e-9 relative more thrust is
// still the boundary, where the zero band of exact arithmetic lets the last
// digits decide), controllable beyond +epsilon, exterior beyond -epsilon.
TEST(ReferenceOctorotor, Eq38QuadrotorsAtExactlyHoverThrustAreOnTheBoundary) {
  const Airframe probe = reference_octorotor();
  const double hover_share = probe.hover_point()(0) / 4.0;
  const Airframe at_limit = reference_octorotor(hover_share);
  for (RotorSet s : {set_of({1, 3, 5, 7}), set_of({2, 4, 6, 8}), set_of({2, 3, 6, 7}), set_of({1, 4, 5, 8})}) {
    const Assessment a = assess(at_limit, s, ThrustLimit::Rated);
    EXPECT_FALSE(a.controllable) << to_string(s);
    EXPECT_TRUE(a.boundary) << to_string(s);
    EXPECT_EQ(a.acai, 0.0) << to_string(s);
    EXPECT_EQ(a.rank, 4);
    int outcomes[3] = {0, 0, 0};  // exterior, boundary, controllable
    for (double d : {1e-9, 1e-6, 1e-4, 1e-3, 1e-2, 3e-2, 0.1}) {
      for (double f : {1.0 + d, 1.0 - d}) {
        const Airframe near = reference_octorotor(f * hover_share);
        const double epsilon = default_band(near).margin;
        const Assessment e = assess(near, s, ThrustLimit::Rated, VerdictBand::exact());  // ACAI of the numbers
        EXPECT_EQ(e.controllable, f > 1.0) << to_string(s) << " " << f;
        const Assessment b = assess(near, s, ThrustLimit::Rated);
        SCOPED_TRACE(to_string(s) + " f = " + std::to_string(f) + " ACAI " + std::to_string(e.acai));
        EXPECT_EQ(b.controllable, e.acai > epsilon);
        EXPECT_EQ(b.boundary, std::abs(e.acai) <= epsilon);
        EXPECT_EQ(b.acai, b.boundary ? 0.0 : e.acai);
        ++outcomes[b.controllable ? 2 : (b.boundary ? 1 : 0)];
        if (d == 1e-9) {
          EXPECT_TRUE(b.boundary);
        }
      }
    }
    EXPECT_GT(outcomes[0], 0) << to_string(s);
    EXPECT_GT(outcomes[1], 2) << to_string(s);
    EXPECT_GT(outcomes[2], 0) << to_string(s);
    // Without an upper limit they are interior points of the cone.
    EXPECT_TRUE(assess(at_limit, s, ThrustLimit::Unbounded).controllable) << to_string(s);
  }
}

// The same-spin rotors {1, 2, 5, 6} (all P) cannot produce yaw independently of
// thrust: row 4 = kappa * row 1 of B, rank 3 (eq. (29)). Rank-deficient sets
// carry Du et al.'s signed distance: Omega lies in the hyperplane tau_z =
// kappa T, whose point closest to G = [m g, 0, 0, 0] is (T, 0, 0, kappa T)
// with T = m g / (1 + kappa^2) (attainable: T/4 per rotor), so ACAI =
// -m g kappa / sqrt(1 + kappa^2).
TEST(ReferenceOctorotor, AllPRotorsHaveRankThree) {
  const Airframe octo = reference_octorotor();
  const double kappa = test::kKd / test::kKb;
  const double mg = octo.hover_point()(0);
  for (ThrustLimit limit : {ThrustLimit::Rated, ThrustLimit::Unbounded}) {
    const Assessment a = assess(octo, set_of({1, 2, 5, 6}), limit);
    EXPECT_EQ(a.rank, 3);
    EXPECT_FALSE(a.controllable);
    EXPECT_FALSE(a.boundary);
    if (limit == ThrustLimit::Rated) {
      EXPECT_NEAR(a.acai, -mg * kappa / std::sqrt(1.0 + kappa * kappa), 1e-9);
    } else {
      EXPECT_EQ(a.acai, 0.0);
    }
  }
  const Assessment full = assess(octo, all_rotors(8), ThrustLimit::Rated);
  EXPECT_TRUE(full.controllable);
  EXPECT_FALSE(full.exact);
  EXPECT_FALSE(full.boundary);
  EXPECT_GT(full.acai, 0.0);
}

// ---------------------------------------------------------------------------
// Physics facts.
TEST(PhysicsFacts, XQuadrotorToleratesNoRotorLoss) {
  const Airframe quad = test::quadrotor_x(2.0);
  EXPECT_TRUE(assess(quad, all_rotors(4), ThrustLimit::Rated).controllable);
  for (int i = 0; i < 4; ++i) {
    const RotorSet healthy = all_rotors(4) & ~(RotorSet{1} << i);
    for (ThrustLimit limit : {ThrustLimit::Rated, ThrustLimit::Unbounded}) {
      const Assessment a = assess(quad, healthy, limit);
      EXPECT_FALSE(a.controllable);
      EXPECT_EQ(a.rank, 3);
    }
  }
}

TEST(PhysicsFacts, CoaxialX8WithThrustToWeightTwoSurvivesEverySingleFailure) {
  for (double tw : {2.0, 2.5}) {
    const Airframe x8 = test::coaxial_x8(tw);
    ASSERT_EQ(x8.rotor_count(), 8);
    for (int i = 0; i < 8; ++i) {
      const RotorSet healthy = all_rotors(8) & ~(RotorSet{1} << i);
      const Assessment a = assess(x8, healthy, ThrustLimit::Rated);
      EXPECT_TRUE(a.controllable) << "tw " << tw << ", rotor " << i + 1 << " failed";
      EXPECT_GT(a.acai, 0.0);
    }
  }
}

TEST(PhysicsFacts, TooLittleThrustIsNotControllable) {
  // Total thrust below the weight: G is outside Omega (negative ACAI).
  const Airframe hexa = du_hexarotor("PNPNPN", 1.535 * 9.8 / 6.0 * 0.9);
  const Assessment a = assess(hexa, all_rotors(6), ThrustLimit::Rated);
  EXPECT_FALSE(a.controllable);
  EXPECT_LT(a.acai, 0.0);
  EXPECT_FALSE(a.exact);
  EXPECT_TRUE(assess(hexa, all_rotors(6), ThrustLimit::Unbounded).controllable);
}

// ---------------------------------------------------------------------------
// ACAI as the distance from G to the boundary of Omega (Du et al. 2015,
// definition of rho): the ball of radius ACAI around G lies in Omega, so
// h(xi) - xi.G >= ACAI for every unit xi, with equality for the closest facet.
TEST(AcaiDefinition, IsTheDistanceToTheBoundaryForRandomMatrices) {
  std::mt19937 rng(20150517);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  std::uniform_real_distribution<double> W(0.5, 2.0);
  int checked = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const int S = 4 + trial % 3;
    EffectivenessMatrix B(4, S);
    for (int k = 0; k < S; ++k) B.col(k) << U(rng), U(rng), U(rng), U(rng);
    Eigen::VectorXd u_max(S), u(S);
    for (int k = 0; k < S; ++k) {
      u_max(k) = W(rng);
      u(k) = u_max(k) * (0.2 + 0.6 * (U(rng) + 1.0) / 2.0);  // strictly inside the box
    }
    const Eigen::Vector4d G = B * u;
    const double rho = acai(B, Eigen::VectorXd::Zero(S), u_max, G);
    ASSERT_GT(rho, 0.0) << "G = B u with 0 < u < u_max must be interior";

    // Lower bound: sampled support gaps.
    for (int s = 0; s < 2000; ++s) {
      const Eigen::Vector4d xi = random_unit(rng);
      EXPECT_GE(support(B, u_max, xi) - xi.dot(G), rho - 1e-12);
    }
    // Tightness: facet normals computed independently (kernel of the 3 x 4
    // transposed triple by LU) attain the minimum.
    double best = std::numeric_limits<double>::infinity();
    Eigen::Vector4d best_xi = Eigen::Vector4d::Zero();
    for (int i = 0; i < S; ++i)
      for (int j = i + 1; j < S; ++j)
        for (int k = j + 1; k < S; ++k) {
          Eigen::Matrix<double, 3, 4> T;
          T << B.col(i).transpose(), B.col(j).transpose(), B.col(k).transpose();
          const Eigen::FullPivLU<Eigen::Matrix<double, 3, 4>> lu(T);
          ASSERT_EQ(lu.rank(), 3);
          const Eigen::Vector4d xi = lu.kernel().col(0).normalized();
          for (double sign : {1.0, -1.0}) {
            const double gap = support(B, u_max, sign * xi) - sign * xi.dot(G);
            if (gap < best) {
              best = gap;
              best_xi = sign * xi;
            }
          }
        }
    EXPECT_NEAR(best, rho, 1e-12 * (1.0 + rho));
    // The point at distance rho along best_xi is on the boundary: a little
    // less is inside, a little more is outside.
    // (Exact numbers, no file precision: the zero band.)
    EXPECT_TRUE(assess(B, u_max, G + 0.999 * rho * best_xi, ThrustLimit::Rated, kExact).controllable);
    EXPECT_FALSE(assess(B, u_max, G + 1.001 * rho * best_xi, ThrustLimit::Rated, kExact).controllable);
    // Any direction: moving less than rho stays inside.
    for (int s = 0; s < 20; ++s) {
      EXPECT_TRUE(assess(B, u_max, G + 0.999 * rho * random_unit(rng), ThrustLimit::Rated, kExact).controllable);
    }
    ++checked;
  }
  EXPECT_EQ(checked, 60);
}

// Independent verdicts for S = 4 and S = 5 (rank 4): B u = G has the solutions
// u0 + t z (z spanning the null space, absent for S = 4); G is interior to
// Omega iff some solution lies in the open box (0, u_max), and to the cone iff
// some solution is > 0. Checked on cases whose margin is well away from 0.
TEST(AcaiDefinition, VerdictAgreesWithTheSolutionSetOfBuEqualsG) {
  std::mt19937 rng(38);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  int decided[2][2] = {{0, 0}, {0, 0}};  // [rated/unbounded][not/controllable]
  for (int trial = 0; trial < 400; ++trial) {
    const int S = 4 + trial % 2;
    EffectivenessMatrix B(4, S);
    for (int k = 0; k < S; ++k) B.col(k) << 1.0, U(rng), U(rng), U(rng);
    Eigen::VectorXd u_max = Eigen::VectorXd::Constant(S, 1.0);
    Eigen::VectorXd u(S);
    for (int k = 0; k < S; ++k) u(k) = 0.5 + 0.8 * U(rng);
    const Eigen::Vector4d G = B * u;
    // Particular solution u and null direction z.
    Eigen::VectorXd z = Eigen::VectorXd::Zero(S);
    if (S == 5) {
      const Eigen::FullPivLU<EffectivenessMatrix> lu(B);
      ASSERT_EQ(lu.rank(), 4);
      z = lu.kernel().col(0);
    }
    // Open t-interval of solutions inside the box / the positive orthant.
    const auto interval_gap = [&](bool bounded) {
      const double inf = std::numeric_limits<double>::infinity();
      double lo = -inf, hi = inf, fixed = inf;  // fixed: margin of the coordinates with z_k = 0
      for (int k = 0; k < S; ++k) {
        if (z(k) == 0.0) {
          fixed = std::min(fixed, bounded ? std::min(u(k), u_max(k) - u(k)) : u(k));
          continue;
        }
        const double a = -u(k) / z(k);
        const double b = (u_max(k) - u(k)) / z(k);
        if (bounded) {
          lo = std::max(lo, std::min(a, b));
          hi = std::min(hi, std::max(a, b));
        } else if (z(k) > 0) {
          lo = std::max(lo, a);
        } else {
          hi = std::min(hi, a);
        }
      }
      return std::min(fixed, hi - lo);
    };
    for (int bounded = 1; bounded >= 0; --bounded) {
      const double gap = interval_gap(bounded == 1);
      if (std::abs(gap) < 1e-6) continue;  // not well separated
      const ThrustLimit limit = bounded ? ThrustLimit::Rated : ThrustLimit::Unbounded;
      const Assessment a = assess(B, u_max, G, limit, kExact);
      EXPECT_EQ(a.controllable, gap > 0.0) << "trial " << trial << " S " << S << " bounded " << bounded;
      if (bounded) {
        EXPECT_EQ(a.acai > 0.0, gap > 0.0);
      }
      ++decided[bounded == 1 ? 0 : 1][gap > 0.0 ? 1 : 0];
    }
  }
  // Both outcomes occur for both limits (the test exercises both branches).
  EXPECT_GT(decided[0][0], 20);
  EXPECT_GT(decided[0][1], 20);
  EXPECT_GT(decided[1][0], 20);
  EXPECT_GT(decided[1][1], 20);
}

// ---------------------------------------------------------------------------
TEST(AcaiInput, RejectsBadArguments) {
  const Airframe octo = reference_octorotor();
  EXPECT_THROW(assess(octo, RotorSet{1} << 8, ThrustLimit::Rated), std::invalid_argument);
  EffectivenessMatrix B = octo.B_str.leftCols(4);
  EXPECT_THROW(assess(B, Eigen::VectorXd::Ones(3), octo.hover_point(), ThrustLimit::Rated, kExact),
               std::invalid_argument);
  EXPECT_THROW(assess(B, -Eigen::VectorXd::Ones(4), octo.hover_point(), ThrustLimit::Rated, kExact),
               std::invalid_argument);
  EXPECT_THROW(assess(B, Eigen::VectorXd::Ones(4), octo.hover_point(), ThrustLimit::Rated, VerdictBand{-1.0, 0.0}),
               std::invalid_argument);
  EXPECT_THROW(assess(B, Eigen::VectorXd::Ones(4), octo.hover_point(), ThrustLimit::Rated, VerdictBand{0.0, 1.0}),
               std::invalid_argument);
  // Outside the numeric domain of the verdicts (magnitudes above 2^100).
  EffectivenessMatrix huge = B;
  huge(1, 0) = 1e160;
  EXPECT_THROW(assess(huge, Eigen::VectorXd::Ones(4), octo.hover_point(), ThrustLimit::Rated, kExact),
               std::invalid_argument);
  EXPECT_THROW(assess(B, Eigen::VectorXd::Constant(4, 1e40), octo.hover_point(), ThrustLimit::Rated, kExact),
               std::invalid_argument);
  EXPECT_THROW(acai(B, Eigen::VectorXd::Ones(4), Eigen::VectorXd::Zero(4), octo.hover_point()), std::invalid_argument);
  B(0, 0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(assess(B, Eigen::VectorXd::Ones(4), octo.hover_point(), ThrustLimit::Unbounded, kExact),
               std::invalid_argument);
  Airframe raw;  // not finalized
  raw.rotors.resize(4);
  EXPECT_THROW(assess(raw, all_rotors(4), ThrustLimit::Rated), std::invalid_argument);
}

// Fewer than four rotors never span the four virtual controls. Their ACAI is
// Du et al.'s signed distance -dist(G, Omega): -|G| for no rotor (Omega =
// {0}), the distance to the segment [0, u_max] b for one rotor, and for more a
// value no farther than any attainable point and attained by none closer.
TEST(AcaiInput, FewerThanFourColumnsAreNotControllable) {
  const Airframe octo = reference_octorotor();
  const Eigen::Vector4d G = octo.hover_point();
  const double u = octo.rotors[0].u_max;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  for (RotorSet s : {RotorSet{0}, set_of({1}), set_of({1, 3}), set_of({1, 3, 5})}) {
    const Assessment a = assess(octo, s, ThrustLimit::Rated);
    EXPECT_FALSE(a.controllable);
    EXPECT_FALSE(a.boundary);
    EXPECT_EQ(a.rank, set_size(s));
    EXPECT_LT(a.acai, 0.0);
    EXPECT_GE(a.acai, -G.norm() - 1e-12);  // u = 0 is attainable
    const std::vector<int> idx = indices(s);
    for (int trial = 0; trial < 200; ++trial) {
      Eigen::Vector4d x = Eigen::Vector4d::Zero();
      for (int i : idx) x += U(rng) * u * octo.B_str.col(i);
      EXPECT_LE(-a.acai, (x - G).norm() + 1e-9);
    }
    EXPECT_EQ(assess(octo, s, ThrustLimit::Unbounded).acai, 0.0);
  }
  EXPECT_DOUBLE_EQ(assess(octo, 0, ThrustLimit::Rated).acai, -G.norm());
  const Eigen::Vector4d b = octo.B_str.col(0);
  const double t = std::clamp(G.dot(b) / b.squaredNorm(), 0.0, u);  // closest point of the segment
  EXPECT_NEAR(assess(octo, set_of({1}), ThrustLimit::Rated).acai, -(t * b - G).norm(), 1e-9);
}

// The band is a property of the airframe (verdict_band.hpp): epsilon = 6 delta F with
// F = m g + sum_k |b_k| u_max,k, rho = 24 delta; a given margin keeps the ratio rho / epsilon.
TEST(VerdictBandRule, DefaultAndOverride) {
  const Airframe octo = reference_octorotor();
  double F = octo.hover_point()(0);
  for (int k = 0; k < 8; ++k) F += octo.B_str.col(k).norm() * octo.rotors[static_cast<std::size_t>(k)].u_max;
  EXPECT_DOUBLE_EQ(force_scale(octo), F);
  const VerdictBand d = default_band(octo);
  EXPECT_DOUBLE_EQ(d.margin, 6.0 * 5e-6 * F);
  EXPECT_DOUBLE_EQ(d.volume, 24.0 * 5e-6);
  const VerdictBand m = band_with_margin(octo, 0.1);
  EXPECT_EQ(m.margin, 0.1);
  EXPECT_DOUBLE_EQ(m.volume, 4.0 * 0.1 / F);
  EXPECT_EQ(band_with_margin(octo, 0.0).volume, 0.0);
  EXPECT_THROW(band_with_margin(octo, -1.0), std::invalid_argument);
  EXPECT_THROW(band_with_margin(octo, F), std::invalid_argument);
  EXPECT_THROW(band_with_margin(octo, std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
  // Invariant under a yaw rotation of the body and a spin flip (|b_k| does not change).
  const Airframe turned = test::planar_multirotor("o", "NNPPNNPP", 8.0, 9.81, 0.4, 0.015, octo.rotors[0].u_max, 45.0);
  EXPECT_NEAR(force_scale(turned), F, 1e-12 * F);
}

}  // namespace
}  // namespace hamr::controllability
