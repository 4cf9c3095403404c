#include "hamr/codegen/report.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "hamr/codegen/generated_header.hpp"
#include "hamr/core/error.hpp"
#include "hamr/core/escape.hpp"
#include "hamr/core/file_names.hpp"
#include "hamr/core/input_file.hpp"
#include "hamr/core/input_limits.hpp"
#include "hamr/core/process.hpp"

namespace hamr::codegen {
namespace {

using nlohmann::json;

json set_list(std::vector<RotorSet> sets) {
  sort_lexicographic(sets);
  json out = json::array();
  for (RotorSet s : sets) out.push_back(numbers(s));
  return out;
}

json json_vec3(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }

template <int Rows>
json matrix_rows(const Eigen::Matrix<double, Rows, Eigen::Dynamic>& M) {
  json rows = json::array();
  for (int r = 0; r < M.rows(); ++r) {
    json row = json::array();
    for (int k = 0; k < M.cols(); ++k) row.push_back(M(r, k) == 0.0 ? 0.0 : M(r, k));  // no -0
    rows.push_back(row);
  }
  return rows;
}

double clean(double v) { return v == 0.0 ? 0.0 : v; }

/// The boundary flags of sets listed lexicographically (the structure sets are).
json flags(const std::vector<bool>& v) {
  json out = json::array();
  for (bool b : v) out.push_back(b);
  return out;
}

/// The robot name recorded in an earlier report `path`, when it is one.
std::optional<std::string> reported_name(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_symlink(path, ec)) return std::nullopt;  // replaced, never read through
  // Through the input gate: a FIFO, a device or a huge file planted as
  // NAME.json is no report (it is replaced), and reading it never blocks.
  std::string text;
  try {
    text = read_input_file(path.string(), limits::kReportFile);
  } catch (const InputError&) {
    return std::nullopt;
  }
  const json j = json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (!j.is_object() || !j.contains("name") || !j["name"].is_string()) return std::nullopt;
  return j["name"].get<std::string>();
}

int count(const std::vector<bool>& v) { return static_cast<int>(std::count(v.begin(), v.end(), true)); }

json sets_json(const controllability::StructureSets& s) {
  return {{"min_path_sets", set_list(s.min_path_sets)},
          {"min_cut_sets", set_list(s.min_cut_sets)},
          {"min_path_sets_boundary", flags(s.min_path_set_boundary)},
          {"min_cut_sets_boundary", flags(s.min_cut_set_boundary)}};
}

/// Number of boundary decisions among the listed verdicts.
struct BoundaryCounts {
  int healthy = 0, single_failures = 0, quadrotors = 0;
  int rated_path = 0, rated_cut = 0, unbounded_path = 0, unbounded_cut = 0;
  int total() const {
    return healthy + single_failures + quadrotors + rated_path + rated_cut + unbounded_path + unbounded_cut;
  }
};

BoundaryCounts boundary_counts(const CompiledAirframe& c) {
  BoundaryCounts b;
  b.healthy = c.healthy.boundary ? 1 : 0;
  for (const auto& s : c.single_failure) b.single_failures += s.boundary ? 1 : 0;
  b.quadrotors = static_cast<int>(c.boundary_quadrotors.size());
  b.rated_path = count(c.rated.min_path_set_boundary);
  b.rated_cut = count(c.rated.min_cut_set_boundary);
  b.unbounded_path = count(c.unbounded.min_path_set_boundary);
  b.unbounded_cut = count(c.unbounded.min_cut_set_boundary);
  return b;
}

/// The rule in one sentence per clause, for the report.
constexpr const char* kVerdictRule =
    "A rotor set is controllable iff its B_str columns have rank 4 and its ACAI exceeds margin epsilon. "
    "|ACAI| <= epsilon is the boundary: not controllable, ACAI reported as exactly 0, flagged as a boundary "
    "decision. Columns whose normalised volume is <= volume_tolerance rho are dependent. A rank-deficient set "
    "has ACAI -dist(G, attainable set). Without an upper thrust limit: controllable iff rank 4 and G "
    "is farther than epsilon inside the cone of the columns. "
    "epsilon = 6 delta F, rho = 24 delta with delta = 5e-6 (6 significant digits) and "
    "F = m g + sum_k |b_k| u_max,k; a given margin N sets epsilon = N and rho = 4 N / F. See docs/verdict_rule.md.";

}  // namespace

