#include "hamr/mission/calibration_fit.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "hamr/core/error.hpp"
#include "hamr/core/input_file.hpp"
#include "hamr/core/input_limits.hpp"
#include "hamr/core/names.hpp"
#include "hamr/core/number.hpp"
#include "hamr/core/text.hpp"
#include "hamr/config/yaml_reader.hpp"

namespace hamr::mission {

namespace {

using reliability::LoadReading;
using reliability::ReliabilityParameters;

/// Pattern search in log10 space from x inside the box [lo, hi] (one
/// coordinate at a time, steps halved when no move improves).
double pattern_search(const std::function<double(const std::vector<double>&)>& f, std::vector<double>& x, double c,
                      double step, const std::vector<double>& lo, const std::vector<double>& hi, int& evaluations) {
  for (; step > 1e-6; step *= 0.5) {
    bool improved = true;
    while (improved) {
      improved = false;
      for (std::size_t d = 0; d < x.size(); ++d) {
        for (double sign : {1.0, -1.0}) {
          std::vector<double> y = x;
          y[d] = std::clamp(y[d] + sign * step, lo[d], hi[d]);
          if (y[d] == x[d]) continue;
          const double cy = f(y);
          ++evaluations;
          if (cy < c) {
            c = cy;
            x = y;
            improved = true;
          }
        }
      }
    }
  }
  return c;
}

}  // namespace

std::pair<double, double> log10_range(FreeConstant k) {
  switch (k) {
    case FreeConstant::c: return {-3.0, 4.0};  // 1/s
    case FreeConstant::beta: return {-2.0, 2.0};
    case FreeConstant::gamma: return {0.0, 5.0};
    case FreeConstant::tau_u: return {-1.0, 8.0};   // s
    case FreeConstant::tau_du: return {-1.0, 8.0};  // s
  }
  return {0.0, 0.0};
}

std::vector<FreeConstant> default_free_constants(LoadReading reading) {
  if (reading == LoadReading::TimeConstant) return {FreeConstant::tau_u, FreeConstant::tau_du};
  return {FreeConstant::c};
}

std::vector<FreeConstant> parse_free_constants(const std::string& list, LoadReading reading) {
  std::vector<FreeConstant> out;
  std::stringstream in(list);
  for (std::string name; std::getline(in, name, ',');) {
    name = trim(name);
    const std::optional<FreeConstant> named = value_of(kFreeConstantNames, name);
    if (!named) {
      throw std::invalid_argument("unknown constant '" + name + "' (known: " + known_names(kFreeConstantNames) + ")");
    }
    const FreeConstant k = *named;
    const bool time_constant = reading == LoadReading::TimeConstant;
    if (!time_constant && (k == FreeConstant::tau_u || k == FreeConstant::tau_du)) {
      throw std::invalid_argument(name + " is not used by reading " + std::string(reliability::to_string(reading)));
    }
    if (time_constant && k == FreeConstant::c) {
      throw std::invalid_argument("c is not free under reading time_constant (only c tau_du matters: fit tau_du)");
    }
    if (std::find(out.begin(), out.end(), k) != out.end()) throw std::invalid_argument("'" + name + "' is repeated");
    out.push_back(k);
  }
  if (out.empty()) throw std::invalid_argument("names no constant");
  return out;
}

double get(const ReliabilityParameters& p, FreeConstant k) {
  switch (k) {
    case FreeConstant::c: return p.udot_ref_per_umax;
    case FreeConstant::beta: return p.beta;
    case FreeConstant::gamma: return p.gamma;
    case FreeConstant::tau_u: return p.tau_u;
    case FreeConstant::tau_du: return p.tau_du;
  }
  return 0.0;
}

void set(ReliabilityParameters& p, FreeConstant k, double v) {
  switch (k) {
    case FreeConstant::c: p.udot_ref_per_umax = v; break;
    case FreeConstant::beta: p.beta = v; break;
    case FreeConstant::gamma: p.gamma = v; break;
    case FreeConstant::tau_u: p.tau_u = v; break;
    case FreeConstant::tau_du: p.tau_du = v; break;
  }
}

double total_cost(const CompiledAirframe& ca, const std::vector<CalibrationPoint>& points,
                  const ReliabilityParameters& p) {
  double c = 0.0;
  for (const CalibrationPoint& pt : points)
    c += cost(residuals(replay(ca, pt.flight, p), pt.observation, pt.flight.t_f));
  return c;
}

FitResult fit(const CompiledAirframe& ca, const std::vector<CalibrationPoint>& points,
              const ReliabilityParameters& start, const std::vector<FreeConstant>& free,
              const std::function<void(const std::string&)>& progress) {
  if (free.empty()) throw std::invalid_argument("fit: no constant to fit");
  if (points.empty()) throw std::invalid_argument("fit: no observation to fit");
  const auto say = [&](const std::string& s) {
    if (progress) progress(s);
  };
  const std::size_t d = free.size();
  const auto params_at = [&](const std::vector<double>& x) {
    ReliabilityParameters p = start;
    for (std::size_t j = 0; j < d; ++j) set(p, free[j], std::pow(10.0, x[j]));
    return p;
  };
  const auto f = [&](const std::vector<double>& x) { return total_cost(ca, points, params_at(x)); };

  // Grid: at most about 1600 points in all, at most 141 per constant.
  const int per_dim =
      std::clamp(static_cast<int>(std::floor(std::pow(1600.0, 1.0 / static_cast<double>(d)) + 1e-9)), 3, 141);
  std::size_t total = 1;
  for (std::size_t j = 0; j < d; ++j) total *= static_cast<std::size_t>(per_dim);
  say("grid: " + std::to_string(total) + " points (" + std::to_string(per_dim) + " per constant)");
  std::vector<std::pair<double, std::vector<double>>> grid;
  grid.reserve(total);
  std::vector<int> idx(d, 0);
  std::vector<double> lower(d), upper(d);
  double spacing = 1e300;
  for (std::size_t j = 0; j < d; ++j) {
    std::tie(lower[j], upper[j]) = log10_range(free[j]);
    spacing = std::min(spacing, (upper[j] - lower[j]) / (per_dim - 1));
  }
  for (std::size_t k = 0; k < total; ++k) {
    std::vector<double> x(d);
    for (std::size_t j = 0; j < d; ++j) {
      const auto [lo, hi] = log10_range(free[j]);
      x[j] = lo + (hi - lo) * idx[j] / (per_dim - 1);
    }
    grid.emplace_back(f(x), x);
    for (std::size_t j = 0; j < d && ++idx[j] == per_dim; ++j) idx[j] = 0;
    if ((k + 1) % 500 == 0 || k + 1 == total) say("grid: " + std::to_string(k + 1) + "/" + std::to_string(total));
  }
  std::sort(grid.begin(), grid.end(), [](const auto& a, const auto& b) { return a.first < b.first; });

  FitResult best;
  best.cost = 1e300;
  int evaluations = static_cast<int>(total);
  const std::size_t starts = std::min<std::size_t>(3, grid.size());
  for (std::size_t s = 0; s < starts; ++s) {
    std::vector<double> x = grid[s].second;
    const double c = pattern_search(f, x, grid[s].first, spacing / 2.0, lower, upper, evaluations);
    say("pattern search " + std::to_string(s + 1) + "/" + std::to_string(starts) + ": cost " +
        format_number("%.6g", c));
    if (c < best.cost) {
      best.cost = c;
      best.parameters = params_at(x);
      best.at_bound.clear();
      for (std::size_t j = 0; j < d; ++j) {
        if (x[j] == lower[j] || x[j] == upper[j]) best.at_bound.push_back(free[j]);
      }
    }
  }
  best.evaluations = evaluations;
  return best;
}

}  // namespace hamr::mission
