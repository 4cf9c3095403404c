// Meshes (series modules of the RBD, paper Fig. 3), Algorithm 2 (relaxed
// Birnbaum importance, Fig. 10) and the Graphviz drawing of the RBD.

#include "hamr/reliability/rbd.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "octorotor_sets.hpp"

namespace hamr::reliability {
namespace {

using test::paths38;  // minimal path sets (38)
using test::S;

std::size_t count(const std::string& hay, const std::string& needle) {
  std::size_t c = 0;
  for (std::size_t pos = hay.find(needle); pos != std::string::npos; pos = hay.find(needle, pos + 1)) ++c;
  return c;
}

// Fig. 3 / Section 7.3: meshes {1,2,5,6} and {3,4,7,8}, chains {1,5},{2,6} and {3,7},{4,8}.
TEST(Meshes, OctorotorHasTwoMeshes) {
  const auto phi = StructureFunction::from_path_sets(8, paths38());
  const auto m = meshes(phi);
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[0].rotors, S({1, 2, 5, 6}));
  EXPECT_EQ(m[1].rotors, S({3, 4, 7, 8}));
  EXPECT_EQ(m[0].chains, (std::vector<RotorSet>{S({1, 5}), S({2, 6})}));
  EXPECT_EQ(m[1].chains, (std::vector<RotorSet>{S({3, 7}), S({4, 8})}));
}

// Series: n meshes of one rotor, each one chain. Parallel: one mesh.
TEST(Meshes, SeriesAndParallel) {
  const auto series = meshes(StructureFunction::from_path_sets(4, {all_rotors(4)}));
  ASSERT_EQ(series.size(), 4u);
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(series[static_cast<std::size_t>(i)].rotors, RotorSet{1} << i);
    EXPECT_EQ(series[static_cast<std::size_t>(i)].chains, std::vector<RotorSet>{RotorSet{1} << i});
  }
  const auto parallel = meshes(StructureFunction::from_path_sets(3, {1u, 2u, 4u}));
  ASSERT_EQ(parallel.size(), 1u);
  EXPECT_EQ(parallel[0].rotors, all_rotors(3));
  EXPECT_EQ(parallel[0].chains, (std::vector<RotorSet>{1u, 2u, 4u}));
}

// The bridge has no series decomposition: one mesh whose chains are its paths.
TEST(Meshes, BridgeIsOneMesh) {
  const std::vector<RotorSet> paths = {S({1, 4}, 5), S({2, 5}, 5), S({1, 3, 5}, 5), S({2, 3, 4}, 5)};
  const auto phi = StructureFunction::from_path_sets(5, paths);
  const auto m = meshes(phi);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0].rotors, all_rotors(5));
  EXPECT_EQ(m[0].chains, phi.min_path_sets());
}

// Irrelevant rotors belong to no mesh.
TEST(Meshes, IrrelevantRotorInNoMesh) {
  const auto m = meshes(StructureFunction::from_path_sets(10, paths38()));
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[0].rotors | m[1].rotors, all_rotors(8));
}