json report_json(const CompiledAirframe& c) {
  const Airframe& a = c.airframe;
  json j;
  j["name"] = a.name;
  j["source"] = a.source_file;
  j["rotor_count"] = a.rotor_count();
  j["mass"] = a.mass;
  j["gravity"] = a.gravity;
  j["center_of_mass"] = json_vec3(a.com);
  json inertia = json::array();
  for (int r = 0; r < 3; ++r) inertia.push_back(json_vec3(a.inertia.row(r).transpose()));
  j["inertia"] = inertia;
  j["hover_thrust"] = a.mass * a.gravity;

  json rotors = json::array();
  for (const Rotor& r : a.rotors) {
    rotors.push_back({{"number", r.number},
                      {"joint", r.joint},
                      {"link", r.link},
                      {"position", json_vec3(r.position)},
                      {"axis", json_vec3(r.axis)},
                      {"spin", to_string(r.spin)},
                      {"k_b", r.k_b},
                      {"yaw_ratio", r.yaw_ratio},
                      {"max_rot_velocity", r.max_rot_velocity},
                      {"u_max", r.u_max},
                      {"J_p", r.J_p}});
  }
  j["rotors"] = rotors;
  j["B_str"] = matrix_rows<4>(a.B_str);
  j["wrench"] = matrix_rows<6>(a.wrench);

  const BoundaryCounts counts = boundary_counts(c);
  j["verdict_rule"] = {{"rule", kVerdictRule},
                       {"margin", c.band.margin},
                       {"volume_tolerance", c.band.volume},
                       {"force_scale", controllability::force_scale(a)},
                       {"data_precision", controllability::kDataPrecision},
                       {"margin_source", c.margin_overridden ? "--margin" : "default"},
                       {"boundary_decisions",
                        {{"total", counts.total()},
                         {"healthy", counts.healthy},
                         {"single_failures", counts.single_failures},
                         {"quadrotors", counts.quadrotors},
                         {"rated_min_path_sets", counts.rated_path},
                         {"rated_min_cut_sets", counts.rated_cut},
                         {"unbounded_min_path_sets", counts.unbounded_path},
                         {"unbounded_min_cut_sets", counts.unbounded_cut}}}};

  json single = json::array();
  json single_ok = json::array();
  json single_boundary = json::array();
  bool exact_used = c.healthy.exact;
  for (const auto& s : c.single_failure) {
    single.push_back(clean(s.acai));
    single_ok.push_back(s.controllable);
    single_boundary.push_back(s.boundary);
    exact_used = exact_used || s.exact;
  }
  j["acai"] = {{"healthy", clean(c.healthy.acai)},
               {"single_failure", single},
               {"healthy_controllable", c.healthy.controllable},
               {"single_failure_controllable", single_ok},
               {"healthy_boundary", c.healthy.boundary},
               {"single_failure_boundary", single_boundary},
               {"exact_verdicts_used", exact_used}};
  j["controllable_quadrotors"] = set_list(c.controllable_quadrotors);
  j["boundary_quadrotors"] = set_list(c.boundary_quadrotors);
  j["controllability"] = {{"rated", sets_json(c.rated)}, {"unbounded", sets_json(c.unbounded)}};

  json rbd;
  rbd["source"] = to_string(c.rbd_source);
  if (c.structure) {
    rbd["path_sets"] = set_list(c.structure->min_path_sets());
    rbd["min_cut_sets"] = set_list(c.structure->min_cut_sets());
    std::vector<RotorSet> mesh_sets;
    for (const auto& m : c.meshes) mesh_sets.push_back(m.rotors);
    rbd["meshes"] = set_list(mesh_sets);
    json chains = json::array();
    for (const auto& m : c.meshes) chains.push_back(set_list(m.chains));
    rbd["mesh_chains"] = chains;
    if (c.structure->has_polynomial()) {
      auto terms = c.structure->terms();
      std::sort(terms.begin(), terms.end(), [](const reliability::Term& x, const reliability::Term& y) {
        return numbers(x.rotors) < numbers(y.rotors);
      });
      json sf = json::array();
      for (const auto& t : terms) sf.push_back({{"rotors", numbers(t.rotors)}, {"coefficient", t.coefficient}});
      rbd["structure_function"] = sf;
    } else {
      rbd["structure_function"] = nullptr;  // not expanded: more than kMaxPolynomialRotors relevant rotors
    }
    rbd["diagram_nodes"] = c.structure->diagram().decision_nodes();
  } else {
    for (const char* key : {"path_sets", "min_cut_sets", "meshes", "mesh_chains", "structure_function"}) {
      rbd[key] = json::array();
    }
    rbd["diagram_nodes"] = 0;
  }
  j["rbd"] = rbd;
  return j;
}

