#include "hamr/mission/calibration_report.hpp"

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

std::string calibration_report(const Replay& r, const Observation& obs, double t_f) {
  std::ostringstream o;
  const std::vector<Residual> rs = residuals(r, obs, t_f);
  o << "| quantity | observed (" << obs.source << ") | hamr | relative residual |\n|---|---|---|---|\n";
  for (const Residual& x : rs) {
    o << "| " << x.quantity << " | " << x.observed << " | " << x.got << " | "
      << format_number("%+.1f%%", 100.0 * x.relative) << " |\n";
  }
  o << "\ncost (sum of squared relative residuals) = " << format_number("%.4g", cost(rs)) << "\n\n";
  o << "| rotor | t_m | Lambda(t_f) | baseline | load beta G_u | rate gamma G_du | G_u(t_f) | G_du(t_f) | max G_du |\n"
       "|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < r.terms.size(); ++i) {
    const auto& t = r.terms[i];
    const double L = t.total();
    const auto share = [&](double v) { return L > 0.0 ? format_number("%.1f%%", 100.0 * v / L) : std::string("-"); };
    o << "| " << i + 1 << " | " << (r.t_m[i] < 0.0 ? std::string("-") : format_number("%.0f", r.t_m[i])) << " | "
      << format_number("%.4f", L) << " | " << share(t.baseline) << " | " << share(t.load) << " | " << share(t.rate)
      << " | " << format_number("%.3f", r.G_u(static_cast<Eigen::Index>(i))) << " | "
      << format_number("%.3f", r.G_du(static_cast<Eigen::Index>(i))) << " | "
      << format_number("%.3f", r.max_G_du(static_cast<Eigen::Index>(i))) << " |\n";
  }
  if (!r.terms_before_fault.empty()) {
    o << "\nShares of Lambda before the fault (0 .. " << format_number("%g", r.fault_time)
      << " s) and of its growth after it (to t_f):\n\n"
         "| rotor | Lambda before | baseline | load | rate | Lambda after | baseline | load | rate |\n"
         "|---|---|---|---|---|---|---|---|---|\n";
    for (std::size_t i = 0; i < r.terms.size() && i < r.terms_before_fault.size(); ++i) {
      const auto& b = r.terms_before_fault[i];
      const reliability::FailureIntegralTerms a{r.terms[i].baseline - b.baseline, r.terms[i].load - b.load,
                                                r.terms[i].rate - b.rate};
      const auto shares = [&](const reliability::FailureIntegralTerms& t) {
        const double L = t.total();
        const auto share = [&](double v) {
          return L > 0.0 ? format_number("%.1f%%", 100.0 * v / L) : std::string("-");
        };
        return format_number("%.4f", L) + " | " + share(t.baseline) + " | " + share(t.load) + " | " + share(t.rate);
      };
      o << "| " << i + 1 << " | " << shares(b) << " | " << shares(a) << " |\n";
    }
  }
  return o.str();
}

}  // namespace hamr::mission