// For random structures the meshes partition the relevant rotors and Phi =
// prod_M Phi_M(chains of M) on every state (the series decomposition); each
// minimal cut set lies inside one mesh.
TEST(Meshes, RandomStructuresFactorise) {
  std::mt19937 rng(3);
  for (int n = 4; n <= 10; ++n) {
    for (int trial = 0; trial < 10; ++trial) {
      // Build a structure with a known series split: a random block on the
      // low rotors in series with a random block on the high rotors.
      const int split = 1 + static_cast<int>(rng() % static_cast<unsigned>(n - 1));
      auto block = [&](int lo, int hi) {
        std::vector<RotorSet> ps;
        const int k = 1 + static_cast<int>(rng() % 4u);
        for (int q = 0; q < k; ++q) {
          RotorSet p = 0;
          while (p == 0) {
            for (int i = lo; i < hi; ++i) {
              if (rng() % 2u) p |= RotorSet{1} << i;
            }
          }
          ps.push_back(p);
        }
        return ps;
      };
      const auto A = block(0, split), B = block(split, n);
      std::vector<RotorSet> paths;
      for (RotorSet a : A) {
        for (RotorSet b : B) paths.push_back(a | b);
      }
      const auto phi = StructureFunction::from_path_sets(n, paths);
      const auto ms = meshes(phi);
      RotorSet relevant = 0, covered = 0;
      for (RotorSet p : phi.min_path_sets()) relevant |= p;
      for (std::size_t k = 0; k < ms.size(); ++k) {
        EXPECT_EQ(covered & ms[k].rotors, 0u) << "meshes overlap";
        covered |= ms[k].rotors;
        if (k > 0) {
          EXPECT_LT(std::countr_zero(ms[k - 1].rotors), std::countr_zero(ms[k].rotors));
        }
      }
      EXPECT_EQ(covered, relevant);
      EXPECT_GE(ms.size(), 2u);  // at least the split we built in
      for (RotorSet c : phi.min_cut_sets()) {
        EXPECT_EQ(std::count_if(ms.begin(), ms.end(), [c](const Mesh& m) { return is_subset(c, m.rotors); }), 1);
      }
      for (RotorSet up = 0; up <= all_rotors(n); ++up) {
        bool product = true;
        for (const Mesh& m : ms) {
          product =
              product && std::any_of(m.chains.begin(), m.chains.end(), [up](RotorSet ch) { return is_subset(ch, up); });
        }
        ASSERT_EQ(product, phi(up)) << to_string(up);
      }
    }
  }
}

// Algorithm 2: rotor 1 DOWN relaxes mesh {1,2,5,6} (R = 1 there, switch Sw1 of
// Fig. 10 closed), so rotors 1,2,5,6 lose all importance, and the other mesh
// keeps the importance plain (41) gives with R1 = R2 = R5 = R6 = 1.
TEST(RelaxedImportance, Algorithm2RotorOneDown) {
  const auto phi = StructureFunction::from_path_sets(8, paths38());
  const auto ms = meshes(phi);
  const std::vector<double> R = {0.0, 0.95, 0.89, 0.97, 0.94, 1.0, 1.0, 0.72};  // Table 3, rotor 1 faulty
  std::vector<double> scratch(8), I_B(8), plain(8);
  relaxed_importance(phi, ms, R, S({1}), scratch, I_B);
  // Exactly 0 in exact arithmetic (chain {2,6} keeps the relaxed mesh up); 1e-15 is rounding.
  for (int r : {1, 2, 5, 6}) EXPECT_NEAR(I_B[static_cast<std::size_t>(r - 1)], 0.0, 1e-15) << "rotor " << r;
  auto R_relaxed = R;
  for (int r : {1, 2, 5, 6}) R_relaxed[static_cast<std::size_t>(r - 1)] = 1.0;
  phi.birnbaum(R_relaxed, plain);
  for (int r : {3, 4, 7, 8}) {
    EXPECT_NEAR(I_B[static_cast<std::size_t>(r - 1)], plain[static_cast<std::size_t>(r - 1)], 1e-15) << "rotor " << r;
    EXPECT_GT(I_B[static_cast<std::size_t>(r - 1)], 0.0);
  }
  // Mesh {3,4,7,8} alone: I_B,3 = R7 (1 - R4 R8) with mesh 1 at R = 1.
  EXPECT_NEAR(I_B[2], R[6] * (1.0 - R[3] * R[7]), 1e-15);
  for (std::size_t i = 0; i < 8; ++i) EXPECT_EQ(scratch[i], R_relaxed[i]);

  // Without Algorithm 2 rotors 2 and 6 dominate (Section 7.3).
  phi.birnbaum(R, plain);
  EXPECT_GT(plain[1], plain[2]);
  EXPECT_GT(plain[5], plain[3]);
}

