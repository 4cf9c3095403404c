// Reports of a mission: table2_json (the layout of the paper's Table 2) and
// the per-run CSV time series.

#include <set>
#include <sstream>

#include "hamr/mission/reports.hpp"
#include "mission_test_support.hpp"

namespace hamr::mission::test {
namespace {

using nlohmann::json;

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, sep)) out.push_back(field);
  if (!line.empty() && line.back() == sep) out.emplace_back();
  return out;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

template <class Map>
std::set<std::string> keys_of(const Map& m) {
  std::set<std::string> out;
  for (auto it = m.begin(); it != m.end(); ++it) out.insert(it.key());
  return out;
}

// Table 2 of the paper: R_s(t_f) and t_m per rotor for every case of both
// scenarios (Section 7.2, 7.3); the faulty rotor's t_m reads "faulty".
TEST(Reports, Table2JsonHasThePaperLayout) {
  const ReferenceRuns& rr = reference_runs();
  const json j = table2_json(rr.runs);
  EXPECT_EQ(keys_of(j), (std::set<std::string>{"fault_free", "faulty", "fault_free_detector", "faulty_detector"}));
  EXPECT_EQ(keys_of(j.at("fault_free")), (std::set<std::string>{"Nominal", "A", "A*", "B", "B*", "Optimal"}));
  EXPECT_EQ(keys_of(j.at("faulty")),
            (std::set<std::string>{"Nominal", "A", "A2", "A*2", "B", "B*", "FT", "FT-INDI", "Optimal"}));
  EXPECT_EQ(keys_of(j.at("faulty_detector")), (std::set<std::string>{"B*", "FT"}));
  for (const RunResult& r : rr.runs) {
    SCOPED_TRACE(r.scenario + "/" + r.case_name);
    const json& run = j.at(r.scenario).at(r.case_name);
    ASSERT_TRUE(run.at("R_s_tf").is_number());
    EXPECT_DOUBLE_EQ(run.at("R_s_tf").get<double>(), r.R_s_tf);
    ASSERT_TRUE(run.at("rms_position_error").is_number());
    EXPECT_DOUBLE_EQ(run.at("rms_position_error").get<double>(), r.rms_position_error);
    const json& lc = run.at("lost_control_at");
    EXPECT_TRUE(lc.is_null() || lc.is_number());
    EXPECT_EQ(lc.is_null(), !r.lost_control_at.has_value());
    const json& t_m = run.at("t_m");
    ASSERT_TRUE(t_m.is_array());
    ASSERT_EQ(t_m.size(), 8u);
    for (std::size_t i = 0; i < 8; ++i) {
      const json& v = t_m[i];
      if (r.scenario.rfind("faulty", 0) == 0 && i == 0) {
        EXPECT_EQ(v, json("faulty")) << "rotor 1 is blocked at 120 s (Section 7.3)";
      } else if (r.t_m[i]) {
        ASSERT_TRUE(v.is_number()) << "rotor " << i + 1;
        EXPECT_DOUBLE_EQ(v.get<double>(), *r.t_m[i]);
        EXPECT_GT(v.get<double>(), 0.0);
        EXPECT_LE(v.get<double>(), r.final_time);
      } else {
        EXPECT_TRUE(v.is_null()) << "rotor " << i + 1;
      }
    }
  }
  // Fault-free: no rotor is declared faulty, so no "faulty" entries.
  for (const char* scenario : {"fault_free", "fault_free_detector"}) {
    for (const auto& [name, run] : j.at(scenario).items()) {
      for (const json& v : run.at("t_m")) EXPECT_FALSE(v.is_string()) << scenario << "/" << name;
    }
  }
}

// t_m is the first time R_i reaches R_th (docs/readings.md "Maintenance time"): a rotor with a reported
// t_m ends below R_th, one without stays above it.
TEST(Reports, MaintenanceTimesMatchTheReliabilityTrace) {
  const ReferenceRuns& rr = reference_runs();
  const double R_th = reference_config().reliability.R_th;
  for (const char* c : {"Nominal", "A", "A*", "B", "B*"}) {
    const RunResult& r = rr.get("fault_free", c);
    for (int i = 0; i < 8; ++i) {
      double first_below = -1.0;
      for (const Sample& s : r.samples) {
        if (s.R(i) <= R_th) {
          first_below = s.t;
          break;
        }
      }
      const auto& tm = r.t_m[static_cast<std::size_t>(i)];
      if (tm) {
        // The crossing lies within one output sample before the first sample below R_th.
        ASSERT_GE(first_below, 0.0) << c << " rotor " << i + 1;
        EXPECT_LE(*tm, first_below + 1e-9) << c << " rotor " << i + 1;
        EXPECT_GT(*tm, first_below - reference_config().output_sample - 1e-9) << c << " rotor " << i + 1;
      } else {
        EXPECT_LT(first_below, 0.0) << c << " rotor " << i + 1;
      }
    }
  }
}

