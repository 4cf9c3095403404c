#include "hamr/campaign/prediction.hpp"

#include <stdexcept>

#include "hamr/controllability/acai.hpp"

namespace hamr::campaign {

Prediction predict(const CompiledAirframe& ca, RotorSet failed, double effectiveness) {
  if (!(effectiveness >= 0.0 && effectiveness < 1.0)) {
    throw std::invalid_argument("predict: effectiveness must lie in [0, 1)");
  }
  const Airframe& af = ca.airframe;
  const int n = af.rotor_count();
  controllability::Assessment a;
  // The compiled airframe's band: the same verdict rule as the compiler's (docs/verdict_rule.md).
  if (effectiveness == 0.0) {
    a = controllability::assess(af, all_rotors(n) & ~failed, controllability::ThrustLimit::Rated, ca.band);
  } else {
    Eigen::VectorXd u_max = af.u_max();
    for (int i : indices(failed)) u_max(i) *= effectiveness;
    a = controllability::assess(af.B_str, u_max, af.hover_point(), controllability::ThrustLimit::Rated, ca.band);
  }
  return {a.controllable, a.acai, a.rank, a.exact};
}

}  // namespace hamr::campaign
