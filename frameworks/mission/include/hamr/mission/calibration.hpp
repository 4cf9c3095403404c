#pragma once
/// @file calibration.hpp
/// Calibration of the free constants of the prognostics reading (34)-(37)
/// against observed maintenance times (docs/prognostics.md "Calibration").
///
/// The paper fixes lambda0, beta, gamma, R_th and R^0 (Table 3) but not the
/// normalisation of the load terms of (36); the two rows of its Table 2 that
/// are given are the calibration points: the nominal case fault-free (R_s(t_f)
/// = 0.269, t_m r1 448 s, r5 660 s, r8 279 s, every other rotor after t_f) and
/// the nominal case with rotor 1 failing at 120 s (R_s(t_f) = 0.069, t_m r2
/// 443 s, r5 626 s, r8 238 s, rotors 3, 4, 6, 7 after t_f). One set of
/// constants is fitted to every observation at once. The method:
///
/// 1. A case with policy Nominal allocates with W_inv = I, so its thrusts do
///    not depend on the reliabilities: each observation's scenario is flown
///    once and the thrust delivered at every inner sample recorded, with the
///    sample at which the FDD's diagnosis set each faulty rotor's R_i = 0
///    (NominalFlight).
/// 2. For a candidate set of constants, (34)-(37) are replayed on those thrusts
///    (ComponentReliability, the same code fly() runs, rotors set faulty at
///    the same samples) and R_S(t_f) taken from the compiled structure
///    function (40): replay() gives exactly what fly() would.
/// 3. The relative residuals r = (got - observed) / observed of R_S(t_f) and of
///    every observed t_m (a t_m after t_f counts as t_f; a rotor observed after
///    t_f that reaches R_th at t_m < t_f counts (t_m - t_f) / t_f), the cost of
///    an observation sum r^2, and the total cost the sum over the observations.
/// 4. fit(): a grid over the log10 of the fitted constants inside their
///    search ranges (log10_range; at most about 1600 points in all), then a
///    pattern search in log10 space inside the same box (steps halved from
///    the grid spacing down to 1e-6 decades) from the three best grid points;
///    the best result wins. A constant that ends on the edge of its range is
///    reported (at_bound): its term is then in effect removed or saturated.

#include <Eigen/Core>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "hamr/mission/run.hpp"
#include "hamr/reliability/component_reliability.hpp"

