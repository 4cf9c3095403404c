// Tests of the health-aware weight policies (42), (43), (45), (46).

#include "hamr/allocation/policies.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "reference_octorotor.hpp"

namespace hamr::allocation {
namespace {

double logistic(double x) { return 1.0 / (1.0 + std::exp(-x)); }

TEST(Policies, Eq42And45CaseAClosedForms) {
  std::mt19937 rng(42);
  const Eigen::VectorXd I_B = test::uniform(rng, 8, 0.0, 1.0);
  const Eigen::VectorXd R = test::uniform(rng, 8, 0.0, 1.0);
  const AllocationWeights a = policy_weights(Policy::A, I_B, R);
  const AllocationWeights s = policy_weights(Policy::AStar, I_B, R);
  for (int i = 0; i < 8; ++i) {
    EXPECT_DOUBLE_EQ(a.W1_inv[i], 1.0 - I_B[i]);                 // (42)
    EXPECT_DOUBLE_EQ(a.W2_inv[i], 1.0 - I_B[i]);                 // W1 = W2
    EXPECT_DOUBLE_EQ(s.W1_inv[i], 1.0 - I_B[i]);                 // (42) for u_v1
    EXPECT_DOUBLE_EQ(s.W2_inv[i], std::pow(1.0 - I_B[i], 5.0));  // (45) for u_v2
  }
  EXPECT_FALSE(a.partitioned);
  EXPECT_TRUE(s.partitioned);
  // Exact binary values: 1 - 0.25 = 0.75, 0.75^5 = 243/1024.
  Eigen::VectorXd q = Eigen::VectorXd::Constant(1, 0.25);
  Eigen::VectorXd out(1);
  weights_case_A(q, out);
  EXPECT_EQ(out[0], 0.75);
  weights_case_A_star_2(q, out);
  EXPECT_EQ(out[0], 243.0 / 1024.0);
}

TEST(Policies, Eq43And46CaseBClosedForms) {
  std::mt19937 rng(43);
  const Eigen::VectorXd I_B = test::uniform(rng, 8, 0.0, 1.0);
  const Eigen::VectorXd R = test::uniform(rng, 8, 0.0, 1.0);
  const AllocationWeights b = policy_weights(Policy::B, I_B, R);
  const AllocationWeights s = policy_weights(Policy::BStar, I_B, R);
  for (int i = 0; i < 8; ++i) {
    const double w43 = 60.0 * logistic(25.0 * (R[i] - 0.95)) + 5.0 * R[i];
    const double w46 = 300.0 * logistic(30.0 * (R[i] - 0.8)) + 5.0 * R[i];
    EXPECT_NEAR(b.W1_inv[i], w43, 1e-13 * w43);
    EXPECT_EQ(b.W2_inv[i], b.W1_inv[i]);
    EXPECT_NEAR(s.W1_inv[i], w43, 1e-13 * w43);
    EXPECT_NEAR(s.W2_inv[i], w46, 1e-13 * w46);
  }
  EXPECT_FALSE(b.partitioned);
  EXPECT_TRUE(s.partitioned);
  // At the sigmoid centres sigma(0) = 1/2: (43) at R = 0.95 is 30 + 4.75,
  // (46) at R = 0.8 is 150 + 4.
  Eigen::VectorXd out(1);
  weights_case_B(Eigen::VectorXd::Constant(1, 0.95), out);
  EXPECT_NEAR(out[0], 34.75, 1e-12);
  weights_case_B_star_2(Eigen::VectorXd::Constant(1, 0.8), out);
  EXPECT_NEAR(out[0], 154.0, 1e-12);
  EXPECT_DOUBLE_EQ(sigmoid(0.0), 0.5);
  EXPECT_NEAR(sigmoid(2.0) + sigmoid(-2.0), 1.0, 1e-15);
}

TEST(Policies, NominalIsIdentity) {
  const AllocationWeights n =
      policy_weights(Policy::Nominal, Eigen::VectorXd::Constant(8, 0.3), Eigen::VectorXd::Ones(8));
  EXPECT_EQ(n.W1_inv, Eigen::VectorXd::Ones(8));
  EXPECT_EQ(n.W2_inv, Eigen::VectorXd::Ones(8));
  EXPECT_FALSE(n.partitioned);
}

// Health ordering: (42), (45) decrease with the importance I_B; (43), (46)
// increase with the reliability R (a more degraded rotor gets less load).
TEST(Policies, WeightsAreMonotoneInHealth) {
  Eigen::VectorXd x(101), a(101), a5(101), b(101), b2(101);
  for (int k = 0; k <= 100; ++k) x[k] = k / 100.0;
  weights_case_A(x, a);
  weights_case_A_star_2(x, a5);
  weights_case_B(x, b);
  weights_case_B_star_2(x, b2);
  for (int k = 1; k <= 100; ++k) {
    EXPECT_LT(a[k], a[k - 1]);
    EXPECT_LT(a5[k], a5[k - 1]);
    EXPECT_GT(b[k], b[k - 1]);
    EXPECT_GT(b2[k], b2[k - 1]);
  }
  EXPECT_GT(b.minCoeff(), 0.0);  // (43) stays positive even at R = 0
  EXPECT_GT(b2.minCoeff(), 0.0);
}

// 1 - I_B below zero from rounding is clamped to 0 (never a negative weight);
// values clearly outside [0, 1] are rejected.
TEST(Policies, RoundingIsClampedOutOfRangeIsRejected) {
  Eigen::VectorXd out(1);
  weights_case_A(Eigen::VectorXd::Constant(1, 1.0 + 1e-12), out);
  EXPECT_EQ(out[0], 0.0);
  weights_case_A_star_2(Eigen::VectorXd::Constant(1, 1.0 + 1e-12), out);
  EXPECT_EQ(out[0], 0.0);
  weights_case_B(Eigen::VectorXd::Constant(1, -1e-12), out);
  EXPECT_NEAR(out[0], 60.0 * logistic(-25.0 * 0.95), 1e-20);
  for (double bad : {1.1, -0.2, std::nan(""), std::numeric_limits<double>::infinity()}) {
    EXPECT_THROW(weights_case_A(Eigen::VectorXd::Constant(1, bad), out), std::invalid_argument);
    EXPECT_THROW(weights_case_B(Eigen::VectorXd::Constant(1, bad), out), std::invalid_argument);
    EXPECT_THROW(policy_weights(Policy::Nominal, Eigen::VectorXd::Constant(8, bad), Eigen::VectorXd::Ones(8)),
                 std::invalid_argument);
  }
  EXPECT_THROW(policy_weights(Policy::A, Eigen::VectorXd::Zero(8), Eigen::VectorXd::Ones(7)), std::invalid_argument);
  Eigen::VectorXd out2(2);
  EXPECT_THROW(weights_case_A(Eigen::VectorXd::Zero(3), out2), std::invalid_argument);
}

// docs/readings.md "Which allocation each case uses": the starred cases use Algorithm 1 with (44) and the redefinition,
// the unstarred ones the clamped generalized inverse.
TEST(Policies, StarredCasesRedefineOnBounds) {
  EXPECT_FALSE(default_options(Policy::Nominal).redefine_on_bounds);
  EXPECT_FALSE(default_options(Policy::A).redefine_on_bounds);
  EXPECT_FALSE(default_options(Policy::B).redefine_on_bounds);
  EXPECT_TRUE(default_options(Policy::AStar).redefine_on_bounds);
  EXPECT_TRUE(default_options(Policy::BStar).redefine_on_bounds);
}

// One spelling per policy, the mission file's (Section 6's names): the table
// reads back what it writes and nothing else.
TEST(Policies, NameTableIsTheOneSpelling) {
  for (Policy p : {Policy::Nominal, Policy::A, Policy::AStar, Policy::B, Policy::BStar, Policy::Optimal}) {
    EXPECT_EQ(value_of(kPolicyNames, to_string(p)), p);
  }
  EXPECT_EQ(std::string(to_string(Policy::BStar)), "B*");
  for (const char* other : {"nominal", "Bstar", "Astar", "C", ""}) EXPECT_FALSE(value_of(kPolicyNames, other)) << other;
  EXPECT_EQ(known_names(kPolicyNames), "Nominal, A, A*, B, B*, optimal");
}

}  // namespace
}  // namespace hamr::allocation
