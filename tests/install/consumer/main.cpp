// An outside program against the installed hamr: the generated header of its
// own airframe (hamr_add_airframe, compiled at build time by the installed
// tool) agrees with the installed compiler library on the same file, and the
// installed libraries compile, report, export, fly and plan (hamr::compiler,
// hamr::codegen, hamr::autopilot, hamr::mission, hamr::campaign and all they
// link). Exit status 0 when every check holds.
#include <cmath>
#include <cstdio>
#include <hamr/airframes/my_hexa.hpp>
#include <string>
#include <vector>

#include "hamr/autopilot/export.hpp"
#include "hamr/campaign/campaign.hpp"
#include "hamr/codegen/report.hpp"
#include "hamr/compiler/compiled_airframe.hpp"
#include "hamr/mission/mission_config.hpp"
#include "hamr/mission/run.hpp"

namespace gen = hamr::airframes::my_hexa;

int failures = 0;
void check(bool ok, const char* what) {
  std::printf("%s %s\n", ok ? "ok  " : "FAIL", what);
  if (!ok) ++failures;
}

int main() {
  const hamr::CompiledAirframe c = hamr::compile_airframe_file(MY_HEXA_URDF);
  // hamr_add_airframe(NAME my_hexa) on a URDF whose robot is hexa_ppnnpn: NAME decides the header and namespace.
  check(std::string(gen::kName) == "my_hexa" && c.airframe.name == "hexa_ppnnpn", "header and namespace named by NAME");
  check(c.rotor_count() == gen::kRotorCount, "generated header = compiled airframe");
  gen::Reliabilities R{};
  std::vector<double> r(static_cast<std::size_t>(gen::kRotorCount));
  for (int i = 0; i < gen::kRotorCount; ++i)
    R[static_cast<std::size_t>(i)] = r[static_cast<std::size_t>(i)] = 0.9 - 0.02 * i;
  check(std::abs(gen::R_S(R) - c.system_reliability(r)) < 1e-12, "R_S of the header = R_S of the library");
  check(hamr::codegen::report_json(c)["rotor_count"] == gen::kRotorCount, "JSON report");
  const auto px4 = hamr::autopilot::export_airframe(c, hamr::autopilot::Autopilot::PX4).front();
  check(px4.file_name == "hexa_ppnnpn_px4.params" && px4.text.find("CA_ROTOR_COUNT\t6\t6") != std::string::npos,
        "PX4 export");

  const hamr::mission::MissionModel model = hamr::mission::load_mission_model(REFERENCE_MISSION);
  const hamr::mission::MissionConfig& m = model.config;
  const hamr::mission::RunResult run = hamr::mission::fly(model, m.scenarios.front(), m.case_named("Nominal"));
  check(!run.lost_control_at && run.R_s_tf > 0.0 && run.R_s_tf < 1.0, "reference mission, Nominal case flown");

  const hamr::campaign::Campaign campaign = hamr::campaign::load_campaign(REFERENCE_CAMPAIGN);
  check(campaign.plan.size() == 216, "reference campaign planned (216 runs)");
  std::printf("consumer: %s, %d rotors, R_S(R) = %.6f; %d failed checks\n", gen::kName, gen::kRotorCount, gen::R_S(R),
              failures);
  return failures == 0 ? 0 : 1;
}
