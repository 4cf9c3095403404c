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

/// The C++ identifier (the namespace name) made from the airframe name: every
/// character outside [A-Za-z0-9_] becomes '_', runs of '_' one '_' ("__" is
/// reserved), "a_" before a leading digit, "a" before a leading "_X"; a C++
/// keyword or alternative token, `std`, a predefined GNU-mode macro (linux,
/// unix, i386), a name without a lower-case letter (the spelling of macros:
/// NULL, EOF, CHAR_BIT, INT8_MAX, NDEBUG, ...) or a lower-case macro of the
/// standard library or glibc (errno, assert, stdin, offsetof, va_arg, ...)
/// gets a trailing '_' (robot "int" -> namespace int_, "NULL" -> NULL_).
/// Throws hamr::InputError(file, "robot name", ...) if nothing usable is
/// left (robot "....").
std::string identifier(const std::string& name, const std::string& file = "");

/// The header text.
std::string generate_header(const CompiledAirframe& c);

}  // namespace hamr::codegen
