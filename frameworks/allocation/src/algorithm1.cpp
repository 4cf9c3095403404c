#include "hamr/allocation/algorithm1.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "hamr/allocation/bounded_least_squares.hpp"
#include "hamr/allocation/prioritized_desaturation.hpp"
#include "hamr/core/error.hpp"
#include "hamr/core/rotor_set.hpp"

namespace hamr::allocation {

namespace {

bool zero_column(const Eigen::Ref<const EffectivenessMatrix>& B, Eigen::Index i) {
  return (B.col(i).array() == 0.0).all();
}

void clamp_into(Eigen::Ref<Eigen::VectorXd> u, const Eigen::Ref<const Eigen::VectorXd>& u_min,
                const Eigen::Ref<const Eigen::VectorXd>& u_max) {
  for (Eigen::Index i = 0; i < u.size(); ++i) u[i] = std::clamp(u[i], u_min[i], u_max[i]);
}

/// B u without temporaries.
Eigen::Vector4d apply(const Eigen::Ref<const EffectivenessMatrix>& B, const Eigen::Ref<const Eigen::VectorXd>& u) {
  Eigen::Vector4d v = Eigen::Vector4d::Zero();
  for (Eigen::Index i = 0; i < B.cols(); ++i) v += B.col(i) * u[i];
  return v;
}

}  // namespace

const char* to_string(AllocationStatus s) {
  switch (s) {
    case AllocationStatus::Exact: return "exact";
    case AllocationStatus::RedefinedWeights: return "redefined-weights";
    case AllocationStatus::Saturated: return "saturated";
    case AllocationStatus::Singular: return "singular";
  }
  return "?";
}

const char* to_string(AllocationStage s) {
  switch (s) {
    case AllocationStage::PolicyWeights: return "policy-weights";
    case AllocationStage::IdentityWeights: return "identity-weights";
    case AllocationStage::Clamped: return "clamped";
    case AllocationStage::BoundedLeastSquares: return "bounded-least-squares";
    case AllocationStage::Prioritized: return "prioritized";
  }
  return "?";
}

std::array<Eigen::Vector4d, 2> partition_thrust_torque(const Eigen::Vector4d& u_v) {
  return {Eigen::Vector4d(u_v[0], 0.0, 0.0, 0.0), Eigen::Vector4d(0.0, u_v[1], u_v[2], u_v[3])};
}

bool within_bounds(const Eigen::Ref<const Eigen::VectorXd>& u_T, const Eigen::Ref<const Eigen::VectorXd>& u_min,
                   const Eigen::Ref<const Eigen::VectorXd>& u_max, double tol) {
  for (Eigen::Index i = 0; i < u_T.size(); ++i) {
    if (!(u_T[i] >= u_min[i] - tol && u_T[i] <= u_max[i] + tol)) return false;
  }
  return true;
}

Algorithm1Workspace::Algorithm1Workspace(int n) {
  if (n < 1 || n > kMaxRotors) {
    throw std::invalid_argument("Algorithm1Workspace: rotor count " + std::to_string(n) + " outside [1, " +
                                std::to_string(kMaxRotors) + "]");
  }
  part = Eigen::VectorXd::Zero(n);
  identity = Eigen::VectorXd::Ones(n);
  factors.fill(GeneralizedInverseFactor(n));
}

const GeneralizedInverseFactor& Algorithm1Workspace::factor_for(const Eigen::Ref<const EffectivenessMatrix>& B_CA,
                                                                const Eigen::Ref<const Eigen::VectorXd>& W_inv,
                                                                double rcond_threshold) {
  for (const GeneralizedInverseFactor& f : factors) {
    if (f.factors(B_CA, W_inv, rcond_threshold)) return f;
  }
  GeneralizedInverseFactor& f = factors[static_cast<std::size_t>(next_factor)];
  next_factor = (next_factor + 1) % static_cast<int>(factors.size());
  f.factor(B_CA, W_inv, rcond_threshold);
  return f;
}

void algorithm1(const Eigen::Ref<const EffectivenessMatrix>& B_CA, std::span<const VirtualControlPart> parts,
                const Eigen::Ref<const Eigen::VectorXd>& u_min, const Eigen::Ref<const Eigen::VectorXd>& u_max,
                const AllocationOptions& options, Algorithm1Workspace& workspace, AllocationResult& out) {
  const Eigen::Index n = B_CA.cols();
  detail::check_rotor_bounds(n, u_min, u_max, -1, "Algorithm 1: ");
  if (parts.empty()) throw std::invalid_argument("Algorithm 1: no sub-vectors u_v,i (30)");
  if (workspace.rotor_count() != n) {
    throw std::invalid_argument("Algorithm 1: workspace made for " + std::to_string(workspace.rotor_count()) +
                                " rotors, B_CA has " + std::to_string(n));
  }
  if (!(options.bound_tolerance >= 0.0 && std::isfinite(options.bound_tolerance))) {
    throw std::invalid_argument("Algorithm 1: bound_tolerance must be finite and >= 0");
  }
  if (!B_CA.allFinite()) throw std::invalid_argument("Algorithm 1: B_CA is not finite");
  Eigen::Vector4d u_v = Eigen::Vector4d::Zero();
  for (std::size_t p = 0; p < parts.size(); ++p) {
    const auto& W = parts[p].W_inv;
    if (W.size() != n) {
      throw std::invalid_argument("Algorithm 1: W_" + std::to_string(p + 1) + "_inv has " + std::to_string(W.size()) +
                                  " entries, expected " + std::to_string(n));
    }
    for (Eigen::Index i = 0; i < n; ++i) {
      if (!(W[i] >= 0.0 && std::isfinite(W[i]))) {
        throw std::invalid_argument("Algorithm 1: W_" + std::to_string(p + 1) + "_inv entry " + std::to_string(i + 1) +
                                    " = " + std::to_string(W[i]) + " is not a finite non-negative weight");
      }
    }
    if (!parts[p].u_v.allFinite()) {
      throw std::invalid_argument("Algorithm 1: u_v," + std::to_string(p + 1) + " is not finite");
    }
    u_v += parts[p].u_v;
  }
  if (out.u_T.size() != n) out.u_T.resize(n);
  Eigen::Ref<Eigen::VectorXd> u = out.u_T;

  const auto finish = [&](AllocationStatus status, AllocationStage stage) {
    clamp_into(u, u_min, u_max);
    for (Eigen::Index i = 0; i < n; ++i) {
      if (zero_column(B_CA, i)) u[i] = 0.0;
    }
    if (!u.allFinite()) {
      throw NumericalError("Algorithm 1: non-finite thrust (internal error)");
    }
    out.status = status;
    out.stage = stage;
    out.unallocated = u_v - apply(B_CA, u);
  };

  // Stage 1: (31)-(32) with the policy weights.
  out.policy_singular = false;
  out.policy_rcond = std::numeric_limits<double>::infinity();
  out.bls_solves = 0;
  out.bls_converged = true;
  u.setZero();
  for (const VirtualControlPart& part : parts) {
    const InverseReport r =
        workspace.factor_for(B_CA, part.W_inv, options.rcond_threshold).solve(part.u_v, workspace.part);
    out.policy_rcond = std::min(out.policy_rcond, r.rcond);
    if (r.status == InverseStatus::Singular) {
      out.policy_singular = true;
      break;
    }
    u += workspace.part;
  }
  if (!out.policy_singular && within_bounds(u, u_min, u_max, options.bound_tolerance)) {
    finish(AllocationStatus::Exact, AllocationStage::PolicyWeights);
    return;
  }

  bool last_singular = out.policy_singular;
  const Desaturation d = options.desaturation;
  if (options.redefine_on_bounds) {
    // Stage 2: Algorithm 1's redefinition W_i_inv = I (sum of (31) = (27) of u_v).
    const InverseReport r = workspace.factor_for(B_CA, workspace.identity, options.rcond_threshold).solve(u_v, u);
    last_singular = r.status == InverseStatus::Singular;
    if (!last_singular && within_bounds(u, u_min, u_max, options.bound_tolerance)) {
      finish(AllocationStatus::RedefinedWeights, AllocationStage::IdentityWeights);
      return;
    }
  }
  const bool clamp = d == Desaturation::Clamp || (d == Desaturation::Paper && !options.redefine_on_bounds);
  if (clamp && !last_singular) {
    // Stage 3: the generalized inverse limited by the rotors.
    finish(AllocationStatus::Saturated, AllocationStage::Clamped);
    return;
  }

  const AllocationStatus status = last_singular ? AllocationStatus::Singular : AllocationStatus::Saturated;
  if (d == Desaturation::Prioritized) {
    // Stage 5: lexicographic bounded solve, roll/pitch > thrust > yaw.
    const PrioritizedReport p =
        prioritized_bounded_least_squares(B_CA, u_v, u_min, u_max, u, kAttitudeThrustYaw, options.rcond_threshold);
    out.bls_solves = p.solves;
    out.bls_converged = p.converged;
    finish(status, AllocationStage::Prioritized);
    return;
  }
  // Stage 4: bounded least squares (exact whenever (26) has a bounded solution).
  const BoundedLeastSquaresReport bls = bounded_least_squares(B_CA, u_v, u_min, u_max, u, options.rcond_threshold);
  out.bls_solves = bls.solves;
  out.bls_converged = bls.converged;
  finish(status, AllocationStage::BoundedLeastSquares);
}

}  // namespace hamr::allocation
