#include "hamr/assess/flight_thrusts.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "hamr/core/error.hpp"
#include "hamr/core/input_limits.hpp"
#include "hamr/core/number.hpp"

namespace hamr::assess {
namespace {

using flightlog::FlightLog;
using flightlog::Topic;

constexpr int kMotorChannels = 12;   // actuator_motors.control[12]
constexpr int kOutputChannels = 16;  // actuator_outputs.output[16]

double seconds(std::uint64_t us) { return 1e-6 * static_cast<double>(us); }

std::string channel_text(const std::string& topic, int c) {
  return topic == "actuator_motors" ? "control[" + std::to_string(c - 1) + "]"
                                    : "output[" + std::to_string(c - 1) + "]";
}

/// A boolean of a status topic over time: its rows' values (latest wins).
struct Flag {
  const Topic* topic = nullptr;
  std::vector<double> value;  ///< 1 when the condition for flight holds
};

Flag read_flag(const FlightLog& log, const char* name, const char* field, bool flight_when) {
  Flag f;
  const Topic* t = log.find_topic(name);
  if (t == nullptr || t->empty()) return f;
  f.topic = t;
  for (double v : t->column(field)) f.value.push_back((v != 0.0) == flight_when ? 1.0 : 0.0);
  return f;
}

/// The flight interval (see flight_thrusts.hpp).
FlightInterval flight_interval(const FlightLog& log, const Topic& thrust) {
  FlightInterval out;
  out.log_start_us = log.start_time_us;
  const Flag armed = read_flag(log, "actuator_armed", "armed", true);
  const Flag air = read_flag(log, "vehicle_land_detected", "landed", false);
  std::vector<const Flag*> flags;
  for (const Flag* f : {&armed, &air}) {
    if (f->topic) flags.push_back(f);
  }
  if (flags.empty()) {
    out.start_us = thrust.timestamps().front();
    out.end_us = thrust.timestamps().back();
    out.rule = "the whole log (it has neither actuator_armed nor vehicle_land_detected)";
    out.segments = 1;
    return out;
  }
  out.rule = armed.topic && air.topic
                 ? "armed (actuator_armed.armed) and in the air (vehicle_land_detected.landed false)"
             : armed.topic ? "armed (actuator_armed.armed; the log has no vehicle_land_detected)"
                           : "in the air (vehicle_land_detected.landed false; the log has no actuator_armed)";
  std::set<std::uint64_t> times;
  for (const Flag* f : flags) times.insert(f->topic->timestamps().begin(), f->topic->timestamps().end());
  std::vector<std::size_t> next(flags.size(), 0);
  std::vector<double> state(flags.size(), 0.0);
  bool flying = false;
  std::uint64_t since = 0, first = 0, last = 0;
  double in_flight = 0.0;
  for (const std::uint64_t t : times) {
    for (std::size_t k = 0; k < flags.size(); ++k) {
      const auto& ts = flags[k]->topic->timestamps();
      while (next[k] < ts.size() && ts[next[k]] <= t) state[k] = flags[k]->value[next[k]++];
    }
    const bool now = std::all_of(state.begin(), state.end(), [](double v) { return v != 0.0; });
    if (now && !flying) {
      since = t;
      if (out.segments++ == 0) first = t;
    } else if (!now && flying) {
      last = t;
      in_flight += seconds(t - since);
    }
    flying = now;
  }
  if (flying) {
    last = std::max(log.last_time_us, since);
    in_flight += seconds(last - since);
  }
  const Flag& decisive = air.topic ? air : armed;
  if (out.segments == 0) {
    throw InputError(log.file, decisive.topic->name(),
                     "the log has no flight: the vehicle is never " + out.rule + ": nothing to assess");
  }
  out.start_us = first;
  out.end_us = last;
  out.on_ground = std::max(0.0, out.duration() - in_flight);
  return out;
}

/// The channel of every rotor, checked against the topic's channels.
std::vector<int> channels_of(const FlightLog& log, const ThrustOptions& o, int n, const std::string& topic,
                             int available) {
  std::vector<int> c = o.motors;
  const std::string what =
      topic == "actuator_motors" ? "motors (actuator_motors.control)" : "outputs (actuator_outputs.noutputs)";
  if (c.empty()) {
    if (n > available) {
      throw InputError(log.file, topic,
                       "has " + std::to_string(available) + " " + what + " for an airframe of " + std::to_string(n) +
                           " rotors: map them with --motors");
    }
    for (int i = 1; i <= n; ++i) c.push_back(i);
    return c;
  }
  if (static_cast<int>(c.size()) != n) {
    throw InputError(log.file, "--motors",
                     "has " + std::to_string(c.size()) + " channels but the airframe has " + std::to_string(n) +
                         " rotors (one channel per rotor)");
  }
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (c[i] < 1 || c[i] > available) {
      throw InputError(log.file, "--motors",
                       "rotor " + std::to_string(i + 1) + "'s channel " + std::to_string(c[i]) +
                           " is outside the log's " + std::to_string(available) + " " + what + ": 1 to " +
                           std::to_string(available));
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (c[j] == c[i]) {
        throw InputError(log.file, "--motors",
                         "channel " + std::to_string(c[i]) + " is given for rotors " + std::to_string(j + 1) + " and " +
                             std::to_string(i + 1));
      }
    }
  }
  return c;
}

/// A PWM limit of output channel c: the first given of the per-output, the
/// MAIN-wide and the global parameter (a negative value means "not set", as
/// older PX4 writes -1), else PX4's default.
std::pair<double, std::string> pwm_limit(const FlightLog& log, const std::string& kind, int c, double fallback) {
  for (const std::string& name : {"PWM_MAIN_" + kind + std::to_string(c), "PWM_MAIN_" + kind, "PWM_" + kind}) {
    const auto it = log.parameters.find(name);
    if (it != log.parameters.end() && flightlog::param_number(it->second) >= 0.0) {
      return {flightlog::param_number(it->second), name};
    }
  }
  return {fallback, "default"};
}

}  // namespace

