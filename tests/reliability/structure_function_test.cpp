// Structure function, polynomial (40), minimal cut sets and Birnbaum
// importance (41) of paper Section 5 (Salazar et al. 2020).

#include "hamr/reliability/structure_function.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "octorotor_sets.hpp"

namespace hamr::reliability {
namespace {

using test::paths38;  // minimal path sets (38)
using test::S;

/// Brute force: sum over all 2^n states of Phi(state) * P(state).
double brute_force_reliability(const std::vector<RotorSet>& paths, const std::vector<double>& R) {
  const int n = static_cast<int>(R.size());
  double sum = 0.0;
  for (RotorSet up = 0; up < (RotorSet{1} << n); ++up) {
    const bool works = std::any_of(paths.begin(), paths.end(), [up](RotorSet p) { return is_subset(p, up); });
    if (!works) continue;
    double prob = 1.0;
    for (int i = 0; i < n; ++i)
      prob *= contains(up, i) ? R[static_cast<std::size_t>(i)] : 1.0 - R[static_cast<std::size_t>(i)];
    sum += prob;
  }
  return sum;
}

/// Brute force minimal cut sets: inclusion-minimal C with Phi(complement of C) = 0.
std::vector<RotorSet> brute_force_cuts(const std::vector<RotorSet>& paths, int n) {
  std::vector<RotorSet> cuts;
  const RotorSet all = all_rotors(n);
  for (RotorSet c = 1; c <= all; ++c) {
    const RotorSet up = all & ~c;
    if (std::none_of(paths.begin(), paths.end(), [up](RotorSet p) { return is_subset(p, up); })) cuts.push_back(c);
  }
  cuts = minimal_sets(cuts);
  sort_lexicographic(cuts);
  return cuts;
}

std::vector<double> random_R(std::mt19937& rng, int n, double lo = 0.0, double hi = 1.0) {
  std::uniform_real_distribution<double> U(lo, hi);
  std::vector<double> R(static_cast<std::size_t>(n));
  for (double& r : R) r = U(rng);
  return R;
}

std::vector<RotorSet> random_paths(std::mt19937& rng, int n) {
  std::uniform_int_distribution<int> count(1, 2 * n);
  std::uniform_int_distribution<RotorSet> mask(1, all_rotors(n));
  std::vector<RotorSet> paths(static_cast<std::size_t>(count(rng)));
  // Sparse-ish masks (AND of two random masks) give varied path sizes.
  for (RotorSet& p : paths) {
    do p = mask(rng) & mask(rng);
    while (p == 0);
  }
  return paths;
}

// Eq. (40): the nine terms of R_S, literally from the paper, ordered by
// order then lexicographic.
TEST(StructureFunction, OctorotorPolynomialIsEq40) {
  const auto phi = StructureFunction::from_path_sets(8, paths38());
  const std::vector<Term> expected = {
      {S({1, 3, 5, 7}), +1},       {S({1, 4, 5, 8}), +1},       {S({2, 3, 6, 7}), +1},
      {S({2, 4, 6, 8}), +1},       {S({1, 2, 3, 5, 6, 7}), -1}, {S({1, 2, 4, 5, 6, 8}), -1},
      {S({1, 3, 4, 5, 7, 8}), -1}, {S({2, 3, 4, 6, 7, 8}), -1}, {S({1, 2, 3, 4, 5, 6, 7, 8}), +1},
  };
  ASSERT_EQ(phi.terms().size(), expected.size());
  for (std::size_t k = 0; k < expected.size(); ++k) {
    EXPECT_EQ(phi.terms()[k].rotors, expected[k].rotors) << "term " << k << ": " << to_string(phi.terms()[k].rotors);
    EXPECT_EQ(phi.terms()[k].coefficient, expected[k].coefficient) << "term " << k;
  }
  EXPECT_EQ(phi.rotor_count(), 8);
  std::vector<RotorSet> p = paths38();
  sort_lexicographic(p);
  EXPECT_EQ(phi.min_path_sets(), p);
}

// Eq. (40) at Table 3's initial reliabilities, against the paper's formula typed by hand.
TEST(StructureFunction, OctorotorReliabilityAtTable3) {
  const auto phi = StructureFunction::from_path_sets(8, paths38());
  const std::vector<double> R = {0.83, 0.95, 0.89, 0.97, 0.94, 1.0, 1.0, 0.72};
  const double R1 = R[0], R2 = R[1], R3 = R[2], R4 = R[3], R5 = R[4], R6 = R[5], R7 = R[6], R8 = R[7];
  const double eq40 = R1 * R3 * R5 * R7 + R1 * R4 * R5 * R8 + R2 * R3 * R6 * R7 + R2 * R4 * R6 * R8 -
                      R1 * R2 * R3 * R5 * R6 * R7 - R1 * R2 * R4 * R5 * R6 * R8 - R1 * R3 * R4 * R5 * R7 * R8 -
                      R2 * R3 * R4 * R6 * R7 * R8 + R1 * R2 * R3 * R4 * R5 * R6 * R7 * R8;
  EXPECT_NEAR(phi.reliability(R), eq40, 1e-14);
  EXPECT_NEAR(phi.reliability(R), brute_force_reliability(paths38(), R), 1e-14);
}

// Fig. 3: R_S is the series of two meshes, each the parallel of two chains.
TEST(StructureFunction, OctorotorReliabilityIsProductOfMeshes) {
  const auto phi = StructureFunction::from_path_sets(8, paths38());
  std::mt19937 rng(38);
  for (int trial = 0; trial < 200; ++trial) {
    const auto R = random_R(rng, 8);
    auto r = [&](int k) { return R[static_cast<std::size_t>(k - 1)]; };
    const double product =
        (1.0 - (1.0 - r(1) * r(5)) * (1.0 - r(2) * r(6))) * (1.0 - (1.0 - r(3) * r(7)) * (1.0 - r(4) * r(8)));
    EXPECT_NEAR(phi.reliability(R), product, 1e-14);
  }
}

// The true minimal cut sets of (38) (the paper's (47) lists only the
// same-direction neighbour pairs; {1,6}, {2,5}, {3,8}, {4,7} are cut sets too).
TEST(StructureFunction, OctorotorMinimalCutSets) {
  const auto phi = StructureFunction::from_path_sets(8, paths38());
  std::vector<RotorSet> expected = {S({1, 2}), S({1, 6}), S({2, 5}), S({5, 6}),
                                    S({3, 4}), S({3, 8}), S({4, 7}), S({7, 8})};
  sort_lexicographic(expected);
  EXPECT_EQ(phi.min_cut_sets(), expected);
  // Each paper cut set (47) is among them.
  for (RotorSet c : {S({1, 2}), S({3, 4}), S({5, 6}), S({7, 8})}) {
    EXPECT_NE(std::find(phi.min_cut_sets().begin(), phi.min_cut_sets().end(), c), phi.min_cut_sets().end());
  }
}

// (41): I_B,i = dR_S/dR_i (central difference, exact for a multilinear
// polynomial up to rounding) = R_S(1_i) - R_S(0_i).
TEST(StructureFunction, BirnbaumMatchesDerivativeAndDifference) {
  const auto phi = StructureFunction::from_path_sets(8, paths38());
  std::mt19937 rng(41);
  std::vector<double> I_B(8);
  for (int trial = 0; trial < 50; ++trial) {
    auto R = random_R(rng, 8, 0.05, 0.95);
    phi.birnbaum(R, I_B);
    for (int i = 0; i < 8; ++i) {
      const auto si = static_cast<std::size_t>(i);
      auto Rp = R, Rm = R, R1 = R, R0 = R;
      const double h = 1e-3;
      Rp[si] += h;
      Rm[si] -= h;
      R1[si] = 1.0;
      R0[si] = 0.0;
      EXPECT_NEAR(I_B[si], (phi.reliability(Rp) - phi.reliability(Rm)) / (2 * h), 1e-11) << "rotor " << i + 1;
      EXPECT_NEAR(I_B[si], phi.reliability(R1) - phi.reliability(R0), 1e-14) << "rotor " << i + 1;
    }
  }
  // With some R_j = 0 exactly (a faulty rotor) the closed form stays exact.
  std::vector<double> R = {0.0, 0.9, 0.8, 0.7, 0.6, 0.5, 0.95, 0.85};
  phi.birnbaum(R, I_B);
  for (int i = 0; i < 8; ++i) {
    auto R1 = R, R0 = R;
    R1[static_cast<std::size_t>(i)] = 1.0;
    R0[static_cast<std::size_t>(i)] = 0.0;
    EXPECT_NEAR(I_B[static_cast<std::size_t>(i)], phi.reliability(R1) - phi.reliability(R0), 1e-14);
  }
}

TEST(StructureFunction, PhiIsPathContainment) {
  const auto phi = StructureFunction::from_path_sets(8, paths38());
  const auto paths = paths38();
  for (RotorSet up = 0; up < 256; ++up) {
    const bool expected = std::any_of(paths.begin(), paths.end(), [up](RotorSet p) { return is_subset(p, up); });
    EXPECT_EQ(phi(up), expected) << to_string(up);
  }
}

// Series system: the only path holds every rotor; R_S = prod R_i, n singleton cuts.
TEST(StructureFunction, SeriesSystem) {
  const int n = 5;
  const auto phi = StructureFunction::from_path_sets(n, {all_rotors(n)});
  ASSERT_EQ(phi.terms().size(), 1u);
  EXPECT_EQ(phi.terms()[0].rotors, all_rotors(n));
  EXPECT_EQ(phi.terms()[0].coefficient, 1);
  ASSERT_EQ(phi.min_cut_sets().size(), static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) EXPECT_EQ(phi.min_cut_sets()[static_cast<std::size_t>(i)], RotorSet{1} << i);
  const std::vector<double> R = {0.9, 0.8, 0.7, 0.6, 0.5};
  EXPECT_NEAR(phi.reliability(R), 0.9 * 0.8 * 0.7 * 0.6 * 0.5, 1e-15);
  std::vector<double> I_B(5);
  phi.birnbaum(R, I_B);
  EXPECT_NEAR(I_B[2], 0.9 * 0.8 * 0.6 * 0.5, 1e-15);
}

// Parallel system: R_S = 1 - prod (1 - R_i), c_T = (-1)^(|T|+1) for every non-empty T.
TEST(StructureFunction, ParallelSystem) {
  const int n = 4;
  std::vector<RotorSet> paths;
  for (int i = 0; i < n; ++i) paths.push_back(RotorSet{1} << i);
  const auto phi = StructureFunction::from_path_sets(n, paths);
  ASSERT_EQ(phi.terms().size(), 15u);
  for (const Term& t : phi.terms()) EXPECT_EQ(t.coefficient, set_size(t.rotors) % 2 == 1 ? 1 : -1);
  EXPECT_EQ(phi.min_cut_sets(), std::vector<RotorSet>{all_rotors(n)});
  const std::vector<double> R = {0.1, 0.2, 0.3, 0.4};
  EXPECT_NEAR(phi.reliability(R), 1.0 - 0.9 * 0.8 * 0.7 * 0.6, 1e-15);
}

// Bridge structure (Section 5.1 mentions it): 1, 2 from the source, 4, 5 to
// the sink, 3 the bridge. Paths {1,4},{2,5},{1,3,5},{2,3,4}.
TEST(StructureFunction, BridgeStructure) {
  const std::vector<RotorSet> paths = {S({1, 4}, 5), S({2, 5}, 5), S({1, 3, 5}, 5), S({2, 3, 4}, 5)};
  const auto phi = StructureFunction::from_path_sets(5, paths);
  // The textbook bridge polynomial (e.g. Gertsbakh 2001).
  std::vector<Term> expected = {
      {S({1, 4}, 5), 1},        {S({2, 5}, 5), 1},          {S({1, 3, 5}, 5), 1},     {S({2, 3, 4}, 5), 1},
      {S({1, 2, 3, 4}, 5), -1}, {S({1, 2, 3, 5}, 5), -1},   {S({1, 2, 4, 5}, 5), -1}, {S({1, 3, 4, 5}, 5), -1},
      {S({2, 3, 4, 5}, 5), -1}, {S({1, 2, 3, 4, 5}, 5), 2},
  };
  ASSERT_EQ(phi.terms().size(), expected.size());
  for (std::size_t k = 0; k < expected.size(); ++k) {
    EXPECT_EQ(phi.terms()[k].rotors, expected[k].rotors) << k;
    EXPECT_EQ(phi.terms()[k].coefficient, expected[k].coefficient) << k;
  }
  std::vector<RotorSet> cuts = {S({1, 2}, 5), S({4, 5}, 5), S({1, 3, 5}, 5), S({2, 3, 4}, 5)};
  sort_lexicographic(cuts);
  EXPECT_EQ(phi.min_cut_sets(), cuts);
  std::mt19937 rng(5);
  for (int trial = 0; trial < 50; ++trial) {
    const auto R = random_R(rng, 5);
    EXPECT_NEAR(phi.reliability(R), brute_force_reliability(paths, R), 1e-14);
  }
}

// k-out-of-n: with equal R = p, R_S = sum_{j>=k} C(n,j) p^j (1-p)^(n-j).
TEST(StructureFunction, KOutOfN) {
  const int n = 7, k = 4;
  std::vector<RotorSet> paths;
  for (RotorSet s = 0; s <= all_rotors(n); ++s) {
    if (set_size(s) == k) paths.push_back(s);
  }
  const auto phi = StructureFunction::from_path_sets(n, paths);
  for (double p : {0.1, 0.5, 0.77, 0.99}) {
    double expected = 0.0;
    for (int j = k; j <= n; ++j) {
      double binom = 1.0;
      for (int q = 1; q <= j; ++q) binom = binom * (n - j + q) / q;
      expected += binom * std::pow(p, j) * std::pow(1.0 - p, n - j);
    }
    EXPECT_NEAR(phi.reliability(std::vector<double>(n, p)), expected, 1e-13) << p;
  }
  // Cut sets: every (n - k + 1)-subset.
  for (RotorSet c : phi.min_cut_sets()) EXPECT_EQ(set_size(c), n - k + 1);
  EXPECT_EQ(phi.min_cut_sets().size(), 35u);  // C(7, 4)
}

// Random structures, n = 6..10: polynomial = E[Phi] over all 2^n states; Phi
// = path containment; cut sets = brute-force minimal cut sets; the supersets
// and duplicates in the input are dropped; I_B = R_S(1_i) - R_S(0_i).
TEST(StructureFunction, RandomStructuresAgainstBruteForce) {
  std::mt19937 rng(2020);
  for (int n = 6; n <= 10; ++n) {
    for (int trial = 0; trial < 8; ++trial) {
      auto paths = random_paths(rng, n);
      paths.push_back(paths.front() | (RotorSet{1} << (n - 1)));  // a superset: not minimal
      paths.push_back(paths.front());                             // a duplicate
      const auto phi = StructureFunction::from_path_sets(n, paths);
      auto minimal = minimal_sets(paths);
      sort_lexicographic(minimal);
      EXPECT_EQ(phi.min_path_sets(), minimal);
      for (RotorSet up = 0; up <= all_rotors(n); ++up) {
        ASSERT_EQ(phi(up), std::any_of(paths.begin(), paths.end(), [up](RotorSet p) { return is_subset(p, up); }));
      }
      EXPECT_EQ(phi.min_cut_sets(), brute_force_cuts(paths, n));
      // Terms: sorted by order then lexicographic, no zero coefficient.
      for (std::size_t q = 0; q < phi.terms().size(); ++q) {
        EXPECT_NE(phi.terms()[q].coefficient, 0);
        if (q > 0) {
          const RotorSet a = phi.terms()[q - 1].rotors, b = phi.terms()[q].rotors;
          EXPECT_TRUE(set_size(a) < set_size(b) || (set_size(a) == set_size(b) && numbers(a) < numbers(b)));
        }
      }
      const auto R = random_R(rng, n);
      EXPECT_NEAR(phi.reliability(R), brute_force_reliability(paths, R), 1e-12) << "n = " << n;
      std::vector<double> I_B(static_cast<std::size_t>(n));
      phi.birnbaum(R, I_B);
      for (int i = 0; i < n; ++i) {
        auto R1 = R, R0 = R;
        R1[static_cast<std::size_t>(i)] = 1.0;
        R0[static_cast<std::size_t>(i)] = 0.0;
        EXPECT_NEAR(I_B[static_cast<std::size_t>(i)],
                    brute_force_reliability(paths, R1) - brute_force_reliability(paths, R0), 1e-12);
      }
    }
  }
}

// A rotor in no path set is irrelevant: no term, no cut set, I_B = 0.
TEST(StructureFunction, IrrelevantRotor) {
  const auto phi = StructureFunction::from_path_sets(9, paths38());
  for (const Term& t : phi.terms()) EXPECT_FALSE(contains(t.rotors, 8));
  for (RotorSet c : phi.min_cut_sets()) EXPECT_FALSE(contains(c, 8));
  std::vector<double> R(9, 0.7), I_B(9, -1.0);
  phi.birnbaum(R, I_B);
  EXPECT_EQ(I_B[8], 0.0);
  EXPECT_EQ(phi.terms().size(), 9u);
}

TEST(StructureFunction, RejectsBadInput) {
  EXPECT_THROW(StructureFunction::from_path_sets(0, {1}), std::invalid_argument);
  EXPECT_THROW(StructureFunction::from_path_sets(32, {1}), std::invalid_argument);
  EXPECT_THROW(StructureFunction::from_path_sets(8, {}), std::invalid_argument);
  EXPECT_THROW(StructureFunction::from_path_sets(8, {S({1, 2}), 0}), std::invalid_argument);
  EXPECT_THROW(StructureFunction::from_path_sets(8, {RotorSet{1} << 8}), std::invalid_argument);
  const auto phi = StructureFunction::from_path_sets(8, paths38());
  std::vector<double> R7(7, 0.5), R8(8, 0.5), I7(7), I8(8);
  EXPECT_THROW(phi.reliability(R7), std::invalid_argument);
  EXPECT_THROW(phi.birnbaum(R7, I8), std::invalid_argument);
  EXPECT_THROW(phi.birnbaum(R8, I7), std::invalid_argument);
  R8[3] = 1.5;
  EXPECT_THROW(phi.reliability(R8), std::invalid_argument);
  R8[3] = std::nan("");
  EXPECT_THROW(phi.reliability(R8), std::invalid_argument);
}

}  // namespace
}  // namespace hamr::reliability
