#pragma once
/// @file algorithm1.hpp
/// Algorithm 1 of the paper (distribution of the control effort, Section 4),
/// with its bounded fallbacks.
///
///   u_v = sum_{i=1}^{p} u_v,i                                           (30)
///   u_T,i = W_i_inv B_CA^T (B_CA W_i_inv B_CA^T)^{-1} u_v,i              (31)
///   u_T = sum_i u_T,i                                                    (32)
///   u_min < u_T < u_max                                                  (33)
///
/// The paper's partition is (44): u_v,1 = [T 0 0 0]^T, u_v,2 = [0 tau_x tau_y
/// tau_z]^T (partition_thrust_torque()).
///
/// Stages, in order (AllocationStage):
///  1. PolicyWeights: (31)-(32) with the caller's W_i_inv. If every (31) is
///     regular and (33) holds, status Exact.
///  2. IdentityWeights (only with AllocationOptions::redefine_on_bounds): the
///     paper's redefinition W_i_inv = I for all i ("as long as a solution
///     exists for (26), W_i_inv = I provides a feasible solution"). By
///     linearity sum_i (31) with W_i_inv = I is the single (27) with W = I of
///     u_v, which is what is solved. Regular and (33) holds: RedefinedWeights.
///  3. Without redefine_on_bounds and a regular but bound-violating stage 1:
///     Clamped, the stage-1 thrusts clamped into [u_min, u_max] (status
///     Saturated). This is the plain generalized inverse (27) limited by the
///     rotors, the unstarred Cases Nominal/A/B.
///  4. Otherwise BoundedLeastSquares: the exact bounded fallback
///     (bounded_least_squares.hpp): the thrusts in [u_min, u_max] that
///     minimise |u_v - B_CA u_T| (the policy weights no longer enter).
///     When (26) has any solution inside the bounds, this
///     finds one (B_CA u_T = u_v up to rounding), even when the minimum-norm
///     solution of stage 2 leaves the bounds (the paper's claim after (33),
///     "W_i_inv = I provides a feasible solution", does not hold in general:
///     tests/properties/allocation_property_test.cpp has airframes where
///     it fails). Otherwise it gives the attainable virtual control closest
///     to u_v. Status Singular when the last exact stage tried (2 with
///     redefinition, 1 without) was singular, Saturated otherwise.
///  5. Prioritized (AllocationOptions::desaturation = Prioritized, instead of
///     3 and 4): the lexicographic bounded solve of
///     prioritized_desaturation.hpp, roll and pitch torque first, then total
///     thrust, yaw last. Exact like 4 whenever u_v is attainable; otherwise
///     the error goes to the lowest priority that can take it. Status as 4.
///
/// Which of 3, 4, 5 handles a bound violation is AllocationOptions::
/// desaturation: Paper (default) is the paper's choice above (3 without
/// redefinition, 4 with it or after a singular stage); Clamp, BoundedLeast-
/// Squares and Prioritized force one of them (Clamp still falls back to 4
/// when the last exact stage was singular, there being nothing to clamp).
///
/// Bounds test (33): the paper's strict inequalities are read as the closed
/// bounds u_min - tol <= u_T <= u_max + tol, tol = bound_tolerance (default
/// 1e-9 N: rounding noise of (27), far below any physical thrust resolution);
/// thrusts inside the tolerance band are then clamped onto the bounds, so every
/// output satisfies u_min <= u_T <= u_max exactly.
///
/// Guarantees for every stage: u_T finite and inside [u_min, u_max]; a rotor
/// with a zero column of B_CA (xi_i = 0, complete failure) gets u_T,i = 0;
/// unallocated = u_v - B_CA u_T (zero up to rounding for Exact and
/// RedefinedWeights, and for BoundedLeastSquares whenever u_v is attainable
/// with the bounds; for Clamped it is whatever the clamp leaves).
///
/// Preconditions (checked, std::invalid_argument): u_min.size() == u_max.size()
/// == n, u_min_i <= 0 <= u_max_i, u_min_i < u_max_i, each part's W_inv of size n
/// with finite entries >= 0, finite u_v parts, at least one part, n <=
/// hamr::kMaxRotors, the workspace made for n rotors.

#include <Eigen/Core>
#include <array>
#include <span>

#include "hamr/allocation/bounded_least_squares.hpp"
#include "hamr/allocation/generalized_inverse.hpp"
#include "hamr/core/enum_names.hpp"

