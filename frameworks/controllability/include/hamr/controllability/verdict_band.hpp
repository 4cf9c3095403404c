#pragma once
/// @file verdict_band.hpp
/// The band of the verdict rule (docs/verdict_rule.md): the tolerances below
/// which a control margin or a volume of rotor columns is not a property of
/// the airframe but of the rounding of its file.
///
/// Precision of airframe data. Every number of an airframe file is taken to
/// carry a relative error of at most delta = 5e-6: half a unit in the sixth
/// significant digit of a number whose first digit is 1 (the precision of
/// C's %g, of most hand-written data, and far coarser than Python repr or the
/// 8-ulp perturbations of the tests). Angles (rpy) below 10 rad then carry an
/// absolute error <= delta. Through the loader (positions composed through
/// rotated frames, axes from two angles, the CoM from link masses and origins)
/// a rotor's B_str column b_k moves by at most 3 delta |b_k| (1 delta from its
/// position, 1 from the axis, 1 from the CoM), u_max = k_b w_max^2 by 3 delta
/// u_max, and the hover point G = [m g, 0, 0, 0] by delta |G|.
///
/// ACAI margin. The attainable set sum_k [0, u_max,k] b_k then moves by at
/// most sum_k |d(u_max,k b_k)| <= 6 delta sum_k |b_k| u_max,k in the Hausdorff
/// distance, and a distance to its boundary (the ACAI) changes by at most that
/// plus |dG|. Hence
///     epsilon = 6 delta F,   F = m g + sum_k |b_k| u_max,k   (over all rotors),
/// a property of the airframe (3e-5 F): an ACAI within [-epsilon, epsilon] can
/// be produced by rounding alone; beyond it, no file of that precision
/// changes its sign. Without an upper thrust limit the same epsilon bounds
/// the distance of G from the boundary of the cone {B u : u >= 0}: a point
/// sum_k c_k b_k of that boundary moves by at most 3 delta sum_k c_k |b_k|,
/// below epsilon for the points near G that need no more than the rated
/// thrusts.
///
/// Volume band. A normalised column b_k / |b_k| moves by at most 6 delta, so a
/// determinant of four normalised columns (their 4-volume, at most 1) moves by
/// at most 24 delta and a 3-volume by at most 18 delta:
///     rho = 24 delta = 1.2e-4.
/// Columns whose normalised volume is <= rho are dependent (rank within the
/// band); a column whose normalised determinant with a facet triple lies
/// within [-rho, rho] lies on the facet's hyperplane.
///
/// An override of epsilon (hamr compile --margin N) scales both: delta_eff =
/// N / (6 F), rho = 4 N / F. A zero margin gives the exact rule on the doubles
/// as given (CGAL decides every sign).

#include "hamr/airframe/airframe.hpp"

namespace hamr::controllability {

/// delta: relative precision of a number in an airframe file (6 significant digits).
inline constexpr double kDataPrecision = 5e-6;
/// epsilon = kMarginPerPrecision * delta * F.
inline constexpr double kMarginPerPrecision = 6.0;
/// rho = kVolumePerPrecision * delta.
inline constexpr double kVolumePerPrecision = 24.0;

/// The tolerances of the verdict rule.
struct VerdictBand {
  double margin = 0.0;  ///< epsilon [N]: |ACAI| <= epsilon is the boundary
  double volume = 0.0;  ///< rho: normalised volumes / determinants <= rho count as 0

  /// The zero band: the exact rule on the doubles as given.
  static constexpr VerdictBand exact() { return {}; }
};

/// Force scale F = m g + sum_k |b_k| u_max,k [N] of a finalized airframe
/// (std::invalid_argument otherwise).
double force_scale(const Airframe& airframe);

/// The default band: epsilon = 6 delta F, rho = 24 delta.
VerdictBand default_band(const Airframe& airframe);

/// The band for a given epsilon (>= 0, < F / 4: std::invalid_argument
/// otherwise): rho = 4 epsilon / F, the same precision for the rank test.
VerdictBand band_with_margin(const Airframe& airframe, double margin);

}  // namespace hamr::controllability
