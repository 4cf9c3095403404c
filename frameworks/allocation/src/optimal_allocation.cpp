#include "hamr/allocation/optimal_allocation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "hamr/allocation/bounded_least_squares.hpp"
#include "hamr/allocation/policies.hpp"
#include "hamr/allocation/prioritized_desaturation.hpp"
#include "hamr/core/rotor_set.hpp"

namespace hamr::allocation {

namespace {

constexpr const char* kOptimalWho = "optimal allocation: ";

double optimal_probability(double x, const char* what, Eigen::Index i) {
  if (!(std::isfinite(x) && x >= -kProbabilityTolerance && x <= 1.0 + kProbabilityTolerance)) {
    throw std::invalid_argument(std::string(kOptimalWho) + what + "_" + std::to_string(i + 1) + " = " +
                                std::to_string(x) + " is not in [0, 1]");
  }
  return std::clamp(x, 0.0, 1.0);
}

void optimal_check_size(Eigen::Index got, Eigen::Index n, const char* what) {
  if (got != n) {
    throw std::invalid_argument(std::string(kOptimalWho) + what + " has " + std::to_string(got) +
                                " entries, expected " + std::to_string(n));
  }
}

}  // namespace

void check(const OptimalAllocationParameters& p) {
  if (!(p.weight >= 0.0 && p.weight <= 1.0))
    throw std::invalid_argument(std::string(kOptimalWho) + "weight must be in [0, 1]");
  if (!(std::isfinite(p.authority) && p.authority >= 0.0)) {
    throw std::invalid_argument(std::string(kOptimalWho) + "authority must be finite and >= 0");
  }
  if (!(std::isfinite(p.concentration) && p.concentration >= 0.0)) {
    throw std::invalid_argument(std::string(kOptimalWho) + "concentration must be finite and >= 0");
  }
  if (!(p.R_th > 0.0 && p.R_th <= 1.0))
    throw std::invalid_argument(std::string(kOptimalWho) + "R_th must be in (0, 1]");
}

int protected_rotor(const Eigen::Ref<const Eigen::VectorXd>& R, const Eigen::Ref<const Eigen::VectorXd>& xi,
                    double R_th) {
  optimal_check_size(xi.size(), R.size(), "xi");
  int k = -1;
  double margin = 0.0;
  for (Eigen::Index i = 0; i < R.size(); ++i) {
    if (!(xi[i] > 0.0)) continue;
    const double r = optimal_probability(R[i], "R", i);
    if (r <= R_th) return -1;  // the first maintenance is due: nothing left to protect
    const double m = std::log(r / R_th);
    if (k < 0 || m < margin) {
      k = static_cast<int>(i);
      margin = m;
    }
  }
  return k;
}

void predicted_loss_direction(const Eigen::Ref<const Eigen::VectorXd>& I_B, const Eigen::Ref<const Eigen::VectorXd>& R,
                              const Eigen::Ref<const Eigen::VectorXd>& xi, const OptimalAllocationParameters& params,
                              Eigen::Ref<Eigen::VectorXd> p) {
  check(params);
  const Eigen::Index n = I_B.size();
  optimal_check_size(R.size(), n, "R");
  optimal_check_size(xi.size(), n, "xi");
  optimal_check_size(p.size(), n, "the direction");
  double largest = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!(std::isfinite(xi[i]) && xi[i] >= 0.0 && xi[i] <= 1.0)) {
      throw std::invalid_argument(std::string(kOptimalWho) + "xi_" + std::to_string(i + 1) + " is not in [0, 1]");
    }
    const double r = optimal_probability(R[i], "R", i);
    // p_S,i = I_B,i R_i (41), (34); the common load factor of (36) dropped (file comment)
    p[i] = xi[i] > 0.0 ? optimal_probability(I_B[i], "I_B", i) * r : 0.0;
    largest = std::max(largest, p[i]);
  }
  const double scale = largest > 0.0 ? (1.0 - params.weight) / largest : 0.0;
  p *= scale;
  const int k = protected_rotor(R, xi, params.R_th);
  if (k < 0) return;
  // Every rotor as close to R_th as k (symmetric inputs, symmetric answers).
  const double margin = std::log(std::clamp(R[k], 0.0, 1.0) / params.R_th);
  for (Eigen::Index i = 0; i < n; ++i) {
    if (xi[i] > 0.0 && std::log(std::clamp(R[i], 0.0, 1.0) / params.R_th) <= margin * (1.0 + 1e-12))
      p[i] += params.weight;
  }
}

