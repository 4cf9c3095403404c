// The stability condition (S-2) of the incremental inner loop
// (hamr/control/indi_stability.hpp) checked for every single and double
// rotor failure the compiler predicts controllable (hamr::campaign::predict,
// the prediction of `hamr campaign`), on every airframe in airframes/, with
// the allocator's weights: W = I (Nominal, and Algorithm 1's redefinition),
// and on the reference octorotor also the weights of Cases A, A*, B, B*
// (paper Section 6, eqs. (42)-(46)) at the initial reliabilities R^0 of
// Table 3 (examples/octorotor_reference/mission.yaml).

#include "hamr/control/indi_stability.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "hamr/allocation/policies.hpp"
#include "hamr/campaign/run_plan.hpp"
#include "hamr/compiler/compiled_airframe.hpp"

namespace hamr::control {
namespace {

/// Lambda of (S-1) for the rotors `failed` blocked and the model unaware of it.
Eigen::Matrix4d blind_mismatch(const CompiledAirframe& ca, RotorSet failed, const allocation::AllocationWeights& w) {
  const int n = ca.rotor_count();
  Eigen::VectorXd xi = Eigen::VectorXd::Ones(n);
  for (int i = 0; i < n; ++i) {
    if (contains(failed, i)) xi(i) = 0.0;
  }
  return effectiveness_mismatch(ca.airframe.B_str, xi,
                                allocation_map(ca.airframe.B_str, w.W1_inv, w.W2_inv, w.partitioned));
}

std::vector<RotorSet> single_and_double_failures(int n) {
  std::vector<RotorSet> sets = campaign::subsets_of_size(n, 1);
  for (RotorSet s : campaign::subsets_of_size(n, 2)) sets.push_back(s);
  return sets;
}

TEST(IndiStability, EveryPredictedControllableFailureContractsWithTheIdentityWeights) {
  // Without the partition Lambda is similar to a symmetric matrix with
  // eigenvalues in [0, 1]; rank 4 (implied by the prediction) makes them > 0.
  int airframes = 0, checked = 0;
  for (const auto& entry : std::filesystem::directory_iterator(HAMR_SOURCE_DIR "/airframes")) {
    if (entry.path().extension() != ".urdf") continue;
    const CompiledAirframe ca = compile_airframe_file(entry.path().string());
    if (!ca.structure) continue;
    ++airframes;
    const int n = ca.rotor_count();
    const allocation::AllocationWeights identity{Eigen::VectorXd::Ones(n), Eigen::VectorXd::Ones(n), false};
    for (RotorSet s : single_and_double_failures(n)) {
      if (!campaign::predict(ca, s, 0.0).controllable) continue;
      const IncrementContraction c = increment_contraction(blind_mismatch(ca, s, identity), kThrustAndTorqueRows);
      EXPECT_TRUE(c.contracts()) << entry.path().filename() << " " << to_string(s) << " rho " << c.spectral_radius;
      for (Eigen::Index i = 0; i < c.eigenvalues.size(); ++i) {
        EXPECT_NEAR(c.eigenvalues(i).imag(), 0.0, 1e-9);
        EXPECT_GT(c.eigenvalues(i).real(), 0.0);
        EXPECT_LE(c.eigenvalues(i).real(), 1.0 + 1e-9);
      }
      ++checked;
    }
  }
  EXPECT_GE(airframes, 5);
  EXPECT_GE(checked, 32);  // the reference octorotor's alone (campaign_ft.yaml)
}

TEST(IndiStability, TheReferenceOctorotorsControllableFailuresContractUnderEveryCasesWeights) {
  const CompiledAirframe ca = compile_airframe_file(HAMR_SOURCE_DIR "/airframes/octo_ppnnppnn.urdf");
  ASSERT_TRUE(ca.structure);
  const Eigen::VectorXd R0 =
      (Eigen::VectorXd(8) << 0.83, 0.95, 0.89, 0.97, 0.94, 1.0, 1.0, 0.72).finished();  // Table 3
  Eigen::VectorXd I_B(8);
  ca.structure->birnbaum({R0.data(), 8}, {I_B.data(), 8});
  int controllable = 0, uncontrollable = 0;
  // The largest rho per policy and rows (printed: docs/indi.md quotes it).
  std::map<std::string, std::pair<double, RotorSet>> worst;
  for (RotorSet s : single_and_double_failures(8)) {
    if (!campaign::predict(ca, s, 0.0).controllable) {
      ++uncontrollable;
      continue;
    }
    ++controllable;
    for (const allocation::Policy p : {allocation::Policy::Nominal, allocation::Policy::A, allocation::Policy::AStar,
                                       allocation::Policy::B, allocation::Policy::BStar}) {
      const allocation::AllocationWeights w = allocation::policy_weights(p, I_B, R0);
      for (const IncrementRows& rows : {kThrustAndTorqueRows, kTorqueRows}) {
        const IncrementContraction c = increment_contraction(blind_mismatch(ca, s, w), rows);
        EXPECT_TRUE(c.contracts()) << to_string(s) << " " << allocation::to_string(p) << " rho " << c.spectral_radius;
        auto& [rho, set] = worst[std::string(allocation::to_string(p)) + (rows[0] ? " thrust+torque" : " torque")];
        if (c.spectral_radius > rho) rho = c.spectral_radius, set = s;
      }
    }
  }
  for (const auto& [what, v] : worst) {
    std::cout << "max rho((I - Lambda)_SS) " << what << ": " << v.first << " at " << to_string(v.second) << "\n";
  }
  EXPECT_EQ(controllable, 32);   // campaign_ft.yaml: 8 single + 24 double failures
  EXPECT_EQ(uncontrollable, 4);  // the minimal cut sets of size 2, eq. (47)
}

TEST(IndiStability, ARankDeficientRemainderDoesNotContract) {
  // Four rotors of the reference octorotor left in a line-symmetric set
  // that cannot produce one axis: Lambda is singular, rho = 1.
  const CompiledAirframe ca = compile_airframe_file(HAMR_SOURCE_DIR "/airframes/octo_ppnnppnn.urdf");
  const allocation::AllocationWeights identity{Eigen::VectorXd::Ones(8), Eigen::VectorXd::Ones(8), false};
  // Rotors 1, 2, 5, 6 (all P) left: no negative yaw torque, rank 3.
  const RotorSet failed = (RotorSet{1} << 2) | (RotorSet{1} << 3) | (RotorSet{1} << 6) | (RotorSet{1} << 7);
  const IncrementContraction c = increment_contraction(blind_mismatch(ca, failed, identity), kThrustAndTorqueRows);
  EXPECT_FALSE(c.contracts());
  EXPECT_NEAR(c.spectral_radius, 1.0, 1e-9);
}

}  // namespace
}  // namespace hamr::control
