#include "hamr/control/lqr.hpp"

#include <Eigen/Cholesky>

#include "hamr/control/dare.hpp"
#include "hamr/core/error.hpp"

namespace hamr::control {

DiscreteLqr dlqr(const Eigen::MatrixXd& Ad, const Eigen::MatrixXd& Bd, const Eigen::MatrixXd& Q,
                 const Eigen::MatrixXd& R) {
  DiscreteLqr out;
  out.P = solve_dare(Ad, Bd, Q, R);                           // checks every precondition
  const Eigen::MatrixXd S = R + Bd.transpose() * out.P * Bd;  // > 0 since R > 0, P >= 0
  const Eigen::LLT<Eigen::MatrixXd> S_llt(S);
  if (S_llt.info() != Eigen::Success) throw NumericalError("dlqr: R + B^T P B is not positive definite");
  out.K = S_llt.solve(Bd.transpose() * out.P * Ad);
  return out;
}

}  // namespace hamr::control