TEST(RelaxedImportance, NoDownEqualsBirnbaumAndBothMeshesDown) {
  const auto phi = StructureFunction::from_path_sets(8, paths38());
  const auto ms = meshes(phi);
  std::mt19937 rng(48);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  std::vector<double> R(8), scratch(8), I_B(8), plain(8);
  for (int trial = 0; trial < 20; ++trial) {
    for (double& r : R) r = U(rng);
    relaxed_importance(phi, ms, R, 0, scratch, I_B);
    phi.birnbaum(R, plain);
    for (std::size_t i = 0; i < 8; ++i) EXPECT_EQ(I_B[i], plain[i]);
    // A DOWN rotor in each mesh (rotor 6 and rotor 8): everything relaxed, all I_B = 0.
    relaxed_importance(phi, ms, R, S({6, 8}), scratch, I_B);
    for (std::size_t i = 0; i < 8; ++i) EXPECT_NEAR(I_B[i], 0.0, 1e-15);
  }
  std::vector<double> R7(7);
  EXPECT_THROW(relaxed_importance(phi, ms, R7, 0, scratch, I_B), std::invalid_argument);
  EXPECT_THROW(relaxed_importance(phi, ms, R, 0, R7, I_B), std::invalid_argument);
}

// Fig. 3 drawn automatically: one cluster per mesh, each rotor once per chain.
TEST(RbdDot, OctorotorStructure) {
  const auto phi = StructureFunction::from_path_sets(8, paths38());
  const auto ms = meshes(phi);
  const std::string dot = rbd_dot(phi, ms, "PPNNPPNN \"octorotor\"");
  EXPECT_EQ(dot.rfind("graph rbd {", 0), 0u);
  EXPECT_NE(dot.find("rankdir=LR"), std::string::npos);
  EXPECT_NE(dot.find("label=\"PPNNPPNN \\\"octorotor\\\"\""), std::string::npos);
  EXPECT_EQ(count(dot, "subgraph cluster_mesh"), 2u);
  EXPECT_NE(dot.find("mesh {1,2,5,6}"), std::string::npos);
  EXPECT_NE(dot.find("mesh {3,4,7,8}"), std::string::npos);
  for (int r = 1; r <= 8; ++r) EXPECT_EQ(count(dot, "[label=\"r" + std::to_string(r) + "\"]"), 1u) << r;
  EXPECT_EQ(count(dot, "\"in\" --"), 2u);                      // two chains leave the left terminal
  EXPECT_EQ(count(dot, "-- \"out\""), 2u);                     // two chains reach the right terminal
  EXPECT_EQ(count(dot, "-- \"j1\";"), 2u);                     // mesh 1 ends at the junction
  EXPECT_EQ(count(dot, "\"j1\" --"), 2u);                      // mesh 2 starts there
  EXPECT_EQ(dot, rbd_dot(phi, ms, "PPNNPPNN \"octorotor\""));  // deterministic
}

// General fallback: the bridge is one mesh; rotor 3 is in two chains, rotors 1,2,4,5 in two each.
TEST(RbdDot, BridgeSingleMesh) {
  const std::vector<RotorSet> paths = {S({1, 4}, 5), S({2, 5}, 5), S({1, 3, 5}, 5), S({2, 3, 4}, 5)};
  const auto phi = StructureFunction::from_path_sets(5, paths);
  const std::string dot = rbd_dot(phi, meshes(phi), "bridge");
  EXPECT_EQ(count(dot, "subgraph cluster_mesh"), 1u);
  for (int r = 1; r <= 5; ++r) EXPECT_EQ(count(dot, "[label=\"r" + std::to_string(r) + "\"]"), 2u) << r;
  EXPECT_EQ(count(dot, "\"in\" --"), 4u);
  EXPECT_EQ(count(dot, "-- \"out\""), 4u);
  EXPECT_EQ(dot.find("\"j1\""), std::string::npos);
  EXPECT_THROW(rbd_dot(phi, {}, "x"), std::invalid_argument);
}

