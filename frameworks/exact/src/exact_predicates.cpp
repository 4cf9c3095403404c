// The only translation unit of hamr that includes CGAL.
//
// Exact versions of the attainable-set predicates of Du, Quan, Yang and Cai
// (J. Guid. Control Dyn. 38(5), 2015). Every double is converted to the
// rational number it represents (CGAL::Exact_rational), facet normals are the
// unnormalised cofactor vectors (generalised cross products), so every sign
// computed here is exact for the given data.
//
// Facets. The zonotope Omega = sum_k [0, u_k] b_k, full-dimensional in R^r,
// is the intersection of the slabs lo(n) <= n.x <= hi(n) over the normals n of
// the hyperplanes spanned by r-1 independent generators, lo / hi the sums of
// the negative / positive n.b_k u_k. The cone {B u : u >= 0} is the
// intersection of the half-spaces n.x >= 0 over those n that have every
// generator on one side (oriented towards them); none at all means the cone is
// R^r.
//
// Reduction to full dimension: when rank(B) = r < 4 the set lies in the column
// space V of B. G outside V is exterior. Otherwise we pick r rows R of B whose
// r x S submatrix B_R has rank r; the coordinate projection onto R is then
// injective on V, so it maps the set (and G) bijectively onto a
// full-dimensional set in R^r, where the facet tests apply. A set of dimension
// < 4 has no interior in R^4, so a point inside it is on the boundary.
//
// Filter. Rationals are slow (a fraction of a microsecond per operation), so
// for rank 4 each facet is first evaluated in interval arithmetic
// (CGAL::Interval_nt with the rounding mode set towards +inf, so each interval
// certainly contains the exact value). Only the facets whose signs the
// intervals leave open are recomputed with rationals, and everything is
// recomputed with rationals when the intervals do not certify rank 4. The
// answer is the exact one either way.
#include "hamr/exact/exact_predicates.hpp"

#include <CGAL/Exact_rational.h>
#include <CGAL/FPU.h>
#include <CGAL/Interval_nt.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace hamr::exact {

