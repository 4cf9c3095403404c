#include "hamr/control/discretize.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include <unsupported/Eigen/MatrixFunctions>

#include "hamr/core/error.hpp"

namespace hamr::control {

DiscreteModel discretize_zoh(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double T) {
  const Eigen::Index n = A.rows();
  const Eigen::Index m = B.cols();
  if (n == 0 || A.cols() != n) {
    throw std::invalid_argument("discretize_zoh: A must be square and non-empty, got " + std::to_string(A.rows()) +
                                "x" + std::to_string(A.cols()));
  }
  if (m == 0 || B.rows() != n) {
    throw std::invalid_argument("discretize_zoh: B must have " + std::to_string(n) +
                                " rows and at least one column, got " + std::to_string(B.rows()) + "x" +
                                std::to_string(B.cols()));
  }
  if (!A.allFinite() || !B.allFinite()) throw std::invalid_argument("discretize_zoh: non-finite entry in A or B");
  if (!std::isfinite(T) || !(T > 0.0)) {
    throw std::invalid_argument("discretize_zoh: sample time T must be positive and finite, got " + std::to_string(T));
  }

  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n + m, n + m);
  M.topLeftCorner(n, n) = A * T;
  M.topRightCorner(n, m) = B * T;
  const Eigen::MatrixXd E = M.exp();
  if (!E.allFinite()) throw NumericalError("discretize_zoh: matrix exponential is not finite");
  return DiscreteModel{E.topLeftCorner(n, n), E.topRightCorner(n, m)};
}

}  // namespace hamr::control
