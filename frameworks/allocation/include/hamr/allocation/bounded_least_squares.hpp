#pragma once
/// @file bounded_least_squares.hpp
/// The exact bounded fallback of the control allocation: bounded-variable
/// least squares (BVLS; Lawson and Hanson's NNLS generalised to two-sided
/// bounds, Stark and Parker 1995) on the virtual control,
///
///   minimise  f(u) = 1/2 |u_v - B_CA u|^2   subject to   u_min <= u <= u_max.   (BLS)
///
/// When (26) has a solution inside the bounds (u_v attainable) the minimum is
/// 0 and the result satisfies B_CA u = u_v up to rounding; otherwise it is the
/// thrust vector whose virtual control is the point of the attainable set
/// Omega = B_CA [u_min, u_max] closest to u_v (Euclidean norm in the units of
/// u_v: newtons and newton-metres, so thrust errors weigh like torque errors).
///
/// Method (primal active set; every iterate stays in the box):
///  - rotors with a zero column of B_CA (xi_i = 0) are fixed at u_i = 0;
///  - start: u = clamp(B_CA^+ u_v) (the minimum-norm solution of (26), i.e.
///    (27) with W = I, clamped); a rotor on a bound is active, the others
///    free (set F);
///  - inner loop: the minimum-norm least-squares step on the free rotors,
///    delta_F = B_F^+ (u_v - B_CA u) (pseudo-inverse of the 4 x 4 B_F B_F^T
///    through its eigen-decomposition, eigenvalues below rcond_threshold times
///    the largest dropped); move along it as far as the box allows; a rotor
///    that reaches a bound becomes active; repeat until the full step is
///    taken;
///  - outer loop: the gradient g = B_CA^T (B_CA u - u_v); an active rotor on
///    its lower bound with g_i < 0 (or on its upper bound with g_i > 0) can
///    lower f: the one with the largest |g_i| becomes free. Its column is then
///    outside the span of B_F (B_F^T (u_v - B_CA u) = 0 after the inner loop,
///    so g_i != 0 forbids b_i in span B_F), and the next step moves it into
///    the box (the NNLS argument), so f decreases strictly and no active set
///    repeats;
///  - stop when no active rotor can lower f: the KKT conditions of (BLS) hold
///    (g_i = 0 on free rotors, g_i >= 0 on lower, g_i <= 0 on upper bounds),
///    which for a convex problem certify the global minimum. The gradient
///    tolerance is 1e-12 times max_i |b_i| (|u_v| + sum_i |b_i| max|u_i|).
/// When (BLS) has several minimisers (more free rotors than rank), the one
/// reached from the start by minimum-norm steps is returned (deterministic,
/// not necessarily the minimum-norm minimiser).
///
/// Preconditions (checked, std::invalid_argument): u_min.size() == u_max.size()
/// == u.size() == n, finite bounds with u_min_i <= 0 <= u_max_i and
/// u_min_i < u_max_i, finite B_CA and u_v, rcond_threshold in (0, 1),
/// n <= hamr::kMaxRotors. No heap allocation.

#include <Eigen/Core>

#include "hamr/allocation/generalized_inverse.hpp"

namespace hamr::allocation {

/// Outcome of one bounded least-squares solve.
struct BoundedLeastSquaresReport {
  int solves = 0;          ///< least-squares steps computed (inner iterations)
  bool converged = false;  ///< the KKT conditions hold (false only when the iteration cap 8 n + 16 was hit)
};

/// Solves (BLS) into u (size n; u_min <= u <= u_max exactly on return).
BoundedLeastSquaresReport bounded_least_squares(const Eigen::Ref<const EffectivenessMatrix>& B_CA,
                                                const Eigen::Vector4d& u_v,
                                                const Eigen::Ref<const Eigen::VectorXd>& u_min,
                                                const Eigen::Ref<const Eigen::VectorXd>& u_max,
                                                Eigen::Ref<Eigen::VectorXd> u,
                                                double rcond_threshold = kDefaultRcondThreshold);

namespace detail {
/// The rotor-bound preconditions every allocator shares: 1 <= n <= kMaxRotors,
/// u_min and u_max (and u, when u_size >= 0) of size n, finite bounds with
/// u_min <= 0 <= u_max and u_min < u_max. `who` prefixes the messages
/// (std::invalid_argument).
void check_rotor_bounds(Eigen::Index n, const Eigen::Ref<const Eigen::VectorXd>& u_min,
                        const Eigen::Ref<const Eigen::VectorXd>& u_max, Eigen::Index u_size, const char* who);

/// The checks of the preconditions above (u of size u_size), shared with
/// prioritized_bounded_least_squares(); `who` prefixes the messages.
void check_bounded_problem(const Eigen::Ref<const EffectivenessMatrix>& B_CA, const Eigen::Vector4d& u_v,
                           const Eigen::Ref<const Eigen::VectorXd>& u_min,
                           const Eigen::Ref<const Eigen::VectorXd>& u_max, Eigen::Index u_size, double rcond_threshold,
                           const char* who);

/// M^+ rhs for a symmetric positive semi-definite 4 x 4 M (a sum of b_i b_i^T
/// over free columns): the eigen-decomposition pseudo-inverse with the
/// eigenvalues at or below rcond_threshold times the largest (and the
/// non-positive ones) dropped; 0 when the decomposition fails.
Eigen::Vector4d pseudo_inverse_solve(const Eigen::Matrix4d& M, const Eigen::Vector4d& rhs, double rcond_threshold);

}  // namespace detail

}  // namespace hamr::allocation
