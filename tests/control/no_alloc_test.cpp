// The per-step methods CascadeController::outer() and inner() must not touch
// the heap (project rule: no heap allocation in per-step hot paths).
// hamr::test::MallocCounter (tests/support) counts malloc-family calls, which
// include every global operator new.

#include <gtest/gtest.h>

#include <cmath>
#include <new>

#include "hamr/control/cascade_controller.hpp"
#include "reference_vehicle.hpp"
#include "malloc_counter.hpp"

namespace hamr::control {
namespace {

TEST(CascadeControllerNoAlloc, OuterAndInnerDoNotAllocate) {
  if (!hamr::test::malloc_counting_supported()) GTEST_SKIP() << "allocation counting needs glibc and no sanitizer";
  const CascadeController c(hamr::control::test::kMass, hamr::control::test::kG, hamr::control::test::kInertia);
  CascadeController::State x = CascadeController::State::LinSpaced(12, -0.3, 0.4);
  const PositionReference pref{5.0, -3.0, 0.2, 0.1};
  AttitudeReference aref;
  aref.z = 10.0;
  aref.psi = 3.0;
  long allocations = 0;
  double sink = 0.0;
  {
    hamr::test::MallocCounter counter;
    for (int k = 0; k < 1000; ++k) {
      x[5] = 0.01 * k;
      const Eigen::Vector2d tilt = c.outer(x, pref);
      aref.phi = tilt[0];
      aref.theta = tilt[1];
      sink += c.inner(x, aref).sum();
    }
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_TRUE(std::isfinite(sink));
  // Sanity: the counter works. libstdc++'s operator new calls malloc once.
  {
    hamr::test::MallocCounter counter;
    // (a direct call to ::operator new, which the compiler may not elide)
    ::operator delete(::operator new(sizeof(double)));
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 1);
}

}  // namespace
}  // namespace hamr::control
