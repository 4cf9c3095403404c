#include "hamr/assess/assessment_report.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "hamr/core/escape.hpp"
#include "hamr/core/number.hpp"

namespace hamr::assess {
namespace {

using nlohmann::json;

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

json rotor_list(RotorSet s) { return numbers(s); }

json set_list(const std::vector<RotorSet>& sets) {
  json out = json::array();
  for (RotorSet s : sets) out.push_back(numbers(s));
  return out;
}

/// "{1,2} {1,3}" (at most `most` sets, then "...").
std::string sets_text(const std::vector<RotorSet>& sets, std::size_t most = 12) {
  if (sets.empty()) return "none";
  std::string out;
  for (std::size_t k = 0; k < sets.size() && k < most; ++k) {
    out += k ? " {" : "{";
    const std::vector<int> rotors = numbers(sets[k]);
    for (std::size_t i = 0; i < rotors.size(); ++i) {
      if (i > 0) out += ',';
      out += std::to_string(rotors[i]);
    }
    out += '}';
  }
  if (sets.size() > most) out += " ...";
  return out;
}

std::vector<RotorSet> px4_survived(const Px4Handling& p, bool survived) {
  std::vector<RotorSet> out;
  for (std::size_t i = 0; i < p.survives.size(); ++i) {
    if (p.survives[i] == survived) out.push_back(RotorSet{1} << i);
  }
  return out;
}

std::string thrust_model(const ThrustSource& s) {
  if (s.topic == "actuator_motors") return "u_i = clamp(control[c_i - 1], 0, 1) x u_max,i (CA_ROTOR*_CT)";
  return "s = clamp((pwm - min) / (max - min), 0, 1); u_i = (f s^2 + (1 - f) s) x u_max,i, f = THR_MDL_FAC = " +
         number_text(s.thrust_model_factor) + (s.thrust_model_factor_given ? "" : " (absent: 0)");
}

const char* kPx4Handling =
    "CA_FAILURE_MODE 1: the first motor PX4's failure detector reports is removed from the effectiveness matrix and "
    "the allocation goes on with the others (ControlAllocator.cpp, check_for_motor_failures); a second failure is "
    "not handled";

std::string px4_note(const Px4Handling& p) {
  if (!p.log_failure_mode) return "the log does not give CA_FAILURE_MODE";
  if (*p.log_failure_mode == 0) return "the log's CA_FAILURE_MODE is 0: PX4 keeps allocating to a failed motor";
  return "the log's CA_FAILURE_MODE is " + std::to_string(*p.log_failure_mode);
}

}  // namespace

json assessment_json(const AssessmentReport& r) {
  const Assessment& a = *r.result;
  const FlightThrusts& f = *r.flight;
  const CompiledAirframe& ca = *r.airframe;
  const int n = a.rotors;
  json t_m = json::array(), R = json::array(), R0 = json::array();
  for (int i = 0; i < n; ++i) {
    const auto& tm = a.t_m[static_cast<std::size_t>(i)];
    t_m.push_back(tm ? json(*tm) : json(nullptr));
    R.push_back(a.R_tf(i));
    R0.push_back(a.R0(i));
  }
  json per_rotor = json::array();
  reliability::FailureIntegralTerms all;
  for (const auto& t : a.terms) {
    const double total = t.total();
    per_rotor.push_back({{"Lambda", total},
                         {"baseline", t.baseline},
                         {"load", t.load},
                         {"rate", t.rate},
                         {"shares",
                          {{"baseline", total > 0 ? t.baseline / total : 0.0},
                           {"load", total > 0 ? t.load / total : 0.0},
                           {"rate", total > 0 ? t.rate / total : 0.0}}}});
    all.baseline += t.baseline;
    all.load += t.load;
    all.rate += t.rate;
  }
  const double total = all.total();
  json failures = json::array();
  for (const RotorFailure& x : f.failures) failures.push_back({{"rotor", x.rotor + 1}, {"t", x.t}});
  const FailureVerdicts v = failure_verdicts(ca);
  const reliability::ReliabilityParameters& p = r.parameters;
  json reliability = {{"mission", r.reliability_file},
                      {"reading", reliability::to_string(p.reading)},
                      {"lambda0", p.lambda0},
                      {"beta", p.beta},
                      {"gamma", p.gamma},
                      {"R_th", p.R_th},
                      {"beta_factor", p.beta_factor},
                      {"udot_ref_per_umax", p.udot_ref_per_umax},
                      {"rate_cutoff", p.rate_cutoff},
                      {"rate_gate", p.rate_gate}};
  if (p.reading == reliability::LoadReading::TimeConstant) {
    reliability["tau_u"] = p.tau_u;
    reliability["tau_du"] = p.tau_du;
  }
  const Eigen::VectorXd u_max_vector = ca.airframe.u_max();
  const std::vector<double> u_max(u_max_vector.data(), u_max_vector.data() + n);
  const ThrustSource& s = f.source;
  json thrusts = {{"topic", s.topic}, {"channels", s.channels}, {"model", thrust_model(s)}};
  if (s.topic == "actuator_outputs") {
    thrusts["pwm_min"] = s.pwm_min;
    thrusts["pwm_max"] = s.pwm_max;
    thrusts["pwm_min_from"] = s.pwm_min_from;
    thrusts["pwm_max_from"] = s.pwm_max_from;
    thrusts["THR_MDL_FAC"] = s.thrust_model_factor;
  }
  const FlightInterval& iv = f.interval;
  const SampleStatistics& st = f.stats;
  json out = {
      {"log", r.log_file},
      {"rotors", n},
      {"R_S_tf", a.R_S_tf},
      {"t_f", a.t.back()},
      {"R", R},
      {"R0", R0},
      {"t_m", t_m},
      {"faulty", rotor_list(a.faulty)},
      {"failures", failures},
      {"lambda",
       {{"per_rotor", per_rotor},
        {"shares",
         {{"baseline", total > 0 ? all.baseline / total : 0.0},
          {"load", total > 0 ? all.load / total : 0.0},
          {"rate", total > 0 ? all.rate / total : 0.0}}}}},
      {"airframe",
       {{"name", ca.airframe.name},
        {"source", r.airframe_source.from_log ? "log parameters" : "file"},
        {"file", r.airframe_source.file},
        {"note", r.airframe_source.note},
        {"mass", ca.airframe.mass},
        {"u_max", u_max}}},
      {"verdicts",
       {{"all_rotors_controllable", ca.healthy.controllable},
        {"single_failures_survived", set_list(v.single_survived)},
        {"single_failures_lost", set_list(v.single_lost)},
        {"double_failures_survived", set_list(v.double_survived)},
        {"double_failures_lost", set_list(v.double_lost)},
        {"px4",
         {{"handling", kPx4Handling},
          {"CA_FAILURE_MODE", r.px4.log_failure_mode ? json(*r.px4.log_failure_mode) : json(nullptr)},
          {"note", px4_note(r.px4)},
          {"survives_loss_of", set_list(px4_survived(r.px4, true))},
          {"lost_after_loss_of", set_list(px4_survived(r.px4, false))}}}}},
      {"thrusts", thrusts},
      {"flight_interval",
       {{"rule", iv.rule},
        {"start_us", iv.start_us},
        {"end_us", iv.end_us},
        {"start_s", 1e-6 * static_cast<double>(iv.start_us - std::min(iv.start_us, iv.log_start_us))},
        {"duration_s", iv.duration()},
        {"segments", iv.segments},
        {"on_ground_s", iv.on_ground}}},
      {"samples",
       {{"topic_rows", st.topic_rows},
        {"in_interval", st.interval_rows},
        {"non_increasing_dropped", st.non_increasing},
        {"used", f.samples()},
        {"assessed", a.samples()},
        {"resample_hz", r.resample_hz ? json(*r.resample_hz) : json(nullptr)},
        {"nan_as_zero", st.nan},
        {"clamped", st.clamped}}},
      {"rate",
       {{"median_hz", 1.0 / st.median_period},
        {"mean_hz", st.mean_rate},
        {"median_period_s", st.median_period},
        {"min_period_s", st.min_period},
        {"max_period_s", st.max_period}}},
      {"gaps",
       {{"limit_s", st.gap_limit},
        {"count", st.gaps},
        {"longest_s", st.longest_gap},
        {"total_s", st.gap_time},
        {"dropouts", st.dropouts},
        {"dropout_s", st.dropout_time}}},
      {"reliability", reliability},
  };
  return out;
}

std::vector<std::size_t> report_rows(const Assessment& a) {
  std::vector<std::size_t> rows;
  const std::size_t N = a.samples();
  for (std::size_t j = 0; j < N; ++j) {
    if (rows.empty() || j + 1 == N || a.t[j] - a.t[rows.back()] >= kRowSpacing - 1e-9) rows.push_back(j);
  }
  return rows;
}

std::string assessment_csv(const AssessmentReport& r) {
  const Assessment& a = *r.result;
  const int n = a.rotors;
  std::ostringstream o;
  o << "t";
  for (int i = 1; i <= n; ++i) o << ",u" << i;
  for (int i = 1; i <= n; ++i) o << ",R" << i;
  o << ",R_S\n";
  char buf[64];
  for (std::size_t j : report_rows(a)) {
    const auto k = static_cast<Eigen::Index>(j);
    std::snprintf(buf, sizeof buf, "%.6f", a.t[j]);
    o << buf;
    for (int i = 0; i < n; ++i) o << fmt(",%.9g", a.u(k, i));
    for (int i = 0; i < n; ++i) o << fmt(",%.9g", a.R(k, i));
    o << fmt(",%.9g", a.R_S(k)) << "\n";
  }
  return o.str();
}

std::vector<std::pair<std::string, std::string>> assessment_plot_scripts(const AssessmentReport& r) {
  const Assessment& a = *r.result;
  const int n = a.rotors;
  const std::vector<std::size_t> rows = report_rows(a);
  // One datablock: t, u_1..u_n, R_1..R_n, R_S.
  std::string data = "$a << EOD\n";
  for (std::size_t j : rows) {
    const auto k = static_cast<Eigen::Index>(j);
    put_plot_number(data, a.t[j]);
    for (int i = 0; i < n; ++i) put_plot_number(data += ' ', a.u(k, i));
    for (int i = 0; i < n; ++i) put_plot_number(data += ' ', a.R(k, i));
    put_plot_number(data += ' ', a.R_S(k));
    data += '\n';
  }
  data += "EOD\n";
  const std::string name = std::filesystem::path(r.log_file).filename().string();
  const std::string of = " of '." + gnuplot_string(name);
  const std::string x = "  set xlabel 't [s] from the start of the flight'\n";
  std::vector<std::pair<std::string, std::string>> out;
  {
    std::string g =
        gnuplot_script_head("component reliability R_i(t), hamr assess", data, "component_reliability", "900,500");
    g += "  set title 'Component reliability R_i" + of + " noenhanced\n" + x + "  set ylabel 'R_i'\n" +
         "  set arrow 1 from graph 0, first " + fmt("%.6g", r.parameters.R_th) + " to graph 1, first " +
         fmt("%.6g", r.parameters.R_th) + " nohead dt 2 lc rgb 'gray'\n" + "  plot for [i=" + std::to_string(n + 2) +
         ":" + std::to_string(2 * n + 1) + "] $a using 1:i with lines title sprintf('r%d', i - " +
         std::to_string(n + 1) + ")\n  unset arrow 1\n}\n";
    out.emplace_back("component_reliability.gp", g);
  }
  {
    std::string g =
        gnuplot_script_head("system reliability R_S(t), hamr assess", data, "system_reliability", "900,500");
    g += "  set title 'System reliability R_S" + of + " noenhanced\n" + x + "  set ylabel 'R_S'\n" +
         "  plot $a using 1:" + std::to_string(2 * n + 2) + " with lines lw 2 title 'R_S'\n}\n";
    out.emplace_back("system_reliability.gp", g);
  }
  {
    std::string g = gnuplot_script_head("rotor thrusts u_i(t), hamr assess", data, "thrusts", "900,500");
    g += "  set title 'Rotor thrust u_i [N]" + of + " noenhanced\n" + x + "  set ylabel 'u_i [N]'\n" +
         "  plot for [i=2:" + std::to_string(n + 1) + "] $a using 1:i with lines title sprintf('r%d', i - 1)\n}\n";
    out.emplace_back("thrusts.gp", g);
  }
  return out;
}

std::string assessment_summary(const AssessmentReport& r) {
  const Assessment& a = *r.result;
  const FlightThrusts& f = *r.flight;
  const CompiledAirframe& ca = *r.airframe;
  const FlightInterval& iv = f.interval;
  const SampleStatistics& st = f.stats;
  const ThrustSource& s = f.source;
  const int n = a.rotors;
  std::ostringstream o;
  o << "assess " << printable(r.log_file) << ": airframe " << printable(ca.airframe.name) << ", " << n << " rotors ("
    << (r.airframe_source.from_log ? "from the log's CA_ROTOR* parameters"
                                   : "from " + printable(r.airframe_source.file))
    << (r.airframe_source.note.empty() ? "" : "; " + r.airframe_source.note) << ")\n";
  o << "thrusts: " << s.topic << " channels";
  for (std::size_t k = 0; k < s.channels.size(); ++k) o << (k ? "," : " ") << s.channels[k];
  o << ", "
    << (s.topic == "actuator_motors" ? "control x CT" : "PWM through THR_MDL_FAC " + number_text(s.thrust_model_factor))
    << "\n";
  o << "flight: " << fmt("%.2f", iv.duration()) << " s from "
    << fmt("%.2f", 1e-6 * static_cast<double>(iv.start_us - std::min(iv.start_us, iv.log_start_us)))
    << " s of the log, " << iv.rule << "; " << iv.segments << " segment(s)"
    << (iv.on_ground > 0 ? ", " + fmt("%.2f", iv.on_ground) + " s on the ground between" : "") << "\n";
  std::size_t nan = 0, clamped = 0;
  for (std::size_t k : st.nan) nan += k;
  for (std::size_t k : st.clamped) clamped += k;
  o << "samples: " << f.samples() << " at " << fmt("%.4g", 1.0 / st.median_period) << " Hz (median; periods "
    << fmt("%.4g", st.min_period) << "-" << fmt("%.4g", st.max_period) << " s), " << st.gaps << " gap(s) over "
    << fmt("%.3g", st.gap_limit) << " s (longest " << fmt("%.3g", st.longest_gap) << " s), " << st.dropouts
    << " dropout(s), " << nan << " NaN value(s) read as 0, " << clamped << " clamped, " << st.non_increasing
    << " row(s) with a repeated timestamp dropped";
  if (r.resample_hz) o << "; resampled at " << number_text(*r.resample_hz) << " Hz to " << a.samples() << " samples";
  o << "\n";
  const reliability::ReliabilityParameters& p = r.parameters;
  o << "reliability: " << printable(r.reliability_file) << " (" << reliability::to_string(p.reading) << ", c "
    << number_text(p.udot_ref_per_umax) << " 1/s, rate_cutoff " << number_text(p.rate_cutoff) << " Hz, rate_gate "
    << number_text(p.rate_gate) << ", R_th " << number_text(p.R_th) << ")\n";
  o << "R_S(t_f) = " << fmt("%.6g", a.R_S_tf) << " at t_f = " << fmt("%.2f", a.t.back()) << " s\n";
  o << "rotor  R_i(0)    R_i(t_f)   t_m [s]   Lambda      baseline  load    rate\n";
  for (int i = 0; i < n; ++i) {
    const auto& t = a.terms[static_cast<std::size_t>(i)];
    const double total = t.total();
    const auto& tm = a.t_m[static_cast<std::size_t>(i)];
    const auto share = [&](double x) { return fmt("%5.1f %%", total > 0 ? 100.0 * x / total : 0.0); };
    char line[200];
    std::snprintf(line, sizeof line, "%5d  %-8.6g  %-9.6g  %-8s  %-10.4g  %s   %s  %s%s\n", i + 1, a.R0(i), a.R_tf(i),
                  tm ? fmt("%.1f", *tm).c_str() : "-", total, share(t.baseline).c_str(), share(t.load).c_str(),
                  share(t.rate).c_str(), contains(a.faulty, i) ? "  (failed, from the log)" : "");
    o << line;
  }
  const FailureVerdicts v = failure_verdicts(ca);
  o << "verdicts: survives the loss of " << sets_text(v.single_survived) << " (single), " << v.double_survived.size()
    << " of " << v.double_survived.size() + v.double_lost.size() << " pairs"
    << (v.double_survived.empty() ? "" : ": " + sets_text(v.double_survived, 8)) << "\n";
  o << "PX4 (CA_FAILURE_MODE 1) keeps a controllable hover after losing " << sets_text(px4_survived(r.px4, true))
    << "; " << px4_note(r.px4) << "\n";
  return o.str();
}

FigureSummary write_assessment(AtomicOutput& out, const AssessmentReport& r, const FigureOptions& figures) {
  out.write("assessment.json", assessment_json(r).dump(2, ' ', false, json::error_handler_t::replace) + "\n");
  out.write("assessment.csv", assessment_csv(r));
  return write_figures(out, "plots", assessment_plot_scripts(r), figures);
}

}  // namespace hamr::assess
