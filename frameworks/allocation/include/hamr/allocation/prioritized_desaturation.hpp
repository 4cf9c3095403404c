#pragma once
/// @file prioritized_desaturation.hpp
/// Prioritised desaturation: the exact bounded allocation with priorities
/// between the rows of the virtual control u_v = [T, tau_x, tau_y, tau_z].
///
/// When u_v is not attainable with thrusts in [u_min, u_max] (the attainable
/// set Omega = B_CA [u_min, u_max] does not contain it), the bounded least
/// squares of bounded_least_squares.hpp trades every row against every other
/// in the Euclidean norm of [N, N m, N m, N m]. A multirotor needs an order
/// instead: the roll and pitch torques keep it upright, the total thrust
/// keeps its altitude, and the yaw torque matters least (a multirotor that
/// spins slowly still flies, one that tilts does not). This is the order of
/// the autopilots:
///  - PX4's sequential desaturation (src/modules/control_allocator/
///    ControlAllocation/ControlAllocationSequentialDesaturation: the axes are
///    desaturated in increasing priority yaw, thrust, pitch, roll, each by
///    moving the thrusts along that axis' column of the pseudo-inverse);
///  - ArduPilot's motor mixer (AP_MotorsMatrix::output_armed_stabilizing:
///    roll and pitch first, the yaw limited to the headroom MOT_YAW_HEADROOM
///    left by them, the throttle adjusted last within what is left).
/// Both are one-pass heuristics along fixed directions; here the same
/// priorities are solved exactly, as a lexicographic (pre-emptive) bounded
/// least-squares problem over the levels L_1 > L_2 > ... (rows of equal
/// priority form one level):
///
///   stage k:  minimise   1/2 |v_{L_k} - B_{L_k} u|^2
///             subject to B_{E_k} u = v*_{E_k},   u_min <= u <= u_max,     (PBLS)
///
/// E_k = L_1 u ... u L_{k-1}, v*_{E_k} the values the earlier stages reached
/// (the image B_E u of a convex problem's minimisers is unique, so v* does
/// not depend on which minimiser an earlier stage returned). With the
/// default priorities (tau_x, tau_y) > T > tau_z:
///  1. the roll and pitch torques closest to the demanded ones,
///  2. then, keeping those, the total thrust closest to the demanded one,
///  3. then, keeping both, the yaw torque closest to the demanded one.
/// Whenever u_v is attainable every stage reaches its demand and the result
/// solves B_CA u = u_v in the bounds (as bounded least squares does).
///
/// Method: stage 1 is the bounded least squares of bounded_least_squares.hpp
/// restricted to the rows of L_1 (started from the clamped minimum-norm
/// solution). Each later stage is the same primal active-set method with the
/// equality rows E kept: on the free rotors F the step is the minimum-norm
/// solution of
///   minimise |r_L - B_{L,F} d|^2  subject to  B_{E,F} d = r_E
/// (r = v - B u; r_E is zero up to rounding and corrects its drift):
///   d_1 = B_{E,F}^T M_E^+ r_E,                M_E = B_{E,F} B_{E,F}^T,
///   d_2 = P B_{L,F}^T M_L^+ (r_L - B_{L,F} d_1),
///   M_L = B_{L,F} P B_{L,F}^T,  P = I - B_{E,F}^T M_E^+ B_{E,F},
/// all through 4 x 4 pseudo-inverses (eigen-decomposition, eigenvalues below
/// rcond_threshold times the largest dropped). The step is cut by the box
/// (ratio test), a blocked rotor becomes active. When the full step is
/// taken, the multipliers of the equality rows mu = M_E^+ B_{E,F} B_{L,F}^T r_L
/// give the reduced gradient of every active rotor,
///   g_j = -b_{L,j}^T r_L + b_{E,j}^T mu,
/// and the active rotor whose bound most hinders (g_j < 0 on its lower bound,
/// g_j > 0 on its upper bound) is freed; no such rotor: the KKT conditions of
/// (PBLS) hold (for the minimum-norm mu; when B_{E,F} is rank deficient the
/// multipliers are not unique and the test is the one for that choice). The
/// iteration cap is 8 n + 16 per stage; `converged` reports whether every
/// stage met its conditions before it.
///
/// Rotors with a zero column of B_CA (xi_i = 0) are fixed at 0. The output
/// satisfies u_min <= u <= u_max exactly.
///
/// Preconditions (checked, std::invalid_argument): as bounded_least_squares()
/// (sizes, finite bounds with u_min_i <= 0 <= u_max_i, u_min_i < u_max_i,
/// finite B_CA and u_v, rcond_threshold in (0, 1), n <= hamr::kMaxRotors);
/// priorities in [0, 3]. No heap allocation.

#include <Eigen/Core>
#include <array>

#include "hamr/allocation/generalized_inverse.hpp"

namespace hamr::allocation {

/// The priority of each row of u_v = [T, tau_x, tau_y, tau_z]: 0 is served
/// first, rows with the same number form one level.
using RowPriorities = std::array<int, 4>;

/// The autopilots' order: roll and pitch torque (0), total thrust (1), yaw torque (2).
inline constexpr RowPriorities kAttitudeThrustYaw{1, 0, 0, 2};

/// Outcome of one prioritised solve.
struct PrioritizedReport {
  int stages = 0;          ///< priority levels solved
  int solves = 0;          ///< least-squares steps computed, all stages
  bool converged = false;  ///< every stage met its KKT conditions before its iteration cap
};

/// Solves the stages (PBLS) of `priorities` in order into u (size n;
/// u_min <= u <= u_max exactly on return).
PrioritizedReport prioritized_bounded_least_squares(const Eigen::Ref<const EffectivenessMatrix>& B_CA,
                                                    const Eigen::Vector4d& u_v,
                                                    const Eigen::Ref<const Eigen::VectorXd>& u_min,
                                                    const Eigen::Ref<const Eigen::VectorXd>& u_max,
                                                    Eigen::Ref<Eigen::VectorXd> u,
                                                    const RowPriorities& priorities = kAttitudeThrustYaw,
                                                    double rcond_threshold = kDefaultRcondThreshold);

}  // namespace hamr::allocation
