// The per-control-step kernels (run every 0.05 s) must not allocate: this
// test counts heap allocations (malloc family, which includes every global
// operator new) around them with hamr::test::MallocCounter (tests/support).

#include <gtest/gtest.h>

#include <vector>

#include "hamr/reliability/component_reliability.hpp"
#include "hamr/reliability/rbd.hpp"
#include "hamr/reliability/structure_function.hpp"
#include "malloc_counter.hpp"

namespace hamr::reliability {
namespace {

TEST(HotPaths, NoHeapAllocation) {
  if (!hamr::test::malloc_counting_supported()) GTEST_SKIP() << "allocation counting needs glibc and no sanitizer";
  const std::vector<RotorSet> paths = {from_numbers({1, 3, 5, 7}, 8), from_numbers({2, 4, 6, 8}, 8),
                                       from_numbers({2, 3, 6, 7}, 8), from_numbers({1, 4, 5, 8}, 8)};
  const auto phi = StructureFunction::from_path_sets(8, paths);
  const auto ms = meshes(phi);
  std::vector<double> R = {0.83, 0.95, 0.89, 0.97, 0.94, 1.0, 1.0, 0.72}, scratch(8), I_B(8);
  Eigen::VectorXd R0 = Eigen::Map<Eigen::VectorXd>(R.data(), 8);
  // Both readings of (36), with failure rates high enough that every rotor
  // crosses R_th inside the loop (the split step), one rotor faulty, and the
  // thrusts taken from a matrix column (the calibration's replay).
  ReliabilityParameters average, constant;
  average.lambda0 = constant.lambda0 = 0.1;
  constant.reading = LoadReading::TimeConstant;
  ComponentReliability cr(average, R0, Eigen::VectorXd::Constant(8, 24.33));
  ComponentReliability cr2(constant, R0, Eigen::VectorXd::Constant(8, 24.33));
  cr2.set_faulty(3);
  Eigen::VectorXd u = Eigen::VectorXd::Constant(8, 9.81);
  Eigen::MatrixXd history = Eigen::MatrixXd::Constant(8, 100, 9.81);

  long allocations = 0;
  double sum = 0.0;
  {
    hamr::test::MallocCounter counter;
    for (int k = 0; k < 100; ++k) {
      sum += phi.reliability(R);
      phi.birnbaum(R, I_B);
      relaxed_importance(phi, ms, R, RotorSet{1}, scratch, I_B);
      u[k % 8] += 0.1;
      cr.step(0.05, u);
      history(k % 8, k) += 0.2;
      cr2.step(0.05, history.col(k));
    }
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 0);
  for (int i = 0; i < 8; ++i) {
    EXPECT_GT(cr.maintenance_time(i), 0.0) << "rotor " << i + 1 << " crossed R_th inside the loop";
    if (i != 3) {
      EXPECT_GT(cr2.maintenance_time(i), 0.0) << "rotor " << i + 1;
    }
  }
  EXPECT_GT(sum, 0.0);
  // The counter works: a vector allocates.
  {
    hamr::test::MallocCounter counter;
    std::vector<double> v(16, sum);
    allocations = counter.count();
    EXPECT_EQ(v[15], sum);
  }
  EXPECT_GT(allocations, 0);
}

}  // namespace
}  // namespace hamr::reliability
