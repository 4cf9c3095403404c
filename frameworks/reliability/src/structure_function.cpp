#include "hamr/reliability/structure_function.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cstddef>
#include <stdexcept>
#include <string>

#include "hamr/bdd/diagram_builder.hpp"

namespace hamr::reliability {
namespace {

// Rotor index of every bit of `relevant`, ascending: compact index k <-> rotor map[k].
int compact_map(RotorSet relevant, std::array<int, kMaxRotors + 1>& map) {
  int m = 0;
  for (RotorSet s = relevant; s != 0; s &= s - 1u) map[static_cast<std::size_t>(m++)] = std::countr_zero(s);
  return m;
}

RotorSet to_compact(RotorSet s, const std::array<int, kMaxRotors + 1>& map, int m) {
  RotorSet out = 0;
  for (int k = 0; k < m; ++k) {
    if (contains(s, map[static_cast<std::size_t>(k)])) out |= RotorSet{1} << k;
  }
  return out;
}

RotorSet from_compact(RotorSet c, const std::array<int, kMaxRotors + 1>& map) {
  RotorSet out = 0;
  for (; c != 0; c &= c - 1u) out |= RotorSet{1} << map[static_cast<std::size_t>(std::countr_zero(c))];
  return out;
}

void check_probabilities(std::span<const double> R, int n, const char* what) {
  if (R.size() != static_cast<std::size_t>(n)) {
    throw std::invalid_argument(std::string(what) + ": R has size " + std::to_string(R.size()) +
                                ", expected the rotor count " + std::to_string(n));
  }
  for (double r : R) {
    if (!(r >= 0.0 && r <= 1.0)) {
      throw std::invalid_argument(std::string(what) + ": component reliability outside [0, 1]");
    }
  }
}

void check_importance_arguments(std::span<const double> R, std::span<const double> I_B, int n, const char* what) {
  check_probabilities(R, n, what);
  if (I_B.size() != static_cast<std::size_t>(n)) {
    throw std::invalid_argument(std::string(what) + ": I_B has size " + std::to_string(I_B.size()) + ", expected " +
                                std::to_string(n));
  }
}

/// The polynomial (40) over the relevant rotors of `paths` by Moebius
/// inversion of the truth table of Phi (O(m 2^m), m <= kMaxPolynomialRotors).
std::vector<Term> polynomial_terms(const std::vector<RotorSet>& paths, RotorSet relevant) {
  std::array<int, kMaxRotors + 1> map{};
  const int m = compact_map(relevant, map);
  const std::size_t N = std::size_t{1} << m;
  // Truth table of Phi over all 2^m up-sets: mark the paths, then close
  // upwards (superset zeta transform).
  std::vector<std::int64_t> f(N, 0);
  for (RotorSet p : paths) f[to_compact(p, map, m)] = 1;
  for (int i = 0; i < m; ++i) {
    const std::size_t bit = std::size_t{1} << i;
    for (std::size_t S = 0; S < N; ++S) {
      if ((S & bit) != 0) f[S] |= f[S ^ bit];
    }
  }
  // Moebius inversion: c_T = sum_{S subset T} (-1)^{|T|-|S|} Phi(S).
  for (int i = 0; i < m; ++i) {
    const std::size_t bit = std::size_t{1} << i;
    for (std::size_t S = 0; S < N; ++S) {
      if ((S & bit) != 0) f[S] -= f[S ^ bit];
    }
  }
  std::vector<Term> terms;
  for (std::size_t T = 0; T < N; ++T) {
    if (f[T] != 0) terms.push_back({from_compact(static_cast<RotorSet>(T), map), f[T]});
  }
  std::sort(terms.begin(), terms.end(), [](const Term& a, const Term& b) {
    const int sa = set_size(a.rotors), sb = set_size(b.rotors);
    if (sa != sb) return sa < sb;
    // Same size: lexicographic on the ascending rotor lists. The first rotor
    // where they differ is the lowest bit of a ^ b; the set holding it comes first.
    const RotorSet d = a.rotors ^ b.rotors;
    return d != 0 && (a.rotors & (d & (~d + 1u))) != 0;
  });
  return terms;
}

/// Per-node buffers of a pass: on the stack for small diagrams, else a
/// per-thread buffer that only grows.
class NodeBuffer {
 public:
  NodeBuffer(std::size_t nodes, int which) {
    if (nodes <= StructureFunction::kStackNodes) {
      data_ = stack_.data();
    } else {
      thread_local std::vector<double> heap[2];
      std::vector<double>& h = heap[which];
      if (h.size() < nodes) h.resize(nodes);
      data_ = h.data();
    }
  }
  double& operator[](std::size_t k) { return data_[k]; }

