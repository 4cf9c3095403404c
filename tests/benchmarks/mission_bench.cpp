// The whole reference run of the paper's Section 7: 11 missions of 684 s
// (fault-free Nominal, A, A*, B, B*; faulty Nominal, A, A2, A*2, B, B*),
// simulation only (no file output). Target: < 2 s wall on one core.
// Beyond the paper (docs/fault_tolerance.md): one mission of B* with and
// without the sensors, Kalman filters and residual detector (target: within
// 1.5x), and the faulty mission of FT (prioritised desaturation) with the
// LQR and with the incremental (INDI) inner loop (target: within 1.5x).
//
// The loop's overhead (docs/benchmarks.md): BM_ReferenceLoop_PlantAndController
// flies the same 684 s with only the plant and the controller: the same
// model (7)-(19), RK4 integrator, samples and cascade LQR, the thrusts of a
// fixed pseudo-inverse allocation B_str^+ u_v, no prognostics, no FDD, no
// recording. BM_OneMission_NominalFaultFree over it is what the rest of the
// loop (health-aware allocation, (34)-(37), R_S, the monitor) costs;
// target <= 1.3x.
#include <benchmark/benchmark.h>

#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>
#include <string>

#include "hamr/mission/mission_model.hpp"
#include "hamr/mission/run.hpp"
#include "hamr/sim/integrator.hpp"
#include "hamr/sim/multirotor_model.hpp"

namespace {

const hamr::mission::MissionModel& reference() {
  static const hamr::mission::MissionModel model =
      hamr::mission::load_mission_model(HAMR_SOURCE_DIR "/examples/octorotor_reference/mission.yaml");
  return model;
}

const hamr::mission::ScenarioConfig& scenario(const hamr::mission::MissionModel& r, const std::string& name) {
  for (const auto& s : r.config.scenarios) {
    if (s.name == name) return s;
  }
  throw std::runtime_error("no scenario " + name);
}

void BM_ReferenceRun_11Missions(benchmark::State& state) {
  const auto& r = reference();
  for (auto _ : state) {
    int runs = 0;
    for (const char* name : {"fault_free", "faulty"}) {
      const auto& s = scenario(r, name);
      for (const auto& c : s.cases) {
        if (r.config.case_named(c).saturation != hamr::allocation::Desaturation::Paper)
          continue;  // the paper's cases only
        auto result = hamr::mission::fly(r, s, r.config.case_named(c));
        benchmark::DoNotOptimize(result.R_s_tf);
        ++runs;
      }
    }
    state.counters["missions"] = runs;
  }
}
BENCHMARK(BM_ReferenceRun_11Missions)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

/// The plant and the controller alone (see the file comment).
void BM_ReferenceLoop_PlantAndController(benchmark::State& state) {
  const auto& r = reference();
  const hamr::Airframe& af = r.airframe.airframe;
  const hamr::sim::MultirotorModel plant(af);
  const Eigen::MatrixXd B = af.B_str;
  const Eigen::MatrixXd B_pinv = B.transpose() * (B * B.transpose()).inverse();
  const Eigen::VectorXd xi = Eigen::VectorXd::Ones(af.rotor_count());
  const double dt = r.config.controller.inner_sample, h = r.config.integration_step;
  const int steps = static_cast<int>(std::lround(r.config.trajectory.duration / dt));
  const int outer_every = static_cast<int>(std::lround(r.config.controller.outer_sample / dt));
  for (auto _ : state) {
    hamr::control::CascadeController controller = r.controller;
    hamr::sim::State x = hamr::sim::State::Zero();
    Eigen::VectorXd u_T(af.rotor_count()), u(af.rotor_count());
    Eigen::Vector2d tilt = Eigen::Vector2d::Zero();
    for (int k = 0; k < steps; ++k) {
      const double t = k * dt;
      const hamr::sim::Reference ref = r.trajectory.at(t);
      if (k % outer_every == 0) {
        tilt = controller.outer(x, {ref.position.x(), ref.position.y(), ref.velocity.x(), ref.velocity.y()});
      }
      const Eigen::Vector4d u_v = controller.inner(x, {ref.position.z(), tilt(0), tilt(1), ref.yaw, ref.velocity.z()});
      u_T.noalias() = B_pinv * u_v;
      plant.delivered_thrust(u_T, xi, u);
      hamr::sim::advance(plant, x, u, dt, h, t);
    }
    benchmark::DoNotOptimize(x);
  }
}
BENCHMARK(BM_ReferenceLoop_PlantAndController)->Unit(benchmark::kMillisecond)->UseRealTime();

void one_mission(benchmark::State& state, const char* scenario_name, const char* case_name) {
  const auto& r = reference();
  const auto& s = scenario(r, scenario_name);
  for (auto _ : state) {
    auto result = hamr::mission::fly(r, s, r.config.case_named(case_name));
    benchmark::DoNotOptimize(result.R_s_tf);
  }
}
void BM_OneMission_NominalFaultFree(benchmark::State& state) { one_mission(state, "fault_free", "Nominal"); }
BENCHMARK(BM_OneMission_NominalFaultFree)->Unit(benchmark::kMillisecond)->UseRealTime();
void BM_OneMission_BStarFaultFree(benchmark::State& state) { one_mission(state, "fault_free", "B*"); }
BENCHMARK(BM_OneMission_BStarFaultFree)->Unit(benchmark::kMillisecond)->UseRealTime();
void BM_OneMission_BStarFaultFree_SensorsResidualDetector(benchmark::State& state) {
  one_mission(state, "fault_free_detector", "B*");
}
BENCHMARK(BM_OneMission_BStarFaultFree_SensorsResidualDetector)->Unit(benchmark::kMillisecond)->UseRealTime();
void BM_OneMission_FTFaulty(benchmark::State& state) { one_mission(state, "faulty", "FT"); }
BENCHMARK(BM_OneMission_FTFaulty)->Unit(benchmark::kMillisecond)->UseRealTime();
// FT with the incremental inner loop (docs/indi.md; target: within 1.5x of FT's LQR inner loop).
void BM_OneMission_FTINDIFaulty(benchmark::State& state) { one_mission(state, "faulty", "FT-INDI"); }
BENCHMARK(BM_OneMission_FTINDIFaulty)->Unit(benchmark::kMillisecond)->UseRealTime();

// The reference mission flown with the large airframes of issue 25
// (tests/data/large_airframes/NAME_mission.yaml, generate.py): one 684 s
// fault-free Nominal run each; target < 0.3 s. The model (compile, LQR) is
// built once outside the timing, as `hamr mission` does before its flights.
void BM_LargeAirframeMission(benchmark::State& state, const char* name) {
  const hamr::mission::MissionModel model = hamr::mission::load_mission_model(
      std::string(HAMR_SOURCE_DIR) + "/tests/data/large_airframes/" + name + "_mission.yaml");
  const auto& s = scenario(model, "fault_free");
  for (auto _ : state) {
    auto result = hamr::mission::fly(model, s, model.config.case_named("Nominal"));
    benchmark::DoNotOptimize(result.R_s_tf);
  }
}
BENCHMARK_CAPTURE(BM_LargeAirframeMission, ring16_tw33, "ring16_tw33")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_LargeAirframeMission, coax16_8arms, "coax16_8arms")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_LargeAirframeMission, ring18_tw25, "ring18_tw25")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_LargeAirframeMission, tworing18_6_12, "tworing18_6_12")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_LargeAirframeMission, ring20_tw5, "ring20_tw5")->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
