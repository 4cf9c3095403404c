// The only translation unit of hamr that includes CGAL.
//
// Exact versions of the attainable-set predicates of Du, Quan, Yang and Cai
// (J. Guid. Control Dyn. 38(5), 2015) under the verdict rule of
// docs/verdict_rule.md (the band (epsilon, rho) is a parameter; see
// exact_predicates.hpp for the rule). Every double is converted to the
// rational number it represents (CGAL::Exact_rational), facet normals are the
// unnormalised cofactor vectors (generalised cross products) n of column
// triples, and every comparison of the rule is made without square roots:
// a + r sqrt(b) is compared with 0 through the signs of a, r and a^2 - r^2 b.
//
// Facets. The zonotope Omega = sum_k [0, u_k] b_k, full-dimensional in R^r,
// is the intersection of the slabs lo(n) <= n.x <= hi(n) over the normals n of
// the hyperplanes spanned by r-1 independent generators, lo / hi the sums of
// the negative / positive n.b_k u_k; the facet margin (hi - lo)/2 - |n.x -
// (hi + lo)/2| divided by |n| is Du et al.'s d_j - |xi_j.(G - f_c)|. The cone
// {B u : u >= 0} is the intersection of the half-spaces n.x >= 0 over those n
// that have every generator on one side (oriented towards them); none at all
// means the cone is R^r.
//
// Flat sets with a zero band: when rank(B) = r < 4 the set lies in the column
// space V of B. G outside V is exterior. Otherwise we pick r rows R of B whose
// r x S submatrix B_R has rank r; the coordinate projection onto R is then
// injective on V, so it maps the set (and G) bijectively onto a
// full-dimensional set in R^r, where the facet tests apply. A set of dimension
// < 4 has no interior in R^4, so a point inside it is on the boundary.
//
// Filter. Rationals are slow (a fraction of a microsecond per operation), so
// each triple is first evaluated in interval arithmetic (CGAL::Interval_nt
// with the rounding mode set towards +inf, so each interval certainly contains
// the exact value). Only the triples for which some comparison is left open
// by the intervals are recomputed with rationals. The answer is the exact one
// either way.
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
    case 0: return T(1);
    case 1: return *e[0][0];
    case 2: return *e[0][0] * *e[1][1] - *e[0][1] * *e[1][0];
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

/// sign(a + r sqrt(b)) for b >= 0 and any real r, without square roots.
template <class T>
int sign_plus_root(const T& a, const T& b, double r) {
  const int sa = sign_of(a);
  if (r == 0.0) return sa;
  const int sb = sign_of(b);
  if (sa == kUnknown || sb == kUnknown || sb < 0) return kUnknown;
  const int st = sb == 0 ? 0 : (r > 0.0 ? 1 : -1);  // sign of r sqrt(b)
  if (sa == 0) return st;
  if (st == 0 || st == sa) return sa;
  const T rr = T(r) * T(r);
  const int d = sign_of(T(a * a - rr * b));  // |a| against |r| sqrt(b)
  if (d == kUnknown) return kUnknown;
  return d == 0 ? 0 : (d > 0 ? sa : st);
}

/// Outcome of one facet test.
enum class Facet {
  None,     ///< not a facet (dependent within the band, or not supporting for the cone)
  Inside,   ///< G beyond the band on the inner side
  On,       ///< G within the band
  Outside,  ///< G beyond the band on the outer side: exterior
};

/// The rule's decisions for one column triple.
struct TripleVerdict {
  bool undecided = false;  ///< the intervals left a comparison open: recompute with rationals
  bool evidence = false;   ///< independent, and some other column is off its hyperplane beyond the band
  Facet facet = Facet::None;
};

/// The data of one predicate in the number type T (r rows, r <= 4).
template <class T>
struct Data {
  Matrix<T> B{0, 0};
  std::vector<T> b2;  ///< squared column norms
  std::vector<T> u;   ///< zonotope: thrust limits
  Vec4<T> G{T(0), T(0), T(0), T(0)};
  Vec4<T> delta{T(0), T(0), T(0), T(0)};  ///< zonotope: G - B u / 2
};

template <class T>
Data<T> make_data(const Matrix<T>& B, const Vec4<T>& G, const std::vector<T>* u) {
  Data<T> d;
  d.B = B;
  d.G = G;
  for (int j = 0; j < B.cols; ++j) {
    T s(0);
    for (int i = 0; i < B.rows; ++i) s += B(i, j) * B(i, j);
    d.b2.push_back(s);
  }
  if (u) {
    d.u = *u;
    d.delta = G;
    for (int j = 0; j < B.cols; ++j) {
      for (int i = 0; i < B.rows; ++i) {
        d.delta[static_cast<std::size_t>(i)] -= T(0.5) * B(i, j) * d.u[static_cast<std::size_t>(j)];
      }
    }
  }
  return d;
}

