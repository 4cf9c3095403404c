#pragma once
/// @file pareto.hpp
/// The Pareto front of the optimal allocation (`hamr pareto`,
/// docs/optimal_allocation.md): the two objectives of the paper's cases, the
/// system reliability R_S(t_f) and the first maintenance time t_m of the
/// weakest rotor (the lowest R_i^0, rotor 8 of Table 3), measured for the
/// trade-off weight w of every `policy: optimal` case swept over [0, 1],
/// beside the cases of the mission file (the paper's) as labelled points.
///
/// The sweep: every case C with policy optimal is replaced, in every
/// scenario that lists it, by the cases C_w000, C_w010, ..., C_w100 (w in
/// steps of 1 / (points - 1), the other parameters C's); the other cases fly
/// as in the mission file. A t_m after t_f is censored: t_m = t_f in the
/// figure and the front, `censored` in the CSV. Runs that lose control are
/// left out of the front.
///
/// The front of a scenario: the swept points that no other swept point
/// dominates (R_S >= and t_m >= with one >). The distance of a point P to it
/// (the additive epsilon indicator in relative terms):
///   d(P) = min_F max( (R_S,P - R_S,F) / R_S,P , (t_m,P - t_m,F) / t_m,P ),
/// over the front points F: d <= 0 means a front point is at least as good
/// as P on both objectives (by -d at least on each); d > 0 is the fraction by
/// which the best front point falls short of P on its worse objective.

#include <string>
#include <utility>
#include <vector>

#include "hamr/core/atomic_output.hpp"
#include "hamr/mission/run.hpp"

namespace hamr::mission {

/// One run on the axes of the front.
struct ParetoPoint {
  std::string scenario, case_name;
  bool swept = false;               ///< a case of the sweep (policy optimal)
  double weight = 0.0;              ///< w of a swept case
  double R_S = 0.0;                 ///< R_S(t_f)
  double t_m = 0.0;                 ///< t_m of the weakest rotor [s] (t_f when censored)
  bool censored = false;            ///< the weakest rotor did not reach R_th before t_f
  bool lost = false;                ///< lost control (not on the front)
  double rms_position_error = 0.0;  ///< [m]
  bool on_front = false;
  double distance = 0.0;  ///< d(P) to the scenario's front (NaN without a front)
};

/// Limits of the sweep (docs/input_limits.md).
inline constexpr int kMinParetoPoints = 2;
inline constexpr int kMaxParetoPoints = 101;

/// The mission of the sweep (file comment). Throws hamr::InputError naming
/// the mission file when it has no case with policy optimal listed in a
/// scenario, or when a swept name is taken or breaks the name rule.
MissionConfig pareto_mission(const MissionConfig& m, int points);

/// The weakest rotor (0-based): the lowest R_i^0, the first on ties.
int weakest_rotor(const MissionConfig& m);

/// The points of the runs of pareto_mission(), fronts and distances filled in.
std::vector<ParetoPoint> pareto_points(const std::vector<RunResult>& runs, const MissionConfig& sweep);

/// pareto.csv: scenario, case, swept, weight, R_S, t_m, censored, lost, rms, on_front, distance.
std::string pareto_csv(const std::vector<ParetoPoint>& points);

/// pareto.md: per scenario the front and every case's distance to it.
std::string pareto_markdown(const std::vector<ParetoPoint>& points, const MissionConfig& sweep);

/// The figures "pareto_<scenario>.gp" (R_S(t_f) against t_m of the weakest rotor).
std::vector<std::pair<std::string, std::string>> pareto_scripts(const std::vector<ParetoPoint>& points,
                                                                const MissionConfig& sweep);

}  // namespace hamr::mission
