// The only translation unit of hamr that includes BuDDy (see diagram_builder.hpp).
#include "hamr/bdd/diagram_builder.hpp"

#include <bdd.h>

#include <mutex>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

namespace hamr::bdd {
namespace {

std::mutex& buddy_mutex() {
  static std::mutex m;
  return m;
}

/// BuDDy's error code of the current build (its default handler exits the process).
int g_error = 0;
void record_error(int code) {
  if (g_error == 0) g_error = code;
}

/// One BuDDy session: bdd_init .. bdd_done under the mutex. Every ::bdd
/// handle must be destroyed before the session ends.
class Session {
 public:
  explicit Session(int n) : lock_(buddy_mutex()) {
    g_error = 0;
    bdd_error_hook(record_error);
    if (bdd_init(100000, 10000) < 0) throw std::runtime_error("BuDDy: bdd_init failed");
    bdd_gbc_hook(nullptr);  // no garbage collection messages on stdout
    bdd_resize_hook(nullptr);
    bdd_setmaxnodenum(kMaxBuildNodes);
    bdd_setmaxincrease(1 << 20);
    bdd_setvarnum(n);
  }
  ~Session() { bdd_done(); }
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  void check() const {
    if (g_error == 0) return;
    const std::string what = std::string("BuDDy: ") + bdd_errstring(g_error);
    if (g_error == BDD_NODENUM || g_error == BDD_MEMORY) {
      throw std::length_error(what + " (more than " + std::to_string(kMaxBuildNodes) + " nodes)");
    }
    throw std::runtime_error(what);
  }

 private:
  std::lock_guard<std::mutex> lock_;
};

/// OR of the cubes of sets[lo, hi), as a balanced tree (smaller intermediate diagrams).
::bdd union_of(std::span<const RotorSet> sets, std::size_t lo, std::size_t hi) {
  if (hi - lo == 1) {
    ::bdd cube = bddtrue;
    // Highest rotor first: each AND puts a new top node over the cube so far.
    for (int i = kMaxRotors - 1; i >= 0; --i) {
      if (contains(sets[lo], i)) cube &= bdd_ithvar(i);
    }
    return cube;
  }
  const std::size_t mid = lo + (hi - lo) / 2;
  return union_of(sets, lo, mid) | union_of(sets, mid, hi);
}

/// The reachable nodes of f in post-order (children first) into `nodes`.
std::uint32_t export_node(const ::bdd& f, std::unordered_map<int, std::uint32_t>& index, std::vector<Node>& nodes) {
  if (f == bddfalse) return kFalse;
  if (f == bddtrue) return kTrue;
  if (const auto it = index.find(f.id()); it != index.end()) return it->second;
  const std::uint32_t low = export_node(bdd_low(f), index, nodes);
  const std::uint32_t high = export_node(bdd_high(f), index, nodes);
  nodes.push_back(Node{bdd_var(f), low, high});
  const auto k = static_cast<std::uint32_t>(nodes.size() - 1);
  index.emplace(f.id(), k);
  return k;
}

}  // namespace

DecisionDiagram diagram_of_path_sets(int n, std::span<const RotorSet> sets) {
  if (n < 1 || n > kMaxRotors) {
    throw std::invalid_argument("diagram_of_path_sets: rotor count " + std::to_string(n) + " outside [1, " +
                                std::to_string(kMaxRotors) + "]");
  }
  for (RotorSet s : sets) {
    if (!is_subset(s, all_rotors(n))) {
      throw std::invalid_argument("diagram_of_path_sets: set " + to_string(s) + " holds a rotor outside 1.." +
                                  std::to_string(n));
    }
  }
  std::vector<Node> nodes(2);
  std::uint32_t root = kFalse;
  {
    Session session(n);
    {
      const ::bdd f = sets.empty() ? bddfalse : union_of(sets, 0, sets.size());
      session.check();
      std::unordered_map<int, std::uint32_t> index;
      root = export_node(f, index, nodes);
    }
    session.check();
  }
  return DecisionDiagram(n, std::move(nodes), root);
}

}  // namespace hamr::bdd