/// Common part of both triple tests: the cofactor normal n and the
/// independence of the triple (|n| > rho P). Returns false when the triple is
/// dependent within the band or undecided (v says which).
template <class T>
bool independent_triple(const Data<T>& d, const std::array<int, 3>& cols, double rho, Vec4<T>& n, T& nn2, T& P2,
                        TripleVerdict& v) {
  const int r = d.B.rows;
  n = cofactor_normal(d.B, cols);
  nn2 = dot_vec(n, n, r);
  P2 = T(1);
  for (int j = 0; j < r - 1; ++j) P2 *= d.b2[static_cast<std::size_t>(cols[static_cast<std::size_t>(j)])];
  const T rr = T(rho) * T(rho);
  const int s = sign_of(T(nn2 - rr * P2));
  if (s == kUnknown) v.undecided = true;
  return s == 1;
}

/// Zonotope facet margin of the triple against the band.
template <class T>
TripleVerdict zonotope_triple(const Data<T>& d, const std::array<int, 3>& cols, const Band& band) {
  TripleVerdict v;
  Vec4<T> n;
  T nn2, P2;
  if (!independent_triple(d, cols, band.volume, n, nn2, P2, v)) return v;
  const int r = d.B.rows;
  const T rr = T(band.volume) * T(band.volume);
  T width(0);  // sum_c |n.b_c| u_c = hi - lo
  for (int c = 0; c < d.B.cols; ++c) {
    if (is_member(c, cols, r - 1)) continue;  // n.b_c = 0 exactly
    const T s = dot_col(n, d.B, c);
    const int e = sign_of(T(s * s - rr * P2 * d.b2[static_cast<std::size_t>(c)]));
    if (e == kUnknown) v.undecided = true;
    v.evidence = v.evidence || e == 1;
    width += CGAL::abs(s) * d.u[static_cast<std::size_t>(c)];
  }
  const T X = T(0.5) * width - CGAL::abs(dot_vec(n, d.delta, r));  // |n| times the facet margin
  const int over = sign_plus_root(X, nn2, -band.margin);           // margin - epsilon
  const int under = sign_plus_root(X, nn2, band.margin);           // margin + epsilon
  if (over == kUnknown || under == kUnknown) v.undecided = true;
  if (v.undecided) return v;
  v.facet = over == 1 ? Facet::Inside : (under == -1 ? Facet::Outside : Facet::On);
  return v;
}

/// Cone facet candidate from the triple against the band.
template <class T>
TripleVerdict cone_triple(const Data<T>& d, const std::array<int, 3>& cols, const Band& band) {
  TripleVerdict v;
  Vec4<T> n;
  T nn2, P2;
  if (!independent_triple(d, cols, band.volume, n, nn2, P2, v)) return v;
  const int r = d.B.rows;
  bool pos = false, neg = false;
  for (int c = 0; c < d.B.cols; ++c) {
    if (is_member(c, cols, r - 1)) continue;
    const T s = dot_col(n, d.B, c);
    const T t = P2 * d.b2[static_cast<std::size_t>(c)];
    const int above = sign_plus_root(s, t, -band.volume);  // n.b_c > rho P |b_c|
    const int below = sign_plus_root(s, t, band.volume);   // n.b_c < -rho P |b_c|
    if (above == kUnknown || below == kUnknown) v.undecided = true;
    pos = pos || above == 1;
    neg = neg || below == -1;
  }
  v.evidence = pos || neg;
  if (v.undecided || pos == neg) return v;                        // both sides: not supporting; neither: no facet
  const T g = pos ? dot_vec(n, d.G, r) : T(-dot_vec(n, d.G, r));  // |n| times the distance of G
  const int over = sign_plus_root(g, nn2, -band.margin);
  const int under = sign_plus_root(g, nn2, band.margin);
  if (over == kUnknown || under == kUnknown) {
    v.undecided = true;
    return v;
  }
  v.facet = over == 1 ? Facet::Inside : (under == -1 ? Facet::Outside : Facet::On);
  return v;
}

/// Outcome over all triples.
struct Scan {
  bool full_rank = false;
  bool on = false;
  bool outside = false;
  void add(const TripleVerdict& v) {
    full_rank = full_rank || v.evidence;
    on = on || v.facet == Facet::On;
    outside = outside || v.facet == Facet::Outside;
  }
  bool exterior() const { return full_rank && outside; }
};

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

void check_number(double v, const char* what) {
  if (!std::isfinite(v) || std::abs(v) > kMaxMagnitude) {
    throw std::invalid_argument(std::string("hamr::exact: ") + what + " is not a finite number of magnitude <= 2^100");
  }
}

/// Validated copy of B (4 x columns, column-major).
std::vector<double> checked_matrix(std::span<const double> B_colmajor, int columns) {
  if (columns < 0 || B_colmajor.size() != static_cast<std::size_t>(4) * static_cast<std::size_t>(columns)) {
    throw std::invalid_argument("hamr::exact: B must hold 4 x " + std::to_string(columns) + " values, got " +
                                std::to_string(B_colmajor.size()));
  }
  for (double v : B_colmajor) check_number(v, "B entry");
  return {B_colmajor.begin(), B_colmajor.end()};
}

