// The per-step methods CascadeController::outer() and inner() must not touch
// the heap (project rule: no heap allocation in per-step hot paths). The
// global operator new of this test executable counts allocations.

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "hamr/control/cascade_controller.hpp"

namespace {
std::atomic<long> g_allocations{0};
}

void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace hamr::control {
namespace {

TEST(CascadeControllerNoAlloc, OuterAndInnerDoNotAllocate) {
  const CascadeController c(8.0, 9.81, Eigen::Vector3d(0.15, 0.15, 0.4));
  CascadeController::State x = CascadeController::State::LinSpaced(12, -0.3, 0.4);
  const PositionReference pref{5.0, -3.0, 0.2, 0.1};
  AttitudeReference aref;
  aref.z = 10.0;
  aref.psi = 3.0;
  const long before = g_allocations.load();
  double sink = 0.0;
  for (int k = 0; k < 1000; ++k) {
    x[5] = 0.01 * k;
    const Eigen::Vector2d tilt = c.outer(x, pref);
    aref.phi = tilt[0];
    aref.theta = tilt[1];
    sink += c.inner(x, aref).sum();
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_TRUE(std::isfinite(sink));
  // Sanity: the counter works.
  const long mark = g_allocations.load();
  // (a direct call to ::operator new, which the compiler may not elide)
  ::operator delete(::operator new(sizeof(double)));
  EXPECT_EQ(g_allocations.load() - mark, 1);
}

}  // namespace
}  // namespace hamr::control
