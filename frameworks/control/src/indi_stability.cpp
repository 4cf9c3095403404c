#include "hamr/control/indi_stability.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <stdexcept>
#include <string>

#include "hamr/core/error.hpp"

namespace hamr::control {

Eigen::Matrix<double, Eigen::Dynamic, 4> allocation_map(const allocation::EffectivenessMatrix& B_model,
                                                        const Eigen::VectorXd& W1_inv, const Eigen::VectorXd& W2_inv,
                                                        bool partitioned) {
  const Eigen::Index n = B_model.cols();
  Eigen::Matrix<double, Eigen::Dynamic, 4> A(n, 4);
  Eigen::VectorXd column(n);
  for (int j = 0; j < 4; ++j) {
    const Eigen::VectorXd& W = (partitioned && j > 0) ? W2_inv : W1_inv;
    const allocation::InverseReport r =
        allocation::solve_generalized_inverse(B_model, W, Eigen::Vector4d::Unit(j), column);
    if (r.status != allocation::InverseStatus::Regular) {
      throw NumericalError("allocation_map: (27) is singular for row " + std::to_string(j + 1));
    }
    A.col(j) = column;
  }
  return A;
}

Eigen::Matrix4d effectiveness_mismatch(const allocation::EffectivenessMatrix& B_model, const Eigen::VectorXd& xi_true,
                                       const Eigen::Matrix<double, Eigen::Dynamic, 4>& A) {
  if (xi_true.size() != B_model.cols() || A.rows() != B_model.cols()) {
    throw std::invalid_argument("effectiveness_mismatch: size mismatch");
  }
  return B_model * xi_true.asDiagonal() * A;  // (S-1)
}

IncrementContraction increment_contraction(const Eigen::Matrix4d& Lambda, const IncrementRows& rows) {
  int idx[4];
  int m = 0;
  for (int j = 0; j < 4; ++j) {
    if (rows[static_cast<std::size_t>(j)]) idx[m++] = j;
  }
  IncrementContraction c;
  if (m == 0) return c;
  Eigen::MatrixXd L(m, m);
  for (int a = 0; a < m; ++a) {
    for (int b = 0; b < m; ++b) L(a, b) = Lambda(idx[a], idx[b]);
  }
  c.eigenvalues = Eigen::EigenSolver<Eigen::MatrixXd>(L, false).eigenvalues();
  for (Eigen::Index i = 0; i < c.eigenvalues.size(); ++i) {
    c.spectral_radius = std::max(c.spectral_radius, std::abs(1.0 - c.eigenvalues(i)));  // (S-2)
  }
  return c;
}

}  // namespace hamr::control
