#include "hamr/reliability/rbd.hpp"

#include <algorithm>
#include <bit>
#include <cstddef>
#include <sstream>
#include <stdexcept>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/connected_components.hpp>

#include "hamr/core/escape.hpp"

namespace hamr::reliability {

std::vector<Mesh> meshes(const StructureFunction& phi) {
  const int n = phi.rotor_count();
  using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS>;
  Graph g(static_cast<std::size_t>(n));
  // Two rotors sharing a minimal cut set are in the same mesh; a star from the
  // cut's first rotor connects the whole cut.
  for (RotorSet c : phi.min_cut_sets()) {
    const int first = std::countr_zero(c);
    for (RotorSet s = c & (c - 1u); s != 0; s &= s - 1u) {
      boost::add_edge(static_cast<std::size_t>(first), static_cast<std::size_t>(std::countr_zero(s)), g);
    }
  }
  std::vector<int> component(static_cast<std::size_t>(n));
  const int count = static_cast<int>(boost::connected_components(g, component.data()));

  RotorSet relevant = 0;
  for (RotorSet p : phi.min_path_sets()) relevant |= p;

  std::vector<RotorSet> groups(static_cast<std::size_t>(count), 0);
  for (int i = 0; i < n; ++i) {
    if (contains(relevant, i))
      groups[static_cast<std::size_t>(component[static_cast<std::size_t>(i)])] |= RotorSet{1} << i;
  }
  std::vector<Mesh> out;
  for (RotorSet m : groups) {
    if (m == 0) continue;
    Mesh mesh;
    mesh.rotors = m;
    std::vector<RotorSet> restricted;
    restricted.reserve(phi.min_path_sets().size());
    for (RotorSet p : phi.min_path_sets()) restricted.push_back(p & m);
    mesh.chains = minimal_sets(std::move(restricted));
    sort_lexicographic(mesh.chains);
    out.push_back(std::move(mesh));
  }
  std::sort(out.begin(), out.end(),
            [](const Mesh& a, const Mesh& b) { return std::countr_zero(a.rotors) < std::countr_zero(b.rotors); });
  return out;
}

void relaxed_importance(const StructureFunction& phi, const std::vector<Mesh>& meshes, std::span<const double> R,
                        RotorSet down, std::span<double> scratch, std::span<double> I_B) {
  const auto n = static_cast<std::size_t>(phi.rotor_count());
  if (R.size() != n || scratch.size() != n || I_B.size() != n) {
    throw std::invalid_argument("relaxed_importance: R, scratch and I_B must have the rotor count " +
                                std::to_string(n) + " as size");
  }
  std::copy(R.begin(), R.end(), scratch.begin());
  for (const Mesh& m : meshes) {
    if ((m.rotors & down) == 0) continue;
    if (!is_subset(m.rotors, all_rotors(static_cast<int>(n)))) {
      throw std::invalid_argument("relaxed_importance: mesh " + to_string(m.rotors) +
                                  " holds a rotor outside the structure");
    }
    for (RotorSet s = m.rotors; s != 0; s &= s - 1u) scratch[static_cast<std::size_t>(std::countr_zero(s))] = 1.0;
  }
  phi.birnbaum(scratch, I_B);
}

namespace {

/// Size range "a" or "a-b" of a family of sets.
std::string size_range(const std::vector<RotorSet>& sets) {
  int lo = kMaxRotors + 1, hi = 0;
  for (RotorSet s : sets) lo = std::min(lo, set_size(s)), hi = std::max(hi, set_size(s));
  return lo == hi ? std::to_string(lo) : std::to_string(lo) + "-" + std::to_string(hi);
}

/// The label of a mesh drawn grouped (rbd.hpp), lines joined by DOT's \n.
std::string grouped_label(const StructureFunction& phi, const Mesh& mesh) {
  std::vector<RotorSet> cuts;
  for (RotorSet c : phi.min_cut_sets()) {
    if (is_subset(c, mesh.rotors)) cuts.push_back(c);
  }
  std::stable_sort(cuts.begin(), cuts.end(), [](RotorSet a, RotorSet b) { return set_size(a) < set_size(b); });
  std::string label = "mesh " + to_string(mesh.rotors) + "\\n" + std::to_string(mesh.chains.size()) +
                      " parallel chains of " + size_range(mesh.chains) + " rotors (not drawn)\\n" +
                      std::to_string(cuts.size()) + " minimal cut sets of " + size_range(cuts) + " rotors";
  const std::size_t shown = std::min<std::size_t>(cuts.size(), 8);
  for (std::size_t i = 0; i < shown; ++i)
    label += (i == 0 ? ":\\n" : (i % 4 == 0 ? ",\\n" : ", ")) + to_string(cuts[i]);
  if (shown < cuts.size()) label += ", ...";
  return label;
}

}  // namespace

std::string rbd_dot(const StructureFunction& phi, const std::vector<Mesh>& meshes, const std::string& title) {
  if (meshes.empty()) throw std::invalid_argument("rbd_dot: no mesh to draw");
  const int n = phi.rotor_count();
  std::ostringstream o;
  o << "graph rbd {\n"
    << "  graph [rankdir=LR, label=" << dot_string(title) << ", labelloc=t, fontname=\"Helvetica\"];\n"
    << "  node [shape=box, fontname=\"Helvetica\"];\n"
    << "  \"in\" [shape=circle, label=\"in\", width=0.3];\n"
    << "  \"out\" [shape=circle, label=\"out\", width=0.3];\n";
  const std::size_t M = meshes.size();
  for (std::size_t k = 1; k < M; ++k) o << "  \"j" << k << "\" [shape=point, width=0.08];\n";
  for (std::size_t k = 0; k < M; ++k) {
    const Mesh& mesh = meshes[k];
    if (mesh.rotors == 0 || !is_subset(mesh.rotors, all_rotors(n)) || mesh.chains.empty()) {
      throw std::invalid_argument("rbd_dot: mesh " + std::to_string(k + 1) + " is empty or outside the structure");
    }
    const std::string left = k == 0 ? "\"in\"" : "\"j" + std::to_string(k) + "\"";
    const std::string right = k + 1 == M ? "\"out\"" : "\"j" + std::to_string(k + 1) + "\"";
    std::size_t boxes = 0;
    for (RotorSet c : mesh.chains) boxes += static_cast<std::size_t>(set_size(c));
    if (boxes > kMaxDrawnMeshBoxes) {
      // The label holds rotor numbers, words and DOT's line break \n only (no name): quoted as is.
      o << "  \"m" << k + 1 << "\" [label=\"" << grouped_label(phi, mesh) << "\", style=dashed];\n"
        << "  " << left << " -- \"m" << k + 1 << "\" -- " << right << ";\n";
      continue;
    }
    o << "  subgraph cluster_mesh" << k + 1 << " {\n"
      << "    label=" << dot_string("mesh " + to_string(mesh.rotors)) << ";\n"
      << "    style=dashed;\n";
    for (std::size_t c = 0; c < mesh.chains.size(); ++c) {
      for (int r : numbers(mesh.chains[c])) {
        o << "    \"m" << k + 1 << "c" << c + 1 << "r" << r << "\" [label=\"r" << r << "\"];\n";
      }
    }
    o << "  }\n";
    for (std::size_t c = 0; c < mesh.chains.size(); ++c) {
      o << "  " << left;
      for (int r : numbers(mesh.chains[c])) o << " -- \"m" << k + 1 << "c" << c + 1 << "r" << r << "\"";
      o << " -- " << right << ";\n";
    }
  }
  o << "}\n";
  return o.str();
}

}  // namespace hamr::reliability