namespace hamr::mission {

/// What is known of one rotor's maintenance time.
struct ObservedMaintenance {
  bool observed = false;        ///< false: not part of the cost
  std::optional<double> time;   ///< t_m [s]; empty: after t_f (Table 2's "-")
};

/// Observed outcome of a flight under a Nominal case.
struct Observation {
  std::string source;                   ///< for the printed table
  /// The scenario: by name, or (name empty) the first whose faults are
  /// exactly `faults` (empty: the first without faults).
  std::string scenario, case_name;      ///< case empty: the scenario's first Nominal case
  std::vector<FaultConfig> faults;
  std::optional<double> R_s_tf;         ///< R_S(t_f), when observed
  std::vector<ObservedMaintenance> t_m;  ///< one per rotor (a faulty rotor is not observed)
};

/// The given rows of the paper's Table 2: the nominal case in the fault-free
/// scenario, and in the faulty one (rotor 1 blocked at 120 s, Section 7.3).
Observation table2_nominal_fault_free();
Observation table2_nominal_faulty();
/// Both, in that order.
std::vector<Observation> table2_observations();

/// Reads a user's observation (docs/prognostics.md "Your own observations"):
/// YAML (.yaml, .yml) `{scenario, case, R_s_tf, t_m: [seconds | after | null, ...]}`
/// or CSV (.csv) rows `quantity,observed` with quantities R_s_tf, t_m_I
/// (1-based rotor I; value seconds or `after`), scenario, case. Throws
/// InputError naming the file and the element for anything else, a value out
/// of range (R_s_tf in (0, 1], t_m in [0, t_f]), a repeated quantity, a rotor
/// outside [1, rotor_count], or nothing observed.
Observation load_observation(const std::string& path, int rotor_count, double t_f);

/// The thrusts of one flight, one column per inner sample.
struct NominalFlight {
  std::string scenario, case_name;
  double dt = 0.0;           ///< inner sample [s]
  double t_f = 0.0;          ///< mission time [s]
  Eigen::MatrixXd u;         ///< n x steps, delivered thrusts at the end of every step [N]
  Eigen::VectorXd R0;        ///< initial reliabilities
  /// Per rotor, the step before which the FDD's diagnosis set R_i = 0
  /// (negative: never): replay() calls set_faulty(i) before that step.
  std::vector<Eigen::Index> faulty_from;
  /// The first of those steps (negative: none): where the shares of Lambda
  /// "before the fault" end.
  Eigen::Index fault_step() const;
};

/// Flies the observation's scenario and case once (defaults: the scenario
/// matching the observation's faults, and its first case with policy
/// Nominal). Throws InputError when no scenario matches, the case is not
/// Nominal or does not exist, and std::runtime_error when the flight loses
/// control.
NominalFlight nominal_flight(const MissionModel& model, const Observation& obs);

/// The checks of nominal_flight() without the flight: throws the same
/// InputError (a scenario or case an observation file names and the mission
/// lacks names the observation file).
void check_observation(const MissionConfig& m, const Observation& obs);

/// Outcome of (34)-(37) replayed on a flight.
struct Replay {
  double R_s_tf = 0.0;
  std::vector<double> t_m;   ///< per rotor; negative: after t_f
  std::vector<reliability::FailureIntegralTerms> terms;  ///< Lambda_i(t_f) by term of (37)
  /// Lambda_i by term up to the flight's fault_step() (empty without a fault).
  std::vector<reliability::FailureIntegralTerms> terms_before_fault;
  double fault_time = -1.0;  ///< time of fault_step() [s] (negative: none)
  Eigen::VectorXd G_u, G_du;  ///< load terms of (36) at t_f
  Eigen::VectorXd max_G_du;   ///< largest G_du over the flight (after the first second)
};

Replay replay(const CompiledAirframe& airframe, const NominalFlight& flight, const reliability::ReliabilityParameters& p);

/// One row of the residual table.
struct Residual {
  std::string quantity;     ///< "R_s(t_f)", "t_m r1", ...
  std::string observed, got;  ///< as printed ("-" after t_f)
  double relative = 0.0;
};

std::vector<Residual> residuals(const Replay& r, const Observation& obs, double t_f);
/// Sum of squared relative residuals.
double cost(const std::vector<Residual>& rs);

/// A constant calibration may fit.
enum class FreeConstant { c, beta, gamma, tau_u, tau_du };
const char* to_string(FreeConstant k);
/// The constants a reading leaves free: time_average {c}, time_constant {tau_u, tau_du}.
std::vector<FreeConstant> default_free_constants(reliability::LoadReading reading);
/// "c,beta" -> {c, beta}. Throws std::invalid_argument for an unknown or
/// repeated name, or one the reading does not use (tau_u, tau_du under
/// time_average; c under time_constant, where only c tau_du matters).
std::vector<FreeConstant> parse_free_constants(const std::string& list, reliability::LoadReading reading);
double get(const reliability::ReliabilityParameters& p, FreeConstant k);
void set(reliability::ReliabilityParameters& p, FreeConstant k, double v);

struct FitResult {
  reliability::ReliabilityParameters parameters;
  double cost = 0.0;
  int evaluations = 0;
  std::vector<FreeConstant> at_bound;  ///< constants that ended on the edge of their search range
};

/// The search range of a constant, [10^lo, 10^hi]: c [1e-3, 1e4] 1/s, beta
/// [1e-2, 1e2], gamma [1, 1e5], tau_u and tau_du [0.1, 1e8] s.
std::pair<double, double> log10_range(FreeConstant k);

/// One observation and the flight it is compared with.
struct CalibrationPoint {
  Observation observation;
  NominalFlight flight;
};

/// Total cost of the constants p over the points.
double total_cost(const CompiledAirframe& airframe, const std::vector<CalibrationPoint>& points,
                  const reliability::ReliabilityParameters& p);

/// Fits `free` to every point at once (see the file comment); progress lines
/// go to `progress` (may be empty). Throws std::invalid_argument without points.
FitResult fit(const CompiledAirframe& airframe, const std::vector<CalibrationPoint>& points,
              const reliability::ReliabilityParameters& start, const std::vector<FreeConstant>& free,
              const std::function<void(const std::string&)>& progress = {});

/// Markdown tables: the residuals and cost line, then per rotor Lambda(t_f),
/// each term's share of it and G_u, G_du at t_f; for a flight with a fault
/// also the shares of Lambda before the fault and of its growth after it.
std::string calibration_report(const Replay& r, const Observation& obs, double t_f);

}  // namespace hamr::mission
