#pragma once
/// @file assessment.hpp
/// The reliability assessment of a flight (`hamr assess`, docs/assess.md):
/// the reliability model (34)-(37) replayed on a flight's thrusts
/// (flight_thrusts.hpp) with hamr's own ComponentReliability, the same code
/// a hamr mission runs, and R_S from the compiled airframe's structure
/// function (40).
///
/// The replay: the model's clock starts at the start of the flight interval
/// (t = 0, hamr's take-off); sample j (time t_j, thrusts u_j) ends the step
/// ComponentReliability::step(t_j - t_(j-1), u_j), t_(-1) = 0: the thrust
/// linear between the samples, the first step at the first sample's thrust
/// (the model's own rule). A hamr run logged by `hamr mission --ulog` is
/// replayed step for step (its first sample is the end of its first control
/// interval). A failure the log reports (RotorFailure) sets R_i = 0
/// (set_faulty) before the first step that starts at or after it.
/// With a resample rate, the thrusts are first interpolated linearly onto the
/// grid t_0 + k / hz (t_0 the first sample) up to the last sample, which is
/// kept as the last point.

#include <Eigen/Core>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "hamr/assess/flight_thrusts.hpp"
#include "hamr/compiler/compiled_airframe.hpp"
#include "hamr/reliability/component_reliability.hpp"

namespace hamr::assess {

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

struct AssessOptions {
  reliability::ReliabilityParameters parameters;  ///< the mission file's `reliability` section
  std::vector<double> initial;                    ///< R_i^0 per rotor; empty: 1 for every rotor
  std::optional<double> resample_hz;              ///< limits::kResampleRate
  /// Called every 65 536 samples and at the end: (samples done, samples in all).
  std::function<void(std::size_t, std::size_t)> progress;
};

struct Assessment {
  int rotors = 0;
  std::vector<double> t;  ///< the assessed sample times [s] from the start of the flight interval
  RowMatrix u;            ///< samples x rotors: the thrusts replayed [N]
  RowMatrix R;            ///< samples x rotors: R_i after the step to each sample
  Eigen::VectorXd R_S;    ///< per sample
  Eigen::VectorXd R0;     ///< initial reliabilities
  Eigen::VectorXd R_tf;   ///< R_i at the last sample
  double R_S_tf = 0.0;
  std::vector<std::optional<double>> t_m;                ///< per rotor: first R_i <= R_th [s]; empty: not reached
  std::vector<reliability::FailureIntegralTerms> terms;  ///< Lambda_i(t_f) by term of (37)
  RotorSet faulty = 0;                                   ///< rotors the log reports failed (R_i = 0)
  std::size_t log_samples = 0;                           ///< thrust samples of the log's flight (before resampling)
  std::size_t samples() const { return t.size(); }
};

/// Interpolates the thrusts linearly onto the uniform grid of `hz` (see the
/// file comment). Throws hamr::InputError(log file, "--resample", ...) for a
/// rate outside limits::kResampleRate or a grid of more than
/// limits::kMaxAssessSamples points.
FlightThrusts resample(const FlightThrusts& f, double hz, const std::string& log_file);

/// The assessment of f on the compiled airframe ca (ca.rotor_count() ==
/// f.rotors). Throws hamr::InputError(log file, "--initial", ...) for
/// initial reliabilities of the wrong count or outside [0, 1], and
/// (through resample) for a bad rate; std::invalid_argument for parameters
/// ComponentReliability refuses.
Assessment assess(const FlightThrusts& f, const CompiledAirframe& ca, const AssessOptions& options,
                  const std::string& log_file);

/// The rotor sets of the verdicts: which single and double rotor failures the
/// airframe survives (the remaining rotors controllable at the rated thrust:
/// single failures from CompiledAirframe::single_failure, a pair when it
/// contains no minimal cut set of the rated structure).
struct FailureVerdicts {
  std::vector<RotorSet> single_survived, single_lost, double_survived, double_lost;
};
FailureVerdicts failure_verdicts(const CompiledAirframe& ca);

}  // namespace hamr::assess
