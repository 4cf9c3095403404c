// Available Control Authority Index and controllability verdicts (Du, Quan,
// Yang and Cai, J. Guid. Control Dyn. 38(5), 2015). See acai.hpp for the maths.
//
// Floating-point first, exact when it matters. The verdict "G strictly inside
// the attainable set" is taken from floating point only when every margin that
// decides it is farther from 0 than a rigorous bound on its rounding error;
// otherwise hamr::exact (CGAL rationals, a separate translation unit) decides.
//
// Rounding error bound. For a column triple (a, b, c) let P = |a| |b| |c|. Each
// cofactor of n = a x b x c (the generalised cross product, a 3x3 determinant)
// is computed with absolute error <= gamma_5 * perm|minor| <= 5 eps * 8 P, so
// |dn| <= 80 eps P. We call the triple well conditioned when |n| > kConditioning
// * P (1e-4); then the unit normal xi = n / |n| is within 2 |dn| / |n| < 3.6e-10
// of the exact one. The facet margin m(xi) = 1/2 sum_k |xi.b_k| w_k -
// |xi.(G - f_c)| is Lipschitz in xi with constant <= scale := sum_k |b_k| w_k +
// |G| (w = u_max - u_min), and is evaluated with a further rounding error <=
// (S + 10) eps scale. Hence every computed margin is within kMarginTolerance *
// scale (1e-9 scale, about 2.5 times the bound above) of the exact margin of an
// exactly computed facet. The cone test uses the same bound on xi.b_k and xi.G
// (1e-9 |b_k|, 1e-9 |G|). Triples that are not well conditioned are never
// decided in floating point.
#include "hamr/controllability/acai.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "hamr/exact/exact_predicates.hpp"

