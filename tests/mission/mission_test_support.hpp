#pragma once
// Shared helpers of the hamr::mission tests: the reference mission and
// airframe (paper Section 7, Tables 1 and 3), mission-file variants written
// into a temporary directory, the reference runs flown once per test program,
// and the paper's eq. (40) written out literally.

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>

#include "hamr/compiler/compiled_airframe.hpp"
#include "hamr/core/error.hpp"
#include "hamr/mission/flights.hpp"
#include "hamr/mission/mission_config.hpp"
#include "hamr/mission/mission_model.hpp"
#include "hamr/mission/run.hpp"

#include "expect_input_error.hpp"
#include "test_files.hpp"

namespace hamr::mission::test {

namespace fs = std::filesystem;

inline const std::string kReferenceMission = HAMR_SOURCE_DIR "/examples/octorotor_reference/mission.yaml";
inline const std::string kReferenceAirframe = HAMR_SOURCE_DIR "/airframes/octo_ppnnppnn.urdf";

using hamr::test::read_text;
using hamr::test::TempDir;
using hamr::test::write_text;

/// The reference mission file as a YAML tree with the airframe replaced by
/// its absolute path (so that variants can live in any directory).
inline YAML::Node reference_yaml() {
  YAML::Node root = YAML::LoadFile(kReferenceMission);
  root["airframe"] = kReferenceAirframe;
  return root;
}

inline std::string emit(const YAML::Node& n) {
  YAML::Emitter e;
  e << n;
  return std::string(e.c_str()) + "\n";
}

/// Writes `edit(reference_yaml())` as dir/name and returns its path.
inline std::string write_variant(const TempDir& dir, const std::string& name,
                                 const std::function<void(YAML::Node&)>& edit) {
  YAML::Node root = reference_yaml();
  edit(root);
  const fs::path p = dir.path() / name;
  write_text(p, emit(root));
  return p.string();
}

/// Files under dir (relative, sorted), directories left out.
inline std::vector<std::string> files_under(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_directory()) out.push_back(fs::relative(e.path(), dir).string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

using hamr::test::count_lines;
using hamr::test::expect_input_error;

/// Runs `env hamr ARGS` (ARGS shell syntax, `env` a prefix such as
/// "env PATH=... "), stdout and stderr captured into files of `dir`.
inline hamr::test::CommandResult run_hamr(const TempDir& dir, const std::string& args, const std::string& env = "") {
  return hamr::test::run_shell(env + hamr::test::shell_quote(HAMR_CLI) + " " + args, dir.path());
}

/// The reference octorotor, compiled once per test program (Section 5.1: path
/// sets (38), structure function (39)-(40), meshes {1,2,5,6} and {3,4,7,8}).
inline const CompiledAirframe& reference_airframe() {
  static const CompiledAirframe ca = [] {
    LoadOptions o;
    o.gravity = 9.81;
    return compile_airframe_file(kReferenceAirframe, o);
  }();
  return ca;
}

inline const MissionConfig& reference_config() {
  static const MissionConfig m = load_mission(kReferenceMission);
  return m;
}

/// The model of the reference mission (mission_model.hpp), built once per test program.
inline const MissionModel& reference_model() {
  static const MissionModel model = make_mission_model(reference_config(), reference_airframe());
  return model;
}

/// The model of a variant of the reference mission on the reference airframe
/// (along `path` instead of the mission's when given).
inline MissionModel model_of(const MissionConfig& m, std::optional<sim::Trajectory> path = std::nullopt) {
  return make_mission_model(m, reference_airframe(), std::move(path));
}

inline const ScenarioConfig& scenario_named(const MissionConfig& m, const std::string& name) {
  for (const auto& s : m.scenarios) {
    if (s.name == name) return s;
  }
  throw std::runtime_error("no scenario " + name);
}

/// All 19 runs of the reference mission (fault_free x 6, faulty x 9,
/// fault_free_detector x 2, faulty_detector x 2), flown once per test
/// program, in file order (fly_mission).
struct ReferenceRuns {
  const MissionModel& model = reference_model();
  std::vector<RunResult> runs;
  const RunResult& get(const std::string& scenario, const std::string& c) const {
    for (const auto& r : runs) {
      if (r.scenario == scenario && r.case_name == c) return r;
    }
    throw std::runtime_error("no run " + scenario + "/" + c);
  }
};

inline const ReferenceRuns& reference_runs() {
  static const ReferenceRuns rr = [] {
    ReferenceRuns out;
    out.runs = fly_mission(out.model);  // on every core; the same results for any thread count
    return out;
  }();
  return rr;
}

/// Eq. (40) of the paper written out literally (R indexed 1..8 as R[i-1]).
inline double eq40_system_reliability(const Eigen::VectorXd& Rv) {
  auto R = [&](int i) { return Rv(i - 1); };
  return R(1) * R(3) * R(5) * R(7) + R(1) * R(4) * R(5) * R(8) + R(2) * R(3) * R(6) * R(7) + R(2) * R(4) * R(6) * R(8) -
         R(1) * R(2) * R(3) * R(5) * R(6) * R(7) - R(1) * R(2) * R(4) * R(5) * R(6) * R(8) -
         R(1) * R(3) * R(4) * R(5) * R(7) * R(8) - R(2) * R(3) * R(4) * R(6) * R(7) * R(8) +
         R(1) * R(2) * R(3) * R(4) * R(5) * R(6) * R(7) * R(8);
}

/// Birnbaum importance (41) from the literal (40): I_B,i = R_S(1_i) - R_S(0_i).
inline double eq41_birnbaum(const Eigen::VectorXd& R, int i0) {
  Eigen::VectorXd hi = R, lo = R;
  hi(i0) = 1.0;
  lo(i0) = 0.0;
  return eq40_system_reliability(hi) - eq40_system_reliability(lo);
}

}  // namespace hamr::mission::test