OptimalAllocator::OptimalAllocator(const EffectivenessMatrix& B_str, const Eigen::VectorXd& u_max)
    : B_str_(B_str), B_CA_(B_str) {
  const Eigen::Index n = B_str.cols();
  if (n < 1 || n > kMaxRotors || !B_str.allFinite()) {
    throw std::invalid_argument(std::string(kOptimalWho) + "B_str must be finite with 1.." +
                                std::to_string(kMaxRotors) + " columns");
  }
  optimal_check_size(u_max.size(), n, "u_max");
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!(std::isfinite(u_max[i]) && u_max[i] > 0.0)) {
      throw std::invalid_argument(std::string(kOptimalWho) + "u_max of rotor " + std::to_string(i + 1) +
                                  " must be finite and > 0");
    }
  }
  u_max_ = u_max;
  u_min_ = Eigen::VectorXd::Zero(n);
  h_ = Eigen::VectorXd::Zero(n);
  c_ = Eigen::VectorXd::Zero(n);
  p_ = Eigen::VectorXd::Zero(n);
}

QuadraticAllocationReport OptimalAllocator::allocate(const Eigen::Vector4d& u_v,
                                                     const Eigen::Ref<const Eigen::VectorXd>& xi,
                                                     const Eigen::Ref<const Eigen::VectorXd>& I_B,
                                                     const Eigen::Ref<const Eigen::VectorXd>& R,
                                                     const OptimalAllocationParameters& params,
                                                     Desaturation desaturation, AllocationResult& out) {
  const Eigen::Index n = B_str_.cols();
  optimal_check_size(I_B.size(), n, "I_B");
  effective_matrix(B_str_, xi, B_CA_);  // (28), checks xi
  predicted_loss_direction(I_B, R, xi, params, p_);
  c_ = params.authority * p_.cwiseQuotient(u_max_);
  for (Eigen::Index i = 0; i < n; ++i) h_[i] = (1.0 + params.concentration * p_[i]) / (u_max_[i] * u_max_[i]);
  if (out.u_T.size() != n) out.u_T.resize(n);
  const QuadraticAllocationReport report = bounded_quadratic_allocation(B_CA_, u_v, u_min_, u_max_, h_, c_, out.u_T);
  out.policy_singular = false;
  out.policy_rcond = 1.0;
  out.bls_solves = report.bls_solves;
  out.bls_converged = report.converged;
  if (report.status == QuadraticAllocationStatus::Unattainable) {
    out.status = AllocationStatus::Saturated;
    out.stage = AllocationStage::BoundedLeastSquares;
    if (desaturation == Desaturation::Prioritized) {
      const PrioritizedReport pr = prioritized_bounded_least_squares(B_CA_, u_v, u_min_, u_max_, out.u_T);
      out.bls_solves += pr.solves;
      out.bls_converged = pr.converged;
      out.stage = AllocationStage::Prioritized;
    }
  } else {
    out.status = AllocationStatus::Exact;
    out.stage = AllocationStage::PolicyWeights;
  }
  Eigen::Vector4d v = u_v;
  for (Eigen::Index i = 0; i < n; ++i) v -= B_CA_.col(i) * out.u_T[i];
  out.unallocated = v;
  return report;
}

}  // namespace hamr::allocation
