// hamr::exact predicates (exact rational arithmetic) against cases with known
// answers and against the floating-point ACAI of Du et al. 2015.
#include "hamr/exact/exact_predicates.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <random>
#include <span>
#include <stdexcept>
#include <vector>

#include "hamr/controllability/acai.hpp"
#include "test_airframes.hpp"

namespace hamr::exact {
namespace {

using hamr::EffectivenessMatrix;

std::span<const double> cols(const EffectivenessMatrix& B) {
  return {B.data(), static_cast<std::size_t>(B.size())};
}
std::span<const double, 4> point(const Eigen::Vector4d& G) { return std::span<const double, 4>(G.data(), 4); }

Side zono(const EffectivenessMatrix& B, const Eigen::VectorXd& u_max, const Eigen::Vector4d& G) {
  return zonotope_side(cols(B), std::span<const double>(u_max.data(), static_cast<std::size_t>(u_max.size())),
                       point(G));
}
Side cone(const EffectivenessMatrix& B, const Eigen::Vector4d& G) {
  return cone_side(cols(B), static_cast<int>(B.cols()), point(G));
}

// Integer B (4 x 4, invertible) and integer u: G = B u is exact in double and
// its coordinates in the parallelepiped B [0, 2]^4 are u itself, so the side is
// known: interior iff every u_k in (0, 2), boundary iff all in [0, 2] and one
// at a bound; for the cone: interior iff all u_k > 0, boundary iff all >= 0.
TEST(ExactPredicates, IntegerParallelepipedAndSimplicialCone) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> entry(-3, 3);
  std::discrete_distribution<int> pick({1, 1, 6, 1, 1});  // u_k = pick - 1 in {-1, 0, 1, 2, 3}
  const auto coord = [&](std::mt19937& g) { return pick(g) - 1; };
  int counts[3] = {0, 0, 0};
  for (int trial = 0; trial < 300; ++trial) {
    EffectivenessMatrix B(4, 4);
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) B(i, j) = entry(rng);
    if (rank4(cols(B), 4) != 4) continue;
    Eigen::Vector4d u(coord(rng), coord(rng), coord(rng), coord(rng));
    const Eigen::Vector4d G = B * u;
    const Eigen::VectorXd u_max = Eigen::VectorXd::Constant(4, 2.0);
    Side zs = Side::Interior, cs = Side::Interior;
    for (int k = 0; k < 4; ++k) {
      if (u(k) < 0 || u(k) > 2) zs = Side::Exterior;
      else if ((u(k) == 0 || u(k) == 2) && zs == Side::Interior) zs = Side::Boundary;
      if (u(k) < 0) cs = Side::Exterior;
      else if (u(k) == 0 && cs == Side::Interior) cs = Side::Boundary;
    }
    EXPECT_EQ(zono(B, u_max, G), zs) << "trial " << trial;
    EXPECT_EQ(cone(B, G), cs) << "trial " << trial;
    ++counts[static_cast<int>(zs) + 1];
    // The floating-point assessment reaches the same verdict, deterministically.
    using controllability::ThrustLimit;
    EXPECT_EQ(controllability::assess(B, u_max, G, ThrustLimit::Rated).controllable, zs == Side::Interior);
    EXPECT_EQ(controllability::assess(B, u_max, G, ThrustLimit::Unbounded).controllable, cs == Side::Interior);
  }
  EXPECT_GT(counts[0], 10);  // exterior
  EXPECT_GT(counts[1], 10);  // boundary
  EXPECT_GT(counts[2], 10);  // interior
}

TEST(ExactPredicates, RankOfKnownMatrices) {
  EffectivenessMatrix B(4, 5);
  B << 1, 0, 1, 2, 3,  //
      0, 1, 1, 1, 1,   //
      0, 0, 0, 0, 0,   //
      1, 1, 2, 3, 4;   // row 4 = row 1 + row 2
  EXPECT_EQ(rank4(cols(B), 5), 2);
  B(2, 4) = 1.0;
  EXPECT_EQ(rank4(cols(B), 5), 3);
  B(3, 0) = 1.0 + 0x1p-52;  // the smallest change of a double still counts
  EXPECT_EQ(rank4(cols(B), 5), 4);
  EXPECT_EQ(rank4(std::span<const double>(), 0), 0);
  EXPECT_THROW(rank4(cols(B), 4), std::invalid_argument);
}

