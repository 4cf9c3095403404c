/// The generated header of an airframe whose structure function is evaluated
/// by its decision diagram (tests/data/large_airframes/ring20_tw5.urdf: 20
/// relevant rotors, no polynomial): kStructureNodes is the library's node
/// array, and R_S and I_B of the header equal the library's (the same passes)
/// at random reliabilities; I_B,i = R_S(1_i) - R_S(0_i), eq. (41).
#include <gtest/gtest.h>

#include <hamr/airframes/ring20_tw5.hpp>
#include <random>
#include <span>
#include <string>
#include <vector>

#include "hamr/compiler/compiled_airframe.hpp"

namespace {

namespace gen = hamr::airframes::ring20_tw5;

TEST(GeneratedDiagram, EqualsTheLibrary) {
  const hamr::CompiledAirframe c =
      hamr::compile_airframe_file(std::string(HAMR_SOURCE_DIR) + "/tests/data/large_airframes/ring20_tw5.urdf");
  ASSERT_TRUE(c.structure.has_value());
  ASSERT_FALSE(c.structure->evaluates_polynomial());
  EXPECT_EQ(gen::kStructureTerms.size(), 0u);  // not expanded: 20 relevant rotors
  const auto& nodes = c.structure->diagram().nodes();
  ASSERT_EQ(gen::kStructureNodes.size(), nodes.size());
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    ASSERT_EQ(gen::kStructureNodes[k].var, nodes[k].var) << k;
    ASSERT_EQ(gen::kStructureNodes[k].low, nodes[k].low) << k;
    ASSERT_EQ(gen::kStructureNodes[k].high, nodes[k].high) << k;
  }
  EXPECT_EQ(gen::kStructureRoot, c.structure->diagram().root());
  std::mt19937 rng(41);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  gen::Reliabilities R{}, I{};
  std::vector<double> lib(R.size());
  for (int trial = 0; trial < 5; ++trial) {
    for (double& r : R) r = U(rng);
    EXPECT_EQ(gen::R_S(R), c.system_reliability(R));
    gen::I_B(R, I);
    c.structure->birnbaum(R, lib);
    for (std::size_t i = 0; i < R.size(); ++i) {
      EXPECT_EQ(I[i], lib[i]) << "rotor " << i + 1;
      auto R1 = R, R0 = R;
      R1[i] = 1.0;
      R0[i] = 0.0;
      EXPECT_NEAR(I[i], gen::R_S(R1) - gen::R_S(R0), 1e-12) << "rotor " << i + 1;
    }
  }
  EXPECT_EQ(gen::R_S(R = {}), 0.0);
  R.fill(1.0);
  EXPECT_EQ(gen::R_S(R), 1.0);
}

}  // namespace
