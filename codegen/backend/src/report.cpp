#include "hamr/codegen/report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "hamr/codegen/generated_header.hpp"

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
  int total() const { return healthy + single_failures + quadrotors + rated_path + rated_cut + unbounded_path + unbounded_cut; }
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

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char ch : s) out += (ch == '\'') ? std::string("'\\''") : std::string(1, ch);
  return out + "'";
}

bool dot_available() { return std::system("command -v dot >/dev/null 2>&1") == 0; }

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
    auto terms = c.structure->terms();
    std::sort(terms.begin(), terms.end(), [](const reliability::Term& x, const reliability::Term& y) {
      return numbers(x.rotors) < numbers(y.rotors);
    });
    json sf = json::array();
    for (const auto& t : terms) sf.push_back({{"rotors", numbers(t.rotors)}, {"coefficient", t.coefficient}});
    rbd["structure_function"] = sf;
  } else {
    for (const char* key : {"path_sets", "min_cut_sets", "meshes", "mesh_chains", "structure_function"}) {
      rbd[key] = json::array();
    }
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
  std::snprintf(line, sizeof line, "%s: %d rotors, mass %.4g kg, thrust-to-weight %.3g\n", a.name.c_str(),
                a.rotor_count(), a.mass, lift / (a.mass * a.gravity));
  s << line;
  std::snprintf(line, sizeof line, "  ACAI healthy %.6g N (%s); single failures tolerated: %d of %d\n",
                c.healthy.acai, c.healthy.controllable ? "controllable" : "NOT controllable", tolerated,
                a.rotor_count());
  s << line;
  s << "  controllable quadrotors: " << c.controllable_quadrotors.size() << "; rated min path/cut sets: "
    << c.rated.min_path_sets.size() << "/" << c.rated.min_cut_sets.size()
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
    s << c.structure->terms().size() << " terms, meshes";
    for (const auto& m : c.meshes) s << " " << to_string(m.rotors);
  } else {
    s << "none (no controllable rotor set)";
  }
  s << "\n";
  return s.str();
}

std::string rbd_dot(const CompiledAirframe& c) {
  if (c.structure) return reliability::rbd_dot(*c.structure, c.meshes, c.airframe.name);
  return "graph rbd {\n  label=\"" + c.airframe.name +
         ": no controllable rotor set, no reliability block diagram\";\n}\n";
}

void write_files_atomically(const std::vector<std::pair<std::filesystem::path, std::string>>& files) {
  namespace fs = std::filesystem;
  std::vector<fs::path> temps;
  auto cleanup = [&temps] {
    std::error_code ec;
    for (const auto& t : temps) fs::remove(t, ec);
  };
  for (const auto& [path, text] : files) {
    fs::path tmp = path;
    tmp += ".tmp-hamr";
    temps.push_back(tmp);
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    out.close();
    if (!out) {
      cleanup();
      throw std::runtime_error(path.string() + ": cannot write file");
    }
  }
  for (std::size_t k = 0; k < files.size(); ++k) {
    std::error_code ec;
    fs::rename(temps[k], files[k].first, ec);
    if (ec) {
      cleanup();
      throw std::runtime_error(files[k].first.string() + ": cannot write file: " + ec.message());
    }
  }
}

std::vector<std::filesystem::path> write_outputs(const CompiledAirframe& c, const std::filesystem::path& dir,
                                                 bool svg) {
  namespace fs = std::filesystem;
  const std::string base = identifier(c.airframe.name);
  // Produce every text first: nothing is written when any of them fails.
  std::vector<std::pair<fs::path, std::string>> files = {
      {dir / (base + ".json"), report_json(c).dump(2) + "\n"},
      {dir / (base + ".hpp"), generate_header(c)},
      {dir / (base + "_rbd.dot"), rbd_dot(c)},
  };
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error(dir.string() + ": cannot create output directory: " + ec.message());

  std::vector<fs::path> written;
  if (svg && dot_available()) {
    // Render into a temporary file first so that a dot failure leaves nothing behind.
    const fs::path dot_tmp = dir / (base + "_rbd.dot.tmp-svg-in");
    const fs::path svg_tmp = dir / (base + "_rbd.svg.tmp-hamr-svg");
    write_files_atomically({{dot_tmp, files[2].second}});
    const std::string cmd = "dot -Tsvg " + shell_quote(dot_tmp.string()) + " -o " + shell_quote(svg_tmp.string()) +
                            " 2>/dev/null";
    const bool ok = std::system(cmd.c_str()) == 0;
    fs::remove(dot_tmp, ec);
    if (ok) {
      std::ifstream in(svg_tmp, std::ios::binary);
      std::stringstream buf;
      buf << in.rdbuf();
      files.emplace_back(dir / (base + "_rbd.svg"), buf.str());
    }
    fs::remove(svg_tmp, ec);
  }
  write_files_atomically(files);
  for (const auto& f : files) written.push_back(f.first);
  return written;
}

}  // namespace hamr::codegen
