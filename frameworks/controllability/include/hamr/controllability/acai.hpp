#pragma once
/// @file acai.hpp
/// Available Control Authority Index (Du, Quan, Yang and Cai, "Controllability
/// analysis for multirotor helicopter rotor degradation and failure", J. Guid.
/// Control Dyn. 38(5), 2015) and the controllability verdicts made with it.
///
/// ACAI. For the attainable set Omega = B [u_min, u_max]^S and the hover
/// point G: for each 3-column subset j of B with rank 3, xi_j is the unit
/// normal of those columns, d_j = 1/2 sum_k |xi_j^T b_k| (u_max,k - u_min,k),
/// f_c the centre B (u_min + u_max)/2, and
///   ACAI = min_j ( d_j - |xi_j^T (G - f_c)| ).
/// ACAI > 0 iff G is interior (then it is the Euclidean distance to the
/// boundary); ACAI <= 0 otherwise (outside, the magnitude is the largest
/// facet violation, at most the distance to Omega). The facet normals are the
/// generalised cross products (cofactor vectors) of the column triples.
///
/// Verdict rule (docs/verdict_rule.md), with the band (epsilon, rho) of the
/// airframe (verdict_band.hpp):
///  - columns whose normalised volume is <= rho are dependent: a triple of
///    normalised 3-volume <= rho gives no facet, and the set has rank 4 iff
///    some four of its columns have normalised 4-volume > rho;
///  - rated: controllable iff rank 4 and ACAI > epsilon. |ACAI| <= epsilon is
///    the boundary: not controllable, ACAI reported as exactly 0, flagged;
///  - rank-deficient sets (Du et al.'s convention: a flat set has no
///    interior, so G is on its boundary when G lies in it and outside it
///    otherwise): ACAI = -dist(G, Omega) (bounded least squares), 0 and
///    flagged as the boundary when dist <= epsilon;
///  - unbounded (u in [0, inf), the cone {B u : u >= 0}): controllable iff
///    rank 4 and the distance xi.G of G from every facet hyperplane of the
///    cone (the triples whose hyperplane has every other column on one side,
///    beyond the band for at least one; xi the unit normal towards them)
///    exceeds epsilon, i.e. G is farther than epsilon inside the cone;
///    boundary when none is below -epsilon (a flat cone: G within epsilon of
///    it). The ACAI of an unbounded assessment is 0.
/// Floating point decides every comparison whose gap exceeds a rigorous bound
/// on its rounding error (derivation in acai.cpp); the rare others, and every
/// one under a zero band (exact inputs), are decided by hamr::exact (rational
/// arithmetic, a separate translation unit). The last digit of the data never
/// decides: within the band the verdict is the boundary whatever the digits.

#include <Eigen/Core>

#include "hamr/airframe/airframe.hpp"
#include "hamr/controllability/verdict_band.hpp"
#include "hamr/core/rotor_set.hpp"

namespace hamr::controllability {

/// Floating-point ACAI of B (4 x S) with bounds [u_min, u_max] at G, without
/// any band (Du et al.'s formula on the given numbers). Columns with u_min =
/// u_max only shift the set. Returns 0 when the other columns have rank < 4
/// (decided exactly). Throws std::invalid_argument on size mismatch,
/// non-finite data or u_min > u_max.
double acai(const EffectivenessMatrix& B, const Eigen::VectorXd& u_min, const Eigen::VectorXd& u_max,
            const Eigen::Vector4d& G);

/// Verdict on one set of healthy rotors.
struct Assessment {
  /// Rated: the ACAI under the rule, > epsilon iff controllable, exactly 0 on
  /// the boundary, < -epsilon outside (-dist(G, Omega) for rank < 4).
  /// Unbounded: 0.
  double acai = 0.0;
  int rank = 0;               ///< rank of the selected columns of B_str within the band
  bool controllable = false;  ///< rank 4 and G inside beyond the band
  bool boundary = false;      ///< the verdict is a boundary decision: G within the band of the boundary
  bool exact = false;         ///< true when exact arithmetic decided a comparison
};

/// Thrust range of the healthy rotors.
enum class ThrustLimit {
  Rated,      ///< u in [0, u_max] (the rated limit of each rotor)
  Unbounded,  ///< u in [0, inf)
};

/// Controllability of the rotors in `healthy` (others removed), hover point
/// airframe.hover_point(), under the given band. Requires a finalized
/// airframe and healthy a subset of its rotors (std::invalid_argument
/// otherwise).
Assessment assess(const Airframe& airframe, RotorSet healthy, ThrustLimit limit, const VerdictBand& band);

/// The same under the airframe's default band (default_band(airframe)).
Assessment assess(const Airframe& airframe, RotorSet healthy, ThrustLimit limit);

/// The same for a bare matrix B (4 x S), bounds [0, u_max] (positive; ignored
/// when Unbounded) and hover point G. The band is the caller's (the
/// airframe's for a fault prediction, VerdictBand::exact() for exact data).
/// Every number must be finite with magnitude <= 2^100 (std::invalid_argument).
Assessment assess(const EffectivenessMatrix& B, const Eigen::VectorXd& u_max, const Eigen::Vector4d& G,
                  ThrustLimit limit, const VerdictBand& band);

}  // namespace hamr::controllability
