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

/// The largest rotor count from_path_sets accepts (the truth table has 2^n entries).
inline constexpr int kMaxStructureRotors = 24;

/// The structure function Phi of a coherent system given by its path sets,
/// with its polynomial (40), minimal cut sets and Birnbaum importance (41).
class StructureFunction {
 public:
  /// From minimal (or any) path sets over n rotors, 1 <= n <= 24: keeps the
  /// minimal ones, builds the truth table of Phi over the 2^m subsets of the m
  /// relevant rotors, and Moebius-inverts it into the integer coefficients c_T
  /// (O(m 2^m) time, 2^m integers of memory). Throws std::invalid_argument for
  /// n outside [1, 24], an empty path list, an empty path set or a path set
  /// holding a rotor outside 0..n-1.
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

  /// R_S for component reliabilities R (size n, each in [0, 1]), eq. (40):
  /// the polynomial evaluated, O(sum_T |T|). Allocation-free. Throws
  /// std::invalid_argument for a wrong size or a value outside [0, 1].
  double reliability(std::span<const double> R) const;

  /// Birnbaum importance (41) of every rotor into I_B (size n), by the closed
  /// form I_B,i = sum_{T containing i} c_T prod_{j in T, j != i} R_j (prefix and
  /// suffix products per term, O(sum_T |T|), exact for R_j = 0). Rotors in no
  /// path set get 0. Allocation-free. Same preconditions as reliability().
  void birnbaum(std::span<const double> R, std::span<double> I_B) const;

 private:
  int n_ = 0;
  std::vector<RotorSet> paths_, cuts_;
  std::vector<Term> terms_;
  std::vector<double> coefficients_;  ///< c_T of terms_ as doubles (hot path)
};

}  // namespace hamr::reliability
