#pragma once
/// @file exact_predicates.hpp
/// Exact-arithmetic predicates behind a plain interface. The implementation is
/// the only translation unit of hamr that includes CGAL (CGAL::Exact_rational):
/// every double is taken as the rational number it represents, so the answers
/// are exact for the given data.
///
/// The predicates implement the verdict rule of docs/verdict_rule.md with a
/// band (epsilon, rho) given by the caller; every comparison of the rule is
/// decided exactly, square roots removed by squaring (a > r sqrt(b) iff a > 0
/// and a^2 > r^2 b for r, b >= 0):
///  - columns i, j, k are independent iff |b_i ^ b_j ^ b_k| > rho |b_i||b_j||b_k|
///    (their cofactor vector n, the generalised cross product, against rho P);
///  - the set has full rank iff some independent triple and column c have
///    |n . b_c| > rho P |b_c| (a 4-volume of normalised columns above rho);
///  - zonotope {B u : 0 <= u <= u_max}: the facet margin of an independent
///    triple is m = (1/2 sum_c |n.b_c| u_c - |n.(G - B u_max / 2)|) / |n|
///    (Du et al. 2015); Interior iff full rank and every m > epsilon, Exterior
///    iff full rank and some m < -epsilon, Boundary otherwise;
///  - cone {B u : u >= 0}: an independent triple is a facet when no column has
///    n.b_c / (P |b_c|) on both sides of the band [-rho, rho] and some column
///    is outside it (oriented towards those columns: sigma = +-1); the
///    distance of G from its hyperplane is sigma n.G / |n|; Interior iff full
///    rank and every such distance is > epsilon, Exterior iff some is
///    < -epsilon, Boundary otherwise.
/// With a zero band (epsilon = rho = 0) this is the exact rule on the doubles
/// as given: Interior iff G is strictly inside the set and rank(B) = 4.
///
/// Domain (checked at every entry, std::invalid_argument): finite numbers of
/// magnitude at most kMaxMagnitude, so that no product the interval filter
/// forms (degree <= 10) overflows; a NaN or an infinity never reaches GMP.

#include <span>

namespace hamr::exact {

/// Largest accepted magnitude of any input number (2^100, about 1.27e30).
inline constexpr double kMaxMagnitude = 0x1p100;

/// Position of the hover point G relative to the attainable set.
enum class Side { Interior = 1, Boundary = 0, Exterior = -1 };

/// The tolerances of the verdict rule (docs/verdict_rule.md).
struct Band {
  double margin = 0.0;  ///< epsilon [N], >= 0: facet margins within [-epsilon, epsilon] are the boundary
  double volume = 0.0;  ///< rho in [0, 1): normalised volumes and determinants <= rho count as 0
};

/// A verdict of the rule.
struct Verdict {
  Side side = Side::Exterior;
  /// Rank 4 within the band. When false the set is flat within the band and
  /// `side` is the exact side of G relative to the flat set (Boundary when G
  /// lies in it, Exterior otherwise) if band.volume == 0; for band.volume > 0
  /// it is Boundary and the split is left to the caller (a distance).
  bool full_rank = false;
};

/// G relative to the zonotope { B u : u in [0, u_max] } (B is 4 x S,
/// column-major, S = u_max.size(), u_max >= 0; columns with u_max = 0 are
/// dropped).
Verdict zonotope_side(std::span<const double> B_colmajor, std::span<const double> u_max, std::span<const double, 4> G,
                      Band band = {});

/// G relative to the convex cone { B u : u >= 0 } (no upper thrust limit).
Verdict cone_side(std::span<const double> B_colmajor, int columns, std::span<const double, 4> G, Band band = {});

/// Exact rank of a 4 x S matrix (column-major).
int rank4(std::span<const double> B_colmajor, int columns);

/// The sum of the values computed exactly, then rounded once to the nearest
/// double: symmetric contributions cancel to exactly 0. Throws
/// std::invalid_argument for a non-finite value and std::overflow_error when
/// the sum rounds to an infinity.
double exact_sum(std::span<const double> values);

}  // namespace hamr::exact
