// Tests of the ControlAllocator plumbing: every policy of Section 6 on the
// reference octorotor (29), bounds (33) on every output, no heap allocation.

#include "hamr/allocation/control_allocator.hpp"

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

#include "malloc_counter.hpp"
#include "reference_octorotor.hpp"

namespace hamr::allocation {
namespace {

using test::kGravity;
using test::kMass;
using test::kUMax;
using test::reference_B_str;

constexpr Policy kPolicies[] = {Policy::Nominal, Policy::A, Policy::AStar, Policy::B, Policy::BStar};

void expect_valid(const AllocationResult& r, const Eigen::VectorXd& xi, const EffectivenessMatrix& B_CA,
                  const Eigen::Vector4d& u_v) {
  ASSERT_EQ(r.u_T.size(), 8);
  ASSERT_TRUE(r.u_T.allFinite());
  ASSERT_TRUE(r.unallocated.allFinite());
  EXPECT_GE(r.u_T.minCoeff(), 0.0);
  EXPECT_LE(r.u_T.maxCoeff(), kUMax);
  for (int i = 0; i < 8; ++i) {
    if (xi[i] == 0.0) {
      EXPECT_EQ(r.u_T[i], 0.0) << "failed rotor " << i + 1;
    }
  }
  const Eigen::Vector4d residual = u_v - B_CA * r.u_T;
  EXPECT_LE((r.unallocated - residual).cwiseAbs().maxCoeff(), 1e-12 * (1.0 + u_v.norm()));
}

TEST(ControlAllocator, NominalHoverGivesMgOver8PerRotor) {
  ControlAllocator alloc(reference_B_str(), kUMax);
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(8);
  const AllocationWeights w = policy_weights(Policy::Nominal, Eigen::VectorXd::Zero(8), ones);
  for (bool redefine : {true, false}) {
    AllocationOptions o;
    o.redefine_on_bounds = redefine;
    const AllocationResult r = alloc.allocate(test::hover(), ones, w, o);
    EXPECT_EQ(r.status, AllocationStatus::Exact);
    for (int i = 0; i < 8; ++i) EXPECT_NEAR(r.u_T[i], kMass * kGravity / 8.0, 1e-12);
  }
}

// (26)/(28): B_CA u_T = u_v to 1e-9 whenever the output is an exact stage, for
// random feasible u_v near hover (u_v = B_str u*, u* = m g / 8 +- 2 N) and
// random health data (I_B in [0, 0.9], R in [0.6, 1]), every policy with its
// paper options. For these u_v the W = I solution stays inside (33), so the
// starred cases (Algorithm 1 with redefinition) must always be exact, and
// Nominal (W = I) must be Exact.
TEST(ControlAllocator, EveryPolicyMeetsFeasibleUvNearHover) {
  std::mt19937 rng(2020);
  const EffectivenessMatrix B = reference_B_str();
  ControlAllocator alloc(B, kUMax);
  const Eigen::VectorXd xi = Eigen::VectorXd::Ones(8);
  AllocationResult r = alloc.make_result();
  AllocationWeights w;
  int exact = 0, total = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Eigen::VectorXd I_B = test::uniform(rng, 8, 0.0, 0.9);
    const Eigen::VectorXd R = test::uniform(rng, 8, 0.6, 1.0);
    const Eigen::Vector4d u_v = test::near_hover(rng, B);
    for (Policy p : kPolicies) {
      policy_weights(p, I_B, R, w);
      alloc.allocate(u_v, xi, w, default_options(p), r);
      expect_valid(r, xi, B, u_v);
      const bool ok = r.status == AllocationStatus::Exact || r.status == AllocationStatus::RedefinedWeights;
      if (ok) {
        EXPECT_LE((B * r.u_T - u_v).cwiseAbs().maxCoeff(), 1e-9) << to_string(p);
      }
      if (is_starred(p)) {
        EXPECT_TRUE(ok) << to_string(p) << " " << to_string(r.status);
      }
      if (p == Policy::Nominal) {
        EXPECT_EQ(r.status, AllocationStatus::Exact);
      }
      exact += r.status == AllocationStatus::Exact;
      ++total;
    }
  }
  EXPECT_GT(exact, total / 2);  // the policy weights themselves usually suffice near hover
}

// Bounds (33) hold for every output, including infeasible u_v, failed rotors,
// zero weights and both options: finite, 0 <= u_T <= u_max, xi_i = 0 -> 0,
// unallocated = u_v - B_CA u_T.
TEST(ControlAllocator, BoundsHoldForEveryOutput) {
  std::mt19937 rng(33);
  const EffectivenessMatrix B_str = reference_B_str();
  ControlAllocator alloc(B_str, kUMax);
  AllocationResult r = alloc.make_result();
  AllocationWeights w;
  std::uniform_int_distribution<int> pick(0, 7);
  std::bernoulli_distribution coin(0.3);
  for (int trial = 0; trial < 2000; ++trial) {
    Eigen::VectorXd xi = test::uniform(rng, 8, 0.0, 1.0);
    for (int k = 0; k < 8; ++k) {
      if (coin(rng)) xi[k] = coin(rng) ? 0.0 : 1.0;
    }
    Eigen::VectorXd I_B = test::uniform(rng, 8, 0.0, 1.0);
    if (coin(rng)) I_B[pick(rng)] = 1.0;  // weight exactly 0 in (42)/(45)
    const Eigen::VectorXd R = test::uniform(rng, 8, 0.0, 1.0);
    const Eigen::Vector4d u_v(std::uniform_real_distribution<double>(-50.0, 300.0)(rng),
                              std::uniform_real_distribution<double>(-30.0, 30.0)(rng),
                              std::uniform_real_distribution<double>(-30.0, 30.0)(rng),
                              std::uniform_real_distribution<double>(-3.0, 3.0)(rng));
    for (Policy p : kPolicies) {
      policy_weights(p, I_B, R, w);
      for (bool redefine : {true, false}) {
        AllocationOptions o;
        o.redefine_on_bounds = redefine;
        alloc.allocate(u_v, xi, w, o, r);
        expect_valid(r, xi, alloc.B_CA(), u_v);
        if (r.status == AllocationStatus::Exact || r.status == AllocationStatus::RedefinedWeights) {
          EXPECT_LE(r.unallocated.cwiseAbs().maxCoeff(), 1e-9);
        }
      }
    }
  }
}

// Rotor 1 blocked and reported (xi_1 = 0, R_1 = 0): every starred policy and
// Nominal give u_T,1 = 0 and still meet u_v near hover.
TEST(ControlAllocator, FaultedRotorGetsZeroAndTheRestMeetsUv) {
  std::mt19937 rng(121);
  const EffectivenessMatrix B_str = reference_B_str();
  ControlAllocator alloc(B_str, kUMax);
  Eigen::VectorXd xi = Eigen::VectorXd::Ones(8);
  xi[0] = 0.0;
  for (int trial = 0; trial < 100; ++trial) {
    Eigen::VectorXd R = test::uniform(rng, 8, 0.6, 1.0);
    R[0] = 0.0;
    const Eigen::VectorXd I_B = test::uniform(rng, 8, 0.0, 0.5);
    const Eigen::Vector4d u_v =
        test::hover() + Eigen::Vector4d(test::uniform(rng, 1, -5.0, 5.0)[0], test::uniform(rng, 1, -0.5, 0.5)[0],
                                        test::uniform(rng, 1, -0.5, 0.5)[0], test::uniform(rng, 1, -0.05, 0.05)[0]);
    for (Policy p : {Policy::Nominal, Policy::AStar, Policy::BStar}) {
      const AllocationResult r = alloc.allocate(u_v, xi, policy_weights(p, I_B, R), default_options(p));
      expect_valid(r, xi, alloc.B_CA(), u_v);
      EXPECT_EQ(r.u_T[0], 0.0);
      ASSERT_TRUE(r.status == AllocationStatus::Exact || r.status == AllocationStatus::RedefinedWeights)
          << to_string(p) << " " << to_string(r.status);
      EXPECT_LE((alloc.B_CA() * r.u_T - u_v).cwiseAbs().maxCoeff(), 1e-9);
    }
  }
}

// allocate() with a result from make_result() performs no heap allocation in
// any stage (exact, redefined, clamped, bounded least squares, singular).
TEST(ControlAllocator, AllocateDoesNoHeapAllocation) {
  if (!hamr::test::malloc_counting_supported()) GTEST_SKIP() << "allocation counting needs glibc and no sanitizer";
  // The counter itself works.
  long allocations = 0;
  {
    hamr::test::MallocCounter counter;
    Eigen::VectorXd probe(64);
    probe.setZero();
    EXPECT_EQ(probe.sum(), 0.0);
    allocations = counter.count();
  }
  ASSERT_GT(allocations, 0);

  const EffectivenessMatrix B = reference_B_str();
  ControlAllocator alloc(B, kUMax);
  AllocationResult r = alloc.make_result();
  Eigen::VectorXd R(8);
  R << 0.83, 0.95, 0.89, 0.97, 0.94, 1.0, 1.0, 0.72;
  const AllocationWeights bstar = policy_weights(Policy::BStar, Eigen::VectorXd::Zero(8), R);
  const AllocationWeights zero{Eigen::VectorXd::Zero(8), Eigen::VectorXd::Zero(8), false};
  Eigen::VectorXd xi = Eigen::VectorXd::Ones(8);
  Eigen::VectorXd xi_mesh = xi;
  xi_mesh[0] = xi_mesh[1] = xi_mesh[4] = xi_mesh[5] = 0.0;
  AllocationOptions starred, clamped;
  clamped.redefine_on_bounds = false;
  const Eigen::Vector4d near(kMass * kGravity + 1.0, 0.2, -0.3, 0.01);
  const Eigen::Vector4d far(10.0 * kUMax, 5.0, 5.0, 1.0);
  const Eigen::Vector4d pitch(kMass * kGravity, 0.0, 17.0, 0.0);

  AllocationStatus s1{}, s2{}, s5{};
  AllocationStage s3{};
  {
    hamr::test::MallocCounter counter;
    alloc.allocate(near, xi, bstar, starred, r);
    s1 = r.status;
    alloc.allocate(far, xi, bstar, starred, r);
    s2 = r.status;
    alloc.allocate(far, xi, bstar, clamped, r);
    s3 = r.stage;
    alloc.allocate(pitch, xi, zero, starred, r);
    alloc.allocate(near, xi_mesh, zero, clamped, r);
    s5 = r.status;
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_EQ(s1, AllocationStatus::Exact);
  EXPECT_EQ(s2, AllocationStatus::Saturated);
  EXPECT_EQ(s3, AllocationStage::Clamped);
  EXPECT_EQ(s5, AllocationStatus::Singular);
}

TEST(ControlAllocator, RejectsBadInput) {
  const EffectivenessMatrix B = reference_B_str();
  EXPECT_THROW(ControlAllocator(B, 0.0), std::invalid_argument);
  EXPECT_THROW(ControlAllocator(B, Eigen::VectorXd::Ones(7)), std::invalid_argument);
  EXPECT_THROW(ControlAllocator(EffectivenessMatrix(4, 0), 1.0), std::invalid_argument);
  ControlAllocator alloc(B, kUMax);
  const AllocationWeights w = policy_weights(Policy::Nominal, Eigen::VectorXd::Zero(8), Eigen::VectorXd::Ones(8));
  EXPECT_THROW(alloc.allocate(test::hover(), Eigen::VectorXd::Ones(7), w, AllocationOptions{}), std::invalid_argument);
  EXPECT_THROW(alloc.allocate(test::hover(), Eigen::VectorXd::Constant(8, 2.0), w, AllocationOptions{}),
               std::invalid_argument);
  const AllocationWeights bad{Eigen::VectorXd::Ones(7), Eigen::VectorXd::Ones(7), false};
  EXPECT_THROW(alloc.allocate(test::hover(), Eigen::VectorXd::Ones(8), bad, AllocationOptions{}),
               std::invalid_argument);
  EXPECT_EQ(alloc.rotor_count(), 8);
  EXPECT_EQ(alloc.u_min(), Eigen::VectorXd::Zero(8));
}

}  // namespace
}  // namespace hamr::allocation
