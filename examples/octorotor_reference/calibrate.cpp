// Calibration of the load normalisation of eq. (36) against the one row of the
// paper's Table 2 that is given (nominal case, fault-free scenario):
//   R_s(t_f) = 0.269, t_m: r1 448 s, r5 660 s, r8 279 s, the other rotors after t_f.
//
// The nominal case allocates with W_inv = I, so its thrusts do not depend on
// the reliabilities: the flight is flown once and eqs. (34)-(37) are replayed
// on its thrust history for every candidate (tau_u, tau_du). Only these two
// integral normalisations are fitted; lambda0, beta, gamma, R_th and R_i^0
// are the paper's (Table 3) and udot_ref is chosen (mission file). The result
// is then kept fixed for every other case and scenario.
//
//   calibrate MISSION.yaml            fit and print the constants and residuals
//   calibrate MISSION.yaml --check    residuals of the constants in the file
#include <cmath>
#include <cstdio>
#include <cstring>
#include <optional>
#include <vector>

#include "hamr/core/error.hpp"
#include "hamr/mission/mission_config.hpp"
#include "hamr/mission/run.hpp"
#include "hamr/reliability/component_reliability.hpp"

namespace {

using hamr::reliability::ComponentReliability;
using hamr::reliability::ReliabilityParameters;

struct Target {
  double R_s = 0.269;
  std::vector<std::optional<double>> t_m = {448.0, std::nullopt, std::nullopt, std::nullopt,
                                            660.0, std::nullopt, std::nullopt, 279.0};
};

struct Outcome {
  double R_s = 0.0;
  std::vector<double> t_m;  // < 0: after t_f
};

Outcome replay(const hamr::mission::MissionContext& ctx, const std::vector<Eigen::VectorXd>& thrusts, double dt,
               ReliabilityParameters p) {
  const auto& m = *ctx.config;
  const int n = ctx.airframe->rotor_count();
  ComponentReliability h(p, Eigen::Map<const Eigen::VectorXd>(m.initial_reliability.data(), n),
                         ctx.airframe->airframe.u_max());
  for (const auto& u : thrusts) h.step(dt, u);
  Outcome o;
  o.R_s = ctx.airframe->system_reliability({h.R().data(), static_cast<std::size_t>(n)});
  for (int i = 0; i < n; ++i) o.t_m.push_back(h.maintenance_time(i));
  return o;
}

/// Relative residuals: R_s, and t_m of every rotor (a rotor that should stay
/// above R_th but does not, or the reverse, counts its distance to t_f).
std::vector<double> residuals(const Outcome& o, const Target& t, double t_f) {
  std::vector<double> r = {(o.R_s - t.R_s) / t.R_s};
  for (std::size_t i = 0; i < t.t_m.size(); ++i) {
    const double got = o.t_m[i] < 0.0 ? t_f : o.t_m[i];
    if (t.t_m[i]) {
      r.push_back((got - *t.t_m[i]) / *t.t_m[i]);
    } else {
      r.push_back(got < t_f ? (got - t_f) / t_f : 0.0);
    }
  }
  return r;
}

double cost(const std::vector<double>& r) {
  double c = 0.0;
  for (double v : r) c += v * v;
  return c;
}

void print(const char* title, const ReliabilityParameters& p, const Outcome& o, const Target& t, double t_f) {
  const auto r = residuals(o, t, t_f);
  std::printf("%s: tau_u = %.6g s, tau_du = %.6g s (udot_ref = %g u_max /s)\n", title, p.tau_u, p.tau_du,
              p.udot_ref_per_umax);
  std::printf("  %-10s %10s %10s %10s\n", "quantity", "paper", "hamr", "residual");
  std::printf("  %-10s %10.3f %10.3f %+9.1f%%\n", "R_s(t_f)", t.R_s, o.R_s, 100.0 * r[0]);
  for (std::size_t i = 0; i < t.t_m.size(); ++i) {
    char paper[16], got[16];
    std::snprintf(paper, sizeof paper, t.t_m[i] ? "%.0f" : "-", t.t_m[i] ? *t.t_m[i] : 0.0);
    std::snprintf(got, sizeof got, o.t_m[i] >= 0.0 ? "%.0f" : "-", o.t_m[i]);
    std::printf("  t_m r%-5zu %10s %10s %+9.1f%%\n", i + 1, paper, got, 100.0 * r[i + 1]);
  }
  std::printf("  cost (sum of squared relative residuals) = %.4g\n", cost(r));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: calibrate MISSION.yaml [--check]\n");
    return 2;
  }
  const bool check = argc > 2 && std::strcmp(argv[2], "--check") == 0;
  try {
    hamr::mission::MissionConfig m = hamr::mission::load_mission(argv[1]);
    hamr::LoadOptions load;
    load.gravity = m.gravity;
    const hamr::CompiledAirframe compiled = hamr::compile_airframe_file(m.airframe, load);
    hamr::mission::validate_for(m, compiled.rotor_count());
    m.output_sample = m.controller.inner_sample;  // record every thrust the prognostics integrate
    hamr::mission::MissionContext ctx{&compiled, &m, hamr::mission::make_trajectory(m)};
    const auto& scenario = m.scenarios.front();
    const auto r = hamr::mission::fly(ctx, scenario, m.case_named("Nominal"));
    if (r.lost_control_at) throw std::runtime_error("the nominal flight lost control");
    std::vector<Eigen::VectorXd> thrusts;
    for (std::size_t k = 1; k < r.samples.size(); ++k) thrusts.push_back(r.samples[k].u);
    const double dt = m.controller.inner_sample, t_f = m.trajectory.duration;
    const Target target;

    ReliabilityParameters p = m.reliability;
    if (check) {
      print("constants of the mission file", p, replay(ctx, thrusts, dt, p), target, t_f);
      return 0;
    }
    // Coarse log-grid, then a local pattern search in log space.
    double best = 1e300, lu = 0.0, ld = 0.0;
    for (double a = 0.0; a <= 6.0; a += 0.1) {
      for (double b = 0.0; b <= 7.0; b += 0.1) {
        p.tau_u = std::pow(10.0, a);
        p.tau_du = std::pow(10.0, b);
        const double c = cost(residuals(replay(ctx, thrusts, dt, p), target, t_f));
        if (c < best) best = c, lu = a, ld = b;
      }
    }
    for (double step = 0.05; step > 1e-5; step *= 0.5) {
      bool improved = true;
      while (improved) {
        improved = false;
        for (auto [da, db] : {std::pair{step, 0.0}, {-step, 0.0}, {0.0, step}, {0.0, -step}}) {
          p.tau_u = std::pow(10.0, lu + da);
          p.tau_du = std::pow(10.0, ld + db);
          const double c = cost(residuals(replay(ctx, thrusts, dt, p), target, t_f));
          if (c < best) best = c, lu += da, ld += db, improved = true;
        }
      }
    }
    p.tau_u = std::pow(10.0, lu);
    p.tau_du = std::pow(10.0, ld);
    print("best fit", p, replay(ctx, thrusts, dt, p), target, t_f);
    return 0;
  } catch (const hamr::InputError& e) {
    std::fprintf(stderr, "calibrate: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "calibrate: error: %s\n", e.what());
    return 1;
  }
}
