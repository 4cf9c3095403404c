#pragma once
/// @file generated_header.hpp
/// C++ code generation: one self-contained header per airframe with the
/// compiled data as constexpr constants (B_str, rotor data, path sets, cut
/// sets, meshes, the structure polynomial (40)) and allocation-free,
/// constexpr functions R_S (40), I_B (41) and the relaxed I_B of Algorithm 2.
/// Namespace hamr::airframes::NAME. Depends only on <array> and <cstdint>.

#include <string>

#include "hamr/compiler/compiled_airframe.hpp"

namespace hamr::codegen {

/// A C++ identifier made from the airframe name ([A-Za-z0-9_], not starting
/// with a digit). Throws hamr::InputError if nothing usable is left.
std::string identifier(const std::string& name);

/// The header text.
std::string generate_header(const CompiledAirframe& c);

}  // namespace hamr::codegen
