// Links the reference octorotor by name (hamr_add_airframe in CMake) and uses
// only its generated header: no hamr library, no allocation.
#include <cstdio>
#include <hamr/airframes/octo_ppnnppnn.hpp>

namespace af = hamr::airframes::octo_ppnnppnn;

int main() {
  // Initial reliabilities of Table 3.
  constexpr af::Reliabilities R0 = {0.83, 0.95, 0.89, 0.97, 0.94, 1.0, 1.0, 0.72};
  constexpr double rs = af::R_S(R0);  // evaluated at compile time
  af::Reliabilities ib{};
  af::I_B(R0, ib);
  std::printf("%s: %d rotors, R_S(R0) = %.6f\n", af::kName, af::kRotorCount, rs);
  for (int i = 0; i < af::kRotorCount; ++i) std::printf("  I_B,%d = %.6f\n", i + 1, ib[static_cast<std::size_t>(i)]);
  af::Reliabilities relaxed{};
  af::I_B_relaxed(R0, /*rotor 1 DOWN*/ 0x1u, relaxed);
  std::printf("after rotor 1 fails (Algorithm 2): I_B,2 = %.6f, I_B,3 = %.6f\n", relaxed[1], relaxed[2]);
  return 0;
}