namespace hamr::allocation {

/// Final outcome of one allocation.
enum class AllocationStatus {
  Exact,             ///< policy weights met (33); B_CA u_T = u_v
  RedefinedWeights,  ///< W_i_inv = I was needed and met (33); B_CA u_T = u_v
  Saturated,         ///< bounded fallback (clamp or bounded least squares); see unallocated
  Singular,          ///< the last exact stage had a singular M; bounded least-squares output
};

/// The stage that produced u_T.
enum class AllocationStage {
  PolicyWeights,        ///< (31)-(32) with the caller's weights
  IdentityWeights,      ///< (27) with W = I (Algorithm 1's redefinition)
  Clamped,              ///< policy-weight (27) clamped into the bounds
  BoundedLeastSquares,  ///< bounded least squares (bounded_least_squares.hpp)
  Prioritized,          ///< prioritised desaturation (prioritized_desaturation.hpp)
};

/// What resolves a violation of (33) (stages 3-5 of the file comment).
enum class Desaturation {
  Paper,                ///< the paper's: clamp without redefinition, bounded least squares with it
  Clamp,                ///< the last regular exact stage clamped into the bounds
  BoundedLeastSquares,  ///< bounded least squares (Euclidean norm of the virtual control)
  Prioritized,          ///< lexicographic: roll/pitch torque, then thrust, then yaw
};

/// The names in mission files (`saturation:`), reports and bindings.
inline constexpr EnumNames<Desaturation, 4> kDesaturationNames{"saturation",
                                                               {{{Desaturation::Paper, "paper"},
                                                                 {Desaturation::Clamp, "clamp"},
                                                                 {Desaturation::BoundedLeastSquares, "least_squares"},
                                                                 {Desaturation::Prioritized, "prioritized"}}}};
/// "paper", "clamp", "least_squares", "prioritized" (kDesaturationNames).
inline const char* to_string(Desaturation d) { return name_of(kDesaturationNames, d).data(); }

const char* to_string(AllocationStatus s);
const char* to_string(AllocationStage s);

/// Options of one allocation.
struct AllocationOptions {
  /// true: Algorithm 1's weight redefinition W_i_inv = I when (33) is violated
  /// (the starred Cases A*, B*); false: the generalized inverse clamped into
  /// the bounds (Nominal, A, B). Both fall back to bounded least squares when
  /// M is singular.
  bool redefine_on_bounds = true;
  Desaturation desaturation = Desaturation::Paper;  ///< stages 3-5 of the file comment
  double rcond_threshold = kDefaultRcondThreshold;  ///< see generalized_inverse.hpp
  double bound_tolerance = 1e-9;                    ///< [N], closed-bound tolerance of (33)
};

/// Result of one allocation. Sized by the allocator; reusing it across calls
/// does no heap allocation.
struct AllocationResult {
  Eigen::VectorXd u_T;                                    ///< rotor thrusts [N], in bounds
  Eigen::Vector4d unallocated = Eigen::Vector4d::Zero();  ///< u_v - B_CA u_T
  AllocationStatus status = AllocationStatus::Singular;
  AllocationStage stage = AllocationStage::BoundedLeastSquares;
  bool policy_singular = false;  ///< some (31) of stage 1 had a singular M
  double policy_rcond = 0.0;     ///< smallest rcond estimate over the (31) of stage 1
  int bls_solves = 0;            ///< least-squares steps of stage 4 or 5 (0 when not used)
  bool bls_converged = true;     ///< stage 4 or 5 met its KKT conditions (true when not used)
};

/// One sub-vector u_v,i of the partition (30) with its weights W_i_inv (the
/// diagonal). W_inv refers to caller-owned storage.
struct VirtualControlPart {
  Eigen::Vector4d u_v;
  Eigen::Ref<const Eigen::VectorXd> W_inv;
};

/// The paper's partition (44): {[T 0 0 0], [0 tau_x tau_y tau_z]}.
std::array<Eigen::Vector4d, 2> partition_thrust_torque(const Eigen::Vector4d& u_v);

/// Closed-bound test of (33) with tolerance tol.
bool within_bounds(const Eigen::Ref<const Eigen::VectorXd>& u_T, const Eigen::Ref<const Eigen::VectorXd>& u_min,
                   const Eigen::Ref<const Eigen::VectorXd>& u_max, double tol);

/// Scratch storage of Algorithm 1 for n rotors (allocated once).
struct Algorithm1Workspace {
  explicit Algorithm1Workspace(int n);
  int rotor_count() const { return static_cast<int>(part.size()); }
  Eigen::VectorXd part;      ///< u_T,i of one (31)
  Eigen::VectorXd identity;  ///< all-ones W_inv
  /// The factorisations of the last distinct (B_CA, W_inv) of (31) and the
  /// redefinition (at most three per sample: W_1, W_2, I), reused while the
  /// weights and the effectiveness stay the same from sample to sample.
  std::array<GeneralizedInverseFactor, 3> factors;
  int next_factor = 0;
  /// The factorisation for (B_CA, W_inv): a kept one, or the oldest slot refactorised.
  const GeneralizedInverseFactor& factor_for(const Eigen::Ref<const EffectivenessMatrix>& B_CA,
                                             const Eigen::Ref<const Eigen::VectorXd>& W_inv, double rcond_threshold);
};

/// Algorithm 1 with its fallbacks (stages 1-4 above) for the sub-vectors
/// `parts` of (30), written into `out` (out.u_T resized to n if needed; no heap
/// allocation when it already has n entries).
void algorithm1(const Eigen::Ref<const EffectivenessMatrix>& B_CA, std::span<const VirtualControlPart> parts,
                const Eigen::Ref<const Eigen::VectorXd>& u_min, const Eigen::Ref<const Eigen::VectorXd>& u_max,
                const AllocationOptions& options, Algorithm1Workspace& workspace, AllocationResult& out);

}  // namespace hamr::allocation
