#pragma once
/// @file structure_function.hpp
/// System reliability from minimal path sets (paper Section 5.1).
///
///   Phi = 1 - prod_j (1 - prod_{i in zeta_j} X_i)                       (39)
///
/// expanded into its multilinear polynomial (powers X_i^k = X_i), e.g. (40):
///
///   R_S(R) = sum_T c_T prod_{i in T} R_i,
///
/// computed by Moebius inversion of the truth table of Phi over the rotor
/// subsets (c_T = sum_{S subset T} (-1)^{|T|-|S|} Phi(S)), exact in integers.
/// Birnbaum importance (41): I_B,i = dR_S/dR_i = R_S(1_i) - R_S(0_i)
///   = sum_{T containing i} c_T prod_{j in T, j != i} R_j  (closed form).

#include <cstdint>
#include <span>
#include <vector>

#include "hamr/core/rotor_set.hpp"

namespace hamr::reliability {

/// One monomial c_T prod_{i in T} R_i of the structure polynomial.
struct Term {
  RotorSet rotors = 0;
  std::int64_t coefficient = 0;
};

class StructureFunction {
 public:
  /// From minimal (or any) path sets over n rotors; n <= 24. Throws
  /// std::invalid_argument for an empty path list or a path outside n.
  static StructureFunction from_path_sets(int n, std::vector<RotorSet> path_sets);

  int rotor_count() const { return n_; }
  /// Minimal path sets, lexicographic.
  const std::vector<RotorSet>& min_path_sets() const { return paths_; }
  /// Minimal cut sets (minimal transversals of the path sets), lexicographic.
  const std::vector<RotorSet>& min_cut_sets() const { return cuts_; }
  /// Non-zero terms of the polynomial, by increasing order then lexicographic.
  const std::vector<Term>& terms() const { return terms_; }

  /// Phi(up): 1 when the rotors in `up` contain a path set.
  bool operator()(RotorSet up) const;

  /// R_S for component reliabilities R (size n), eq. (40). Allocation-free.
  double reliability(std::span<const double> R) const;

  /// Birnbaum importance (41) of every rotor into I_B (size n). Allocation-free.
  void birnbaum(std::span<const double> R, std::span<double> I_B) const;

 private:
  int n_ = 0;
  std::vector<RotorSet> paths_, cuts_;
  std::vector<Term> terms_;
};

}  // namespace hamr::reliability
