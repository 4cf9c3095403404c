#include "hamr/allocation/control_allocator.hpp"

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "hamr/core/rotor_set.hpp"

namespace hamr::allocation {

namespace {

int checked_rotor_count(const EffectivenessMatrix& B_str) {
  const Eigen::Index n = B_str.cols();
  if (n < 1 || n > kMaxRotors) {
    throw std::invalid_argument("ControlAllocator: B_str has " + std::to_string(n) + " columns, expected 1.." +
                                std::to_string(kMaxRotors));
  }
  if (!B_str.allFinite()) throw std::invalid_argument("ControlAllocator: B_str is not finite");
  return static_cast<int>(n);
}

}  // namespace

ControlAllocator::ControlAllocator(const EffectivenessMatrix& B_str, const Eigen::VectorXd& u_max)
    : B_str_(B_str), B_CA_(B_str), workspace_(checked_rotor_count(B_str)) {
  const Eigen::Index n = B_str_.cols();
  if (u_max.size() != n) {
    throw std::invalid_argument("ControlAllocator: u_max has " + std::to_string(u_max.size()) + " entries, B_str has " +
                                std::to_string(n) + " columns");
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!(u_max[i] > 0.0 && std::isfinite(u_max[i]))) {
      throw std::invalid_argument("ControlAllocator: u_max of rotor " + std::to_string(i + 1) +
                                  " must be finite and > 0");
    }
  }
  u_max_ = u_max;
  u_min_ = Eigen::VectorXd::Zero(n);
}

ControlAllocator::ControlAllocator(const EffectivenessMatrix& B_str, double u_max)
    : ControlAllocator(B_str, Eigen::VectorXd::Constant(B_str.cols(), u_max)) {}

AllocationResult ControlAllocator::make_result() const {
  AllocationResult r;
  r.u_T = Eigen::VectorXd::Zero(rotor_count());
  return r;
}

void ControlAllocator::allocate(const Eigen::Vector4d& u_v, const Eigen::Ref<const Eigen::VectorXd>& xi,
                                const AllocationWeights& weights, const AllocationOptions& options,
                                AllocationResult& out) {
  const Eigen::Index n = B_str_.cols();
  if (weights.W1_inv.size() != n || (weights.partitioned && weights.W2_inv.size() != n)) {
    throw std::invalid_argument("ControlAllocator: weights have " + std::to_string(weights.W1_inv.size()) + "/" +
                                std::to_string(weights.W2_inv.size()) + " entries, expected " + std::to_string(n));
  }
  effective_matrix(B_str_, xi, B_CA_);  // (28), checks xi
  if (weights.partitioned) {
    const std::array<Eigen::Vector4d, 2> u = partition_thrust_torque(u_v);  // (44)
    const std::array<VirtualControlPart, 2> parts{{{u[0], weights.W1_inv}, {u[1], weights.W2_inv}}};
    algorithm1(B_CA_, parts, u_min_, u_max_, options, workspace_, out);
  } else {
    const std::array<VirtualControlPart, 1> parts{{{u_v, weights.W1_inv}}};
    algorithm1(B_CA_, parts, u_min_, u_max_, options, workspace_, out);
  }
}

AllocationResult ControlAllocator::allocate(const Eigen::Vector4d& u_v, const Eigen::Ref<const Eigen::VectorXd>& xi,
                                            const AllocationWeights& weights, const AllocationOptions& options) {
  AllocationResult r = make_result();
  allocate(u_v, xi, weights, options, r);
  return r;
}

}  // namespace hamr::allocation
