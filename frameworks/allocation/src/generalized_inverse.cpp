#include "hamr/allocation/generalized_inverse.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace hamr::allocation {

void effective_matrix(const Eigen::Ref<const EffectivenessMatrix>& B_str, const Eigen::Ref<const Eigen::VectorXd>& xi,
                      EffectivenessMatrix& B_CA) {
  const Eigen::Index n = B_str.cols();
  if (xi.size() != n) {
    throw std::invalid_argument("effective_matrix: xi has " + std::to_string(xi.size()) + " entries, B_str has " +
                                std::to_string(n) + " columns");
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!(xi[i] >= 0.0 && xi[i] <= 1.0)) {
      throw std::invalid_argument("effective_matrix: xi_" + std::to_string(i + 1) + " = " + std::to_string(xi[i]) +
                                  " is not in [0, 1]");
    }
  }
  if (B_CA.cols() != n) B_CA.resize(4, n);
  for (Eigen::Index i = 0; i < n; ++i) B_CA.col(i) = B_str.col(i) * xi[i];
}

namespace {

/// The preconditions of (27) on the weights and the threshold.
void check_inputs(const Eigen::Ref<const EffectivenessMatrix>& B_CA, const Eigen::Ref<const Eigen::VectorXd>& W_inv,
                  Eigen::Index u_T_size, double rcond_threshold) {
  const Eigen::Index n = B_CA.cols();
  if (W_inv.size() != n || u_T_size != n) {
    throw std::invalid_argument("generalized inverse (27): W_inv has " + std::to_string(W_inv.size()) +
                                " entries and u_T " + std::to_string(u_T_size) + ", B_CA has " + std::to_string(n) +
                                " columns");
  }
  if (!(rcond_threshold > 0.0 && rcond_threshold < 1.0)) {
    throw std::invalid_argument("generalized inverse (27): rcond_threshold must be in (0, 1)");
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!(W_inv[i] >= 0.0 && std::isfinite(W_inv[i]))) {
      throw std::invalid_argument("generalized inverse (27): W_inv_" + std::to_string(i + 1) + " = " +
                                  std::to_string(W_inv[i]) + " is not a finite non-negative weight");
    }
  }
}

/// M of (27) equilibrated (d) and factorised (ldlt); status Regular when M is
/// regular and well conditioned.
InverseReport factor_M(const Eigen::Ref<const EffectivenessMatrix>& B_CA,
                       const Eigen::Ref<const Eigen::VectorXd>& W_inv, double rcond_threshold, Eigen::Vector4d& d,
                       Eigen::LDLT<Eigen::Matrix4d>& ldlt) {
  InverseReport report;
  // M = B_CA W_inv B_CA^T = sum_i W_inv_i b_i b_i^T (fixed-size, no temporaries).
  Eigen::Matrix4d M = Eigen::Matrix4d::Zero();
  for (Eigen::Index i = 0; i < B_CA.cols(); ++i) {
    if (W_inv[i] == 0.0) continue;
    const Eigen::Vector4d b = B_CA.col(i);
    M.noalias() += (W_inv[i] * b) * b.transpose();
  }
  // Symmetric (Jacobi) equilibration M_s = D M D, D = diag(M_kk^{-1/2}).
  for (int k = 0; k < 4; ++k) {
    const double m = M(k, k);
    if (!(m > std::numeric_limits<double>::min()) || !std::isfinite(m)) return report;
    d[k] = 1.0 / std::sqrt(m);
  }
  const Eigen::Matrix4d Ms = d.asDiagonal() * M * d.asDiagonal();
  ldlt.compute(Ms);
  if (ldlt.info() != Eigen::Success) return report;
  const double rcond = ldlt.rcond();
  report.rcond = std::isfinite(rcond) ? rcond : 0.0;
  if (!(rcond >= rcond_threshold) || !ldlt.isPositive()) return report;
  report.status = InverseStatus::Regular;
  return report;
}

