#pragma once
/// @file structure_function.hpp
/// System reliability from minimal path sets (paper Section 5.1).
///
///   Phi = 1 - prod_j (1 - prod_{i in zeta_j} X_i)                       (39)
///
/// Phi is held as its reduced ordered binary decision diagram (hamr::bdd,
/// built once with BuDDy from the minimal path sets, then a plain node array
/// that any number of threads read). With independent components, Shannon's
/// expansion Phi = X_v Phi_high + (1 - X_v) Phi_low at every node gives
///
///   R_S = P(root),  P(k) = (1 - R_v) P(low) + R_v P(high),  P(0) = 0, P(1) = 1,
///
/// one bottom-up pass (the expectation of (39), i.e. the value of (40)), and
/// the Birnbaum importance (41) of every rotor in one more, top-down pass:
/// with T(k) the probability that the walk from the root reaches node k
/// (T(root) = 1, each node passing T (1 - R_v) to low and T R_v to high),
///
///   I_B,i = dR_S/dR_i = sum_{nodes k testing i} T(k) (P(high) - P(low)),
///
/// since every path of the diagram tests rotor i at most once and R_S is
/// affine in R_i. Both passes are O(nodes) and exact in the sense of (40) for
/// R in {0, 1}.
///
/// The multilinear polynomial (40), R_S = sum_T c_T prod_{i in T} R_i, is
/// kept for printing (the report, the generated header) when the path sets
/// involve at most kMaxPolynomialRotors rotors: Moebius inversion of the
/// truth table of Phi over the 2^m subsets of those m rotors
/// (c_T = sum_{S subset T} (-1)^{|T|-|S|} Phi(S)), exact in integers. A
/// polynomial of at most kMaxEvaluatedTerms terms (every shipped airframe's:
/// 1 to 558) is also what reliability() and birnbaum() evaluate, term by term
/// and by the closed form I_B,i = sum_{T containing i} c_T prod_{j in T, j != i} R_j,
/// so that their results stay those of the polynomial to the last bit; the
/// two evaluations agree to 1e-12 (tests/reliability/decision_diagram_test.cpp).

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "hamr/bdd/decision_diagram.hpp"
#include "hamr/core/rotor_set.hpp"

namespace hamr::reliability {

/// One monomial c_T prod_{i in T} R_i of the structure polynomial.
struct Term {
  RotorSet rotors = 0;
  std::int64_t coefficient = 0;
};

/// The largest rotor count from_path_sets accepts (one bit per rotor; the
/// size that binds is the diagram's, at most hamr::bdd::kMaxBuildNodes).
inline constexpr int kMaxStructureRotors = kMaxRotors;

/// The polynomial (40) is expanded when its path sets involve at most this
/// many rotors (a truth table of 2^16 entries; at most 65 536 terms).
inline constexpr int kMaxPolynomialRotors = 16;

/// A polynomial of at most this many terms is evaluated instead of the diagram.
inline constexpr std::size_t kMaxEvaluatedTerms = 1024;

/// The structure function Phi of a coherent system given by its path sets,
/// with its decision diagram, minimal cut sets, Birnbaum importance (41) and,
/// where small enough, its polynomial (40).
class StructureFunction {
 public:
  /// From minimal (or any) path sets over n rotors, 1 <= n <= 31: keeps the
  /// minimal ones, builds the decision diagram of (39) (variable order =
  /// rotor index), the minimal cut sets as the minimal solutions of its dual,
  /// and, when the m relevant rotors are at most kMaxPolynomialRotors, the
  /// integer coefficients c_T of (40) (O(m 2^m)). Throws std::invalid_argument
  /// for n outside [1, 31], an empty path list, an empty path set or a path
  /// set holding a rotor outside 0..n-1; std::length_error when the diagram
  /// needs more than hamr::bdd::kMaxBuildNodes nodes.
  static StructureFunction from_path_sets(int n, std::vector<RotorSet> path_sets);

  int rotor_count() const { return n_; }
  /// Minimal path sets, lexicographic.
  const std::vector<RotorSet>& min_path_sets() const { return paths_; }
  /// Minimal cut sets (minimal transversals of the path sets), lexicographic.
  const std::vector<RotorSet>& min_cut_sets() const { return cuts_; }
  /// Whether the polynomial (40) was expanded (at most kMaxPolynomialRotors relevant rotors).
  bool has_polynomial() const { return has_polynomial_; }
  /// Non-zero terms of the polynomial, by increasing order then lexicographic;
  /// empty when !has_polynomial().
  const std::vector<Term>& terms() const { return terms_; }
  /// The decision diagram of Phi.
  const bdd::DecisionDiagram& diagram() const { return diagram_; }

  /// Phi(up): 1 when the rotors in `up` contain a path set (one walk of the diagram).
  bool operator()(RotorSet up) const { return diagram_(up); }

  /// Whether reliability() and birnbaum() evaluate the polynomial (at most
  /// kMaxEvaluatedTerms terms) rather than the diagram.
  bool evaluates_polynomial() const { return !coefficients_.empty(); }

  /// R_S for component reliabilities R (size n, each in [0, 1]): the
  /// polynomial term by term (O(sum_T |T|)) or the bottom-up pass over the
  /// diagram (O(nodes)). Allocation-free, except for a diagram of more than
  /// kStackNodes nodes on the first call on a thread (a per-thread buffer).
  /// Throws std::invalid_argument for a wrong size or a value outside [0, 1].
  double reliability(std::span<const double> R) const;

  /// Birnbaum importance (41) of every rotor into I_B (size n): the closed
  /// form over the polynomial (prefix and suffix products per term, exact for
  /// R_j = 0) or the bottom-up and the top-down pass over the diagram.
  /// Rotors in no path set get 0. Allocation and preconditions as reliability().
  void birnbaum(std::span<const double> R, std::span<double> I_B) const;

  /// reliability() and birnbaum() by the diagram whatever the polynomial's size.
  double diagram_reliability(std::span<const double> R) const;
  void diagram_birnbaum(std::span<const double> R, std::span<double> I_B) const;

  /// Diagrams up to this many nodes (terminals included) are evaluated in
  /// stack buffers.
  static constexpr std::size_t kStackNodes = 1024;

 private:
  int n_ = 0;
  std::vector<RotorSet> paths_, cuts_;
  bool has_polynomial_ = false;
  std::vector<Term> terms_;
  std::vector<double> coefficients_;  ///< c_T of terms_ as doubles when the polynomial is evaluated
  bdd::DecisionDiagram diagram_;
};

}  // namespace hamr::reliability
