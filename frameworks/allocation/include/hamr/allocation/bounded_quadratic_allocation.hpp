#pragma once
/// @file bounded_quadratic_allocation.hpp
/// The exact solver of the optimal health-aware allocation (optimal_allocation.hpp):
/// a strictly convex quadratic programme over the thrusts that give the
/// demanded virtual control (26) within the rotor bounds (33),
///
///   minimise  J(u) = 1/2 sum_i h_i u_i^2 + sum_i c_i u_i
///   subject to  B_CA u = u_v,   u_min <= u <= u_max,                   (QP)
///
/// h_i > 0 (a diagonal Hessian H), c any finite vector. Every u of the
/// feasible set is u = u_p + N z with N a basis of the null space of B_CA
/// (n - 4 dimensions when B_CA has rank 4): (QP) is the projection of the
/// unconstrained minimiser onto a polytope of that null space, with a unique
/// solution whenever the feasible set is not empty (J strictly convex).
///
/// Method: with x = H^{1/2} u, A = B_CA H^{-1/2}, y = -H^{-1/2} c, (QP) is
/// min 1/2 |x - y|^2 subject to A x = u_v and the scaled bounds. It is solved
/// in the range space of A (4 x 4 systems, never the n x n one):
///  1. Equality only: x = y + A^T mu with (A A^T) mu = u_v - A y. When this is
///     inside the bounds it is the solution (the usual case: one 4 x 4
///     solve); status Interior.
///  2. Otherwise a feasible start: the bounded least squares of
///     bounded_least_squares.hpp (B_CA u = u_v inside the bounds whenever
///     u_v is attainable). When it leaves a residual |u_v - B_CA u| above
///     the attainability tolerance (1e-9 times |u_v| + sum_i |b_i| max|u_i|),
///     u_v is outside the attainable set and no u solves (QP): status
///     Unattainable, u = that bounded least-squares solution.
///  3. Primal active set (Nocedal and Wright, Algorithm 16.3): the rotors on
///     a bound form the working set W, the others F. The step on F solves
///     the equality-constrained problem of F,
///       d_F = -g_F + A_F^T mu,  (A_F A_F^T) mu = r + A_F g_F,
///     g = x - y the gradient, r = u_v - A x (zero up to rounding; it
///     corrects the drift); it is cut by the bounds (ratio test) and a rotor
///     that reaches one joins W. When the full step is ~0, the bound
///     multipliers nu_j = g_j - a_j^T mu of the rotors of W are tested:
///     nu_j >= 0 on a lower bound and nu_j <= 0 on an upper bound for every
///     j is the KKT system of (QP), which for a convex problem certifies the
///     global minimum (status ActiveSet); otherwise the rotor with the most
///     violated sign leaves W (J then decreases strictly, so no working set
///     repeats). 4 x 4 systems by LDL^T, by the eigen-decomposition
///     pseudo-inverse (eigenvalues below rcond_threshold times the largest
///     dropped) when A_F A_F^T is rank deficient. Iteration cap 8 n + 16;
///     at the cap u is feasible and converged is false.
/// The KKT conditions in the thrusts, as the unit tests check them:
///   h_i u_i + c_i - b_i^T mu = 0     for u_min_i < u_i < u_max_i,
///                          >= 0     for u_i = u_min_i,   <= 0 for u_i = u_max_i,
///   B_CA u = u_v,  u_min <= u <= u_max.
///
/// Rotors with a zero column of B_CA (xi_i = 0) are fixed at u_i = 0. The
/// output satisfies u_min <= u <= u_max exactly.
///
/// Preconditions (checked, std::invalid_argument): as bounded_least_squares()
/// (sizes, finite bounds with u_min_i <= 0 <= u_max_i, u_min_i < u_max_i,
/// finite B_CA and u_v, rcond_threshold in (0, 1), n <= hamr::kMaxRotors);
/// h and c of size n, h_i finite and > 0, c finite. No heap allocation.

#include <Eigen/Core>

#include "hamr/allocation/generalized_inverse.hpp"

namespace hamr::allocation {

/// How (QP) was solved.
enum class QuadraticAllocationStatus {
  Interior,      ///< step 1: no bound active
  ActiveSet,     ///< step 3: some rotors on their bounds
  Unattainable,  ///< u_v outside the attainable set: bounded least squares instead
};

/// "interior", "active-set", "unattainable".
const char* to_string(QuadraticAllocationStatus s);

/// Outcome of one solve of (QP).
struct QuadraticAllocationReport {
  QuadraticAllocationStatus status = QuadraticAllocationStatus::Unattainable;
  int iterations = 0;      ///< active-set steps of step 3 (0 for Interior)
  int bls_solves = 0;      ///< least-squares steps of the feasible start (0 for Interior)
  bool converged = false;  ///< the KKT conditions hold (false only at the iteration cap; true for Unattainable
                           ///< when its bounded least squares converged)
};

/// Solves (QP) into u (size n).
QuadraticAllocationReport bounded_quadratic_allocation(
    const Eigen::Ref<const EffectivenessMatrix>& B_CA, const Eigen::Vector4d& u_v,
    const Eigen::Ref<const Eigen::VectorXd>& u_min, const Eigen::Ref<const Eigen::VectorXd>& u_max,
    const Eigen::Ref<const Eigen::VectorXd>& h, const Eigen::Ref<const Eigen::VectorXd>& c,
    Eigen::Ref<Eigen::VectorXd> u, double rcond_threshold = kDefaultRcondThreshold);

}  // namespace hamr::allocation
