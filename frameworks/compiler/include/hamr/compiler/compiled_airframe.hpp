#pragma once
/// @file compiled_airframe.hpp
/// The airframe compiler: from an airframe (URDF) to everything the
/// health-aware flight stack needs (paper Sections 2, 4 and 5):
///   1. B_str (4 x n) and the 6 x n wrench map (eq. (29) for the reference);
///   2. the ACAI of all rotors and after every single failure (Du et al. 2015);
///   3. the controllable quadrotor subsets and the minimal path and cut sets of
///      the controllability structure function, at the rated thrust limit and
///      without an upper limit;
///   4. the reliability block diagram of Section 5.1: path sets = controllable
///      quadrotor subsets (eq. (38)), structure function (39) expanded into
///      (40), its minimal cut sets and its meshes (series modules).
/// Every verdict follows one rule with one band per airframe
/// (docs/verdict_rule.md, hamr/controllability/verdict_band.hpp): the
/// default band, or the one of CompileOptions::margin.
/// Everything here is data: the compiled airframe never changes in flight.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "hamr/airframe/airframe.hpp"
#include "hamr/airframe/urdf_loader.hpp"
#include "hamr/controllability/enumeration.hpp"
#include "hamr/controllability/symmetry.hpp"
#include "hamr/core/input_limits.hpp"
#include "hamr/reliability/rbd.hpp"
#include "hamr/reliability/structure_function.hpp"

namespace hamr {

/// Where the RBD path sets came from.
enum class RbdSource {
  ControllableQuadrotors,  ///< the paper's choice (Section 5.1): controllable 4-rotor subsets
  MinimalPathSets,         ///< no controllable quadrotor: the rated minimal path sets instead
  None,                    ///< nothing is controllable: no RBD (R_S = 0)
};
const char* to_string(RbdSource s);

/// Options of the compiler.
struct CompileOptions {
  /// epsilon [N] of the verdict rule (hamr compile --margin); empty: the
  /// default 6 delta F of verdict_band.hpp.
  std::optional<double> margin;
  /// The most orbits of rotor sets each enumeration visits (controllability::enumerate_structure).
  std::size_t max_orbits = controllability::kMaxEnumeratedOrbits;
};

struct CompiledAirframe {
  Airframe airframe;

  controllability::VerdictBand band;        ///< the band every verdict below used
  bool margin_overridden = false;           ///< band from CompileOptions::margin
  controllability::RotorSymmetry symmetry;  ///< the symmetry group the enumeration used

  controllability::Assessment healthy;                      ///< all rotors
  std::vector<controllability::Assessment> single_failure;  ///< rotor i removed
  std::vector<RotorSet> controllable_quadrotors;            ///< lexicographic
  std::vector<RotorSet> boundary_quadrotors;                ///< 4-rotor sets on the boundary, lexicographic
  controllability::StructureSets rated;                     ///< u in [0, u_max]
  controllability::StructureSets unbounded;                 ///< u in [0, inf)

  RbdSource rbd_source = RbdSource::None;
  std::optional<reliability::StructureFunction> structure;  ///< (39)-(40); empty when None
  std::vector<reliability::Mesh> meshes;                    ///< series modules of the RBD

  int rotor_count() const { return airframe.rotor_count(); }
  /// R_S for component reliabilities R (0 when there is no RBD).
  double system_reliability(std::span<const double> R) const;
};

/// The most rotors compile_airframe accepts (hamr/core/input_limits.hpp).
/// What binds first is the size of the controllability structure: the orbits
/// the enumeration visits (CompileOptions::max_orbits) and the nodes of the
/// structure function's decision diagram (bdd::kMaxBuildNodes).
inline constexpr int kMaxCompiledRotors = limits::kMaxCompiledRotors;

/// Compiles a loaded airframe. Uncontrollable airframes are valid results.
/// Throws hamr::InputError (naming airframe.source_file) for more than
/// kMaxCompiledRotors rotors, for a controllability structure beyond the
/// limits above, for numbers outside the verdicts' domain (B_str, u_max or
/// m g not finite or above 2^100 in magnitude) and for a margin outside
/// [0, F/4).
CompiledAirframe compile_airframe(Airframe airframe, const CompileOptions& options = {});

/// Loads (hamr::load_airframe) and compiles; throws hamr::InputError on bad input.
CompiledAirframe compile_airframe_file(const std::string& urdf_path, const LoadOptions& options = {},
                                       const CompileOptions& compile = {});

}  // namespace hamr
