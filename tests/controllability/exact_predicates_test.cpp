// hamr::exact predicates (exact rational arithmetic) against cases with known
// answers and against the floating-point ACAI of Du et al. 2015.
#include "hamr/exact/exact_predicates.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <limits>
#include <random>
#include <span>
#include <stdexcept>
#include <utility>
#include <vector>

#include "hamr/controllability/acai.hpp"
#include "test_airframes.hpp"

namespace hamr::exact {
namespace {

using hamr::EffectivenessMatrix;

std::span<const double> cols(const EffectivenessMatrix& B) { return {B.data(), static_cast<std::size_t>(B.size())}; }
std::span<const double, 4> point(const Eigen::Vector4d& G) { return std::span<const double, 4>(G.data(), 4); }

// The exact side under a zero band (the exact rule on the numbers as given).
Side zono(const EffectivenessMatrix& B, const Eigen::VectorXd& u_max, const Eigen::Vector4d& G) {
  return zonotope_side(cols(B), std::span<const double>(u_max.data(), static_cast<std::size_t>(u_max.size())), point(G))
      .side;
}
Side cone(const EffectivenessMatrix& B, const Eigen::Vector4d& G) {
  return cone_side(cols(B), static_cast<int>(B.cols()), point(G)).side;
}

constexpr controllability::VerdictBand kExact = controllability::VerdictBand::exact();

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
      if (u(k) < 0 || u(k) > 2)
        zs = Side::Exterior;
      else if ((u(k) == 0 || u(k) == 2) && zs == Side::Interior)
        zs = Side::Boundary;
      if (u(k) < 0)
        cs = Side::Exterior;
      else if (u(k) == 0 && cs == Side::Interior)
        cs = Side::Boundary;
    }
    EXPECT_EQ(zono(B, u_max, G), zs) << "trial " << trial;
    EXPECT_EQ(cone(B, G), cs) << "trial " << trial;
    ++counts[static_cast<int>(zs) + 1];
    // The floating-point assessment reaches the same verdict, deterministically.
    using controllability::ThrustLimit;
    EXPECT_EQ(controllability::assess(B, u_max, G, ThrustLimit::Rated, kExact).controllable, zs == Side::Interior);
    EXPECT_EQ(controllability::assess(B, u_max, G, ThrustLimit::Unbounded, kExact).controllable, cs == Side::Interior);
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
  B << 1, 1, 1, 1,  //
      1, -1, 0, 0,  //
      0, 0, 1, -1,  //
      2, 2, 2, 2;   // row 4 = 2 row 1: rank 3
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
  const auto a = controllability::assess(B, u_max, inside, controllability::ThrustLimit::Rated, kExact);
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
                                      controllability::ThrustLimit::Unbounded, kExact)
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