namespace hamr::controllability {

namespace {

constexpr double kConditioning = 1e-4;      ///< well-conditioned triple: |n| > 1e-4 |a||b||c|
constexpr double kMarginTolerance = 1e-9;   ///< relative rounding bound of a margin (see above)
constexpr double kRankTolerance = 1e-10;    ///< sigma_i > 1e-10 sigma_1 certifies a nonzero singular value

/// Generalised cross product in R^4: n_i = (-1)^i det([a b c] without row i),
/// so n.x = det[x a b c] and n is orthogonal to a, b and c.
Eigen::Vector4d cross4(const Eigen::Vector4d& a, const Eigen::Vector4d& b, const Eigen::Vector4d& c) {
  const auto minor = [&](int r0, int r1, int r2) {
    return a[r0] * (b[r1] * c[r2] - b[r2] * c[r1]) - b[r0] * (a[r1] * c[r2] - a[r2] * c[r1]) +
           c[r0] * (a[r1] * b[r2] - a[r2] * b[r1]);
  };
  return {minor(1, 2, 3), -minor(0, 2, 3), minor(0, 1, 3), -minor(0, 1, 2)};
}

/// Result of scanning all column triples of a zonotope.
struct ZonotopeScan {
  double min_margin = std::numeric_limits<double>::infinity();  ///< over well-conditioned facets
  int well_conditioned = 0;  ///< number of well-conditioned triples
  bool ill = false;          ///< some triple with a nonzero column is not well conditioned
};

/// Facet margins m_j = d_j - |xi_j.delta| of the zonotope sum_k [0, w_k] b_k
/// shifted to its centre (delta = G - f_c). For triples that are not well
/// conditioned, on_ill(i, j, k, margin) is called (margin = +inf when n = 0).
template <class OnIll>
ZonotopeScan scan_zonotope(const EffectivenessMatrix& B, const Eigen::VectorXd& w, const Eigen::Vector4d& delta,
                           OnIll&& on_ill) {
  ZonotopeScan out;
  const int S = static_cast<int>(B.cols());
  Eigen::VectorXd norms(S);
  for (int k = 0; k < S; ++k) norms(k) = B.col(k).norm();
  const auto margin = [&](const Eigen::Vector4d& xi) {
    double d = 0.0;
    for (int k = 0; k < S; ++k) d += std::abs(xi.dot(B.col(k))) * w(k);
    return 0.5 * d - std::abs(xi.dot(delta));
  };
  for (int i = 0; i < S; ++i) {
    for (int j = i + 1; j < S; ++j) {
      for (int k = j + 1; k < S; ++k) {
        const double P = norms(i) * norms(j) * norms(k);
        if (P == 0.0) continue;  // an exactly zero column: the triple is dependent
        const Eigen::Vector4d n = cross4(B.col(i), B.col(j), B.col(k));
        const double nn = n.norm();
        if (nn > kConditioning * P) {
          ++out.well_conditioned;
          out.min_margin = std::min(out.min_margin, margin(n / nn));
        } else {
          out.ill = true;
          on_ill(i, j, k, nn > 0.0 ? margin(n / nn) : std::numeric_limits<double>::infinity());
        }
      }
    }
  }
  return out;
}

/// Rank of B: certified from the singular values when possible, else exact.
int rank_of(const EffectivenessMatrix& B, bool& used_exact) {
  const int S = static_cast<int>(B.cols());
  if (S == 0) return 0;
  const int full = std::min(4, S);
  const Eigen::JacobiSVD<EffectivenessMatrix> svd(B);
  const auto& sv = svd.singularValues();  // descending, min(4, S) values
  int certain = 0;
  for (int i = 0; i < full; ++i) certain += sv(i) > kRankTolerance * sv(0) ? 1 : 0;
  if (certain == full && sv(0) > 0.0) return full;
  used_exact = true;
  return exact::rank4(std::span<const double>(B.data(), static_cast<std::size_t>(4 * S)), S);
}

/// Sign of acai made to agree with the exact verdict.
double consistent_acai(double value, exact::Side side) {
  switch (side) {
    case exact::Side::Interior:
      return value > 0.0 ? value : std::numeric_limits<double>::min();
    case exact::Side::Boundary:
      return 0.0;
    case exact::Side::Exterior:
      return std::min(value, 0.0);
  }
  return value;
}

void check_matrix(const EffectivenessMatrix& B, const Eigen::Vector4d& G, const char* where) {
  if (!B.allFinite()) throw std::invalid_argument(std::string(where) + ": B has non-finite entries");
  if (!G.allFinite()) throw std::invalid_argument(std::string(where) + ": G has non-finite entries");
}

Assessment assess_rated(const EffectivenessMatrix& B, const Eigen::VectorXd& u_max, const Eigen::Vector4d& G) {
  Assessment a;
  const int S = static_cast<int>(B.cols());
  if (S < 4) {
    a.rank = rank_of(B, a.exact);
    return a;
  }
  const Eigen::Vector4d delta = G - 0.5 * (B * u_max);
  double scale = G.norm();
  for (int k = 0; k < S; ++k) scale += B.col(k).norm() * u_max(k);
  const double tol = kMarginTolerance * scale;

  // Facet margins of ill-conditioned triples enter the value only when the
  // triple has rank 3 exactly.
  double ill_margin = std::numeric_limits<double>::infinity();
  bool ill_exact = false;
  const auto on_ill = [&](int i, int j, int k, double m) {
    if (!(m < ill_margin)) return;
    EffectivenessMatrix T(4, 3);
    T << B.col(i), B.col(j), B.col(k);
    ill_exact = true;
    if (exact::rank4(std::span<const double>(T.data(), 12), 3) == 3) ill_margin = m;
  };
  const ZonotopeScan scan = scan_zonotope(B, u_max, delta, on_ill);
  a.exact = ill_exact;
  const double value = std::min(scan.min_margin, ill_margin);

  if (!scan.ill && scan.well_conditioned > 0 && scan.min_margin > tol) {
    // Every exact margin is positive: G interior, which also certifies rank 4
    // (with rank 3 every facet would have d_j = 0).
    a.rank = 4;
    a.controllable = true;
    a.acai = value;
    return a;
  }
  a.rank = rank_of(B, a.exact);
  if (scan.min_margin < -tol) {
    // A genuine facet separates G: exterior (or a flat set not containing G).
    a.acai = a.rank < 4 ? 0.0 : value;
    return a;
  }
  // Undecided in floating point: G within rounding distance of a facet, or a
  // nearly dependent triple.
  a.exact = true;
  const exact::Side side =
      exact::zonotope_side(std::span<const double>(B.data(), static_cast<std::size_t>(4 * S)),
                           std::span<const double>(u_max.data(), static_cast<std::size_t>(S)),
                           std::span<const double, 4>(G.data(), 4));
  a.controllable = side == exact::Side::Interior;
  if (a.controllable) a.rank = 4;
  a.acai = a.rank < 4 ? 0.0 : consistent_acai(value, side);
  return a;
}

Assessment assess_unbounded(const EffectivenessMatrix& B, const Eigen::Vector4d& G) {
  Assessment a;
  const int S = static_cast<int>(B.cols());
  if (S < 4) {
    a.rank = rank_of(B, a.exact);
    return a;
  }
  Eigen::VectorXd norms(S);
  for (int k = 0; k < S; ++k) norms(k) = B.col(k).norm();
  const double g_tol = kMarginTolerance * G.norm();

  bool uncertain = false;     // some decision was within rounding error
  bool rank4_certified = false;
  bool exterior = false;
  for (int i = 0; i < S && !exterior; ++i) {
    for (int j = i + 1; j < S && !exterior; ++j) {
      for (int k = j + 1; k < S && !exterior; ++k) {
        const double P = norms(i) * norms(j) * norms(k);
        if (P == 0.0) continue;
        const Eigen::Vector4d n = cross4(B.col(i), B.col(j), B.col(k));
        const double nn = n.norm();
        if (!(nn > kConditioning * P)) {
          uncertain = true;
          continue;
        }
        const Eigen::Vector4d xi = n / nn;
        bool pos = false, neg = false, ambiguous = false;
        for (int c = 0; c < S && !(pos && neg); ++c) {
          if (c == i || c == j || c == k) continue;  // exactly on the hyperplane
          const double s = xi.dot(B.col(c));
          const double e = kMarginTolerance * norms(c);
          pos = pos || s > e;
          neg = neg || s < -e;
          ambiguous = ambiguous || std::abs(s) <= e;
        }
        rank4_certified = rank4_certified || pos || neg;
        if (pos && neg) continue;  // certainly not a supporting hyperplane
        if (!pos && !neg) {
          uncertain = true;  // every column within rounding of the hyperplane
          continue;
        }
        const double g = (pos ? 1.0 : -1.0) * xi.dot(G);
        if (g > g_tol) continue;  // satisfied whether or not it is a facet
        if (ambiguous || g >= -g_tol) {
          uncertain = true;
          continue;
        }
        exterior = true;  // a certain facet with G certainly on the wrong side
      }
    }
  }
  if (!exterior && !uncertain && rank4_certified) {
    a.rank = 4;
    a.controllable = true;
    return a;
  }
  a.rank = rank_of(B, a.exact);
  if (exterior) return a;
  a.exact = true;
  const exact::Side side = exact::cone_side(std::span<const double>(B.data(), static_cast<std::size_t>(4 * S)), S,
                                            std::span<const double, 4>(G.data(), 4));
  a.controllable = side == exact::Side::Interior;
  if (a.controllable) a.rank = 4;
  return a;
}

}  // namespace

double acai(const EffectivenessMatrix& B, const Eigen::VectorXd& u_min, const Eigen::VectorXd& u_max,
            const Eigen::Vector4d& G) {
  check_matrix(B, G, "hamr::controllability::acai");
  const int S = static_cast<int>(B.cols());
  if (u_min.size() != S || u_max.size() != S) {
    throw std::invalid_argument("hamr::controllability::acai: B has " + std::to_string(S) +
                                " columns but the bounds have " + std::to_string(u_min.size()) + " and " +
                                std::to_string(u_max.size()) + " entries");
  }
  if (!u_min.allFinite() || !u_max.allFinite() || (u_max - u_min).minCoeff() < 0.0) {
    throw std::invalid_argument("hamr::controllability::acai: bounds must be finite with u_min <= u_max");
  }
  // Columns with an empty range only shift Omega; the facets come from the rest.
  const Eigen::Vector4d delta = G - 0.5 * (B * (u_min + u_max));
  int active = 0;
  for (int k = 0; k < S; ++k) active += (u_max(k) > u_min(k)) ? 1 : 0;
  EffectivenessMatrix Ba(4, active);
  Eigen::VectorXd w(active);
  for (int k = 0, c = 0; k < S; ++k) {
    if (u_max(k) > u_min(k)) {
      Ba.col(c) = B.col(k);
      w(c++) = u_max(k) - u_min(k);
    }
  }
  bool used_exact = false;
  if (rank_of(Ba, used_exact) < 4) return 0.0;
  double ill_margin = std::numeric_limits<double>::infinity();
  const auto on_ill = [&](int i, int j, int k, double m) {
    if (!(m < ill_margin)) return;
    EffectivenessMatrix T(4, 3);
    T << Ba.col(i), Ba.col(j), Ba.col(k);
    if (exact::rank4(std::span<const double>(T.data(), 12), 3) == 3) ill_margin = m;
  };
  const ZonotopeScan scan = scan_zonotope(Ba, w, delta, on_ill);
  return std::min(scan.min_margin, ill_margin);
}

Assessment assess(const EffectivenessMatrix& B, const Eigen::VectorXd& u_max, const Eigen::Vector4d& G,
                  ThrustLimit limit) {
  check_matrix(B, G, "hamr::controllability::assess");
  if (limit == ThrustLimit::Unbounded) return assess_unbounded(B, G);
  if (u_max.size() != B.cols()) {
    throw std::invalid_argument("hamr::controllability::assess: B has " + std::to_string(B.cols()) +
                                " columns but u_max has " + std::to_string(u_max.size()) + " entries");
  }
  if (u_max.size() > 0 && !(u_max.allFinite() && u_max.minCoeff() > 0.0)) {
    throw std::invalid_argument("hamr::controllability::assess: u_max must be positive and finite");
  }
  return assess_rated(B, u_max, G);
}

Assessment assess(const Airframe& airframe, RotorSet healthy, ThrustLimit limit) {
  const int n = airframe.rotor_count();
  if (airframe.B_str.cols() != n) {
    throw std::invalid_argument("hamr::controllability::assess: airframe '" + airframe.name +
                                "' is not finalized (B_str has " + std::to_string(airframe.B_str.cols()) +
                                " columns for " + std::to_string(n) + " rotors)");
  }
  if (n > kMaxRotors || !is_subset(healthy, all_rotors(n))) {
    throw std::invalid_argument("hamr::controllability::assess: rotor set " + to_string(healthy) +
                                " is not a subset of the " + std::to_string(n) + " rotors of '" + airframe.name +
                                "'");
  }
  const int S = set_size(healthy);
  EffectivenessMatrix B(4, S);
  Eigen::VectorXd u(S);
  int c = 0;
  for (int i = 0; i < n; ++i) {
    if (!contains(healthy, i)) continue;
    B.col(c) = airframe.B_str.col(i);
    u(c++) = airframe.rotors[static_cast<std::size_t>(i)].u_max;
  }
  return assess(B, u, airframe.hover_point(), limit);
}

}  // namespace hamr::controllability
