#include "hamr/compiler/compiled_airframe.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "hamr/controllability/acai.hpp"
#include "hamr/controllability/enumeration.hpp"
#include "hamr/core/error.hpp"

namespace hamr {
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

namespace {

/// The verdicts' numeric domain (hamr::exact and the ACAI accept finite numbers of magnitude
/// <= 2^100): a property of the input, reported as bad input naming the file.
void check_verdict_domain(const Airframe& a) {
  constexpr double kLimit = 0x1p100;
  const auto bad = [&](const std::string& what) {
    throw InputError(a.source_file, "robot '" + a.name + "'",
                     what + " is not a finite number of magnitude <= 2^100 (about 1.27e30)");
  };
  const double hover = a.mass * a.gravity;
  if (!(std::isfinite(hover) && std::abs(hover) <= kLimit)) bad("the hover thrust m g");
  for (int k = 0; k < a.rotor_count(); ++k) {
    const Rotor& r = a.rotors[static_cast<std::size_t>(k)];
    if (!(std::isfinite(r.u_max) && r.u_max <= kLimit)) bad("u_max of rotor " + std::to_string(r.number));
    for (int i = 0; i < 4; ++i) {
      const double v = a.B_str(i, k);
      if (!(std::isfinite(v) && std::abs(v) <= kLimit)) bad("the B_str column of rotor " + std::to_string(r.number));
    }
  }
}

}  // namespace

CompiledAirframe compile_airframe(Airframe airframe, const CompileOptions& options) {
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
                         std::to_string(kMaxCompiledRotors));
  }
  check_verdict_domain(a);
  if (options.margin) {
    try {
      c.band = controllability::band_with_margin(a, *options.margin);
    } catch (const std::invalid_argument& e) {
      throw InputError(a.source_file, "--margin", e.what());
    }
    c.margin_overridden = true;
  } else {
    c.band = controllability::default_band(a);
  }
  const controllability::VerdictBand& band = c.band;
  const RotorSet all = all_rotors(n);

  c.healthy = controllability::assess(a, all, ThrustLimit::Rated, band);
  c.single_failure.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    c.single_failure.push_back(controllability::assess(a, all & ~(RotorSet{1} << i), ThrustLimit::Rated, band));
  }
  // One verdict per orbit of the symmetry group (symmetric sets have equal verdicts).
  c.symmetry = controllability::RotorSymmetry::of(a, band);
  try {
    controllability::QuadrotorSets quads = controllability::quadrotor_sets(a, band, c.symmetry);
    c.controllable_quadrotors = std::move(quads.controllable);
    c.boundary_quadrotors = std::move(quads.boundary);
    c.rated = controllability::enumerate_structure(a, ThrustLimit::Rated, band, c.symmetry, options.max_orbits);
    c.unbounded = controllability::enumerate_structure(a, ThrustLimit::Unbounded, band, c.symmetry, options.max_orbits);

    // Section 5.1: the RBD is built on the controllable quadrotor configurations.
    if (!c.controllable_quadrotors.empty()) {
      c.rbd_source = RbdSource::ControllableQuadrotors;
      c.structure = reliability::StructureFunction::from_path_sets(n, c.controllable_quadrotors);
    } else if (!c.rated.min_path_sets.empty()) {
      c.rbd_source = RbdSource::MinimalPathSets;
      c.structure = reliability::StructureFunction::from_path_sets(n, c.rated.min_path_sets);
    }
  } catch (const std::length_error& e) {
    // A size limit of the enumeration or of the decision diagram (docs/input_limits.md): a property of the input.
    throw InputError(a.source_file, "robot '" + a.name + "'",
                     "has " + std::to_string(n) + " rotors whose controllability structure is too large: " + e.what());
  }
  if (c.structure) c.meshes = reliability::meshes(*c.structure);
  return c;
}

CompiledAirframe compile_airframe_file(const std::string& urdf_path, const LoadOptions& options,
                                       const CompileOptions& compile) {
  return compile_airframe(load_airframe(urdf_path, options), compile);
}

}  // namespace hamr
