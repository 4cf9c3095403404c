#include "hamr/compiler/compiled_airframe.hpp"

#include <string>
#include <utility>

#include "hamr/controllability/acai.hpp"
#include "hamr/core/error.hpp"

namespace hamr {
namespace {

/// enumerate_structure (hamr/controllability/enumeration.hpp) visits up to 2^n rotor subsets
/// and accepts at most 20 rotors.
constexpr int kMaxCompiledRotors = 20;

}  // namespace

const char* to_string(RbdSource s) {
  switch (s) {
    case RbdSource::ControllableQuadrotors: return "controllable_quadrotors";
    case RbdSource::MinimalPathSets: return "min_path_sets_rated";
    case RbdSource::None: break;
  }
  return "none";
}

double CompiledAirframe::system_reliability(std::span<const double> R) const {
  return structure ? structure->reliability(R) : 0.0;
}

CompiledAirframe compile_airframe(Airframe airframe) {
  using controllability::ThrustLimit;
  CompiledAirframe c;
  c.airframe = std::move(airframe);
  const Airframe& a = c.airframe;
  const int n = a.rotor_count();
  if (n > kMaxCompiledRotors) {
    // A property of the input (the loader accepts any rotor count >= 4): report it as bad input
    // naming the file, not as an internal std::invalid_argument from the enumeration.
    throw InputError(a.source_file, "robot '" + a.name + "'",
                     "has " + std::to_string(n) + " rotors; the airframe compiler handles at most " +
                         std::to_string(kMaxCompiledRotors) + " (it enumerates rotor subsets)");
  }
  const RotorSet all = all_rotors(n);

  c.healthy = controllability::assess(a, all, ThrustLimit::Rated);
  c.single_failure.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    c.single_failure.push_back(controllability::assess(a, all & ~(RotorSet{1} << i), ThrustLimit::Rated));
  }
  c.controllable_quadrotors = controllability::controllable_quadrotors(a);
  c.rated = controllability::enumerate_structure(a, ThrustLimit::Rated);
  c.unbounded = controllability::enumerate_structure(a, ThrustLimit::Unbounded);

  // Section 5.1: the RBD is built on the controllable quadrotor configurations.
  if (!c.controllable_quadrotors.empty()) {
    c.rbd_source = RbdSource::ControllableQuadrotors;
    c.structure = reliability::StructureFunction::from_path_sets(n, c.controllable_quadrotors);
  } else if (!c.rated.min_path_sets.empty()) {
    c.rbd_source = RbdSource::MinimalPathSets;
    c.structure = reliability::StructureFunction::from_path_sets(n, c.rated.min_path_sets);
  }
  if (c.structure) c.meshes = reliability::meshes(*c.structure);
  return c;
}

CompiledAirframe compile_airframe_file(const std::string& urdf_path, const LoadOptions& options) {
  return compile_airframe(load_airframe(urdf_path, options));
}

}  // namespace hamr
