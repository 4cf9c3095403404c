#include "hamr/autopilot/failure_handling.hpp"

#include <Eigen/SVD>
#include <cstdio>
#include <stdexcept>

#include "export_text.hpp"

namespace hamr::autopilot {
namespace {

/// Remaining motor commands must lie in (margin, 1 - margin) of full range.
constexpr double kCommandMargin = 1e-9;

/// ArduPilot's check_for_failed_motor acts only with this many motors or more.
constexpr int kArduPilotMinMotorsForLossHandling = 6;

/// "{1,3,5}" (hamr's set notation), "{}" for none.
std::string rotor_list(const std::vector<int>& rotors) {
  std::string s = "{";
  for (std::size_t k = 0; k < rotors.size(); ++k) {
    if (k > 0) s += ',';
    s += std::to_string(rotors[k]);
  }
  return s + "}";
}

const char* handling_text(Autopilot a) {
  switch (a) {
    case Autopilot::PX4:
      return "PX4 (CA_FAILURE_MODE 1, set below; ControlAllocator.cpp check_for_motor_failures) removes the first\n"
             "failed motor that its failure detector reports from the effectiveness matrix and allocates\n"
             "on the others: it survives the loss when the remaining rotors are controllable (hamr's\n"
             "verdict). A second failure is not handled. Detection needs FD_ACT_EN and ESC telemetry.";
    case Autopilot::ArduPilot:
      return "ArduPilot (AP_MotorsMatrix.cpp check_for_failed_motor) detects a lost motor only with 6 or\n"
             "more motors, then lets its command saturate (thrust boost) but keeps this mix unchanged: it\n"
             "survives when the unchanged mix without that motor still has a hover, i.e. a command v\n"
             "with E_-k M_-k v = hover and every other motor strictly inside (0, 1) (hamr: docs/export.md).";
    case Autopilot::Betaflight:
      return "Betaflight has no motor-failure handling (no detection, the mix is never changed): it\n"
             "survives none. For information, 'fixed mix' says whether this mix without that motor\n"
             "still has a hover (a command v with E_-k M_-k v = hover, other motors inside (0, 1)).";
  }
  return "";
}

}  // namespace

bool fixed_mix_hover(const EffectivenessRows& E, const MotorMix& M, const Eigen::Vector4d& hover, int lost) {
  if (E.cols() != M.rows() || lost < 0 || lost >= E.cols()) {
    throw std::invalid_argument("fixed_mix_hover: sizes do not match or rotor index out of range");
  }
  Eigen::Matrix4d G = Eigen::Matrix4d::Zero();
  for (Eigen::Index j = 0; j < E.cols(); ++j) {
    if (j != lost) G += E.col(j) * M.row(j);
  }
  const Eigen::JacobiSVD<Eigen::Matrix4d> svd(G, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Vector4d sigma = svd.singularValues();
  if (!(sigma(3) > 1e-10 * sigma(0))) return false;
  const Eigen::Vector4d v = svd.solve(hover);
  for (Eigen::Index j = 0; j < E.cols(); ++j) {
    if (j == lost) continue;
    const double u = M.row(j).dot(v);
    if (!(u > kCommandMargin && u < 1.0 - kCommandMargin)) return false;
  }
  return true;
}

std::vector<SingleFailure> single_failures(const CompiledAirframe& c, Autopilot autopilot, const MotorMix& mix) {
  const int n = c.rotor_count();
  std::vector<SingleFailure> out(static_cast<std::size_t>(n));
  EffectivenessRows E;
  if (autopilot != Autopilot::PX4) {
    if (mix.rows() != n) throw std::invalid_argument("single_failures: the mix does not have one row per rotor");
    E = mixer_axes_effectiveness(c.airframe, autopilot);
  }
  for (int k = 0; k < n; ++k) {
    SingleFailure& f = out[static_cast<std::size_t>(k)];
    f.rotor = k + 1;
    f.hamr = c.single_failure[static_cast<std::size_t>(k)];
    switch (autopilot) {
      case Autopilot::PX4: f.autopilot_survives = f.hamr.controllable; break;
      case Autopilot::ArduPilot:
        f.fixed_mix_hover = fixed_mix_hover(E, mix, c.airframe.hover_point(), k);
        f.autopilot_survives = n >= kArduPilotMinMotorsForLossHandling && f.fixed_mix_hover;
        break;
      case Autopilot::Betaflight:
        f.fixed_mix_hover = fixed_mix_hover(E, mix, c.airframe.hover_point(), k);
        f.autopilot_survives = false;
        break;
    }
  }
  return out;
}

std::string failure_comment(const std::vector<SingleFailure>& failures, Autopilot autopilot,
                            const std::string& prefix) {
  std::string s;
  auto line = [&](const std::string& text) { detail::comment_line(s, prefix, text); };
  line("Single rotor failures. hamr: the other rotors at rated thrust keep the hover point controllable");
  line("(rank 4 and ACAI > margin epsilon, the compiler's single-failure verdicts; boundary: |ACAI| <= epsilon,");
  line("not controllable).");
  std::string text = handling_text(autopilot);
  for (std::size_t at = 0; at != std::string::npos;) {
    const std::size_t nl = text.find('\n', at);
    line(text.substr(at, nl == std::string::npos ? std::string::npos : nl - at));
    at = nl == std::string::npos ? nl : nl + 1;
  }
  const bool mix_column = autopilot != Autopilot::PX4;
  line(std::string("  rotor  hamr                          ") + (mix_column ? "fixed mix  " : "") +
       display_name(autopilot));
  std::vector<int> hamr_ok, hamr_boundary, autopilot_ok, differ;
  for (const SingleFailure& f : failures) {
    char buf[160];
    char verdict[64];
    const char* label = f.hamr.controllable ? "controllable" : f.hamr.boundary ? "boundary" : "uncontrollable";
    std::snprintf(verdict, sizeof verdict, "%s (ACAI %.4g)", label, f.hamr.acai == 0.0 ? 0.0 : f.hamr.acai);  // no -0
    std::snprintf(buf, sizeof buf, "  %5d  %-30s%s%s", f.rotor, verdict,
                  mix_column ? (f.fixed_mix_hover ? "hover      " : "no hover   ") : "",
                  f.autopilot_survives ? "survives" : "lost");
    line(buf);
    if (f.hamr.controllable) hamr_ok.push_back(f.rotor);
    if (f.hamr.boundary) hamr_boundary.push_back(f.rotor);
    if (f.autopilot_survives) autopilot_ok.push_back(f.rotor);
    if (f.hamr.controllable != f.autopilot_survives) differ.push_back(f.rotor);
  }
  const std::string n = std::to_string(failures.size());
  line("hamr: controllable after losing one of " + rotor_list(hamr_ok) + " (" + std::to_string(hamr_ok.size()) +
       " of " + n + " rotors).");
  if (!hamr_boundary.empty()) line("hamr: on the boundary after losing one of " + rotor_list(hamr_boundary) + ".");
  line(std::string(display_name(autopilot)) + ": survives losing one of " + rotor_list(autopilot_ok) + " (" +
       std::to_string(autopilot_ok.size()) + " of " + n + " rotors).");
  line(differ.empty() ? std::string("They agree on every rotor.") : "They differ on " + rotor_list(differ) + ".");
  return s;
}

}  // namespace hamr::autopilot
