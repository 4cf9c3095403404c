// The node array of a decision diagram and the walks that need no BuDDy
// (see decision_diagram.hpp).
#include "hamr/bdd/decision_diagram.hpp"

#include <stdexcept>
#include <string>
#include <utility>

namespace hamr::bdd {

DecisionDiagram::DecisionDiagram(int variables, std::vector<Node> nodes, std::uint32_t root)
    : n_(variables), nodes_(std::move(nodes)), root_(root) {
  const auto bad = [](const std::string& what) { throw std::invalid_argument("DecisionDiagram: " + what); };
  if (n_ < 0 || n_ > kMaxRotors) bad("variable count " + std::to_string(n_) + " outside [0, 31]");
  if (nodes_.size() < 2) bad("no terminals");
  if (nodes_.size() > std::size_t{0xFFFFFFFFu}) bad("too many nodes");
  if (root_ >= nodes_.size() || (nodes_.size() > 2 && root_ != nodes_.size() - 1)) {
    bad("the root is not the last node");
  }
  for (std::size_t k = 0; k < 2; ++k)
    nodes_[k] = Node{n_, static_cast<std::uint32_t>(k), static_cast<std::uint32_t>(k)};
  for (std::size_t k = 2; k < nodes_.size(); ++k) {
    const Node& v = nodes_[k];
    if (v.var < 0 || v.var >= n_) bad("node " + std::to_string(k) + " tests variable " + std::to_string(v.var));
    if (v.low >= k || v.high >= k) bad("node " + std::to_string(k) + " has a child at or above it");
    if (v.low == v.high) bad("node " + std::to_string(k) + " has equal children");
    if (nodes_[v.low].var <= v.var || nodes_[v.high].var <= v.var) {
      bad("node " + std::to_string(k) + " has a child testing a variable at or before its own");
    }
  }
}

bool DecisionDiagram::evaluate_from(std::uint32_t k, RotorSet up) const {
  while (k > kTrue) {
    const Node& v = nodes_[k];
    k = contains(up, v.var) ? v.high : v.low;
  }
  return k == kTrue;
}

DecisionDiagram DecisionDiagram::dual() const {
  const auto swap_terminal = [](std::uint32_t k) { return k <= kTrue ? kTrue - k : k; };
  std::vector<Node> out = nodes_;
  for (std::size_t k = 2; k < out.size(); ++k) {
    out[k].low = swap_terminal(nodes_[k].high);
    out[k].high = swap_terminal(nodes_[k].low);
  }
  return DecisionDiagram(n_, std::move(out), swap_terminal(root_));
}

std::vector<RotorSet> DecisionDiagram::minimal_solutions() const {
  // Min(k) for every node, children first (increasing index). The sets of
  // Min(low) lack var; those built from Min(high) hold it: the two families
  // are disjoint and together minimal (decision_diagram.hpp).
  std::vector<std::vector<RotorSet>> min(nodes_.size());
  min[kTrue] = {RotorSet{0}};
  for (std::uint32_t k = 2; k <= root_ && k < nodes_.size(); ++k) {
    const Node& v = nodes_[k];
    std::vector<RotorSet> out = min[v.low];
    for (RotorSet s : min[v.high]) {
      if (!evaluate_from(v.low, s)) out.push_back(s | (RotorSet{1} << v.var));
    }
    min[k] = std::move(out);
  }
  std::vector<RotorSet> result = std::move(min[root_]);
  sort_lexicographic(result);
  return result;
}

}  // namespace hamr::bdd
