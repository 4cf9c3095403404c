#pragma once
/// @file control_allocator.hpp
/// The control allocation block of the paper (Fig. 2, Section 4): plumbing
/// around the kernels of generalized_inverse.hpp and algorithm1.hpp.
///
/// Per step: B_CA = B_str Xi (28) from the effectiveness xi reported by FDD;
/// then Algorithm 1 (algorithm1.hpp) with
///  - weights.partitioned: the partition (44), u_v,1 = [T 0 0 0] with W1_inv
///    and u_v,2 = [0 tau_x tau_y tau_z] with W2_inv;
///  - otherwise one sub-vector u_v with W1_inv (the generalized inverse (27)).
/// options.redefine_on_bounds selects Algorithm 1's redefinition W = I versus
/// the clamped generalized inverse (see default_options() in policies.hpp).
///
/// Bounds: u_min = 0 (rotors cannot push) and u_max > 0 per rotor.
///
/// All scratch storage is allocated in the constructor; allocate() with a
/// result made by make_result() does no heap allocation.

#include <Eigen/Core>

#include "hamr/allocation/algorithm1.hpp"
#include "hamr/allocation/generalized_inverse.hpp"
#include "hamr/allocation/policies.hpp"

namespace hamr::allocation {

class ControlAllocator {
 public:
  /// B_str (4 x n, 1 <= n <= kMaxRotors, finite) and per-rotor u_max (> 0,
  /// finite) [N]. Throws std::invalid_argument otherwise.
  ControlAllocator(const EffectivenessMatrix& B_str, const Eigen::VectorXd& u_max);
  /// The same limit u_max for every rotor.
  ControlAllocator(const EffectivenessMatrix& B_str, double u_max);

  int rotor_count() const { return static_cast<int>(B_str_.cols()); }
  const EffectivenessMatrix& B_str() const { return B_str_; }
  const Eigen::VectorXd& u_min() const { return u_min_; }
  const Eigen::VectorXd& u_max() const { return u_max_; }
  /// B_CA of the last allocate() call (B_str before the first one).
  const EffectivenessMatrix& B_CA() const { return B_CA_; }

  /// A result sized for this allocator (the only allocation of the pair).
  AllocationResult make_result() const;

  /// Allocates u_v with effectiveness xi (size n, entries in [0, 1]) and the
  /// given weights (sizes n, entries finite >= 0) into out. Throws
  /// std::invalid_argument on bad input; never writes NaN/inf or thrusts
  /// outside [0, u_max].
  void allocate(const Eigen::Vector4d& u_v, const Eigen::Ref<const Eigen::VectorXd>& xi,
                const AllocationWeights& weights, const AllocationOptions& options, AllocationResult& out);

  /// Convenience form returning a new result.
  AllocationResult allocate(const Eigen::Vector4d& u_v, const Eigen::Ref<const Eigen::VectorXd>& xi,
                            const AllocationWeights& weights, const AllocationOptions& options);

 private:
  EffectivenessMatrix B_str_;
  EffectivenessMatrix B_CA_;
  Eigen::VectorXd u_min_, u_max_;
  Algorithm1Workspace workspace_;
};

}  // namespace hamr::allocation
