#pragma once
/// @file decision_diagram.hpp
/// A reduced ordered binary decision diagram (Bryant 1986) of a monotone
/// Boolean function of the rotors, as a plain immutable node array: what the
/// structure function (paper eq. (39)) is evaluated on in flight. It is built
/// once (diagram_builder.hpp, the only BuDDy translation unit) and then only
/// read: evaluation never touches BuDDy, so any number of threads can walk one
/// diagram at once.
///
/// Layout. nodes[0] is the terminal 0, nodes[1] the terminal 1; every other
/// node k tests rotor var (0-based): f_k = x_var ? f_high : f_low. Variables
/// are ordered by rotor index (a node's children test higher rotors or are
/// terminals) and the children of node k have indices below k, so one pass
/// in increasing index visits every child before its parents (bottom-up) and
/// one in decreasing index every parent before its children (top-down). The
/// root is the last node (a terminal for a constant function). Reduced: no
/// node has low == high, no two nodes are equal, every node is reachable.
///
/// For a monotone (coherent) f, f_low <= f_high at every node, and
///  - the minimal solutions (minimal path sets when f = Phi) follow from the
///    recursion  Min(k) = Min(low) + { {var} u s : s in Min(high), f_low(s) = 0 }
///    (Rauzy 1993, "New algorithms for fault trees analysis"), on memoised nodes;
///  - the dual f^d(x) = not f(not x) has the same nodes with low and high
///    exchanged and the terminals exchanged, and its minimal solutions are the
///    minimal transversals of f's minimal solutions (the minimal cut sets).

#include <cstddef>
#include <cstdint>
#include <vector>

#include "hamr/core/rotor_set.hpp"

namespace hamr::bdd {

/// One decision node: rotor `var`, children by index into the node array.
struct Node {
  std::int32_t var = 0;    ///< rotor index tested; the terminals hold the variable count
  std::uint32_t low = 0;   ///< the child for x_var = 0
  std::uint32_t high = 0;  ///< the child for x_var = 1
};

/// Index of the terminal 0 and of the terminal 1.
inline constexpr std::uint32_t kFalse = 0;
inline constexpr std::uint32_t kTrue = 1;

/// The diagram of a monotone function of `variables` rotors (see the file comment).
class DecisionDiagram {
 public:
  /// The constant 0 over n variables.
  DecisionDiagram() = default;
  /// From a node array in the layout above (the terminals' entries are
  /// overwritten) and its root; checks it (std::invalid_argument naming the
  /// first violation): children below their parent and testing later
  /// variables, no low == high, variables in [0, n), n in [0, 31], the root
  /// the last node (or a terminal when there are no decision nodes).
  DecisionDiagram(int variables, std::vector<Node> nodes, std::uint32_t root);

  int variables() const { return n_; }
  const std::vector<Node>& nodes() const { return nodes_; }
  /// Decision nodes (the terminals not counted).
  std::size_t decision_nodes() const { return nodes_.size() - 2; }
  std::uint32_t root() const { return root_; }

  /// f(up): 1 when the rotors in `up` satisfy f; one walk from the root, O(n).
  bool operator()(RotorSet up) const { return evaluate_from(root(), up); }
  /// The same from node k (the subfunction of node k).
  bool evaluate_from(std::uint32_t k, RotorSet up) const;

  /// The dual f^d(x) = not f(not x): children and terminals exchanged.
  DecisionDiagram dual() const;

  /// The minimal solutions of a monotone f (lexicographic by the ascending
  /// rotor lists, hamr::sort_lexicographic). Results on a non-monotone
  /// diagram are solutions but not necessarily all minimal ones.
  std::vector<RotorSet> minimal_solutions() const;

 private:
  int n_ = 0;
  std::vector<Node> nodes_{Node{0, kFalse, kFalse}, Node{0, kTrue, kTrue}};
  std::uint32_t root_ = kFalse;
};

}  // namespace hamr::bdd
