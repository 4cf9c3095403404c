#pragma once
/// @file symmetry.hpp
/// The symmetry group of an airframe's controllability: the rotor
/// permutations sigma for which an orthogonal 3 x 3 Q maps every torque
/// column of B_str onto that of the image rotor, Q tau_k = tau_sigma(k), while
/// the thrust row and u_max agree on k and sigma(k) (all within the data
/// precision of the verdict band). Then M = diag(1, Q) is an isometry of the
/// virtual-control space [T, tau_x, tau_y, tau_z] that fixes the hover point
/// G = [m g, 0, 0, 0] and maps the attainable set of S, rated or unbounded,
/// onto that of sigma(S): the ACAI, the ranks and the normalised volumes of
/// S and sigma(S) agree, and so does every verdict (docs/verdict_rule.md; the
/// property is tested in tests/properties/verdict_symmetry_property_test.cpp).
/// Rotations of the frame about its thrust axis and mirror planes through it
/// (which exchange the spins) are such symmetries: a ring of n alternating
/// rotors has 2n, its dihedral group (rotations by two arms, reflections).
///
/// Finding it. Two reference rotors a, b with independent torque columns fix
/// Q up to the sign of its action on tau_a x tau_b: for every pair of images
/// (a', b') with the same thrust, u_max, |tau|, and tau_a.tau_b, Q is the
/// orthogonal map of (tau_a, tau_b, tau_a x tau_b) onto
/// (tau_a', tau_b', +-tau_a' x tau_b') (orthonormalised), and sigma(k) is the
/// rotor whose column Q tau_k matches within the tolerance (each rotor at most
/// once). Every symmetry arises this way; the permutations found are closed
/// under composition (a group, so the least image of a set is an invariant of
/// its orbit). Tolerance: a column is known to 3 delta |b_k| (verdict_band.hpp),
/// so two columns equal up to the data differ by at most 6 delta |b_k|;
/// delta = band.volume / kVolumePerPrecision. A zero band (exact verdicts) or
/// torque columns that span less than a plane give the trivial group.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "hamr/airframe/airframe.hpp"
#include "hamr/controllability/verdict_band.hpp"
#include "hamr/core/rotor_set.hpp"

namespace hamr::controllability {

/// The largest group kept; beyond it (airframes with many identical rotors at
/// one place) only the identity is used, which is always correct.
inline constexpr std::size_t kMaxSymmetryGroup = 4096;

class RotorSymmetry {
 public:
  /// The trivial group of no rotors (a default-constructed CompiledAirframe's).
  RotorSymmetry() : RotorSymmetry(0) {}
  /// The trivial group of n rotors.
  explicit RotorSymmetry(int n);
  /// The symmetry group of a finalized airframe under the band (file comment).
  static RotorSymmetry of(const Airframe& airframe, const VerdictBand& band);

  int rotor_count() const { return n_; }
  /// Number of permutations (1 for the trivial group).
  std::size_t order() const { return perms_.size(); }
  /// Image tables perm[k] = sigma(k); the identity first.
  const std::vector<std::vector<int>>& permutations() const { return perms_; }

  /// sigma_g(s).
  RotorSet image(std::size_t g, RotorSet s) const;
  /// The least image of s over the group (as an unsigned integer): the same
  /// for every set of one orbit.
  RotorSet canonical(RotorSet s) const;
  /// The distinct images of s (its orbit), ascending.
  std::vector<RotorSet> orbit(RotorSet s) const;

 private:
  void add_tables(const std::vector<int>& perm);

  int n_ = 0;
  std::vector<std::vector<int>> perms_;
  /// Per permutation, 4 tables of 256: the image of each byte of a set.
  std::vector<RotorSet> byte_images_;
};

}  // namespace hamr::controllability
