#pragma once
/// @file assessment_report.hpp
/// What `hamr assess` writes and prints (docs/assess.md): assessment.json,
/// assessment.csv, the figures (plots/*.gp rendered to PNG and SVG, as the
/// mission reports draw them: hamr/core/gnuplot_figures.hpp) and the printed
/// summary. Every number reported is finite (a quantity that is not, e.g. a
/// maintenance time not reached, is null in JSON and "-" in text).

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "hamr/assess/assessment.hpp"
#include "hamr/core/atomic_output.hpp"
#include "hamr/core/gnuplot_figures.hpp"

namespace hamr::assess {

/// Where the airframe came from.
struct AirframeSource {
  bool from_log = false;  ///< the log's CA_* parameters (else a URDF file)
  std::string file;       ///< the URDF, or the log
  std::string note;       ///< e.g. "mass from MPC_THR_HOVER 0.5; inertia estimated"
};

/// What PX4's own one-motor failure handling would do
/// (codegen/autopilot/failure_handling.hpp: with CA_FAILURE_MODE 1 the first
/// motor the failure detector reports is removed from the allocation).
struct Px4Handling {
  std::vector<bool> survives;           ///< per rotor: a controllable hover without it
  std::optional<int> log_failure_mode;  ///< CA_FAILURE_MODE in the log, when given
};

/// Everything one assessment reports.
struct AssessmentReport {
  std::string log_file;
  const FlightThrusts* flight = nullptr;  ///< as read from the log (before any resampling)
  const Assessment* result = nullptr;
  const CompiledAirframe* airframe = nullptr;
  AirframeSource airframe_source;
  Px4Handling px4;
  std::string reliability_file;  ///< the mission file whose `reliability` section was used
  reliability::ReliabilityParameters parameters;
  std::optional<double> resample_hz;
};

/// assessment.json (the keys: docs/assess.md).
nlohmann::json assessment_json(const AssessmentReport& r);

/// The rows of the CSV and the figures: the first and last sample and every
/// sample at least kRowSpacing after the previous row.
inline constexpr double kRowSpacing = 0.1;  // [s]
std::vector<std::size_t> report_rows(const Assessment& a);

/// assessment.csv: t [s from the start of the flight], u1..un [N], R1..Rn, R_S.
std::string assessment_csv(const AssessmentReport& r);

/// The gnuplot scripts ("component_reliability.gp", "system_reliability.gp",
/// "thrusts.gp").
std::vector<std::pair<std::string, std::string>> assessment_plot_scripts(const AssessmentReport& r);

/// The printed summary (lines ending in '\n').
std::string assessment_summary(const AssessmentReport& r);

/// Stages assessment.json, assessment.csv and plots/ into out (not committed).
FigureSummary write_assessment(AtomicOutput& out, const AssessmentReport& r, const FigureOptions& figures = {});

}  // namespace hamr::assess
