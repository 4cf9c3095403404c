// Available Control Authority Index and controllability verdicts (Du, Quan,
// Yang and Cai, J. Guid. Control Dyn. 38(5), 2015) under the verdict rule of
// docs/verdict_rule.md. See acai.hpp for the maths and verdict_band.hpp for
// the band (epsilon, rho).
//
// Floating point first, exact when it matters. Every comparison of the rule
// (a normalised volume against rho, a facet margin against +-epsilon, a cone
// determinant against +-rho) is taken from floating point only when its gap
// exceeds a rigorous bound on the rounding error of the computed quantity;
// otherwise hamr::exact (CGAL rationals, a separate translation unit) decides
// the whole set. With rho, epsilon > 0 that happens only when a quantity of
// the data falls within about 1e-12 of a band edge; with a zero band (exact
// inputs) at every boundary case.
//
// Rounding error bounds (eps = machine epsilon). For a column triple (a, b, c)
// let P = |a| |b| |c|. Each cofactor of n = a x b x c (a 3x3 determinant) is
// computed with absolute error <= gamma_5 * perm|minor| <= 5 eps * 8 P, so
// |dn| <= 80 eps P; the normalised volume |n| / P is within 82 eps of the
// exact one, and a normalised determinant n.x / (P |x|) within 90 eps: both
// are trusted when farther than kNormalisedTolerance = 1e-12 (about 4500 eps)
// from the band edge. With v = |n| / P the unit normal xi = n / |n| is within
// 2 |dn| / |n| <= 160 eps / v of the exact one. The facet margin m(xi) =
// 1/2 sum_k |xi.b_k| w_k - |xi.(G - f_c)| is Lipschitz in xi with constant <=
// scale := sum_k |b_k| w_k + |G| (w = u_max - u_min), and is evaluated with a
// further rounding error <= (S + 10) eps scale. Hence the computed margin is
// within (160 eps / v + (S + 10) eps) scale of the exact margin of the exactly
// computed facet; twice that is the tolerance used (3.6e-10 scale for v >=
// 1e-4).
#include "hamr/controllability/acai.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <span>
#include <stdexcept>
#include <string>

#include "hamr/allocation/bounded_least_squares.hpp"
#include "hamr/exact/exact_predicates.hpp"

