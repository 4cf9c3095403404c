#include "hamr/allocation/generalized_inverse.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace hamr::allocation {

void effective_matrix(const Eigen::Ref<const EffectivenessMatrix>& B_str,
                      const Eigen::Ref<const Eigen::VectorXd>& xi, EffectivenessMatrix& B_CA) {
  const Eigen::Index n = B_str.cols();
  if (xi.size() != n) {
    throw std::invalid_argument("effective_matrix: xi has " + std::to_string(xi.size()) +
                                " entries, B_str has " + std::to_string(n) + " columns");
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!(xi[i] >= 0.0 && xi[i] <= 1.0)) {
      throw std::invalid_argument("effective_matrix: xi_" + std::to_string(i + 1) + " = " +
                                  std::to_string(xi[i]) + " is not in [0, 1]");
    }
  }
  if (B_CA.cols() != n) B_CA.resize(4, n);
  for (Eigen::Index i = 0; i < n; ++i) B_CA.col(i) = B_str.col(i) * xi[i];
}

InverseReport solve_generalized_inverse(const Eigen::Ref<const EffectivenessMatrix>& B_CA,
                                        const Eigen::Ref<const Eigen::VectorXd>& W_inv,
                                        const Eigen::Vector4d& u_v, Eigen::Ref<Eigen::VectorXd> u_T,
                                        double rcond_threshold) {
  const Eigen::Index n = B_CA.cols();
  if (W_inv.size() != n || u_T.size() != n) {
    throw std::invalid_argument("generalized inverse (27): W_inv has " +
                                std::to_string(W_inv.size()) + " entries and u_T " +
                                std::to_string(u_T.size()) + ", B_CA has " + std::to_string(n) +
                                " columns");
  }
  if (!(rcond_threshold > 0.0 && rcond_threshold < 1.0)) {
    throw std::invalid_argument("generalized inverse (27): rcond_threshold must be in (0, 1)");
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!(W_inv[i] >= 0.0 && std::isfinite(W_inv[i]))) {
      throw std::invalid_argument("generalized inverse (27): W_inv_" + std::to_string(i + 1) +
                                  " = " + std::to_string(W_inv[i]) +
                                  " is not a finite non-negative weight");
    }
  }
  if (!u_v.allFinite()) {
    throw std::invalid_argument("generalized inverse (27): u_v is not finite");
  }

  u_T.setZero();
  InverseReport report;

  // M = B_CA W_inv B_CA^T = sum_i W_inv_i b_i b_i^T (fixed-size, no temporaries).
  Eigen::Matrix4d M = Eigen::Matrix4d::Zero();
  for (Eigen::Index i = 0; i < n; ++i) {
    if (W_inv[i] == 0.0) continue;
    const Eigen::Vector4d b = B_CA.col(i);
    M.noalias() += (W_inv[i] * b) * b.transpose();
  }

  // Symmetric (Jacobi) equilibration M_s = D M D, D = diag(M_kk^{-1/2}).
  Eigen::Vector4d d;
  for (int k = 0; k < 4; ++k) {
    const double m = M(k, k);
    if (!(m > std::numeric_limits<double>::min()) || !std::isfinite(m)) return report;
    d[k] = 1.0 / std::sqrt(m);
  }
  const Eigen::Matrix4d Ms = d.asDiagonal() * M * d.asDiagonal();
  const Eigen::LDLT<Eigen::Matrix4d> ldlt(Ms);
  if (ldlt.info() != Eigen::Success) return report;
  const double rcond = ldlt.rcond();
  report.rcond = std::isfinite(rcond) ? rcond : 0.0;
  if (!(rcond >= rcond_threshold) || !ldlt.isPositive()) return report;

  // lambda = M^{-1} u_v = D M_s^{-1} D u_v;  u_T = W_inv B_CA^T lambda.
  const Eigen::Vector4d lambda = d.cwiseProduct(ldlt.solve(d.cwiseProduct(u_v)));
  if (!lambda.allFinite()) return report;
  for (Eigen::Index i = 0; i < n; ++i) u_T[i] = W_inv[i] * B_CA.col(i).dot(lambda);
  if (!u_T.allFinite()) {
    u_T.setZero();
    return report;
  }
  report.status = InverseStatus::Regular;
  return report;
}

GeneralizedInverseResult generalized_inverse(const Eigen::Ref<const EffectivenessMatrix>& B_CA,
                                             const Eigen::Ref<const Eigen::VectorXd>& W_inv,
                                             const Eigen::Vector4d& u_v, double rcond_threshold) {
  GeneralizedInverseResult result;
  result.u_T = Eigen::VectorXd::Zero(B_CA.cols());
  const InverseReport r = solve_generalized_inverse(B_CA, W_inv, u_v, result.u_T, rcond_threshold);
  result.status = r.status;
  result.rcond = r.rcond;
  return result;
}

}  // namespace hamr::allocation
