#pragma once
/// @file acai.hpp
/// Available Control Authority Index (Du, Quan, Yang and Cai, "Controllability
/// analysis for multirotor helicopter rotor degradation and failure", J. Guid.
/// Control Dyn. 38(5), 2015): the signed distance from the hover point G to the
/// boundary of the attainable set Omega = B [u_min, u_max]^S.
///
///   For each 3-column subset j of B with rank 3, xi_j is the unit normal of
///   those columns, d_j = 1/2 sum_k |xi_j^T b_k| (u_max,k - u_min,k), f_c the
///   centre B (u_min + u_max)/2, and
///   ACAI = min_j ( d_j - |xi_j^T (G - f_c)| ).
///
/// ACAI > 0 iff G is interior (then it is the Euclidean distance to the
/// boundary); ACAI <= 0 otherwise (outside, the magnitude is the largest
/// facet violation). rank(B) < 4 gives ACAI = 0 by definition here.
///
/// The facet normals are the generalised cross products (cofactor vectors) of
/// the column triples; the support function is h(xi) = xi.f_c + d(xi). Without
/// an upper thrust limit the attainable set is the cone {B u : u >= 0}; G is
/// interior iff rank(B) = 4 and xi.G > 0 for every facet normal xi (a triple
/// of rank 3 with every column on its side), no facet meaning the cone is R^4.
///
/// Verdicts are exact (hover points exactly on the boundary are common: a
/// balanced rotor subset at u_max = m g / 4, a PNPNPN hexarotor after a
/// failure). A facet margin is trusted in floating point only when its
/// magnitude exceeds 1e-9 * (|G| + sum_k |b_k| u_max,k), a rigorous bound on
/// its rounding error for triples with |b_i x b_j x b_k| > 1e-4 |b_i||b_j||b_k|
/// (derivation in acai.cpp); nearly dependent triples and undecided margins go
/// to hamr::exact (rational arithmetic, a separate translation unit).

#include <Eigen/Core>

#include "hamr/airframe/airframe.hpp"
#include "hamr/core/rotor_set.hpp"

namespace hamr::controllability {

/// Floating-point ACAI of B (4 x S) with bounds [u_min, u_max] at G. Columns
/// with u_min = u_max only shift the set. Returns 0 when the other columns
/// have rank < 4 (decided exactly). Throws std::invalid_argument on size
/// mismatch, non-finite data or u_min > u_max.
double acai(const EffectivenessMatrix& B, const Eigen::VectorXd& u_min,
            const Eigen::VectorXd& u_max, const Eigen::Vector4d& G);

/// Verdict on one set of healthy rotors.
struct Assessment {
  /// Floating-point ACAI (0 when unbounded or rank < 4), its sign made to
  /// agree with the exact verdict: > 0 iff controllable, exactly 0 when G is
  /// exactly on the boundary.
  double acai = 0.0;
  int rank = 0;               ///< rank of the selected columns of B_str
  bool controllable = false;  ///< rank 4 and G strictly interior (exact where needed)
  bool exact = false;         ///< true when exact arithmetic was used (verdict or rank)
};

/// Thrust range of the healthy rotors.
enum class ThrustLimit {
  Rated,      ///< u in [0, u_max] (the rated limit of each rotor)
  Unbounded,  ///< u in [0, inf)
};

/// Controllability of the rotors in `healthy` (others removed), hover point
/// airframe.hover_point(). The verdict is exact: the floating-point margin
/// decides only when it is larger than its rounding error bound, otherwise
/// hamr::exact decides. Requires a finalized airframe and healthy a subset of
/// its rotors (std::invalid_argument otherwise).
Assessment assess(const Airframe& airframe, RotorSet healthy, ThrustLimit limit);

/// The same for a bare matrix B (4 x S), bounds [0, u_max] (positive; ignored
/// when Unbounded) and hover point G.
Assessment assess(const EffectivenessMatrix& B, const Eigen::VectorXd& u_max,
                  const Eigen::Vector4d& G, ThrustLimit limit);

}  // namespace hamr::controllability