/// u_T = W_inv B_CA^T M^{-1} u_v with the factorised M (zero and Singular
/// unless `factored` is Regular and the result finite).
InverseReport solve_M(const InverseReport& factored, const Eigen::Vector4d& d, const Eigen::LDLT<Eigen::Matrix4d>& ldlt,
                      const Eigen::Ref<const EffectivenessMatrix>& B_CA, const Eigen::Ref<const Eigen::VectorXd>& W_inv,
                      const Eigen::Vector4d& u_v, Eigen::Ref<Eigen::VectorXd> u_T) {
  u_T.setZero();
  InverseReport report{InverseStatus::Singular, factored.rcond};
  if (factored.status != InverseStatus::Regular) return report;
  // lambda = M^{-1} u_v = D M_s^{-1} D u_v;  u_T = W_inv B_CA^T lambda.
  const Eigen::Vector4d lambda = d.cwiseProduct(ldlt.solve(d.cwiseProduct(u_v)));
  if (!lambda.allFinite()) return report;
  for (Eigen::Index i = 0; i < u_T.size(); ++i) u_T[i] = W_inv[i] * B_CA.col(i).dot(lambda);
  if (!u_T.allFinite()) {
    u_T.setZero();
    return report;
  }
  report.status = InverseStatus::Regular;
  return report;
}

}  // namespace

void GeneralizedInverseFactor::factor(const Eigen::Ref<const EffectivenessMatrix>& B_CA,
                                      const Eigen::Ref<const Eigen::VectorXd>& W_inv, double rcond_threshold) {
  check_inputs(B_CA, W_inv, W_inv.size(), rcond_threshold);
  B_CA_ = B_CA;
  W_inv_ = W_inv;
  rcond_threshold_ = rcond_threshold;
  factored_ = true;
  report_ = factor_M(B_CA_, W_inv_, rcond_threshold, d_, ldlt_);
}

bool GeneralizedInverseFactor::factors(const Eigen::Ref<const EffectivenessMatrix>& B_CA,
                                       const Eigen::Ref<const Eigen::VectorXd>& W_inv, double rcond_threshold) const {
  return factored_ && rcond_threshold == rcond_threshold_ && B_CA.cols() == B_CA_.cols() &&
         W_inv.size() == W_inv_.size() && B_CA == B_CA_ && W_inv == W_inv_;
}

InverseReport GeneralizedInverseFactor::solve(const Eigen::Vector4d& u_v, Eigen::Ref<Eigen::VectorXd> u_T) const {
  if (!factored_) throw std::logic_error("generalized inverse (27): solve() before factor()");
  if (u_T.size() != B_CA_.cols()) {
    throw std::invalid_argument("generalized inverse (27): u_T has " + std::to_string(u_T.size()) +
                                " entries, B_CA has " + std::to_string(B_CA_.cols()) + " columns");
  }
  if (!u_v.allFinite()) throw std::invalid_argument("generalized inverse (27): u_v is not finite");
  return solve_M(report_, d_, ldlt_, B_CA_, W_inv_, u_v, u_T);
}

InverseReport solve_generalized_inverse(const Eigen::Ref<const EffectivenessMatrix>& B_CA,
                                        const Eigen::Ref<const Eigen::VectorXd>& W_inv, const Eigen::Vector4d& u_v,
                                        Eigen::Ref<Eigen::VectorXd> u_T, double rcond_threshold) {
  check_inputs(B_CA, W_inv, u_T.size(), rcond_threshold);
  if (!u_v.allFinite()) throw std::invalid_argument("generalized inverse (27): u_v is not finite");
  Eigen::Vector4d d = Eigen::Vector4d::Zero();
  Eigen::LDLT<Eigen::Matrix4d> ldlt;
  const InverseReport factored = factor_M(B_CA, W_inv, rcond_threshold, d, ldlt);
  return solve_M(factored, d, ldlt, B_CA, W_inv, u_v, u_T);
}

GeneralizedInverseResult generalized_inverse(const Eigen::Ref<const EffectivenessMatrix>& B_CA,
                                             const Eigen::Ref<const Eigen::VectorXd>& W_inv, const Eigen::Vector4d& u_v,
                                             double rcond_threshold) {
  GeneralizedInverseResult result;
  result.u_T = Eigen::VectorXd::Zero(B_CA.cols());
  const InverseReport r = solve_generalized_inverse(B_CA, W_inv, u_v, result.u_T, rcond_threshold);
  result.status = r.status;
  result.rcond = r.rcond;
  return result;
}

}  // namespace hamr::allocation
