#pragma once
/// @file rbd.hpp
/// The reliability block diagram of a structure function: its series modules
/// ("meshes", paper Fig. 3 and Algorithm 2), the relaxed importance of
/// Algorithm 2, and an automatic Graphviz drawing.
///
/// Meshes: Phi = AND over minimal cut sets of (OR of their rotors). Grouping
/// the cut sets by the connected components of the graph "two rotors share a
/// minimal cut set" (Boost.Graph) splits Phi into independent blocks in
/// series; no finer series split exists, since every cut set of a series
/// system lies inside one block. For the reference octorotor the meshes are
/// {1,2,5,6} and {3,4,7,8}. Inside a mesh M the block is Phi_M, whose minimal
/// path sets (the chains) are the minimal sets of {P intersect M : P minimal
/// path}; Phi = prod_M Phi_M.

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "hamr/reliability/structure_function.hpp"

namespace hamr::reliability {

/// One series module of the RBD: its rotors and, inside it, the parallel of
/// series chains (the path sets restricted to the mesh, minimal, lexicographic).
struct Mesh {
  RotorSet rotors = 0;
  std::vector<RotorSet> chains;
};

/// The finest series decomposition of phi, meshes ordered by their smallest rotor.
/// Rotors that appear in no path set (irrelevant) belong to no mesh.
std::vector<Mesh> meshes(const StructureFunction& phi);

/// Algorithm 2 ("I_B soft computing"): every mesh that holds a DOWN rotor
/// (eq. (48): faulty or R_i <= R_th) has the reliabilities of all its rotors
/// set to 1, then I_B is computed by (41). R, I_B have size n. down is the set
/// of DOWN rotors (bit i = rotor index i); a DOWN rotor in no mesh changes
/// nothing. R is copied into scratch, which receives the relaxed
/// reliabilities. Allocation-free. Throws std::invalid_argument when R,
/// scratch or I_B do not have size n.
void relaxed_importance(const StructureFunction& phi, const std::vector<Mesh>& meshes, std::span<const double> R,
                        RotorSet down, std::span<double> scratch, std::span<double> I_B);

/// The most rotor boxes (sum of its chains' lengths) a mesh is drawn with;
/// a larger mesh is drawn grouped. Above every shipped airframe's (456 for
/// dodeca_y12's one mesh); Graphviz lays such a drawing out in well under a
/// second, while a 20-rotor ring's some 30 000 boxes take it minutes.
inline constexpr std::size_t kMaxDrawnMeshBoxes = 600;

/// Graphviz DOT source of the RBD: a series of meshes, each a parallel of
/// series chains (Fig. 3); with a single mesh this is the parallel of the
/// path chains. Terminals "in" and "out", meshes in series from left to right
/// joined at junction points, one dashed cluster per mesh, one box labelled
/// "r<number>" per rotor and chain (a rotor in several chains appears once per
/// chain); rankdir=LR; `title` is the graph label. A mesh of more than
/// kMaxDrawnMeshBoxes boxes is drawn grouped: one box holding its rotors, the
/// number and lengths of its chains, the number and sizes of its minimal cut
/// sets and its smallest cut sets (at most 8), in the same series. Deterministic. Throws
/// std::invalid_argument for an empty mesh list or a mesh outside the structure.
std::string rbd_dot(const StructureFunction& phi, const std::vector<Mesh>& meshes, const std::string& title);

}  // namespace hamr::reliability