namespace {

using Q = CGAL::Exact_rational;
using I = CGAL::Interval_nt<false>;  // valid only under Protect_FPU_rounding<true>

/// A small dense matrix, column-major.
template <class T>
struct Matrix {
  int rows = 0;
  int cols = 0;
  std::vector<T> a;
  Matrix(int r, int c) : rows(r), cols(c), a(static_cast<std::size_t>(r * c), T(0)) {}
  T& operator()(int i, int j) { return a[static_cast<std::size_t>(j * rows + i)]; }
  const T& operator()(int i, int j) const { return a[static_cast<std::size_t>(j * rows + i)]; }
};

using Vec = std::array<double, 4>;
template <class T>
using Vec4 = std::array<T, 4>;

/// Sign of a value: -1, 0, +1 when certain, kUnknown when an interval straddles 0.
constexpr int kUnknown = 2;
int sign_of(const Q& v) { return static_cast<int>(CGAL::sign(v)); }
int sign_of(const I& v) {
  if (v.inf() > 0.0) return 1;
  if (v.sup() < 0.0) return -1;
  if (v.inf() == 0.0 && v.sup() == 0.0) return 0;
  return kUnknown;
}

/// Rank by Gaussian elimination over Q (exact). When `pivots_in_first` is
/// given, it receives the number of pivots among the first that many columns
/// (the rank of that left block).
int rank_of(Matrix<Q> m, int first = -1, int* pivots_in_first = nullptr) {
  int rank = 0;
  for (int c = 0; c < m.cols && rank < m.rows; ++c) {
    if (c == first && pivots_in_first) *pivots_in_first = rank;
    int pivot = -1;
    for (int r = rank; r < m.rows; ++r) {
      if (!CGAL::is_zero(m(r, c))) {
        pivot = r;
        break;
      }
    }
    if (pivot < 0) continue;
    if (pivot != rank) {
      for (int k = c; k < m.cols; ++k) std::swap(m(pivot, k), m(rank, k));
    }
    for (int r = rank + 1; r < m.rows; ++r) {
      if (CGAL::is_zero(m(r, c))) continue;
      const Q f = m(r, c) / m(rank, c);
      for (int k = c; k < m.cols; ++k) m(r, k) -= f * m(rank, k);
    }
    ++rank;
  }
  if (pivots_in_first && first >= 0 && *pivots_in_first < 0) *pivots_in_first = rank;
  return rank;
}

/// Determinant of a k x k matrix (k <= 3) given as pointers e[i][j].
template <class T>
T det_small(const std::array<std::array<const T*, 3>, 3>& e, int k) {
  switch (k) {
    case 0:
      return T(1);
    case 1:
      return *e[0][0];
    case 2:
      return *e[0][0] * *e[1][1] - *e[0][1] * *e[1][0];
    default:
      return *e[0][0] * (*e[1][1] * *e[2][2] - *e[1][2] * *e[2][1]) -
             *e[0][1] * (*e[1][0] * *e[2][2] - *e[1][2] * *e[2][0]) +
             *e[0][2] * (*e[1][0] * *e[2][1] - *e[1][1] * *e[2][0]);
  }
}

/// Generalised cross product in R^r of the r-1 columns `cols` of m (r x S):
/// n_i = (-1)^i det(M without row i), so n.x = det[x, M] and n.m_c = 0 for
/// the chosen columns; n = 0 iff they are linearly dependent.
template <class T>
Vec4<T> cofactor_normal(const Matrix<T>& m, const std::array<int, 3>& cols) {
  const int r = m.rows;
  Vec4<T> n{T(0), T(0), T(0), T(0)};
  for (int skip = 0; skip < r; ++skip) {
    std::array<std::array<const T*, 3>, 3> e{};
    int row = 0;
    for (int i = 0; i < r; ++i) {
      if (i == skip) continue;
      for (int j = 0; j < r - 1; ++j) {
        e[static_cast<std::size_t>(row)][static_cast<std::size_t>(j)] = &m(i, cols[static_cast<std::size_t>(j)]);
      }
      ++row;
    }
    const T d = det_small(e, r - 1);
    n[static_cast<std::size_t>(skip)] = (skip % 2 == 0) ? d : T(-d);
  }
  return n;
}

/// Calls f(cols) for every k-subset (k <= 3) of {0..S-1} in lexicographic order.
template <class F>
void for_each_subset(int S, int k, F&& f) {
  std::array<int, 3> c{0, 1, 2};
  if (k == 0) {
    f(c);
    return;
  }
  if (k > S) return;
  while (true) {
    f(c);
    int i = k - 1;
    while (i >= 0 && c[static_cast<std::size_t>(i)] == S - k + i) --i;
    if (i < 0) return;
    ++c[static_cast<std::size_t>(i)];
    for (int j = i + 1; j < k; ++j) c[static_cast<std::size_t>(j)] = c[static_cast<std::size_t>(j - 1)] + 1;
  }
}

template <class T>
T dot_col(const Vec4<T>& n, const Matrix<T>& m, int col) {
  T s(0);
  for (int i = 0; i < m.rows; ++i) s += n[static_cast<std::size_t>(i)] * m(i, col);
  return s;
}

template <class T>
T dot_vec(const Vec4<T>& n, const Vec4<T>& g, int r) {
  T s(0);
  for (int i = 0; i < r; ++i) s += n[static_cast<std::size_t>(i)] * g[static_cast<std::size_t>(i)];
  return s;
}

bool is_member(int k, const std::array<int, 3>& cols, int count) {
  for (int j = 0; j < count; ++j) {
    if (cols[static_cast<std::size_t>(j)] == k) return true;
  }
  return false;
}

/// Outcome of one facet test.
enum class Facet {
  None,       ///< not a facet (dependent columns, or not supporting for the cone)
  Inside,     ///< G strictly on the inner side
  On,         ///< G exactly on the facet hyperplane (rationals only)
  Outside,    ///< G strictly outside: exterior
  Undecided,  ///< the intervals cannot tell
};

/// Classifies the normal n; returns false (and sets f) when it decides already.
template <class T>
bool normal_is_nonzero(const Vec4<T>& n, int r, Facet& f) {
  bool all_zero = true, certain_nonzero = false;
  for (int i = 0; i < r; ++i) {
    const int s = sign_of(n[static_cast<std::size_t>(i)]);
    all_zero = all_zero && s == 0;
    certain_nonzero = certain_nonzero || s == 1 || s == -1;
  }
  if (all_zero) {
    f = Facet::None;
    return false;
  }
  if (!certain_nonzero) {
    f = Facet::Undecided;
    return false;
  }
  return true;
}

/// Zonotope facet from the columns `cols` (r-1 of them). `rank4` is set when
/// some generator is certainly off the hyperplane (then the r columns are
/// independent).
template <class T>
Facet zonotope_facet(const Matrix<T>& B, const std::vector<T>& u, const Vec4<T>& G, const std::array<int, 3>& cols,
                     bool& rank_full) {
  const int r = B.rows;
  const Vec4<T> n = cofactor_normal(B, cols);
  Facet early = Facet::None;
  if (!normal_is_nonzero(n, r, early)) return early;
  T lo(0), hi(0);
  for (int k = 0; k < B.cols; ++k) {
    if (is_member(k, cols, r - 1)) continue;  // n.b_k = 0 exactly
    const T s = dot_col(n, B, k);
    const int sg = sign_of(s);
    if (sg == 1 || sg == -1) rank_full = true;
    if constexpr (std::is_same_v<T, I>) {
      // max(s, 0) and min(s, 0) are monotone: evaluate them on the bounds.
      hi += I(std::max(s.inf(), 0.0), std::max(s.sup(), 0.0)) * u[static_cast<std::size_t>(k)];
      lo += I(std::min(s.inf(), 0.0), std::min(s.sup(), 0.0)) * u[static_cast<std::size_t>(k)];
    } else {
      if (sg > 0) hi += s * u[static_cast<std::size_t>(k)];
      if (sg < 0) lo += s * u[static_cast<std::size_t>(k)];
    }
  }
  const T g = dot_vec(n, G, r);
  const int below = sign_of(T(g - lo));  // > 0: strictly above the lower face
  const int above = sign_of(T(hi - g));  // > 0: strictly below the upper face
  if (below == -1 || above == -1) return Facet::Outside;
  if (below == 1 && above == 1) return Facet::Inside;
  if (below == kUnknown || above == kUnknown) return Facet::Undecided;
  return Facet::On;
}

/// Cone facet candidate from the columns `cols` (r-1 of them).
template <class T>
Facet cone_facet(const Matrix<T>& B, const Vec4<T>& G, const std::array<int, 3>& cols, bool& rank_full) {
  const int r = B.rows;
  const Vec4<T> n = cofactor_normal(B, cols);
  Facet early = Facet::None;
  if (!normal_is_nonzero(n, r, early)) return early;
  bool pos = false, neg = false, unknown = false;
  for (int k = 0; k < B.cols && !(pos && neg); ++k) {
    if (is_member(k, cols, r - 1)) continue;
    const int s = sign_of(dot_col(n, B, k));
    pos = pos || s == 1;
    neg = neg || s == -1;
    unknown = unknown || s == kUnknown;
  }
  rank_full = rank_full || pos || neg;
  if (pos && neg) return Facet::None;  // not a supporting hyperplane
  const int g = sign_of(dot_vec(n, G, r));
  if (unknown) {
    // Supporting or not, a G certainly on the generators' side satisfies it.
    if ((pos && g == 1) || (neg && g == -1)) return Facet::Inside;
    return Facet::Undecided;
  }
  if (!pos && !neg) return Facet::None;  // every generator on the hyperplane: no facet
  if (g == kUnknown) return Facet::Undecided;
  const int side = pos ? g : -g;
  if (side == 1) return Facet::Inside;
  if (side == -1) return Facet::Outside;
  return Facet::On;
}

/// The data reduced to full dimension r (see the file comment).
struct Reduced {
  int rank = 0;          ///< rank of B
  bool in_span = false;  ///< G in the column space of B
  Matrix<Q> B{0, 0};     ///< r x S
  Vec4<Q> G{Q(0), Q(0), Q(0), Q(0)};
};

Reduced reduce(const Matrix<Q>& B, const Vec4<Q>& G) {
  Reduced out;
  Matrix<Q> BG(4, B.cols + 1);
  for (int j = 0; j < B.cols; ++j)
    for (int i = 0; i < 4; ++i) BG(i, j) = B(i, j);
  for (int i = 0; i < 4; ++i) BG(i, B.cols) = G[static_cast<std::size_t>(i)];
  int rank_B = -1;
  const int rank_BG = rank_of(BG, B.cols, &rank_B);
  out.rank = rank_B;
  out.in_span = rank_BG == rank_B;
  if (!out.in_span || out.rank == 0) return out;
  const int r = out.rank;
  if (r == 4) {
    out.B = B;
    out.G = G;
    return out;
  }
  // Choose r rows with rank(B_R) = r (at most C(4, r) <= 6 candidates).
  for (unsigned rows = 0; rows < 16u; ++rows) {
    if (std::popcount(rows) != r) continue;
    Matrix<Q> sub(r, B.cols);
    Vec4<Q> g{Q(0), Q(0), Q(0), Q(0)};
    int k = 0;
    for (int i = 0; i < 4; ++i) {
      if (!((rows >> i) & 1u)) continue;
      for (int j = 0; j < B.cols; ++j) sub(k, j) = B(i, j);
      g[static_cast<std::size_t>(k)] = G[static_cast<std::size_t>(i)];
      ++k;
    }
    if (rank_of(sub) == r) {
      out.B = std::move(sub);
      out.G = g;
      return out;
    }
  }
  throw std::logic_error("hamr::exact: no row subset of full rank (impossible)");
}

void check_finite(double v, const char* what) {
  if (!std::isfinite(v)) throw std::invalid_argument(std::string("hamr::exact: ") + what + " is not finite");
}

/// Validated copy of B (4 x columns, column-major).
std::vector<double> checked_matrix(std::span<const double> B_colmajor, int columns) {
  if (columns < 0 || B_colmajor.size() != static_cast<std::size_t>(4) * static_cast<std::size_t>(columns)) {
    throw std::invalid_argument("hamr::exact: B must hold 4 x " + std::to_string(columns) + " values, got " +
                                std::to_string(B_colmajor.size()));
  }
  for (double v : B_colmajor) check_finite(v, "B entry");
  return {B_colmajor.begin(), B_colmajor.end()};
}

Vec checked_point(std::span<const double, 4> G) {
  for (double v : G) check_finite(v, "G");
  return {G[0], G[1], G[2], G[3]};
}

template <class T>
Matrix<T> to_matrix(const std::vector<double>& b, int columns) {
  Matrix<T> B(4, columns);
  for (int j = 0; j < columns; ++j)
    for (int i = 0; i < 4; ++i) B(i, j) = T(b[static_cast<std::size_t>(4 * j + i)]);
  return B;
}

template <class T>
Vec4<T> to_vec(const Vec& g) {
  return {T(g[0]), T(g[1]), T(g[2]), T(g[3])};
}

/// Shared driver: filtered pass for rank 4, then rationals for the undecided
/// facets, or the full rational computation when rank 4 is not certified.
/// FacetFn(matrix, G, cols, rank_full) -> Facet for T in {I, Q}.
template <class FacetI, class FacetQ>
Side decide(const std::vector<double>& b, int S, const Vec& G, FacetI&& facet_i, FacetQ&& facet_q) {
  std::vector<std::array<int, 3>> undecided;
  bool rank4 = false;
  if (S >= 4) {
    const CGAL::Protect_FPU_rounding<true> upward;
    const Matrix<I> BI = to_matrix<I>(b, S);
    const Vec4<I> GI = to_vec<I>(G);
    bool outside = false;
    for_each_subset(S, 3, [&](const std::array<int, 3>& cols) {
      if (outside) return;
      switch (facet_i(BI, GI, cols, rank4)) {
        case Facet::Outside:
          outside = true;
          break;
        case Facet::Undecided:
        case Facet::On:
          undecided.push_back(cols);
          break;
        case Facet::None:
        case Facet::Inside:
          break;
      }
    });
    if (outside) return Side::Exterior;
  }
  const Matrix<Q> BQ = to_matrix<Q>(b, S);
  const Vec4<Q> GQ = to_vec<Q>(G);
  bool on = false, outside = false;
  const auto visit = [&](const Matrix<Q>& M, const Vec4<Q>& g, const std::array<int, 3>& cols) {
    bool unused = false;
    switch (facet_q(M, g, cols, unused)) {
      case Facet::Outside:
        outside = true;
        break;
      case Facet::On:
        on = true;
        break;
      default:
        break;
    }
  };
  if (rank4) {
    for (const auto& cols : undecided) {
      visit(BQ, GQ, cols);
      if (outside) return Side::Exterior;
    }
    return on ? Side::Boundary : Side::Interior;
  }
  const Reduced red = reduce(BQ, GQ);
  if (!red.in_span) return Side::Exterior;
  if (red.rank == 0) return Side::Boundary;  // the set is {0} and G = 0
  for_each_subset(S, red.rank - 1, [&](const std::array<int, 3>& cols) {
    if (!outside) visit(red.B, red.G, cols);
  });
  if (outside) return Side::Exterior;
  if (red.rank < 4 || on) return Side::Boundary;
  return Side::Interior;
}

}  // namespace

