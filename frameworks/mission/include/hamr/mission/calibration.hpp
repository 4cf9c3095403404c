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
/// 4. fit() (calibration_fit.hpp): a grid over the log10 of the fitted constants inside their
///    search ranges (log10_range; at most about 1600 points in all), then a
///    pattern search in log10 space inside the same box (steps halved from
///    the grid spacing down to 1e-6 decades) from the three best grid points;
///    the best result wins. A constant that ends on the edge of its range is
///    reported (at_bound): its term is then in effect removed or saturated.
///
/// This file: steps 1-3 (the flight, the replay, the residuals); the
/// observations are observation.hpp, the fit calibration_fit.hpp, the
/// printed tables calibration_report.hpp.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "hamr/mission/observation.hpp"
#include "hamr/mission/run.hpp"
#include "hamr/reliability/component_reliability.hpp"

namespace hamr::mission {

/// The thrusts of one flight, one column per inner sample.
struct NominalFlight {
  std::string scenario, case_name;
  double dt = 0.0;     ///< inner sample [s]
  double t_f = 0.0;    ///< mission time [s]
  Eigen::MatrixXd u;   ///< n x steps, delivered thrusts at the end of every step [N]
  Eigen::VectorXd R0;  ///< initial reliabilities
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
  std::vector<double> t_m;                               ///< per rotor; negative: after t_f
  std::vector<reliability::FailureIntegralTerms> terms;  ///< Lambda_i(t_f) by term of (37)
  /// Lambda_i by term up to the flight's fault_step() (empty without a fault).
  std::vector<reliability::FailureIntegralTerms> terms_before_fault;
  double fault_time = -1.0;   ///< time of fault_step() [s] (negative: none)
  Eigen::VectorXd G_u, G_du;  ///< load terms of (36) at t_f
  Eigen::VectorXd max_G_du;   ///< largest G_du over the flight (after the first second)
};

Replay replay(const CompiledAirframe& airframe, const NominalFlight& flight,
              const reliability::ReliabilityParameters& p);

/// One row of the residual table.
struct Residual {
  std::string quantity;       ///< "R_s(t_f)", "t_m r1", ...
  std::string observed, got;  ///< as printed ("-" after t_f)
  double relative = 0.0;
};

std::vector<Residual> residuals(const Replay& r, const Observation& obs, double t_f);
/// Sum of squared relative residuals.
double cost(const std::vector<Residual>& rs);

}  // namespace hamr::mission