std::string summary(const CompiledAirframe& c) {
  const Airframe& a = c.airframe;
  std::ostringstream s;
  double lift = 0.0;
  for (const Rotor& r : a.rotors) lift += r.u_max * r.axis.z();
  int tolerated = 0;
  for (const auto& f : c.single_failure) tolerated += f.controllable ? 1 : 0;
  char line[256];
  std::snprintf(line, sizeof line, "%s: %d rotors, mass %.4g kg, thrust-to-weight %.3g\n", printable(a.name).c_str(),
                a.rotor_count(), a.mass, lift / (a.mass * a.gravity));
  s << line;
  std::snprintf(line, sizeof line, "  ACAI healthy %.6g N (%s); single failures tolerated: %d of %d\n", c.healthy.acai,
                c.healthy.controllable ? "controllable" : "NOT controllable", tolerated, a.rotor_count());
  s << line;
  s << "  controllable quadrotors: " << c.controllable_quadrotors.size()
    << "; rated min path/cut sets: " << c.rated.min_path_sets.size() << "/" << c.rated.min_cut_sets.size()
    << "; unbounded: " << c.unbounded.min_path_sets.size() << "/" << c.unbounded.min_cut_sets.size() << "\n";
  const BoundaryCounts b = boundary_counts(c);
  std::snprintf(line, sizeof line, "  verdict margin %.3g N (%s), volume tolerance %.3g; boundary decisions: %d",
                c.band.margin, c.margin_overridden ? "--margin" : "default", c.band.volume, b.total());
  s << line;
  if (b.total() > 0) {
    s << " (single failures " << b.single_failures << ", quadrotors " << b.quadrotors << ", rated path/cut sets "
      << b.rated_path << "/" << b.rated_cut << ", unbounded " << b.unbounded_path << "/" << b.unbounded_cut
      << (b.healthy ? ", all rotors" : "") << ")";
  }
  s << "\n";
  s << "  RBD (" << to_string(c.rbd_source) << "): ";
  if (c.structure) {
    s << c.structure->diagram().decision_nodes() << " diagram nodes, ";
    if (c.structure->has_polynomial()) {
      s << c.structure->terms().size() << " terms";
    } else {
      s << "polynomial not expanded";
    }
    s << ", meshes";
    for (const auto& m : c.meshes) s << " " << to_string(m.rotors);
  } else {
    s << "none (no controllable rotor set)";
  }
  s << "\n";
  return s.str();
}

std::string rbd_dot(const CompiledAirframe& c) {
  if (c.structure) return reliability::rbd_dot(*c.structure, c.meshes, c.airframe.name);
  return "graph rbd {\n  label=" +
         dot_string(c.airframe.name + ": no controllable rotor set, no reliability block diagram") + ";\n}\n";
}

WrittenOutputs write_outputs(const CompiledAirframe& c, AtomicOutput& out, bool svg,
                             std::chrono::milliseconds dot_timeout) {
  namespace fs = std::filesystem;
  const std::string& name = c.airframe.name;
  const std::string base = file_name_part(name, c.airframe.source_file, "robot name");
  (void)identifier(name, c.airframe.source_file);  // the header's namespace: refused here, before anything is staged
  // "a b", "a.b" and "a/b" share the file names a_b.*: never replace the
  // outputs of another robot (a case-insensitive file system finds A_B.json too).
  if (const auto earlier = reported_name(out.root() / (base + ".json")); earlier && *earlier != name) {
    throw InputError(c.airframe.source_file, "robot name",
                     "robot '" + printable(name) + "' and robot '" + printable(*earlier) + "' (in " +
                         printable((out.root() / (base + ".json")).string()) + ") map to the same output files " +
                         base + ".*; rename one of them or use another -o");
  }
  WrittenOutputs result;
  auto stage = [&](const std::string& file, const std::string& text) {
    out.write(file, text);
    result.files.push_back(out.root() / file);
  };
  // Names that are not UTF-8 are written with U+FFFD (JSON holds text only).
  stage(base + ".json", report_json(c).dump(2, ' ', false, json::error_handler_t::replace) + "\n");
  stage(base + ".hpp", generate_header(c));
  const std::string dot = rbd_dot(c);
  stage(base + "_rbd.dot", dot);
  if (!svg) return result;
  const std::optional<fs::path> program = find_program("dot");
  if (!program) {
    result.dot_missing = true;
    return result;
  }
  // The DOT text on standard input, the SVG from standard output: no file
  // name reaches dot's command line.
  const ProcessResult r =
      run_process({.argv = {program->string(), "-Tsvg"}, .input = dot, .capture_output = true, .timeout = dot_timeout});
  if (r.timed_out) {
    result.dot_timed_out = r.reason();
    return result;
  }
  if (!r.ok()) {
    throw std::runtime_error(printable((out.root() / (base + "_rbd.svg")).string()) + ": dot failed: " + r.reason());
  }
  stage(base + "_rbd.svg", r.out);
  return result;
}

std::vector<std::filesystem::path> write_outputs(const CompiledAirframe& c, const std::filesystem::path& dir,
                                                 bool svg) {
  AtomicOutput out(dir);
  WrittenOutputs w = write_outputs(c, out, svg);
  out.commit();
  return w.files;
}

}  // namespace hamr::codegen
