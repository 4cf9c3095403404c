// The per-control-step kernels (run every 0.05 s) must not allocate: this
// test counts calls of the global operator new around them.

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <vector>

#include "hamr/reliability/component_reliability.hpp"
#include "hamr/reliability/rbd.hpp"
#include "hamr/reliability/structure_function.hpp"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace hamr::reliability {
namespace {

TEST(HotPaths, NoHeapAllocation) {
  const std::vector<RotorSet> paths = {from_numbers({1, 3, 5, 7}, 8), from_numbers({2, 4, 6, 8}, 8),
                                       from_numbers({2, 3, 6, 7}, 8), from_numbers({1, 4, 5, 8}, 8)};
  const auto phi = StructureFunction::from_path_sets(8, paths);
  const auto ms = meshes(phi);
  std::vector<double> R = {0.83, 0.95, 0.89, 0.97, 0.94, 1.0, 1.0, 0.72}, scratch(8), I_B(8);
  Eigen::VectorXd R0 = Eigen::Map<Eigen::VectorXd>(R.data(), 8);
  ComponentReliability cr(ReliabilityParameters{}, R0, Eigen::VectorXd::Constant(8, 24.33));
  Eigen::VectorXd u = Eigen::VectorXd::Constant(8, 9.81);

  const long before = g_allocations.load();
  double sum = 0.0;
  for (int k = 0; k < 100; ++k) {
    sum += phi.reliability(R);
    phi.birnbaum(R, I_B);
    relaxed_importance(phi, ms, R, RotorSet{1}, scratch, I_B);
    u[k % 8] += 0.1;
    cr.step(0.05, u);
  }
  const long after = g_allocations.load();
  EXPECT_EQ(after - before, 0);
  EXPECT_GT(sum, 0.0);
  // The counter works: a vector allocates.
  std::vector<double> v(16, sum);
  EXPECT_GT(g_allocations.load(), after);
  EXPECT_EQ(v[15], sum);
}

}  // namespace
}  // namespace hamr::reliability