// Flat sets (rank < 4) have no interior: a point inside them is on the
// boundary, a point outside their span is exterior.
TEST(ExactPredicates, RankDeficientSetsHaveNoInterior) {
  EffectivenessMatrix B(4, 4);
  B << 1, 1, 1, 1,    //
      1, -1, 0, 0,    //
      0, 0, 1, -1,    //
      2, 2, 2, 2;     // row 4 = 2 row 1: rank 3
  const Eigen::VectorXd u_max = Eigen::VectorXd::Ones(4);
  const Eigen::Vector4d inside(2.0, 0.0, 0.0, 4.0);  // B [0.5 0.5 0.5 0.5]
  const Eigen::Vector4d off_span(2.0, 0.0, 0.0, 3.0);
  const Eigen::Vector4d in_span_outside(5.0, 0.0, 0.0, 10.0);
  EXPECT_EQ(zono(B, u_max, inside), Side::Boundary);
  EXPECT_EQ(zono(B, u_max, off_span), Side::Exterior);
  EXPECT_EQ(zono(B, u_max, in_span_outside), Side::Exterior);
  EXPECT_EQ(cone(B, inside), Side::Boundary);
  EXPECT_EQ(cone(B, in_span_outside), Side::Boundary);
  EXPECT_EQ(cone(B, off_span), Side::Exterior);
  EXPECT_EQ(cone(B, Eigen::Vector4d(-1.0, 0.0, 0.0, -2.0)), Side::Exterior);
  // The floating-point assessment agrees and reports the exact rank.
  const auto a = controllability::assess(B, u_max, inside, controllability::ThrustLimit::Rated);
  EXPECT_FALSE(a.controllable);
  EXPECT_EQ(a.rank, 3);
  EXPECT_EQ(a.acai, 0.0);
}

// Ranks 0, 1 and 2: a point, a segment / ray and a parallelogram / wedge.
TEST(ExactPredicates, LowRankSets) {
  const Eigen::VectorXd u2 = Eigen::VectorXd::Ones(2);
  EffectivenessMatrix Z = EffectivenessMatrix::Zero(4, 2);
  EXPECT_EQ(zono(Z, u2, Eigen::Vector4d::Zero()), Side::Boundary);
  EXPECT_EQ(zono(Z, u2, Eigen::Vector4d(1, 0, 0, 0)), Side::Exterior);
  EXPECT_EQ(cone(Z, Eigen::Vector4d::Zero()), Side::Boundary);

  EffectivenessMatrix L(4, 2);  // both columns along e1: Omega = [0, 3] e1
  L << 1, 2, 0, 0, 0, 0, 0, 0;
  EXPECT_EQ(zono(L, u2, Eigen::Vector4d(2.5, 0, 0, 0)), Side::Boundary);
  EXPECT_EQ(zono(L, u2, Eigen::Vector4d(3.5, 0, 0, 0)), Side::Exterior);
  EXPECT_EQ(zono(L, u2, Eigen::Vector4d(-0.5, 0, 0, 0)), Side::Exterior);
  EXPECT_EQ(cone(L, Eigen::Vector4d(30, 0, 0, 0)), Side::Boundary);
  EXPECT_EQ(cone(L, Eigen::Vector4d(-1, 0, 0, 0)), Side::Exterior);

  EffectivenessMatrix P(4, 2);  // a parallelogram in the (e1, e2) plane
  P << 1, 1, 1, -1, 0, 0, 0, 0;
  EXPECT_EQ(zono(P, u2, Eigen::Vector4d(1, 0, 0, 0)), Side::Boundary);
  EXPECT_EQ(zono(P, u2, Eigen::Vector4d(1, 1.5, 0, 0)), Side::Exterior);
  EXPECT_EQ(zono(P, u2, Eigen::Vector4d(1, 0, 1e-300, 0)), Side::Exterior);  // off the plane by a hair
  EXPECT_EQ(cone(P, Eigen::Vector4d(10, 9, 0, 0)), Side::Boundary);
  EXPECT_EQ(cone(P, Eigen::Vector4d(10, 11, 0, 0)), Side::Exterior);
}

