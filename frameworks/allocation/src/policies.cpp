#include "hamr/allocation/policies.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace hamr::allocation {

namespace {

/// Checks a probability-like value (I_B_i or R_i) and clamps rounding excess.
double probability(double x, const char* what, Eigen::Index i) {
  if (!(std::isfinite(x) && x >= -kProbabilityTolerance && x <= 1.0 + kProbabilityTolerance)) {
    throw std::invalid_argument(std::string("allocation policy: ") + what + "_" + std::to_string(i + 1) + " = " +
                                std::to_string(x) + " is not in [0, 1]");
  }
  return std::clamp(x, 0.0, 1.0);
}

void check_sizes(Eigen::Index in, Eigen::Index out) {
  if (in != out) {
    throw std::invalid_argument("allocation policy: input has " + std::to_string(in) + " entries, output " +
                                std::to_string(out));
  }
}

void check_all(const Eigen::Ref<const Eigen::VectorXd>& v, const char* what) {
  for (Eigen::Index i = 0; i < v.size(); ++i) probability(v[i], what, i);
}

}  // namespace

AllocationOptions default_options(Policy p) {
  AllocationOptions o;
  o.redefine_on_bounds = is_starred(p);
  return o;
}

double sigmoid(double x) { return 1.0 / (1.0 + std::exp(-x)); }

void weights_case_A(const Eigen::Ref<const Eigen::VectorXd>& I_B, Eigen::Ref<Eigen::VectorXd> out) {
  check_sizes(I_B.size(), out.size());
  for (Eigen::Index i = 0; i < I_B.size(); ++i) out[i] = 1.0 - probability(I_B[i], "I_B", i);
}

void weights_case_A_star_2(const Eigen::Ref<const Eigen::VectorXd>& I_B, Eigen::Ref<Eigen::VectorXd> out) {
  check_sizes(I_B.size(), out.size());
  for (Eigen::Index i = 0; i < I_B.size(); ++i) {
    const double w = 1.0 - probability(I_B[i], "I_B", i);
    const double w2 = w * w;
    out[i] = w2 * w2 * w;
  }
}

void weights_case_B(const Eigen::Ref<const Eigen::VectorXd>& R, Eigen::Ref<Eigen::VectorXd> out) {
  check_sizes(R.size(), out.size());
  for (Eigen::Index i = 0; i < R.size(); ++i) {
    const double r = probability(R[i], "R", i);
    out[i] = 60.0 * sigmoid(25.0 * (r - 0.95)) + 5.0 * r;
  }
}

void weights_case_B_star_2(const Eigen::Ref<const Eigen::VectorXd>& R, Eigen::Ref<Eigen::VectorXd> out) {
  check_sizes(R.size(), out.size());
  for (Eigen::Index i = 0; i < R.size(); ++i) {
    const double r = probability(R[i], "R", i);
    out[i] = 300.0 * sigmoid(30.0 * (r - 0.8)) + 5.0 * r;
  }
}

void policy_weights(Policy p, const Eigen::Ref<const Eigen::VectorXd>& I_B, const Eigen::Ref<const Eigen::VectorXd>& R,
                    AllocationWeights& out) {
  const Eigen::Index n = I_B.size();
  if (n < 1 || R.size() != n) {
    throw std::invalid_argument("allocation policy: I_B has " + std::to_string(n) + " entries and R " +
                                std::to_string(R.size()) + " (need the same size >= 1)");
  }
  check_all(I_B, "I_B");
  check_all(R, "R");
  if (out.W1_inv.size() != n) out.W1_inv.resize(n);
  if (out.W2_inv.size() != n) out.W2_inv.resize(n);
  out.partitioned = is_starred(p);
  switch (p) {
    case Policy::Nominal:
    case Policy::Optimal: out.W1_inv.setOnes(); break;
    case Policy::A: weights_case_A(I_B, out.W1_inv); break;
    case Policy::B: weights_case_B(R, out.W1_inv); break;
    case Policy::AStar:
      weights_case_A(I_B, out.W1_inv);
      weights_case_A_star_2(I_B, out.W2_inv);
      return;
    case Policy::BStar:
      weights_case_B(R, out.W1_inv);
      weights_case_B_star_2(R, out.W2_inv);
      return;
  }
  out.W2_inv = out.W1_inv;
}

AllocationWeights policy_weights(Policy p, const Eigen::Ref<const Eigen::VectorXd>& I_B,
                                 const Eigen::Ref<const Eigen::VectorXd>& R) {
  AllocationWeights w;
  policy_weights(p, I_B, R, w);
  return w;
}

}  // namespace hamr::allocation
