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

#include <Eigen/Core>

#include "hamr/airframe/airframe.hpp"
#include "hamr/core/rotor_set.hpp"

namespace hamr::controllability {

/// Floating-point ACAI of B (4 x S) with bounds [u_min, u_max] at G.
double acai(const EffectivenessMatrix& B, const Eigen::VectorXd& u_min,
            const Eigen::VectorXd& u_max, const Eigen::Vector4d& G);

/// Verdict on one set of healthy rotors.
struct Assessment {
  double acai = 0.0;          ///< floating-point ACAI (0 when unbounded or rank < 4)
  int rank = 0;               ///< rank of the selected columns of B_str
  bool controllable = false;  ///< rank 4 and G strictly interior (exact where needed)
  bool exact = false;         ///< true when the verdict needed exact arithmetic
};

/// Thrust range of the healthy rotors.
enum class ThrustLimit {
  Rated,      ///< u in [0, u_max] (the rated limit of each rotor)
  Unbounded,  ///< u in [0, inf)
};

/// Controllability of the rotors in `healthy` (others removed), hover point
/// airframe.hover_point(). The verdict is exact: the floating-point margin
/// decides only when it is larger than its rounding error bound, otherwise
/// hamr::exact decides.
Assessment assess(const Airframe& airframe, RotorSet healthy, ThrustLimit limit);

/// The same for a bare matrix B (4 x S), bounds [0, u_max] (ignored when
/// Unbounded) and hover point G.
Assessment assess(const EffectivenessMatrix& B, const Eigen::VectorXd& u_max,
                  const Eigen::Vector4d& G, ThrustLimit limit);

}  // namespace hamr::controllability