 private:
  std::array<double, StructureFunction::kStackNodes> stack_;
  double* data_ = nullptr;
};

/// The bottom-up pass: P(k) = (1 - R_v) P(low) + R_v P(high) for every node.
void probabilities(const bdd::DecisionDiagram& d, std::span<const double> R, NodeBuffer& P) {
  const std::vector<bdd::Node>& nodes = d.nodes();
  P[bdd::kFalse] = 0.0;
  P[bdd::kTrue] = 1.0;
  for (std::size_t k = 2; k < nodes.size(); ++k) {
    const bdd::Node& v = nodes[k];
    const double r = R[static_cast<std::size_t>(v.var)];
    P[k] = (1.0 - r) * P[v.low] + r * P[v.high];
  }
}

}  // namespace

StructureFunction StructureFunction::from_path_sets(int n, std::vector<RotorSet> path_sets) {
  if (n < 1 || n > kMaxStructureRotors) {
    throw std::invalid_argument("StructureFunction: rotor count " + std::to_string(n) + " outside [1, " +
                                std::to_string(kMaxStructureRotors) + "]");
  }
  if (path_sets.empty()) {
    throw std::invalid_argument("StructureFunction: no path set (the system can never work)");
  }
  const RotorSet all = all_rotors(n);
  for (RotorSet p : path_sets) {
    if (p == 0) throw std::invalid_argument("StructureFunction: empty path set");
    if (!is_subset(p, all)) {
      throw std::invalid_argument("StructureFunction: path set " + to_string(p) + " holds a rotor outside 1.." +
                                  std::to_string(n));
    }
  }

  StructureFunction phi;
  phi.n_ = n;
  phi.paths_ = minimal_sets(std::move(path_sets));
  sort_lexicographic(phi.paths_);
  phi.diagram_ = bdd::diagram_of_path_sets(n, phi.paths_);
  // Minimal cut sets = minimal transversals of the minimal path sets = the
  // minimal solutions of the dual Phi^d(x) = not Phi(not x).
  phi.cuts_ = phi.diagram_.dual().minimal_solutions();

  // A rotor outside every path never changes Phi, so no term contains it.
  RotorSet relevant = 0;
  for (RotorSet p : phi.paths_) relevant |= p;
  if (set_size(relevant) <= kMaxPolynomialRotors) {
    phi.has_polynomial_ = true;
    phi.terms_ = polynomial_terms(phi.paths_, relevant);
    if (phi.terms_.size() <= kMaxEvaluatedTerms) {
      phi.coefficients_.reserve(phi.terms_.size());
      for (const Term& t : phi.terms_) phi.coefficients_.push_back(static_cast<double>(t.coefficient));
    }
  }
  return phi;
}

double StructureFunction::reliability(std::span<const double> R) const {
  check_probabilities(R, n_, "StructureFunction::reliability");
  if (evaluates_polynomial()) {
    double sum = 0.0;
    for (std::size_t k = 0; k < terms_.size(); ++k) {
      double prod = coefficients_[k];
      for (RotorSet s = terms_[k].rotors; s != 0; s &= s - 1u) {
        prod *= R[static_cast<std::size_t>(std::countr_zero(s))];
      }
      sum += prod;
    }
    return sum;
  }
  return diagram_reliability(R);
}

double StructureFunction::diagram_reliability(std::span<const double> R) const {
  check_probabilities(R, n_, "StructureFunction::diagram_reliability");
  NodeBuffer P(diagram_.nodes().size(), 0);
  probabilities(diagram_, R, P);
  return P[diagram_.root()];
}

void StructureFunction::birnbaum(std::span<const double> R, std::span<double> I_B) const {
  check_importance_arguments(R, I_B, n_, "StructureFunction::birnbaum");
  std::fill(I_B.begin(), I_B.end(), 0.0);
  if (evaluates_polynomial()) {
    // Per term T: I_B,i += c_T prod_{j in T, j != i} R_j for every i in T, with
    // prefix and suffix products (no division, so R_j = 0 is fine): O(|T|).
    std::array<int, kMaxRotors + 1> idx{};
    std::array<double, kMaxRotors + 1> prefix{};
    for (std::size_t k = 0; k < terms_.size(); ++k) {
      int len = 0;
      double p = coefficients_[k];
      for (RotorSet s = terms_[k].rotors; s != 0; s &= s - 1u) {
        const int i = std::countr_zero(s);
        idx[static_cast<std::size_t>(len)] = i;
        prefix[static_cast<std::size_t>(len)] = p;  // c_T times the product of the rotors before i
        p *= R[static_cast<std::size_t>(i)];
        ++len;
      }
      double suffix = 1.0;
      for (int q = len - 1; q >= 0; --q) {
        const auto i = static_cast<std::size_t>(idx[static_cast<std::size_t>(q)]);
        I_B[i] += prefix[static_cast<std::size_t>(q)] * suffix;
        suffix *= R[i];
      }
    }
    return;
  }
  diagram_birnbaum(R, I_B);
}

void StructureFunction::diagram_birnbaum(std::span<const double> R, std::span<double> I_B) const {
  check_importance_arguments(R, I_B, n_, "StructureFunction::diagram_birnbaum");
  std::fill(I_B.begin(), I_B.end(), 0.0);
  const std::vector<bdd::Node>& nodes = diagram_.nodes();
  const std::uint32_t root = diagram_.root();
  if (root <= bdd::kTrue) return;
  NodeBuffer P(nodes.size(), 0), T(nodes.size(), 1);
  probabilities(diagram_, R, P);
  // The top-down pass: T(k) = probability of reaching node k from the root;
  // every parent (higher index) is done before its children.
  for (std::size_t k = 0; k < root; ++k) T[k] = 0.0;
  T[root] = 1.0;
  for (std::size_t k = root; k >= 2; --k) {
    const bdd::Node& v = nodes[k];
    const auto i = static_cast<std::size_t>(v.var);
    const double r = R[i], t = T[k];
    I_B[i] += t * (P[v.high] - P[v.low]);
    T[v.low] += t * (1.0 - r);
    T[v.high] += t * r;
  }
}

}  // namespace hamr::reliability