// The band's edges are decided exactly (exact_predicates.hpp): the zonotope [0, 2]^4 (B = I)
// has facet margins 1 - |G_i - 1|; with epsilon = 1/2 a margin of exactly 1/2 or -1/2 is the
// boundary, beyond them Interior / Exterior. A column tilted out of the span of three others
// by t has the normalised 4-volume t / sqrt(1 + t^2), compared with rho; G is G_4 from the
// orthant cone's facet x_4 = 0, compared with epsilon.
TEST(ExactPredicates, BandEdgesAreDecidedExactly) {
  const EffectivenessMatrix I4 = EffectivenessMatrix::Identity(4, 4);
  const Eigen::VectorXd two = Eigen::VectorXd::Constant(4, 2.0);
  const Band half{0.5, 0.0};
  const auto side = [&](double g4) {
    const Eigen::Vector4d G(1.0, 1.0, 1.0, g4);
    return zonotope_side(cols(I4), std::span<const double>(two.data(), 4), point(G), half).side;
  };
  EXPECT_EQ(side(1.25), Side::Interior);                                          // margin 0.75
  EXPECT_EQ(side(1.5), Side::Boundary);                                           // margin 0.5 = epsilon
  EXPECT_EQ(side(2.5), Side::Boundary);                                           // margin -0.5 = -epsilon
  EXPECT_EQ(side(2.75), Side::Exterior);                                          // margin -0.75
  EXPECT_EQ(zono(I4, two, Eigen::Vector4d(1.0, 1.0, 1.0, 2.5)), Side::Exterior);  // zero band

  for (const auto& [t, full] : {std::pair{0.05, false}, std::pair{0.2, true}}) {
    EffectivenessMatrix B(4, 4);
    B << 1, 0, 0, 1,  //
        0, 1, 0, 0,   //
        0, 0, 1, 0,   //
        0, 0, 0, t;
    const Eigen::VectorXd u = Eigen::VectorXd::Ones(4);
    const Eigen::Vector4d G = B * Eigen::Vector4d::Constant(0.5);
    const Verdict z = zonotope_side(cols(B), std::span<const double>(u.data(), 4), point(G), Band{0.0, 0.1});
    EXPECT_EQ(z.full_rank, full) << "t = " << t;
    EXPECT_EQ(z.side, full ? Side::Interior : Side::Boundary) << "t = " << t;
    EXPECT_EQ(cone_side(cols(B), 4, point(G), Band{0.0, 0.1}).full_rank, full) << "t = " << t;
  }

  const Eigen::Vector4d G(1.0, 1.0, 1.0, 0.001);  // 0.001 from the facet x_4 = 0
  EXPECT_EQ(cone_side(cols(I4), 4, point(G), Band{0.01, 0.0}).side, Side::Boundary);
  EXPECT_EQ(cone_side(cols(I4), 4, point(G), Band{0.001, 0.0}).side, Side::Boundary);
  EXPECT_EQ(cone_side(cols(I4), 4, point(G), Band{1e-4, 0.0}).side, Side::Interior);
  EXPECT_EQ(cone(I4, G), Side::Interior);
  EXPECT_EQ(cone_side(cols(I4), 4, point(Eigen::Vector4d(1.0, 1.0, 1.0, -0.001)), Band{1e-4, 0.0}).side,
            Side::Exterior);
}

// The domain of the exact code is checked at its entry: no infinity, NaN or number whose
// products could overflow the interval filter reaches GMP (a joint origin of 1e160 used to
// end in SIGFPE inside mpq_set_d through exact_sum).
TEST(ExactPredicates, RejectsNumbersOutsideTheDomain) {
  const double u[4] = {1.0, 1.0, 1.0, 1.0};
  const double G[4] = {1, 0, 0, 0};
  for (double bad : {1e160, -1e31, std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN()}) {
    std::vector<double> b = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    b[5] = bad;
    EXPECT_THROW(zonotope_side(b, u, std::span<const double, 4>(G)), std::invalid_argument) << bad;
    EXPECT_THROW(cone_side(b, 4, std::span<const double, 4>(G)), std::invalid_argument) << bad;
    EXPECT_THROW(rank4(b, 4), std::invalid_argument) << bad;
    const double Gbad[4] = {bad, 0, 0, 0};
    const std::vector<double> ok = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    EXPECT_THROW(zonotope_side(ok, u, std::span<const double, 4>(Gbad)), std::invalid_argument) << bad;
  }
  const std::vector<double> id = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  EXPECT_NO_THROW(zonotope_side(id, u, std::span<const double, 4>(G), Band{kMaxMagnitude, 0.5}));
  EXPECT_THROW(zonotope_side(id, u, std::span<const double, 4>(G), Band{-1.0, 0.0}), std::invalid_argument);
  EXPECT_THROW(zonotope_side(id, u, std::span<const double, 4>(G), Band{0.0, 1.0}), std::invalid_argument);
  // The largest accepted magnitude still works (degree-10 products stay below 2^1024).
  std::vector<double> big = id;
  for (double& v : big) v *= kMaxMagnitude;
  const double Gbig[4] = {kMaxMagnitude, 0, 0, 0};
  EXPECT_EQ(zonotope_side(big, u, std::span<const double, 4>(Gbig)).side, Side::Boundary);
  EXPECT_EQ(rank4(big, 4), 4);
  // exact_sum: non-finite terms and sums beyond the doubles are errors, not signals.
  const std::vector<double> with_inf = {1.0, std::numeric_limits<double>::infinity()};
  EXPECT_THROW(exact_sum(with_inf), std::invalid_argument);
  const std::vector<double> huge = {std::numeric_limits<double>::max(), std::numeric_limits<double>::max()};
  EXPECT_THROW(exact_sum(huge), std::overflow_error);
  const std::vector<double> cancel = {0.1, 0.2, -0.1, -0.2};
  EXPECT_EQ(exact_sum(cancel), 0.0);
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
