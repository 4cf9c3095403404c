#include "export_text.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "hamr/core/error.hpp"

namespace hamr::autopilot::detail {

std::string float32_text(double v) {
  const float f = static_cast<float>(v);
  if (f == 0.0f) return "0";
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, f);
  return std::string(buf, end);
}

std::string fixed_text(double v, int decimals) {
  if (std::fabs(v) < 0.5 * std::pow(10.0, -decimals)) v = 0.0;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::string comment_safe(const std::string& text) {
  std::string out;
  for (char ch : text) {
    const auto u = static_cast<unsigned char>(ch);
    out += (u < 0x20 || u > 0x7e) ? '?' : (ch == '#' ? '_' : ch);
  }
  return out;
}

void require_rotor_count(const CompiledAirframe& c, Autopilot autopilot, int max, const std::string& where) {
  const int n = c.rotor_count();
  if (n <= max) return;
  throw InputError(c.airframe.source_file, std::string("--format ") + to_string(autopilot),
                   std::to_string(n) + " rotors: " + display_name(autopilot) + " takes at most " + std::to_string(max) +
                       " (" + where + ")");
}

void comment_line(std::string& out, const std::string& prefix, const std::string& text) {
  out += prefix;
  if (!text.empty()) {
    out += ' ';
    out += text;
  }
  out += '\n';
}

std::string lateral_force_comment(const Airframe& a, const MotorMix& M, const std::string& autopilot,
                                  const std::string& prefix) {
  double tilt = 0.0;
  for (const Rotor& r : a.rotors) tilt = std::max(tilt, r.axis.head<2>().norm());
  if (!(tilt > kZeroFactor)) return "";
  const Eigen::Matrix<double, 2, 4> F = horizontal_force(a, M);
  std::string s;
  comment_line(
      s, prefix,
      "Tilted rotors: up to " + fixed_text(tilt, 4) + " of a rotor's thrust is horizontal. " + autopilot + "'s");
  comment_line(s, prefix, "motor matrix has no lateral force: it neither models nor compensates the horizontal force");
  comment_line(s, prefix, "[N] (hamr body frame, x forward, y left) that a unit command of each column produces:");
  const char* names[4] = {"throttle", "roll", "pitch", "yaw"};
  for (int k = 0; k < 4; ++k) {
    comment_line(s, prefix,
                 std::string("  ") + names[k] + ": (" + fixed_text(F(0, k), 4) + ", " + fixed_text(F(1, k), 4) + ")");
  }
  comment_line(s, prefix, "Torques and vertical thrust include the tilt.");
  comment_line(s, prefix, "");
  return s;
}

CompiledAirframe in_plan_order(const CompiledAirframe& c, const MotorPlan& plan) {
  CompiledAirframe out = c;
  out.airframe = in_motor_order(c.airframe, plan);
  for (std::size_t k = 0; k < plan.rotor_of_motor.size(); ++k) {
    out.single_failure[k] = c.single_failure[static_cast<std::size_t>(plan.rotor_of_motor[k])];
  }
  return out;
}

std::vector<SingleFailure> single_failures_by_rotor(const CompiledAirframe& in_order, Autopilot autopilot,
                                                    const MotorMix& mix) {
  std::vector<SingleFailure> f = single_failures(in_order, autopilot, mix);
  for (std::size_t k = 0; k < f.size(); ++k) f[k].rotor = in_order.airframe.rotors[k].number;
  return f;
}

std::string source_text(const CompiledAirframe& c) {
  if (c.airframe.source_file.empty()) return "built in memory";
  return "from " + comment_safe(std::filesystem::path(c.airframe.source_file).filename().string());
}

}  // namespace hamr::autopilot::detail
