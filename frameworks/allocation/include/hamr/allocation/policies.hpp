#pragma once
/// @file policies.hpp
/// The health-aware allocation policies of the paper (Section 6): weights
/// W_inv built from the Birnbaum importances I_B (41) or the rotor
/// reliabilities R_i (34).
///
///   Nominal: W_inv = I                                                 (Sec. 6)
///   Case A:  W_inv = diag(1 - I_B)                                        (42)
///   Case B:  w_i   = 60 sigma(25 (R_i - 0.95)) + 5 R_i                    (43)
///   Case A*: W_1_inv = (42), W_2_inv = diag((1 - I_B)^5)                  (45)
///   Case B*: W_1_inv = (43), w_2,i = 300 sigma(30 (R_i - 0.8)) + 5 R_i    (46)
///
/// sigma(x) = 1 / (1 + e^{-x}) is the logistic sigmoid. The starred cases use
/// Algorithm 1 with the partition (44) (u_v,1 = [T 0 0 0] weighted by W_1_inv,
/// u_v,2 = [0 tau_x tau_y tau_z] by W_2_inv) and the redefinition W = I when
/// (33) is violated; the unstarred cases use one matrix (W_1 = W_2) in the
/// generalized inverse (27) clamped by the rotor limits (docs/readings.md "Which allocation each case uses", Section
/// 7.2 of the paper). default_options() encodes that choice; callers may
/// override it.
///
/// Algorithm 2 (soft computation of I_B) changes only the I_B the caller
/// passes in (hamr::reliability); it is not handled here.
///
/// Input ranges: I_B_i and R_i must be finite and lie in [0, 1] up to a
/// rounding tolerance kProbabilityTolerance = 1e-9 (else
/// std::invalid_argument). 1 - I_B is clamped to >= 0, so an importance that
/// exceeds 1 by rounding gives the weight 0, never a negative one; R outside
/// [0, 1] within the tolerance is clamped into it.

#include <Eigen/Core>
#include <string_view>

#include "hamr/allocation/algorithm1.hpp"

namespace hamr::allocation {

/// The paper's allocation cases (Section 6). A2 / A*2 are A / A* with the
/// I_B of Algorithm 2. Optimal (beyond the paper) is the QP of
/// optimal_allocation.hpp; it has no weights here (policy_weights() gives
/// it the Nominal's).
enum class Policy { Nominal, A, AStar, B, BStar, Optimal };

/// The names in mission files (`policy:`), reports and bindings.
inline constexpr EnumNames<Policy, 6> kPolicyNames{"policy",
                                                   {{{Policy::Nominal, "Nominal"},
                                                     {Policy::A, "A"},
                                                     {Policy::AStar, "A*"},
                                                     {Policy::B, "B"},
                                                     {Policy::BStar, "B*"},
                                                     {Policy::Optimal, "optimal"}}}};

/// "Nominal", "A", "A*", "B", "B*", "optimal" (kPolicyNames).
inline const char* to_string(Policy p) { return name_of(kPolicyNames, p).data(); }

/// True for A* and B* (Algorithm 1 with the partition (44)).
constexpr bool is_starred(Policy p) { return p == Policy::AStar || p == Policy::BStar; }

/// True for the policies whose weights read the Birnbaum importance I_B (41):
/// A (42), A* (43)-(44) and Optimal (optimal_allocation.hpp). Nominal's
/// weights are 1 and B's and B*'s read only R (45)-(46), so a loop need not
/// evaluate (41) for them.
constexpr bool uses_importance(Policy p) { return p == Policy::A || p == Policy::AStar || p == Policy::Optimal; }

/// Options the paper's case uses: redefine_on_bounds = is_starred(p).
AllocationOptions default_options(Policy p);

/// Allowed rounding excess of I_B and R outside [0, 1].
inline constexpr double kProbabilityTolerance = 1e-9;

/// The weights of one allocation: W1_inv for u_v,1 and W2_inv for u_v,2 of
/// (44) when partitioned; otherwise W1_inv for the whole u_v (W2_inv = W1_inv
/// is kept equal for reference).
struct AllocationWeights {
  Eigen::VectorXd W1_inv;
  Eigen::VectorXd W2_inv;
  bool partitioned = false;
};

/// Logistic sigmoid 1 / (1 + e^{-x}).
double sigmoid(double x);

/// (42): w_i = max(0, 1 - I_B_i). No heap allocation (out must have the size of I_B).
void weights_case_A(const Eigen::Ref<const Eigen::VectorXd>& I_B, Eigen::Ref<Eigen::VectorXd> out);
/// (45): w_i = max(0, 1 - I_B_i)^5.
void weights_case_A_star_2(const Eigen::Ref<const Eigen::VectorXd>& I_B, Eigen::Ref<Eigen::VectorXd> out);
/// (43): w_i = 60 sigma(25 (R_i - 0.95)) + 5 R_i.
void weights_case_B(const Eigen::Ref<const Eigen::VectorXd>& R, Eigen::Ref<Eigen::VectorXd> out);
/// (46): w_i = 300 sigma(30 (R_i - 0.8)) + 5 R_i.
void weights_case_B_star_2(const Eigen::Ref<const Eigen::VectorXd>& R, Eigen::Ref<Eigen::VectorXd> out);

/// The weights of policy p into `out` (vectors resized to n = I_B.size() if
/// needed; no heap allocation when already sized). I_B is used by A and A*,
/// R by B and B*; both must have the same size n >= 1 (the unused one is
/// still range-checked).
void policy_weights(Policy p, const Eigen::Ref<const Eigen::VectorXd>& I_B, const Eigen::Ref<const Eigen::VectorXd>& R,
                    AllocationWeights& out);

/// Convenience form returning new storage.
AllocationWeights policy_weights(Policy p, const Eigen::Ref<const Eigen::VectorXd>& I_B,
                                 const Eigen::Ref<const Eigen::VectorXd>& R);

}  // namespace hamr::allocation
