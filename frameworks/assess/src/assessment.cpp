#include "hamr/assess/assessment.hpp"

#include <cmath>
#include <stdexcept>

#include "hamr/core/error.hpp"
#include "hamr/core/input_limits.hpp"
#include "hamr/core/number.hpp"

namespace hamr::assess {

FlightThrusts resample(const FlightThrusts& f, double hz, const std::string& log_file) {
  if (!std::isfinite(hz) || !limits::kResampleRate.contains(hz)) {
    throw InputError(log_file, "--resample", limits::kResampleRate.violation(hz));
  }
  const std::size_t N = f.samples();
  const auto n = static_cast<std::size_t>(f.rotors);
  const double t0 = f.t.front(), span = f.t.back() - t0;
  const double points = std::floor(span * hz) + 2.0;  // the grid and the last sample
  if (points > limits::kMaxAssessSamples) {
    throw InputError(log_file, "--resample",
                     number_text(hz) + " Hz gives " + number_text(points) + " samples over the " + number_text(span) +
                         " s of the flight, more than the limit of " + number_text(limits::kMaxAssessSamples));
  }
  FlightThrusts out = f;
  out.t.clear();
  out.u.clear();
  out.t.reserve(static_cast<std::size_t>(points));
  out.u.reserve(static_cast<std::size_t>(points) * n);
  std::size_t j = 0;  // f.t[j] <= t < f.t[j + 1]
  for (std::size_t k = 0;; ++k) {
    double t = t0 + static_cast<double>(k) / hz;
    const bool last = t >= f.t.back() - 1e-9 / hz;
    if (last) t = f.t.back();
    while (j + 2 < N && f.t[j + 1] <= t) ++j;
    const double w = std::clamp((t - f.t[j]) / (f.t[j + 1] - f.t[j]), 0.0, 1.0);
    out.t.push_back(t);
    for (std::size_t i = 0; i < n; ++i) out.u.push_back((1.0 - w) * f.u[j * n + i] + w * f.u[(j + 1) * n + i]);
    if (last) break;
  }
  return out;
}

Assessment assess(const FlightThrusts& flight, const CompiledAirframe& ca, const AssessOptions& o,
                  const std::string& log_file) {
  const int n = ca.rotor_count();
  if (flight.rotors != n) {
    throw std::invalid_argument("assess: the thrusts are of " + std::to_string(flight.rotors) +
                                " rotors, the airframe has " + std::to_string(n));
  }
  Assessment a;
  a.rotors = n;
  a.log_samples = flight.samples();
  a.R0 = Eigen::VectorXd::Ones(n);
  if (!o.initial.empty()) {
    if (static_cast<int>(o.initial.size()) != n) {
      throw InputError(log_file, "--initial",
                       "has " + std::to_string(o.initial.size()) + " values but the airframe has " + std::to_string(n) +
                           " rotors (one R_i^0 per rotor)");
    }
    for (int i = 0; i < n; ++i) {
      const double r = o.initial[static_cast<std::size_t>(i)];
      if (!(r >= 0.0 && r <= 1.0)) {
        throw InputError(log_file, "--initial",
                         "rotor " + std::to_string(i + 1) + ": " + number_text(r) + " is not a reliability in [0, 1]");
      }
      a.R0(i) = r;
    }
  }
  FlightThrusts resampled;
  const FlightThrusts* f = &flight;
  if (o.resample_hz) {
    resampled = resample(flight, *o.resample_hz, log_file);
    f = &resampled;
  }
  reliability::ComponentReliability h(o.parameters, a.R0, ca.airframe.u_max());
  const std::size_t N = f->samples();
  a.t = f->t;
  a.u = Eigen::Map<const RowMatrix>(f->u.data(), static_cast<Eigen::Index>(N), n);
  a.R.resize(static_cast<Eigen::Index>(N), n);
  a.R_S.resize(static_cast<Eigen::Index>(N));
  const auto apply_failures = [&](std::size_t& next, double until) {
    for (; next < f->failures.size() && f->failures[next].t <= until; ++next) {
      h.set_faulty(f->failures[next].rotor);
      a.faulty |= RotorSet{1} << f->failures[next].rotor;
    }
  };
  std::size_t next_failure = 0;
  double previous = 0.0;
  for (std::size_t j = 0; j < N; ++j) {
    apply_failures(next_failure, previous);
    const double dt = f->t[j] - previous;
    if (dt > 0.0) h.step(dt, a.u.row(static_cast<Eigen::Index>(j)).transpose());
    previous = f->t[j];
    a.R.row(static_cast<Eigen::Index>(j)) = h.R().transpose();
    a.R_S(static_cast<Eigen::Index>(j)) = ca.system_reliability({h.R().data(), static_cast<std::size_t>(n)});
    if (o.progress && (j + 1) % 65536 == 0) o.progress(j + 1, N);
  }
  // A failure reported at the last sample still counts at the end.
  if (next_failure < f->failures.size()) {
    apply_failures(next_failure, previous);
    a.R.row(static_cast<Eigen::Index>(N) - 1) = h.R().transpose();
    a.R_S(static_cast<Eigen::Index>(N) - 1) = ca.system_reliability({h.R().data(), static_cast<std::size_t>(n)});
  }
  if (o.progress) o.progress(N, N);
  a.R_tf = h.R();
  a.R_S_tf = a.R_S(static_cast<Eigen::Index>(N) - 1);
  for (int i = 0; i < n; ++i) {
    const double tm = h.maintenance_time(i);
    a.t_m.push_back(tm >= 0.0 ? std::optional<double>(tm) : std::nullopt);
    a.terms.push_back(h.failure_integral_terms(i));
  }
  return a;
}

FailureVerdicts failure_verdicts(const CompiledAirframe& ca) {
  FailureVerdicts v;
  const int n = ca.rotor_count();
  for (int i = 0; i < n; ++i) {
    const RotorSet s = RotorSet{1} << i;
    (ca.single_failure[static_cast<std::size_t>(i)].controllable ? v.single_survived : v.single_lost).push_back(s);
  }
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      const RotorSet pair = (RotorSet{1} << i) | (RotorSet{1} << j);
      bool survived = ca.healthy.controllable;
      for (RotorSet cut : ca.rated.min_cut_sets) survived = survived && (cut & ~pair) != 0;
      (survived ? v.double_survived : v.double_lost).push_back(pair);
    }
  }
  return v;
}

}  // namespace hamr::assess