Vec checked_point(std::span<const double, 4> G) {
  for (double v : G) check_number(v, "G");
  return {G[0], G[1], G[2], G[3]};
}

void check_band(const Band& band) {
  check_number(band.margin, "band margin");
  if (band.margin < 0.0) throw std::invalid_argument("hamr::exact: band margin must be >= 0");
  if (!(band.volume >= 0.0 && band.volume < 1.0)) {
    throw std::invalid_argument("hamr::exact: band volume must lie in [0, 1)");
  }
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

/// Shared driver: every triple in intervals, the undecided ones with
/// rationals; for a set that is flat within a zero band, the exact reduction.
/// triple(data, cols, band) -> TripleVerdict for T in {I, Q}; u: the
/// zonotope's limits (nullptr for the cone).
template <class Triple>
Verdict decide(const std::vector<double>& b, int S, const Vec& G, const std::vector<double>* u, const Band& band,
               Triple&& triple) {
  Scan scan;
  std::vector<std::array<int, 3>> undecided;
  if (S >= 4) {
    const CGAL::Protect_FPU_rounding<true> upward;
    std::vector<I> ui;
    if (u) ui.assign(u->begin(), u->end());  // point intervals: exact in any rounding mode
    const Data<I> d = make_data(to_matrix<I>(b, S), to_vec<I>(G), u ? &ui : nullptr);
    for_each_subset(S, 3, [&](const std::array<int, 3>& cols) {
      if (scan.exterior()) return;
      const TripleVerdict v = triple(d, cols, band);
      if (v.undecided) {
        undecided.push_back(cols);
      } else {
        scan.add(v);
      }
    });
    if (scan.exterior()) return {Side::Exterior, true};
  }
  const Matrix<Q> BQ = to_matrix<Q>(b, S);
  const Vec4<Q> GQ = to_vec<Q>(G);
  std::vector<Q> uq;
  if (u) uq.assign(u->begin(), u->end());
  if (!undecided.empty()) {
    const Data<Q> d = make_data(BQ, GQ, u ? &uq : nullptr);
    for (const auto& cols : undecided) {
      scan.add(triple(d, cols, band));
      if (scan.exterior()) return {Side::Exterior, true};
    }
  }
  if (scan.full_rank) return {scan.on ? Side::Boundary : Side::Interior, true};
  if (band.volume > 0.0) return {Side::Boundary, false};  // flat within the band: the caller measures
  const Reduced red = reduce(BQ, GQ);
  if (!red.in_span) return {Side::Exterior, false};
  if (red.rank == 0) return {Side::Boundary, false};  // the set is {0} and G = 0
  const Data<Q> d = make_data(red.B, red.G, u ? &uq : nullptr);
  bool outside = false;
  for_each_subset(S, red.rank - 1, [&](const std::array<int, 3>& cols) {
    if (!outside) outside = triple(d, cols, Band{}).facet == Facet::Outside;
  });
  return {outside ? Side::Exterior : Side::Boundary, false};
}

}  // namespace

Verdict zonotope_side(std::span<const double> B_colmajor, std::span<const double> u_max, std::span<const double, 4> G,
                      Band band) {
  check_band(band);
  const int S_all = static_cast<int>(u_max.size());
  const std::vector<double> b_all = checked_matrix(B_colmajor, S_all);
  const Vec g = checked_point(G);
  // Columns with u_max = 0 contribute only the point 0: drop them.
  std::vector<double> b, u;
  for (int j = 0; j < S_all; ++j) {
    const double uj = u_max[static_cast<std::size_t>(j)];
    check_number(uj, "u_max");
    if (uj < 0.0) throw std::invalid_argument("hamr::exact::zonotope_side: u_max must be >= 0");
    if (uj == 0.0) continue;
    b.insert(b.end(), b_all.begin() + 4 * j, b_all.begin() + 4 * j + 4);
    u.push_back(uj);
  }
  const int S = static_cast<int>(u.size());
  return decide(b, S, g, &u, band, [](const auto& d, const std::array<int, 3>& cols, const Band& bd) {
    return zonotope_triple(d, cols, bd);
  });
}

Verdict cone_side(std::span<const double> B_colmajor, int columns, std::span<const double, 4> G, Band band) {
  check_band(band);
  const std::vector<double> b = checked_matrix(B_colmajor, columns);
  const Vec g = checked_point(G);
  return decide(b, columns, g, nullptr, band,
                [](const auto& d, const std::array<int, 3>& cols, const Band& bd) { return cone_triple(d, cols, bd); });
}

int rank4(std::span<const double> B_colmajor, int columns) {
  return rank_of(to_matrix<Q>(checked_matrix(B_colmajor, columns), columns));
}

double exact_sum(std::span<const double> values) {
  Q sum(0);
  for (double v : values) {
    if (!std::isfinite(v)) throw std::invalid_argument("hamr::exact::exact_sum: a value is not finite");
    sum += Q(v);
  }
  const double out = CGAL::to_double(sum);
  if (!std::isfinite(out)) throw std::overflow_error("hamr::exact::exact_sum: the sum overflows a double");
  return out;
}

}  // namespace hamr::exact