std::map<std::string, double> parameter_numbers(const FlightLog& log) {
  std::map<std::string, double> out;
  for (const auto& [name, value] : log.parameters) out.emplace(name, flightlog::param_number(value));
  return out;
}

FlightThrusts flight_thrusts(const FlightLog& log, const Eigen::VectorXd& u_max, const ThrustOptions& options) {
  const int n = static_cast<int>(u_max.size());
  FlightThrusts out;
  out.rotors = n;
  ThrustSource& src = out.source;
  const Topic* topic = log.find_topic("actuator_motors");
  if (topic == nullptr || topic->empty()) topic = log.find_topic("actuator_outputs");
  if (topic == nullptr || topic->empty()) {
    throw InputError(log.file, "actuator_motors",
                     "the log has no rows of actuator_motors or actuator_outputs: no thrusts to assess");
  }
  src.topic = topic->name();
  const bool motors = src.topic == "actuator_motors";
  out.interval = flight_interval(log, *topic);
  const FlightInterval& iv = out.interval;

  // The rows inside the interval, their timestamps increasing.
  const std::vector<std::uint64_t>& ts = topic->timestamps();
  std::vector<std::size_t> rows;
  SampleStatistics& st = out.stats;
  st.topic_rows = topic->size();
  for (std::size_t k = 0; k < ts.size(); ++k) {
    if (ts[k] < iv.start_us || ts[k] > iv.end_us) continue;
    ++st.interval_rows;
    if (!rows.empty() && ts[k] <= ts[rows.back()]) {
      ++st.non_increasing;
      continue;
    }
    rows.push_back(k);
  }
  if (rows.size() < 2) {
    throw InputError(
        log.file, src.topic,
        "has " + std::to_string(rows.size()) + " row(s) in the flight (" + iv.rule + "): at least 2 are needed");
  }
  if (static_cast<double>(rows.size()) > limits::kMaxAssessSamples) {
    throw InputError(log.file, src.topic,
                     "has " + std::to_string(rows.size()) + " rows in the flight, more than the limit of " +
                         number_text(limits::kMaxAssessSamples) + " samples (thin them with --resample)");
  }

  int available = kMotorChannels;
  if (!motors) {
    double most = 0.0;
    const std::vector<double> count = topic->column("noutputs");
    for (std::size_t k : rows) most = std::max(most, count[k]);
    available = static_cast<int>(std::clamp(most, 0.0, static_cast<double>(kOutputChannels)));
  }
  src.channels = channels_of(log, options, n, src.topic, available);

  double f = 0.0;
  if (!motors) {
    if (const auto it = log.parameters.find("THR_MDL_FAC"); it != log.parameters.end()) {
      f = flightlog::param_number(it->second);
      src.thrust_model_factor_given = true;
      if (!(f >= 0.0 && f <= 1.0)) {
        throw InputError(log.file, "THR_MDL_FAC", number_text(f) + " is outside PX4's range [0, 1] (motor_params.c)");
      }
    }
    src.thrust_model_factor = f;
    for (int i = 0; i < n; ++i) {
      const int c = src.channels[static_cast<std::size_t>(i)];
      const auto [lo, lo_from] = pwm_limit(log, "MIN", c, 1000.0);
      const auto [hi, hi_from] = pwm_limit(log, "MAX", c, 2000.0);
      if (!(hi > lo)) {
        throw InputError(log.file, hi_from == "default" ? lo_from : hi_from,
                         "output " + std::to_string(c) + ": PWM maximum " + number_text(hi) +
                             " us is not above its minimum " + number_text(lo) + " us (" + lo_from + ")");
      }
      src.pwm_min.push_back(lo);
      src.pwm_max.push_back(hi);
      src.pwm_min_from.push_back(lo_from);
      src.pwm_max_from.push_back(hi_from);
    }
  }

  const std::size_t N = rows.size();
  out.t.resize(N);
  for (std::size_t j = 0; j < N; ++j) out.t[j] = seconds(ts[rows[j]] - iv.start_us);
  out.u.assign(N * static_cast<std::size_t>(n), 0.0);
  st.nan.assign(static_cast<std::size_t>(n), 0);
  st.clamped.assign(static_cast<std::size_t>(n), 0);
  for (int i = 0; i < n; ++i) {
    const int c = src.channels[static_cast<std::size_t>(i)];
    const std::vector<double> v = topic->column(channel_text(src.topic, c));
    std::size_t& nan = st.nan[static_cast<std::size_t>(i)];
    std::size_t& clamped = st.clamped[static_cast<std::size_t>(i)];
    for (std::size_t j = 0; j < N; ++j) {
      double x = v[rows[j]];
      if (std::isnan(x)) {
        ++nan;
        continue;  // PX4: a stopped or unused motor, no thrust
      }
      if (!motors) {
        const double s = (x - src.pwm_min[static_cast<std::size_t>(i)]) /
                         (src.pwm_max[static_cast<std::size_t>(i)] - src.pwm_min[static_cast<std::size_t>(i)]);
        // A signal below the minimum (disarmed, 900 us) is no thrust, not a
        // clamped value; above the maximum it is.
        if (s > 1.0) ++clamped;
        x = std::clamp(s, 0.0, 1.0);
        x = f * x * x + (1.0 - f) * x;
      } else if (x < 0.0 || x > 1.0) {
        ++clamped;
        x = std::clamp(x, 0.0, 1.0);
      }
      out.u[j * static_cast<std::size_t>(n) + static_cast<std::size_t>(i)] = x * u_max(i);
    }
    if (nan == N) {
      throw InputError(log.file, motors ? "--motors" : src.topic,
                       "rotor " + std::to_string(i + 1) + "'s channel " + channel_text(src.topic, c) + " of " +
                           src.topic +
                           " is NaN (an unused motor) in every sample of the flight: map the rotors with "
                           "--motors");
    }
  }

  // Rates and gaps.
  std::vector<double> periods(N - 1);
  for (std::size_t j = 1; j < N; ++j) periods[j - 1] = out.t[j] - out.t[j - 1];
  std::vector<double> sorted = periods;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2), sorted.end());
  st.median_period = sorted[sorted.size() / 2];
  st.min_period = *std::min_element(periods.begin(), periods.end());
  st.max_period = *std::max_element(periods.begin(), periods.end());
  st.mean_rate = static_cast<double>(N - 1) / (out.t.back() - out.t.front());
  st.gap_limit = kGapFactor * st.median_period;
  for (double p : periods) {
    if (p > st.gap_limit) {
      ++st.gaps;
      st.gap_time += p;
      st.longest_gap = std::max(st.longest_gap, p);
    }
  }
  for (const flightlog::Dropout& d : log.dropouts) {
    if (d.time_us >= iv.start_us && d.time_us <= iv.end_us) {
      ++st.dropouts;
      st.dropout_time += 1e-3 * d.duration_ms;
    }
  }

  // Failures reported by PX4's failure detector.
  if (const Topic* fd = log.find_topic("failure_detector_status"); fd != nullptr && !fd->empty()) {
    const std::vector<double> mask = fd->column("motor_failure_mask");
    RotorSet failed = 0;
    for (std::size_t k = 0; k < fd->size(); ++k) {
      const std::uint64_t t = fd->timestamps()[k];
      if (t > iv.end_us) break;
      const auto bits = static_cast<std::uint32_t>(mask[k]);
      for (int i = 0; i < n; ++i) {
        const int bit = motors ? src.channels[static_cast<std::size_t>(i)] - 1 : i;
        if (((bits >> bit) & 1u) && !contains(failed, i)) {
          failed |= RotorSet{1} << i;
          out.failures.push_back({i, t <= iv.start_us ? 0.0 : seconds(t - iv.start_us)});
        }
      }
    }
  }
  return out;
}

}  // namespace hamr::assess
