#pragma once
/// @file exact_predicates.hpp
/// Exact-arithmetic predicates behind a plain interface. The implementation is
/// the only translation unit of hamr that includes CGAL (CGAL::Exact_rational):
/// every double is taken as the rational number it represents, so the answers
/// are exact for the given data.

#include <span>

namespace hamr::exact {

/// Position of the hover point G relative to the attainable set.
enum class Side { Interior = 1, Boundary = 0, Exterior = -1 };

/// Exact position of G relative to the zonotope { B u : u in [0, u_max] }
/// (B is 4 x S, column-major, S = u_max.size()). Interior requires rank(B) = 4.
/// Facets are enumerated from the 3-column subsets of rank 3 (Du et al. 2015).
Side zonotope_side(std::span<const double> B_colmajor, std::span<const double> u_max,
                   std::span<const double, 4> G);

/// Exact position of G relative to the convex cone { B u : u >= 0 }
/// (no upper thrust limit). Interior requires rank(B) = 4.
Side cone_side(std::span<const double> B_colmajor, int columns, std::span<const double, 4> G);

/// Exact rank of a 4 x S matrix (column-major).
int rank4(std::span<const double> B_colmajor, int columns);

/// The sum of the values computed exactly, then rounded once to the nearest
/// double: symmetric contributions cancel to exactly 0.
double exact_sum(std::span<const double> values);

}  // namespace hamr::exact