Side zonotope_side(std::span<const double> B_colmajor, std::span<const double> u_max,
                   std::span<const double, 4> G) {
  const int S_all = static_cast<int>(u_max.size());
  const std::vector<double> b_all = checked_matrix(B_colmajor, S_all);
  const Vec g = checked_point(G);
  // Columns with u_max = 0 contribute only the point 0: drop them.
  std::vector<double> b, u;
  for (int j = 0; j < S_all; ++j) {
    const double uj = u_max[static_cast<std::size_t>(j)];
    if (!(std::isfinite(uj) && uj >= 0.0)) {
      throw std::invalid_argument("hamr::exact::zonotope_side: u_max must be finite and >= 0");
    }
    if (uj == 0.0) continue;
    b.insert(b.end(), b_all.begin() + 4 * j, b_all.begin() + 4 * j + 4);
    u.push_back(uj);
  }
  const int S = static_cast<int>(u.size());
  const std::vector<Q> uq(u.begin(), u.end());
  const std::vector<I> ui(u.begin(), u.end());  // point intervals: exact in any rounding mode
  return decide(
      b, S, g,
      [&](const Matrix<I>& B, const Vec4<I>& GI, const std::array<int, 3>& cols, bool& rank4) {
        return zonotope_facet(B, ui, GI, cols, rank4);
      },
      [&](const Matrix<Q>& B, const Vec4<Q>& GQ, const std::array<int, 3>& cols, bool& rank4) {
        return zonotope_facet(B, uq, GQ, cols, rank4);
      });
}

Side cone_side(std::span<const double> B_colmajor, int columns, std::span<const double, 4> G) {
  const std::vector<double> b = checked_matrix(B_colmajor, columns);
  const Vec g = checked_point(G);
  return decide(
      b, columns, g,
      [](const Matrix<I>& B, const Vec4<I>& GI, const std::array<int, 3>& cols, bool& rank4) {
        return cone_facet(B, GI, cols, rank4);
      },
      [](const Matrix<Q>& B, const Vec4<Q>& GQ, const std::array<int, 3>& cols, bool& rank4) {
        return cone_facet(B, GQ, cols, rank4);
      });
}

int rank4(std::span<const double> B_colmajor, int columns) {
  return rank_of(to_matrix<Q>(checked_matrix(B_colmajor, columns), columns));
}

double exact_sum(std::span<const double> values) {
  Q sum(0);
  for (double v : values) sum += Q(v);
  return CGAL::to_double(sum);
}

}  // namespace hamr::exact