// Graphviz accepts the output (skipped when `dot` is not installed).
TEST(RbdDot, GraphvizAcceptsIt) {
  if (std::system("command -v dot > /dev/null 2>&1") != 0) GTEST_SKIP() << "dot not on PATH";
  const auto phi = StructureFunction::from_path_sets(8, paths38());
  const std::string base = std::string(HAMR_BINARY_DIR) + "/tests/reliability/rbd_octorotor";
  {
    std::ofstream f(base + ".dot");
    f << rbd_dot(phi, meshes(phi), "PPNNPPNN octorotor (38)");
  }
  const std::string cmd = "dot -Tsvg '" + base + ".dot' -o '" + base + ".svg' 2> '" + base + ".err'";
  EXPECT_EQ(std::system(cmd.c_str()), 0);
  std::ifstream err(base + ".err");
  const std::string messages((std::istreambuf_iterator<char>(err)), std::istreambuf_iterator<char>());
  EXPECT_EQ(messages, "");
  std::ifstream svg(base + ".svg");
  const std::string s((std::istreambuf_iterator<char>(svg)), std::istreambuf_iterator<char>());
  EXPECT_NE(s.find("<svg"), std::string::npos);
  EXPECT_EQ(count(s, "class=\"cluster\""), 2u);
}

// A mesh of more than kMaxDrawnMeshBoxes boxes is drawn grouped: one box with
// its rotors, chain and cut-set counts and its smallest cut sets; a small
// mesh in series with it is still drawn chain by chain; Graphviz accepts it.
TEST(RbdDot, LargeMeshIsDrawnGrouped) {
  // A 5-out-of-12 block (its chains: the C(12, 5) = 792 5-subsets of rotors 1..12, 3960 boxes;
  // its minimal cut sets: the C(12, 8) = 495 8-subsets) in series with the mesh of the two
  // chains {13, 15} and {14, 16}.
  std::vector<RotorSet> big;
  for (RotorSet s = 0; s < (RotorSet{1} << 12); ++s) {
    if (set_size(s) == 5) big.push_back(s);
  }
  std::vector<RotorSet> paths;
  for (RotorSet b : big) {
    for (RotorSet m : {S({13, 15}, 16), S({14, 16}, 16)}) paths.push_back(b | m);
  }
  const auto phi = StructureFunction::from_path_sets(16, paths);
  const auto ms = meshes(phi);
  ASSERT_EQ(ms.size(), 2u);
  const std::string dot = rbd_dot(phi, ms, "grouped");
  EXPECT_NE(dot.find("\"m1\" [label=\"mesh {1,2,3,4,5,6,7,8,9,10,11,12}\\n792 parallel chains of 5 rotors (not "
                     "drawn)\\n495 minimal cut sets of 8 rotors:\\n{1,2,3,4,5,6,7,8}, "),
            std::string::npos)
      << dot;
  EXPECT_NE(dot.find("subgraph cluster_mesh2"), std::string::npos);
  EXPECT_EQ(dot.find("cluster_mesh1"), std::string::npos);
  EXPECT_EQ(count(dot, "[label=\"r"), 4u);  // the small mesh's two chains of two rotors
  if (std::system("command -v dot > /dev/null 2>&1") != 0) GTEST_SKIP() << "dot not on PATH";
  const std::string base = std::string(HAMR_BINARY_DIR) + "/tests/reliability/rbd_grouped";
  {
    std::ofstream f(base + ".dot");
    f << dot;
  }
  const std::string cmd = "dot -Tsvg '" + base + ".dot' -o '" + base + ".svg' 2> '" + base + ".err'";
  EXPECT_EQ(std::system(cmd.c_str()), 0);
  std::ifstream err(base + ".err");
  const std::string messages((std::istreambuf_iterator<char>(err)), std::istreambuf_iterator<char>());
  EXPECT_EQ(messages, "");
}

}  // namespace
}  // namespace hamr::reliability
