// The decision diagram of a monotone function (hamr::bdd): the node array
// BuDDy's result is exported to, its walks (evaluation, dual, minimal
// solutions), and the structure function's passes over it against the
// polynomial (40) and brute force.

#include "hamr/bdd/decision_diagram.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <stdexcept>
#include <thread>
#include <vector>

#include "hamr/bdd/diagram_builder.hpp"
#include "hamr/reliability/structure_function.hpp"
#include "octorotor_sets.hpp"

namespace hamr::reliability {
namespace {

using bdd::DecisionDiagram;
using bdd::Node;
using test::paths38;
using test::S;

bool contains_a_set(const std::vector<RotorSet>& sets, RotorSet up) {
  return std::any_of(sets.begin(), sets.end(), [up](RotorSet p) { return is_subset(p, up); });
}

std::vector<RotorSet> random_family(std::mt19937& rng, int n, int count) {
  std::uniform_int_distribution<RotorSet> mask(1, all_rotors(n));
  std::vector<RotorSet> out(static_cast<std::size_t>(count));
  for (RotorSet& p : out) {
    do p = mask(rng) & mask(rng);
    while (p == 0);
  }
  return out;
}

/// The polynomial (40) evaluated term by term: sum_T c_T prod_{i in T} R_i.
double polynomial_value(const StructureFunction& phi, const std::vector<double>& R) {
  double sum = 0.0;
  for (const Term& t : phi.terms()) {
    double p = static_cast<double>(t.coefficient);
    for (RotorSet s = t.rotors; s != 0; s &= s - 1u) p *= R[static_cast<std::size_t>(std::countr_zero(s))];
    sum += p;
  }
  return sum;
}

/// dR_S/dR_i of the polynomial: sum over the terms holding i of c_T prod_{j in T, j != i} R_j.
double polynomial_derivative(const StructureFunction& phi, const std::vector<double>& R, int i) {
  double sum = 0.0;
  for (const Term& t : phi.terms()) {
    if (!contains(t.rotors, i)) continue;
    double p = static_cast<double>(t.coefficient);
    for (RotorSet s = t.rotors & ~(RotorSet{1} << i); s != 0; s &= s - 1u) {
      p *= R[static_cast<std::size_t>(std::countr_zero(s))];
    }
    sum += p;
  }
  return sum;
}

// The diagram of (38): reduced (no two equal nodes, no redundant test), the
// function of path containment on all 256 states, and its minimal solutions
// are the path sets (38), those of its dual the cut sets.
TEST(DecisionDiagram, OctorotorPathSets) {
  const auto paths = paths38();
  const DecisionDiagram d = bdd::diagram_of_path_sets(8, paths);
  EXPECT_EQ(d.variables(), 8);
  for (RotorSet up = 0; up <= all_rotors(8); ++up) ASSERT_EQ(d(up), contains_a_set(paths, up)) << to_string(up);
  for (std::size_t a = 2; a < d.nodes().size(); ++a) {
    EXPECT_NE(d.nodes()[a].low, d.nodes()[a].high);
    for (std::size_t b = 2; b < a; ++b) {
      EXPECT_FALSE(d.nodes()[a].var == d.nodes()[b].var && d.nodes()[a].low == d.nodes()[b].low &&
                   d.nodes()[a].high == d.nodes()[b].high);
    }
  }
  auto expected = paths;
  sort_lexicographic(expected);
  EXPECT_EQ(d.minimal_solutions(), expected);
  // Dual: f^d(x) = not f(not x) on every state.
  const DecisionDiagram dual = d.dual();
  for (RotorSet up = 0; up <= all_rotors(8); ++up) ASSERT_EQ(dual(up), !d(all_rotors(8) & ~up));
  // The dual's minimal solutions are the minimal cut sets: brute force over
  // all 255 non-empty sets, among them the four pairs of eq. (47).
  std::vector<RotorSet> cuts;
  for (RotorSet c = 1; c <= all_rotors(8); ++c) {
    if (!contains_a_set(paths, all_rotors(8) & ~c)) cuts.push_back(c);
  }
  cuts = minimal_sets(cuts);
  sort_lexicographic(cuts);
  EXPECT_EQ(dual.minimal_solutions(), cuts);
  for (RotorSet c : {S({1, 2}), S({3, 4}), S({5, 6}), S({7, 8})}) {
    EXPECT_NE(std::find(cuts.begin(), cuts.end(), c), cuts.end()) << to_string(c);
  }
}

TEST(DecisionDiagram, Constants) {
  const DecisionDiagram zero = bdd::diagram_of_path_sets(5, {});
  EXPECT_EQ(zero.decision_nodes(), 0u);
  EXPECT_FALSE(zero(all_rotors(5)));
  EXPECT_TRUE(zero.minimal_solutions().empty());
  const std::vector<RotorSet> empty_set = {0};
  const DecisionDiagram one = bdd::diagram_of_path_sets(5, empty_set);
  EXPECT_TRUE(one(0));
  EXPECT_EQ(one.minimal_solutions(), std::vector<RotorSet>{0});
  // The dual of "no path set" (never works) is "always works": one empty cut set {}.
  EXPECT_EQ(zero.dual().minimal_solutions(), std::vector<RotorSet>{0});
  EXPECT_TRUE(one.dual().minimal_solutions().empty());
}

// Random monotone families, n = 1..14: the function, the minimal solutions
// (= the minimal sets of the family) and the dual's (= brute-force minimal
// transversals) on every state.
TEST(DecisionDiagram, RandomFamiliesAgainstBruteForce) {
  std::mt19937 rng(1993);
  for (int n = 1; n <= 14; ++n) {
    for (int trial = 0; trial < 6; ++trial) {
      const auto sets = random_family(rng, n, 1 + trial * n);
      const DecisionDiagram d = bdd::diagram_of_path_sets(n, sets);
      std::vector<RotorSet> transversals;
      for (RotorSet up = 0; up <= all_rotors(n); ++up) {
        ASSERT_EQ(d(up), contains_a_set(sets, up)) << "n = " << n;
        if (std::all_of(sets.begin(), sets.end(), [up](RotorSet p) { return (p & up) != 0; })) {
          transversals.push_back(up);
        }
      }
      auto minimal = minimal_sets(sets);
      sort_lexicographic(minimal);
      EXPECT_EQ(d.minimal_solutions(), minimal) << "n = " << n;
      transversals = minimal_sets(transversals);
      sort_lexicographic(transversals);
      EXPECT_EQ(d.dual().minimal_solutions(), transversals) << "n = " << n;
    }
  }
}

TEST(DecisionDiagram, RejectsMalformedNodeArrays) {
  const Node t{};
  // Child above its parent, equal children, a variable out of range, order violated, root not last.
  EXPECT_THROW(DecisionDiagram(3, {t, t, Node{0, 3, 1}, Node{1, 0, 1}}, 3), std::invalid_argument);
  EXPECT_THROW(DecisionDiagram(3, {t, t, Node{0, 1, 1}}, 2), std::invalid_argument);
  EXPECT_THROW(DecisionDiagram(3, {t, t, Node{3, 0, 1}}, 2), std::invalid_argument);
  EXPECT_THROW(DecisionDiagram(3, {t, t, Node{1, 0, 1}, Node{1, 0, 2}}, 3), std::invalid_argument);
  EXPECT_THROW(DecisionDiagram(3, {t, t, Node{1, 0, 1}, Node{0, 0, 2}}, 2), std::invalid_argument);
  EXPECT_THROW(DecisionDiagram(32, {t, t}, 0), std::invalid_argument);
  EXPECT_NO_THROW(DecisionDiagram(3, {t, t, Node{1, 0, 1}, Node{0, 0, 2}}, 3));
  EXPECT_THROW(bdd::diagram_of_path_sets(0, {}), std::invalid_argument);
  const std::vector<RotorSet> outside = {RotorSet{1} << 4};
  EXPECT_THROW(bdd::diagram_of_path_sets(4, outside), std::invalid_argument);
}

// The diagram's passes equal the polynomial (40) evaluated term by term, and
// its derivative, to 1e-12 on random structures (n = 4..16) and random
// reliabilities, including R_i in {0, 1}; reliability() and birnbaum() are
// the polynomial's while it has at most kMaxEvaluatedTerms terms.
TEST(StructureDiagram, ReliabilityAndBirnbaumEqualThePolynomial) {
  std::mt19937 rng(40);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  for (int n = 4; n <= 16; ++n) {
    for (int trial = 0; trial < 4; ++trial) {
      const auto phi = StructureFunction::from_path_sets(n, random_family(rng, n, 2 + n * trial));
      ASSERT_TRUE(phi.has_polynomial());
      std::vector<double> R(static_cast<std::size_t>(n)), I_B(static_cast<std::size_t>(n));
      for (int draw = 0; draw < 5; ++draw) {
        for (double& r : R) r = U(rng);
        if (draw == 4) R[0] = 0.0, R[static_cast<std::size_t>(n - 1)] = 1.0;
        EXPECT_NEAR(phi.diagram_reliability(R), polynomial_value(phi, R), 1e-12) << "n = " << n;
        phi.diagram_birnbaum(R, I_B);
        for (int i = 0; i < n; ++i) {
          EXPECT_NEAR(I_B[static_cast<std::size_t>(i)], polynomial_derivative(phi, R, i), 1e-12)
              << "n = " << n << ", rotor " << i + 1;
        }
        EXPECT_EQ(phi.evaluates_polynomial(), phi.terms().size() <= kMaxEvaluatedTerms);
        if (phi.evaluates_polynomial()) {
          EXPECT_EQ(phi.reliability(R), polynomial_value(phi, R));
        }
      }
    }
  }
}

// Beyond kMaxPolynomialRotors relevant rotors there is no polynomial; the
// passes still equal brute force (here a 2-out-of-... bridge chain of 20
// rotors: consecutive pairs), and the evaluation allocates only its first
// per-thread buffer.
TEST(StructureDiagram, NoPolynomialBeyondTheLimit) {
  const int n = 20;
  std::vector<RotorSet> paths;
  for (int i = 0; i + 1 < n; ++i) paths.push_back((RotorSet{3} << i));
  const auto phi = StructureFunction::from_path_sets(n, paths);
  EXPECT_FALSE(phi.has_polynomial());
  EXPECT_TRUE(phi.terms().empty());
  std::vector<double> R(static_cast<std::size_t>(n), 0.9);
  // P(no two consecutive working) complement, by the chain recursion over states.
  double p_end_up = 0.0, p_end_down = 1.0;  // no consecutive pair working so far, last rotor up / down
  for (int i = 0; i < n; ++i) {
    const double up = p_end_down * 0.9, down = (p_end_up + p_end_down) * 0.1;
    p_end_up = up;
    p_end_down = down;
  }
  EXPECT_NEAR(phi.reliability(R), 1.0 - p_end_up - p_end_down, 1e-14);
  std::vector<double> I_B(static_cast<std::size_t>(n));
  phi.birnbaum(R, I_B);
  for (int i = 0; i < n; ++i) {
    auto R1 = R, R0 = R;
    R1[static_cast<std::size_t>(i)] = 1.0;
    R0[static_cast<std::size_t>(i)] = 0.0;
    EXPECT_NEAR(I_B[static_cast<std::size_t>(i)], phi.reliability(R1) - phi.reliability(R0), 1e-14);
  }
  // Symmetric structure, symmetric answer: rotor i and rotor n-1-i.
  for (int i = 0; i < n; ++i) {
    EXPECT_NEAR(I_B[static_cast<std::size_t>(i)], I_B[static_cast<std::size_t>(n - 1 - i)], 1e-15);
  }
}

// One diagram, many threads: evaluation reads only the node array.
TEST(StructureDiagram, ConcurrentEvaluationAndBuilds) {
  const auto phi = StructureFunction::from_path_sets(8, paths38());
  const std::vector<double> R = {0.83, 0.95, 0.89, 0.97, 0.94, 1.0, 1.0, 0.72};
  const double expected = phi.reliability(R);
  std::vector<std::thread> threads;
  std::vector<int> ok(4, 0);
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      bool good = true;
      for (int k = 0; k < 200; ++k) {
        good = good && phi.reliability(R) == expected;
        // Concurrent builds are serialised (BuDDy is process-global).
        if (k % 50 == 0) good = good && StructureFunction::from_path_sets(8, paths38()).reliability(R) == expected;
      }
      ok[static_cast<std::size_t>(t)] = good ? 1 : 0;
    });
  }
  for (auto& th : threads) th.join();
  EXPECT_EQ(ok, std::vector<int>(4, 1));
}

}  // namespace
}  // namespace hamr::reliability
