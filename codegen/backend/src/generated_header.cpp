#include "hamr/codegen/generated_header.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <regex>
#include <sstream>
#include <string_view>
#include <system_error>

#include "hamr/core/error.hpp"
#include "hamr/core/escape.hpp"
#include "hamr/core/number.hpp"

namespace hamr::codegen {
namespace {

/// Shortest round-trip decimal of v, always a valid double literal.
std::string literal(double v) {
  if (v == 0.0) return "0.0";
  char buf[64];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  std::string s(buf, end);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

std::string mask(RotorSet s) {
  std::ostringstream o;
  o << "0x" << std::hex << s << "u";
  return o.str();
}

template <class Range, class F>
std::string join(const Range& r, F f, const char* sep = ", ") {
  std::string out;
  bool first = true;
  for (const auto& x : r) {
    if (!first) out += sep;
    out += f(x);
    first = false;
  }
  return out;
}

std::string cpp_vec3(const Eigen::Vector3d& v) {
  // Appended piecewise: `"{" + std::string` trips GCC 12's false -Wrestrict.
  std::string out("{");
  out.append(literal(v.x())).append(", ").append(literal(v.y())).append(", ").append(literal(v.z()));
  return out.append("}");
}

std::string set_array(const char* name, const char* doc, std::vector<RotorSet> sets) {
  sort_lexicographic(sets);
  std::string out = "/// " + std::string(doc) + "\ninline constexpr std::array<RotorSet, " +
                    std::to_string(sets.size()) + "> " + name + " = {";
  out += join(sets, [](RotorSet s) { return mask(s) + " /*" + to_string(s) + "*/"; });
  return out + "};\n";
}

/// C++20 keywords and alternative tokens (a namespace cannot be named so),
/// and `std` (inside namespace ...::std, the header's std::array would name it).
bool reserved_word(std::string_view id) {
  static constexpr std::array<std::string_view, 96> words = {
      "alignas", "alignof", "and", "and_eq", "asm", "auto", "bitand", "bitor", "bool", "break", "case", "catch", "char",
      "char8_t", "char16_t", "char32_t", "class", "compl", "concept", "const", "consteval", "constexpr", "constinit",
      "const_cast", "continue", "co_await", "co_return", "co_yield", "decltype", "default", "delete", "do", "double",
      "dynamic_cast", "else", "enum", "explicit", "export", "extern", "false", "float", "for", "friend", "goto", "if",
      "inline", "int", "long", "mutable", "namespace", "new", "noexcept", "not", "not_eq", "nullptr", "operator", "or",
      "or_eq", "private", "protected", "public", "register", "reinterpret_cast", "requires", "return", "short",
      "signed", "sizeof", "static", "static_assert", "static_cast", "struct", "switch", "template", "this",
      "thread_local", "throw", "true", "try", "typedef", "typeid", "typename", "union", "unsigned", "using", "virtual",
      "void", "volatile", "wchar_t", "while", "xor", "xor_eq", "std",
      // predefined object-like macros of GCC and Clang in GNU mode (-std=gnu++20, CMake's default)
      "linux", "unix", "i386"};
  return std::find(words.begin(), words.end(), id) != words.end();
}

/// A macro name of the C and C++ standard libraries (and of glibc and
/// POSIX, which g++ exposes by default through _GNU_SOURCE): the generated
/// namespace must not be one, since any header included before ours may
/// define it (NULL, EOF, EXIT_SUCCESS, CHAR_BIT, INFINITY, errno, assert,
/// stdin, ...). Macros are spelled in capitals by convention, so every
/// identifier without a lower-case letter counts as one (this also covers a
/// project's own -DDEBUG or -DNDEBUG), as does one that starts with a word
/// in capitals and an underscore (glibc's SYS_open, M_PIf, L_tmpnam) and
/// <cinttypes>' PRId64, SCNu8, ...; the lower-case macros of the standard
/// library and of glibc are listed. tests/codegen/output_safety_test.cpp
/// checks the rule against every macro the compiler defines.
bool macro_name(const std::string& id) {
  if (id.find_first_of("abcdefghijklmnopqrstuvwxyz") == std::string::npos) return true;
  static const std::regex capital_prefix("[A-Z][A-Z0-9]*_[A-Za-z0-9_]*|(PRI|SCN)[A-Za-z0-9]*");
  if (std::regex_match(id, capital_prefix)) return true;
  static const std::regex lower_case_macros(
      "errno|assert|assert_perror|stdin|stdout|stderr|offsetof|setjmp|sigsetjmp|va_(arg|copy|end|start)|"
      "math_errhandling|alloca|strdupa|strndupa|issubnormal|sigmask|sched_priority|sa_(handler|sigaction)|"
      "si_[a-z_]+|sigev_notify_[a-z_]+|(be|le)(16|32|64)toh|hto(be|le)(16|32|64)|"
      "timer(add|clear|cmp|isset|sub)|pthread_cleanup_[a-z_]+|major|minor|makedev");
  return std::regex_match(id, lower_case_macros);
}

}  // namespace

std::string identifier(const std::string& name, const std::string& file) {
  std::string id;
  for (char ch : name) {
    const char c = (std::isalnum(static_cast<unsigned char>(ch)) || ch == '_') ? ch : '_';
    if (c == '_' && !id.empty() && id.back() == '_') continue;  // "__" is reserved to the implementation
    id += c;
  }
  if (id.empty() || id.find_first_not_of('_') == std::string::npos) {
    throw InputError(file, "robot name",
                     quote(name) +
                         " cannot be turned into a C++ identifier (the generated header's namespace): give "
                         "the robot a name with a letter or a digit");
  }
  if (std::isdigit(static_cast<unsigned char>(id.front()))) id = "a_" + id;
  if (id.size() > 1 && id[0] == '_' && std::isupper(static_cast<unsigned char>(id[1]))) id = "a" + id;  // "_X" reserved
  if (reserved_word(id) || macro_name(id)) id += '_';
  return id;
}

namespace {

/// The structure function's decision diagram (hamr/bdd/decision_diagram.hpp)
/// and R_S, I_B by its two passes (hamr/reliability/structure_function.hpp):
/// what the generated header evaluates when the library does.
std::string diagram_functions(const bdd::DecisionDiagram& d) {
  std::ostringstream h;
  h << "/// The structure function (39) as its reduced ordered binary decision diagram: node k\n"
    << "/// tests rotor index var (bit var of a RotorSet); its children low (rotor failed) and\n"
    << "/// high (rotor working) are node indices below k; nodes 0 and 1 are the terminals 0 and 1.\n"
    << "struct Node {\n  int var;\n  std::uint32_t low;\n  std::uint32_t high;\n};\n"
    << "inline constexpr std::array<Node, " << d.nodes().size() << "> kStructureNodes = {{";
  for (std::size_t k = 0; k < d.nodes().size(); ++k) {
    const bdd::Node& v = d.nodes()[k];
    h << (k ? ", " : "") << "{" << v.var << ", " << v.low << ", " << v.high << "}";
  }
  h << "}};\n"
    << "inline constexpr std::uint32_t kStructureRoot = " << d.root() << ";\n\n";
  h << R"(/// System reliability R_S(R) (the value of (40)): P(k) = (1 - R_var) P(low) + R_var P(high)
/// bottom-up, R_S = P(root). Allocation-free (a stack array of one double per node).
constexpr double R_S(const Reliabilities& R) noexcept {
  std::array<double, kStructureNodes.size()> P{};
  P[1] = 1.0;
  for (std::size_t k = 2; k < kStructureNodes.size(); ++k) {
    const Node& v = kStructureNodes[k];
    const double r = R[static_cast<std::size_t>(v.var)];
    P[k] = (1.0 - r) * P[v.low] + r * P[v.high];
  }
  return P[kStructureRoot];
}

/// Birnbaum importance I_B,i = dR_S/dR_i, eq. (41): T(k), the probability of reaching node k
/// from the root, top-down; I_B,i = sum over the nodes testing i of T(k) (P(high) - P(low)).
constexpr void I_B(const Reliabilities& R, Reliabilities& out) noexcept {
  for (double& v : out) v = 0.0;
  std::array<double, kStructureNodes.size()> P{}, T{};
  P[1] = 1.0;
  for (std::size_t k = 2; k < kStructureNodes.size(); ++k) {
    const Node& v = kStructureNodes[k];
    const double r = R[static_cast<std::size_t>(v.var)];
    P[k] = (1.0 - r) * P[v.low] + r * P[v.high];
  }
  T[kStructureRoot] = 1.0;
  for (std::size_t k = kStructureRoot; k >= 2; --k) {
    const Node& v = kStructureNodes[k];
    const auto i = static_cast<std::size_t>(v.var);
    out[i] += T[k] * (P[v.high] - P[v.low]);
    T[v.low] += T[k] * (1.0 - R[i]);
    T[v.high] += T[k] * R[i];
  }
}

)";
  return h.str();
}

}  // namespace

std::string generate_header(const CompiledAirframe& c) {
  const Airframe& a = c.airframe;
  const int n = a.rotor_count();
  const std::string id = identifier(a.name, a.source_file);
  std::ostringstream h;
  // Names go into // comments: one printable line (hamr::printable, escape.hpp).
  const auto one_line = [](const std::string& text) { return printable(text); };
  h << "// Generated by `hamr compile` from "
    << (a.source_file.empty() ? std::string("<in-memory airframe>") : one_line(a.source_file)) << ". Do not edit.\n"
    << "// Airframe '" << one_line(a.name) << "': " << n << " rotors. Data and functions follow Salazar et al. 2020:\n"
    << "// B_str eq. (29), path sets (38), structure polynomial (40), Birnbaum importance (41), Algorithm 2.\n"
    << "#pragma once\n\n#include <array>\n#include <cstdint>\n\n"
    << "namespace hamr::airframes::" << id << " {\n\n"
    << "inline constexpr char kName[] = \"" << id << "\";\n"
    << "inline constexpr int kRotorCount = " << n << ";\n"
    << "inline constexpr double kMass = " << literal(a.mass) << ";  // [kg]\n"
    << "inline constexpr double kGravity = " << literal(a.gravity) << ";  // [m/s^2]\n"
    << "inline constexpr std::array<double, 3> kCenterOfMass = " << cpp_vec3(a.com) << ";  // base frame [m]\n"
    << "/// Composite inertia about the centre of mass, base axes [kg m^2].\n"
    << "inline constexpr std::array<std::array<double, 3>, 3> kInertia = {{" << cpp_vec3(a.inertia.row(0).transpose())
    << ", " << cpp_vec3(a.inertia.row(1).transpose()) << ", " << cpp_vec3(a.inertia.row(2).transpose()) << "}};\n\n";

  h << "/// Effectiveness matrix B_str, eq. (29): rows T, tau_x, tau_y, tau_z per newton of rotor thrust.\n"
    << "inline constexpr std::array<std::array<double, kRotorCount>, 4> kBStr = {{\n";
  for (int r = 0; r < 4; ++r) {
    h << "    {";
    for (int k = 0; k < n; ++k) h << (k ? ", " : "") << literal(a.B_str(r, k));
    h << "},\n";
  }
  h << "}};\n";
  auto per_rotor = [&](const char* name, const char* doc, auto f) {
    h << "/// " << doc << "\ninline constexpr std::array<double, kRotorCount> " << name << " = {"
      << join(a.rotors, [&](const Rotor& r) { return literal(f(r)); }) << "};\n";
  };
  per_rotor("kUMax", "Rated thrust limit per rotor [N].", [](const Rotor& r) { return r.u_max; });
  per_rotor("kThrustFactor", "k_b per rotor [N s^2].", [](const Rotor& r) { return r.k_b; });
  per_rotor("kYawRatio", "k_d / k_b per rotor [m].", [](const Rotor& r) { return r.yaw_ratio; });
  per_rotor("kPropellerInertia", "J_p per rotor [kg m^2].", [](const Rotor& r) { return r.J_p; });
  h << "/// +1: CW rotor (P, positive reaction torque), -1: CCW rotor (N).\n"
    << "inline constexpr std::array<int, kRotorCount> kReactionSign = {"
    << join(a.rotors, [](const Rotor& r) { return std::string(r.spin == Spin::CW ? "+1" : "-1"); }) << "};\n"
    << "inline constexpr std::array<std::array<double, 3>, kRotorCount> kRotorPosition = {{"
    << join(a.rotors, [](const Rotor& r) { return cpp_vec3(r.position); }) << "}};\n"
    << "inline constexpr std::array<std::array<double, 3>, kRotorCount> kRotorAxis = {{"
    << join(a.rotors, [](const Rotor& r) { return cpp_vec3(r.axis); }) << "}};\n\n";

  const auto boolean = [](bool b) { return std::string(b ? "true" : "false"); };
  h << "/// The verdict rule (docs/verdict_rule.md): controllable iff rank 4 and ACAI > kVerdictMargin;\n"
    << "/// |ACAI| <= kVerdictMargin is the boundary (ACAI 0, not controllable); normalised column\n"
    << "/// volumes <= kVolumeTolerance count as dependent.\n"
    << "inline constexpr double kVerdictMargin = " << literal(c.band.margin) << ";  // epsilon [N]\n"
    << "inline constexpr double kVolumeTolerance = " << literal(c.band.volume) << ";  // rho\n\n";
  h << "/// Available control authority index (Du et al. 2015) [N]: all rotors, and rotor i removed.\n"
    << "inline constexpr double kAcaiHealthy = " << literal(c.healthy.acai) << ";\n"
    << "inline constexpr bool kHealthyControllable = " << boolean(c.healthy.controllable) << ";\n"
    << "inline constexpr std::array<double, kRotorCount> kAcaiSingleFailure = {"
    << join(c.single_failure, [](const auto& s) { return literal(s.acai); }) << "};\n"
    << "inline constexpr std::array<bool, kRotorCount> kSingleFailureControllable = {"
    << join(c.single_failure, [&](const auto& s) { return boolean(s.controllable); }) << "};\n"
    << "/// Single failures decided on the boundary (|ACAI| <= kVerdictMargin).\n"
    << "inline constexpr std::array<bool, kRotorCount> kSingleFailureBoundary = {"
    << join(c.single_failure, [&](const auto& s) { return boolean(s.boundary); }) << "};\n\n";

  h << "/// Rotor sets as bit masks: bit i is rotor number i + 1.\nusing RotorSet = std::uint32_t;\n";
  h << set_array("kControllableQuadrotors", "Controllable 4-rotor subsets at the rated limit (eq. (38)).",
                 c.controllable_quadrotors);
  h << set_array("kBoundaryQuadrotors", "4-rotor subsets on the boundary (not controllable by the verdict rule).",
                 c.boundary_quadrotors);
  h << set_array("kRatedMinPathSets", "Minimal path sets of controllability, rated limit.", c.rated.min_path_sets);
  h << set_array("kRatedMinCutSets", "Minimal cut sets of controllability, rated limit.", c.rated.min_cut_sets);
  h << set_array("kUnboundedMinCutSets", "Minimal cut sets of controllability, no upper limit (eq. (47)).",
                 c.unbounded.min_cut_sets);
  std::vector<RotorSet> paths, cuts, meshes;
  if (c.structure) {
    paths = c.structure->min_path_sets();
    cuts = c.structure->min_cut_sets();
  }
  for (const auto& m : c.meshes) meshes.push_back(m.rotors);
  h << set_array("kPathSets", "Path sets of the reliability block diagram (Section 5.1).", paths);
  h << set_array("kRbdMinCutSets", "Minimal cut sets of the reliability block diagram.", cuts);
  h << set_array("kMeshes", "Meshes: the series modules of the RBD (Algorithm 2).", meshes);

  h << "\n/// One monomial coefficient * prod_{i in rotors} R_i of the structure polynomial (40).\n"
    << "struct Term {\n  RotorSet rotors;\n  std::int64_t coefficient;\n};\n";
  const std::size_t nterms = c.structure ? c.structure->terms().size() : 0;
  h << "inline constexpr std::array<Term, " << nterms << "> kStructureTerms = {{";
  if (c.structure) {
    h << join(c.structure->terms(), [](const reliability::Term& t) {
      std::string term("{");
      return term.append(mask(t.rotors)).append(", ").append(std::to_string(t.coefficient)).append("}");
    });
  }
  h << "}};\n\n";

  h << "using Reliabilities = std::array<double, kRotorCount>;\n\n";
  if (!c.structure || c.structure->evaluates_polynomial()) {
    h << R"(/// System reliability R_S(R), eq. (40). Allocation-free.
constexpr double R_S(const Reliabilities& R) noexcept {
  double sum = 0.0;
  for (const Term& t : kStructureTerms) {
    double p = static_cast<double>(t.coefficient);
    for (int i = 0; i < kRotorCount; ++i) {
      if ((t.rotors >> i) & 1u) p *= R[static_cast<std::size_t>(i)];
    }
    sum += p;
  }
  return sum;
}

/// Birnbaum importance I_B,i = dR_S/dR_i = R_S(1_i) - R_S(0_i), eq. (41), in closed form.
constexpr void I_B(const Reliabilities& R, Reliabilities& out) noexcept {
  for (double& v : out) v = 0.0;
  for (const Term& t : kStructureTerms) {
    for (int i = 0; i < kRotorCount; ++i) {
      if (!((t.rotors >> i) & 1u)) continue;
      double p = static_cast<double>(t.coefficient);
      for (int j = 0; j < kRotorCount; ++j) {
        if (j != i && ((t.rotors >> j) & 1u)) p *= R[static_cast<std::size_t>(j)];
      }
      out[static_cast<std::size_t>(i)] += p;
    }
  }
}

)";
  } else {
    h << diagram_functions(c.structure->diagram());
  }
  h << R"(/// Algorithm 2: every mesh holding a DOWN rotor (eq. (48)) gets reliability 1
/// for all its rotors, then I_B by (41).
constexpr void I_B_relaxed(const Reliabilities& R, RotorSet down, Reliabilities& out) noexcept {
  Reliabilities relaxed = R;
  for (RotorSet mesh : kMeshes) {
    if (mesh & down) {
      for (int i = 0; i < kRotorCount; ++i) {
        if ((mesh >> i) & 1u) relaxed[static_cast<std::size_t>(i)] = 1.0;
      }
    }
  }
  I_B(relaxed, out);
}

)";
  h << "}  // namespace hamr::airframes::" << id << "\n";
  return h.str();
}

}  // namespace hamr::codegen