// A cone whose generators surround the origin is all of R^4 (no facet).
TEST(ExactPredicates, ConeSpanningEverything) {
  EffectivenessMatrix B(4, 5);
  B << 1, 0, 0, 0, -1,  //
      0, 1, 0, 0, -1,   //
      0, 0, 1, 0, -1,   //
      0, 0, 0, 1, -1;
  for (const Eigen::Vector4d& G : {Eigen::Vector4d(-3, 2, 0, 1), Eigen::Vector4d(0, 0, 0, 0)}) {
    EXPECT_EQ(cone(B, G), Side::Interior);
  }
  EXPECT_TRUE(controllability::assess(B, Eigen::VectorXd::Ones(5), Eigen::Vector4d(-3, 2, 0, 1),
                                      controllability::ThrustLimit::Unbounded)
                  .controllable);
}

// Exact sides against the floating-point ACAI on random cases far from the
// boundary (|ACAI| > 1e-6 of the data scale): ACAI > 0 <=> interior.
TEST(ExactPredicates, AgreeWithFloatingAcaiOnWellSeparatedRandomCases) {
  std::mt19937 rng(2015);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  int interior = 0, exterior = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int S = 4 + trial % 4;
    EffectivenessMatrix B(4, S);
    for (int k = 0; k < S; ++k) B.col(k) << 1.0 + 0.2 * U(rng), U(rng), U(rng), 0.1 * U(rng);
    Eigen::VectorXd u_max(S), u(S);
    for (int k = 0; k < S; ++k) {
      u_max(k) = 1.5 + U(rng);
      u(k) = u_max(k) * (0.5 + 0.7 * U(rng));
    }
    const Eigen::Vector4d G = B * u;
    const double rho = controllability::acai(B, Eigen::VectorXd::Zero(S), u_max, G);
    if (std::abs(rho) < 1e-6 * (G.norm() + u_max.sum())) continue;
    EXPECT_EQ(zono(B, u_max, G), rho > 0 ? Side::Interior : Side::Exterior) << "trial " << trial;
    (rho > 0 ? interior : exterior)++;
  }
  EXPECT_GT(interior, 30);
  EXPECT_GT(exterior, 30);
}

// The hexarotor PNPNPN after a single failure (Du et al. 2015): G exactly on
// the boundary of the attainable set and of the cone.
TEST(ExactPredicates, DuHexarotorSingleFailureIsOnTheBoundary) {
  const Airframe hexa = test::du_hexarotor("PNPNPN");
  const EffectivenessMatrix B = hexa.B_str.rightCols(5);  // rotor 1 failed
  const Eigen::VectorXd u_max = hexa.u_max().tail(5);
  EXPECT_EQ(zono(B, u_max, hexa.hover_point()), Side::Boundary);
  EXPECT_EQ(cone(B, hexa.hover_point()), Side::Boundary);
  EXPECT_EQ(zono(hexa.B_str, hexa.u_max(), hexa.hover_point()), Side::Interior);
}

TEST(ExactPredicates, RejectsBadInput) {
  const std::vector<double> b(16, 1.0);
  const std::vector<double> u{1.0, 1.0, 1.0};
  const double G[4] = {1, 0, 0, 0};
  EXPECT_THROW(zonotope_side(b, u, std::span<const double, 4>(G)), std::invalid_argument);
  const std::vector<double> bad{1.0, 1.0, -1.0, 1.0};
  EXPECT_THROW(zonotope_side(b, bad, std::span<const double, 4>(G)), std::invalid_argument);
  std::vector<double> nan_b(16, 1.0);
  nan_b[3] = std::numeric_limits<double>::infinity();
  EXPECT_THROW(cone_side(nan_b, 4, std::span<const double, 4>(G)), std::invalid_argument);
}

}  // namespace
}  // namespace hamr::exact