namespace hamr::controllability {

namespace {

constexpr double kMachineEps = std::numeric_limits<double>::epsilon();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNormalisedTolerance = 1e-12;  ///< rounding bound of a normalised volume / determinant (above)
constexpr double kRankTolerance = 1e-10;        ///< sigma_i > 1e-10 sigma_1 certifies a nonzero singular value

/// Generalised cross product in R^4: n_i = (-1)^i det([a b c] without row i),
/// so n.x = det[x a b c] and n is orthogonal to a, b and c.
Eigen::Vector4d cross4(const Eigen::Vector4d& a, const Eigen::Vector4d& b, const Eigen::Vector4d& c) {
  const auto minor = [&](int r0, int r1, int r2) {
    return a[r0] * (b[r1] * c[r2] - b[r2] * c[r1]) - b[r0] * (a[r1] * c[r2] - a[r2] * c[r1]) +
           c[r0] * (a[r1] * b[r2] - a[r2] * b[r1]);
  };
  return {minor(1, 2, 3), -minor(0, 2, 3), minor(0, 1, 3), -minor(0, 1, 2)};
}

/// Twice the rounding bound of a facet margin (file comment).
double margin_tolerance(double normalised_volume, int columns, double scale) {
  return 2.0 * (160.0 * kMachineEps / normalised_volume + (columns + 10) * kMachineEps) * scale;
}

/// True when x is within the rounding tolerance of the band edge `edge`.
bool near(double x, double edge, double tolerance) { return std::abs(x - edge) <= tolerance; }

exact::Band exact_band(const VerdictBand& band) { return {band.margin, band.volume}; }

std::span<const double> colmajor(const EffectivenessMatrix& B) {
  return {B.data(), static_cast<std::size_t>(B.size())};
}

/// Facet margins m_j = d_j - |xi_j.delta| of the zonotope sum_k [0, w_k] b_k
/// shifted to its centre (delta = G - f_c), over the triples that are
/// independent within the band, with the rule's comparisons.
struct ZonotopeScan {
  double min_margin = kInf;  ///< over the independent triples
  bool full_rank = false;    ///< some independent triple has a column off its hyperplane beyond the band
  bool uncertain = false;    ///< some comparison within its rounding bound of a band edge
};

/// on_uncertain(i, j, k, margin) is called for the triples whose volume is
/// within rounding of rho and whose normal is nonzero (margin = their facet
/// margin); it returns whether that margin counts.
template <class OnUncertain>
ZonotopeScan scan_zonotope(const EffectivenessMatrix& B, const Eigen::VectorXd& w, const Eigen::Vector4d& delta,
                           double scale, const VerdictBand& band, OnUncertain&& on_uncertain) {
  ZonotopeScan out;
  const int S = static_cast<int>(B.cols());
  Eigen::VectorXd norms(S);
  for (int k = 0; k < S; ++k) norms(k) = B.col(k).norm();
  for (int i = 0; i < S; ++i) {
    for (int j = i + 1; j < S; ++j) {
      for (int k = j + 1; k < S; ++k) {
        const double P = norms(i) * norms(j) * norms(k);
        if (P == 0.0) continue;  // an exactly zero column: the triple is dependent
        const Eigen::Vector4d n = cross4(B.col(i), B.col(j), B.col(k));
        const double nn = n.norm();
        const double volume = nn / P;
        const bool volume_uncertain = near(volume, band.volume, kNormalisedTolerance);
        if (!volume_uncertain && volume < band.volume) continue;  // dependent within the band
        if (nn == 0.0) {
          out.uncertain = true;
          continue;
        }
        double width = 0.0;
        for (int c = 0; c < S; ++c) {
          if (c == i || c == j || c == k) continue;  // n.b_c = 0 exactly
          const double s = n.dot(B.col(c));
          width += std::abs(s) * w(c);
          if (volume_uncertain || norms(c) == 0.0) continue;
          const double f = std::abs(s) / (P * norms(c));  // normalised 4-volume
          if (near(f, band.volume, kNormalisedTolerance)) {
            out.uncertain = true;
          } else if (f > band.volume) {
            out.full_rank = true;
          }
        }
        const double m = (0.5 * width - std::abs(n.dot(delta))) / nn;
        if (volume_uncertain) {
          out.uncertain = true;
          if (on_uncertain(i, j, k, m)) out.min_margin = std::min(out.min_margin, m);
          continue;
        }
        const double tol = margin_tolerance(volume, S, scale);
        if (near(m, band.margin, tol) || near(m, -band.margin, tol)) out.uncertain = true;
        out.min_margin = std::min(out.min_margin, m);
      }
    }
  }
  return out;
}

/// Facets of the cone {B u : u >= 0} under the band: the smallest signed
/// distance xi.G of G from a facet hyperplane (xi its unit normal towards the
/// generators), i.e. the distance from G to the boundary of the cone when G
/// is inside.
struct ConeScan {
  double min_distance = kInf;  ///< +inf when there is no facet (the cone is R^4)
  bool full_rank = false;
  bool uncertain = false;
};

ConeScan scan_cone(const EffectivenessMatrix& B, const Eigen::Vector4d& G, const VerdictBand& band) {
  ConeScan out;
  const int S = static_cast<int>(B.cols());
  Eigen::VectorXd norms(S);
  for (int k = 0; k < S; ++k) norms(k) = B.col(k).norm();
  const double g_norm = G.norm();
  for (int i = 0; i < S; ++i) {
    for (int j = i + 1; j < S; ++j) {
      for (int k = j + 1; k < S; ++k) {
        const double P = norms(i) * norms(j) * norms(k);
        if (P == 0.0) continue;
        const Eigen::Vector4d n = cross4(B.col(i), B.col(j), B.col(k));
        const double nn = n.norm();
        const double volume = nn / P;
        if (near(volume, band.volume, kNormalisedTolerance)) {
          out.uncertain = true;
          continue;
        }
        if (volume < band.volume) continue;
        bool pos = false, neg = false;
        for (int c = 0; c < S && !(pos && neg); ++c) {
          if (c == i || c == j || c == k || norms(c) == 0.0) continue;
          const double f = n.dot(B.col(c)) / (P * norms(c));
          if (near(std::abs(f), band.volume, kNormalisedTolerance)) {
            out.uncertain = true;
          } else if (f > band.volume) {
            pos = true;
          } else if (f < -band.volume) {
            neg = true;
          }
        }
        out.full_rank = out.full_rank || pos || neg;
        if (pos == neg) continue;  // both sides: not supporting; neither: no facet
        const double g = (pos ? 1.0 : -1.0) * n.dot(G) / nn;
        // xi.G with xi within 160 eps / volume of the exact unit normal (file comment).
        const double tol = 2.0 * (160.0 * kMachineEps / volume + 10.0 * kMachineEps) * g_norm;
        if (near(std::abs(g), band.margin, tol)) out.uncertain = true;
        out.min_distance = std::min(out.min_distance, g);
      }
    }
  }
  return out;
}

/// Exact rank of B: certified from the singular values when possible.
int exact_rank(const EffectivenessMatrix& B, bool& used_exact) {
  const int S = static_cast<int>(B.cols());
  if (S == 0) return 0;
  const int full = std::min(4, S);
  const Eigen::JacobiSVD<EffectivenessMatrix> svd(B);
  const auto& sv = svd.singularValues();  // descending, min(4, S) values
  int certain = 0;
  for (int i = 0; i < full; ++i) certain += sv(i) > kRankTolerance * sv(0) ? 1 : 0;
  if (certain == full && sv(0) > 0.0) return full;
  used_exact = true;
  return exact::rank4(colmajor(B), S);
}

/// Rank of a set that is flat within the band (< 4): the largest r such that
/// some r columns have normalised r-volume > rho (exact rank for rho = 0).
int flat_rank(const EffectivenessMatrix& B, double rho, bool& used_exact) {
  if (rho == 0.0) return exact_rank(B, used_exact);
  const int S = static_cast<int>(B.cols());
  EffectivenessMatrix U(4, S);
  int nonzero = 0;
  for (int k = 0; k < S; ++k) {
    const double norm = B.col(k).norm();
    if (norm > 0.0) U.col(nonzero++) = B.col(k) / norm;
  }
  int rank = nonzero > 0 ? 1 : 0;
  for (int i = 0; i < nonzero; ++i) {
    for (int j = i + 1; j < nonzero; ++j) {
      const double c = U.col(i).dot(U.col(j));
      if (std::sqrt(std::max(0.0, 1.0 - c * c)) > rho) rank = std::max(rank, 2);
      for (int k = j + 1; k < nonzero; ++k) {
        if (cross4(U.col(i), U.col(j), U.col(k)).norm() > rho) return 3;
      }
    }
  }
  return rank;
}

/// Distance from G to {B u : 0 <= u <= u_max} by bounded least squares.
double distance_to_zonotope(const EffectivenessMatrix& B, const Eigen::VectorXd& u_max, const Eigen::Vector4d& G) {
  const int S = static_cast<int>(B.cols());
  if (S == 0) return G.norm();
  Eigen::VectorXd u(S);
  allocation::bounded_least_squares(B, G, Eigen::VectorXd::Zero(S), u_max, u);
  return (B * u - G).norm();
}

/// The value reported with an exact side: its sign made to agree with it.
double consistent_acai(double value, exact::Side side, double margin) {
  const double above = std::nextafter(margin, kInf);
  switch (side) {
    case exact::Side::Interior: return std::max(value, above);
    case exact::Side::Boundary: return 0.0;
    case exact::Side::Exterior: return std::min(value, -above);
  }
  return value;
}

void check_data(const EffectivenessMatrix& B, const Eigen::Vector4d& G, const char* where) {
  const auto in_domain = [](double v) { return std::isfinite(v) && std::abs(v) <= exact::kMaxMagnitude; };
  if (!B.unaryExpr(in_domain).all()) {
    throw std::invalid_argument(std::string(where) +
                                ": B has entries that are not finite numbers of magnitude <= 2^100");
  }
  if (!G.unaryExpr(in_domain).all()) {
    throw std::invalid_argument(std::string(where) +
                                ": G has entries that are not finite numbers of magnitude <= 2^100");
  }
}

void check_band(const VerdictBand& band, const char* where) {
  if (!(std::isfinite(band.margin) && band.margin >= 0.0 && band.margin <= exact::kMaxMagnitude && band.volume >= 0.0 &&
        band.volume < 1.0)) {
    throw std::invalid_argument(std::string(where) + ": the band needs 0 <= margin <= 2^100 and 0 <= volume < 1");
  }
}

/// The flat case of a rated assessment: ACAI = -dist(G, Omega).
void assess_flat_rated(const EffectivenessMatrix& B, const Eigen::VectorXd& u_max, const Eigen::Vector4d& G,
                       const VerdictBand& band, Assessment& a) {
  a.rank = flat_rank(B, band.volume, a.exact);
  const double dist = distance_to_zonotope(B, u_max, G);
  exact::Side side = dist <= band.margin ? exact::Side::Boundary : exact::Side::Exterior;
  if (band.volume == 0.0) {  // a zero band: whether G lies in the flat set is decided exactly
    a.exact = true;
    side =
        exact::zonotope_side(colmajor(B), std::span<const double>(u_max.data(), static_cast<std::size_t>(u_max.size())),
                             std::span<const double, 4>(G.data(), 4))
            .side;
  }
  a.boundary = side == exact::Side::Boundary;
  a.acai = consistent_acai(-dist, side, band.margin);
}

Assessment assess_rated(const EffectivenessMatrix& B, const Eigen::VectorXd& u_max, const Eigen::Vector4d& G,
                        const VerdictBand& band) {
  Assessment a;
  const int S = static_cast<int>(B.cols());
  if (S < 4) {
    assess_flat_rated(B, u_max, G, band, a);
    return a;
  }
  const Eigen::Vector4d delta = G - 0.5 * (B * u_max);
  double scale = G.norm();
  for (int k = 0; k < S; ++k) scale += B.col(k).norm() * u_max(k);
  // Triples whose volume is within rounding of rho: exact decides; their margin counts meanwhile.
  const auto count_uncertain = [](int, int, int, double) { return true; };
  const ZonotopeScan scan = scan_zonotope(B, u_max, delta, scale, band, count_uncertain);
  bool full_rank = scan.full_rank;
  exact::Side side;
  if (scan.uncertain) {
    a.exact = true;
    const exact::Verdict v =
        exact::zonotope_side(colmajor(B), std::span<const double>(u_max.data(), static_cast<std::size_t>(S)),
                             std::span<const double, 4>(G.data(), 4), exact_band(band));
    full_rank = v.full_rank;
    side = v.side;
  } else {
    side = scan.min_margin > band.margin    ? exact::Side::Interior
           : scan.min_margin < -band.margin ? exact::Side::Exterior
                                            : exact::Side::Boundary;
  }
  if (!full_rank) {
    assess_flat_rated(B, u_max, G, band, a);
    return a;
  }
  a.rank = 4;
  a.controllable = side == exact::Side::Interior;
  a.boundary = side == exact::Side::Boundary;
  a.acai = consistent_acai(scan.min_margin, side, band.margin);
  return a;
}

/// Upper limits standing in for "unbounded" when measuring the distance of G
/// to a flat cone: rotor k may give |G| / (rho |b_k|), the hover force divided
/// by the volume band (rho at least 1e-12, so that the limits stay finite and
/// the least-squares tolerances meaningful).
Eigen::VectorXd cone_caps(const EffectivenessMatrix& B, const Eigen::Vector4d& G, double rho) {
  Eigen::VectorXd caps(B.cols());
  const double g = G.norm() > 0.0 ? G.norm() : 1.0;
  for (int k = 0; k < B.cols(); ++k) {
    const double norm = B.col(k).norm();
    caps(k) = norm > 0.0 ? g / (std::max(rho, 1e-12) * norm) : 1.0;
  }
  return caps;
}

Assessment assess_unbounded(const EffectivenessMatrix& B, const Eigen::Vector4d& G, const VerdictBand& band) {
  Assessment a;
  const int S = static_cast<int>(B.cols());
  const ConeScan scan = S >= 4 ? scan_cone(B, G, band) : ConeScan{};
  bool full_rank = scan.full_rank;
  exact::Side side = scan.min_distance > band.margin    ? exact::Side::Interior
                     : scan.min_distance < -band.margin ? exact::Side::Exterior
                                                        : exact::Side::Boundary;
  if (scan.uncertain || (!full_rank && band.volume == 0.0)) {
    a.exact = true;
    const exact::Verdict v =
        exact::cone_side(colmajor(B), S, std::span<const double, 4>(G.data(), 4), exact_band(band));
    full_rank = v.full_rank;
    side = v.side;
  }
  if (!full_rank) {
    a.rank = flat_rank(B, band.volume, a.exact);
    if (band.volume > 0.0) {
      const double dist = distance_to_zonotope(B, cone_caps(B, G, band.volume), G);
      side = dist <= band.margin ? exact::Side::Boundary : exact::Side::Exterior;
    }
    a.boundary = side == exact::Side::Boundary;
    return a;
  }
  a.rank = 4;
  a.controllable = side == exact::Side::Interior;
  a.boundary = side == exact::Side::Boundary;
  return a;
}

}  // namespace

double acai(const EffectivenessMatrix& B, const Eigen::VectorXd& u_min, const Eigen::VectorXd& u_max,
            const Eigen::Vector4d& G) {
  check_data(B, G, "hamr::controllability::acai");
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
  if (exact_rank(Ba, used_exact) < 4) return 0.0;
  // No band: a triple of nearly dependent columns is a facet iff it has rank 3 exactly.
  const auto rank_three = [&](int i, int j, int k, double) {
    EffectivenessMatrix T(4, 3);
    T << Ba.col(i), Ba.col(j), Ba.col(k);
    return exact::rank4(colmajor(T), 3) == 3;
  };
  return scan_zonotope(Ba, w, delta, 1.0, VerdictBand::exact(), rank_three).min_margin;
}

Assessment assess(const EffectivenessMatrix& B, const Eigen::VectorXd& u_max, const Eigen::Vector4d& G,
                  ThrustLimit limit, const VerdictBand& band) {
  check_data(B, G, "hamr::controllability::assess");
  check_band(band, "hamr::controllability::assess");
  if (limit == ThrustLimit::Unbounded) return assess_unbounded(B, G, band);
  if (u_max.size() != B.cols()) {
    throw std::invalid_argument("hamr::controllability::assess: B has " + std::to_string(B.cols()) +
                                " columns but u_max has " + std::to_string(u_max.size()) + " entries");
  }
  if (u_max.size() > 0 && !(u_max.allFinite() && u_max.minCoeff() > 0.0 && u_max.maxCoeff() <= exact::kMaxMagnitude)) {
    throw std::invalid_argument("hamr::controllability::assess: u_max must be positive, finite and <= 2^100");
  }
  return assess_rated(B, u_max, G, band);
}

Assessment assess(const Airframe& airframe, RotorSet healthy, ThrustLimit limit, const VerdictBand& band) {
  const int n = airframe.rotor_count();
  if (airframe.B_str.cols() != n) {
    throw std::invalid_argument("hamr::controllability::assess: airframe '" + airframe.name +
                                "' is not finalized (B_str has " + std::to_string(airframe.B_str.cols()) +
                                " columns for " + std::to_string(n) + " rotors)");
  }
  if (n > kMaxRotors || !is_subset(healthy, all_rotors(n))) {
    throw std::invalid_argument("hamr::controllability::assess: rotor set " + to_string(healthy) +
                                " is not a subset of the " + std::to_string(n) + " rotors of '" + airframe.name + "'");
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
  return assess(B, u, airframe.hover_point(), limit, band);
}

Assessment assess(const Airframe& airframe, RotorSet healthy, ThrustLimit limit) {
  return assess(airframe, healthy, limit, default_band(airframe));
}

}  // namespace hamr::controllability