TEST(Reports, RunCsvHasHeaderAndOneRowPerSample) {
  const ReferenceRuns& rr = reference_runs();
  std::vector<std::string> expected = {"t",  "x", "y", "z", "phi",   "theta", "psi",   "vx",     "vy",
                                       "vz", "p", "q", "r", "x_ref", "y_ref", "z_ref", "psi_ref"};
  // (built with += : GCC 12 warns falsely (-Wrestrict) on "u" + std::to_string(i))
  for (const char* prefix : {"u", "R"}) {
    for (int i = 1; i <= 8; ++i) {
      std::string name = prefix;
      name += std::to_string(i);
      expected.push_back(name);
    }
  }
  for (const char* c : {"R_S", "position_error", "unallocated"}) expected.emplace_back(c);
  ASSERT_EQ(expected.size(), 36u);

  for (const RunResult* r : {&rr.get("fault_free", "Nominal"), &rr.get("faulty", "A"), &rr.get("faulty", "B*")}) {
    SCOPED_TRACE(r->scenario + "/" + r->case_name);
    const std::vector<std::string> lines = lines_of(run_csv(*r));
    ASSERT_EQ(lines.size(), r->samples.size() + 1);
    EXPECT_EQ(split(lines[0], ','), expected);
    for (std::size_t k = 1; k < lines.size(); ++k) {
      const std::vector<std::string> f = split(lines[k], ',');
      ASSERT_EQ(f.size(), expected.size()) << "row " << k;
      const Sample& s = r->samples[k - 1];
      EXPECT_NEAR(std::stod(f[0]), s.t, 1e-4);
      EXPECT_NEAR(std::stod(f[3]), s.x(2), 1e-7 * (1.0 + std::abs(s.x(2))));  // z
      EXPECT_NEAR(std::stod(f[17]), s.u(0), 1e-7 * (1.0 + s.u(0)));           // u1
      EXPECT_NEAR(std::stod(f[25]), s.R(0), 1e-8);                            // R1
      EXPECT_NEAR(std::stod(f[33]), s.R_S, 1e-8);                             // R_S
    }
  }
}

// The figures of a scenario with `plots: false` are not drawn; the paper's
// two scenarios keep their 7 and 6 figures (Figs. 5-13 and the extra
// altitude and tracking-error plots; recovery only with a fault).
TEST(Reports, ScenariosWithoutPlotsHaveNoFigures) {
  const ReferenceRuns& rr = reference_runs();
  const auto scripts = plot_scripts(rr.runs, rr.model);
  std::size_t fault_free = 0, faulty = 0;
  for (const auto& [name, text] : scripts) {
    EXPECT_EQ(name.find("_detector"), std::string::npos) << name;
    const bool ff = name.size() > 14 && name.compare(name.size() - 14, 14, "_fault_free.gp") == 0;
    const bool f = name.size() > 10 && name.compare(name.size() - 10, 10, "_faulty.gp") == 0;
    EXPECT_TRUE(ff || f) << name;
    fault_free += ff;
    faulty += f;
  }
  EXPECT_EQ(fault_free, 6u);
  EXPECT_EQ(faulty, 7u);
  MissionConfig all = rr.model.config;
  for (ScenarioConfig& s : all.scenarios) s.plots = true;
  EXPECT_EQ(plot_scripts(rr.runs, model_of(all, rr.model.trajectory)).size(), 26u);
}

TEST(Reports, RunStemsSpellTheStar) {
  const ReferenceRuns& rr = reference_runs();
  EXPECT_EQ(run_stem(rr.get("faulty", "A*2")), "faulty_Astar2");
  EXPECT_EQ(run_stem(rr.get("fault_free", "B*")), "fault_free_Bstar");
  EXPECT_EQ(run_stem(rr.get("fault_free", "Nominal")), "fault_free_Nominal");
}

TEST(Reports, WriteReportsWritesEveryRun) {
  const ReferenceRuns& rr = reference_runs();
  TempDir dir("reports");
  const fs::path out = dir.path() / "out";
  EXPECT_EQ(write_reports(out, rr.runs, rr.model, /*render=*/false), 0);
  for (const RunResult& r : rr.runs) {
    const fs::path csv = out / "runs" / (run_stem(r) + ".csv");
    ASSERT_TRUE(fs::exists(csv)) << csv;
    EXPECT_EQ(read_text(csv), run_csv(r));
  }
  EXPECT_EQ(json::parse(read_text(out / "table2.json")), table2_json(rr.runs));
  const std::string md = read_text(out / "table2.md");
  EXPECT_NE(md.find("## Scenario fault_free"), std::string::npos);
  EXPECT_NE(md.find("## Scenario faulty"), std::string::npos);
  EXPECT_NE(md.find("| A*2 |"), std::string::npos);
}

}  // namespace
}  // namespace hamr::mission::test
