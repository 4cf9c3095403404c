#include "hamr/allocation/bounded_quadratic_allocation.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "hamr/allocation/bounded_least_squares.hpp"
#include "hamr/core/rotor_set.hpp"

namespace hamr::allocation {

namespace {

constexpr const char* kQpWho = "bounded quadratic allocation: ";

enum class QpBound : std::uint8_t { Free, Lower, Upper, Fixed };

using QpColumns = Eigen::Matrix<double, 4, Eigen::Dynamic, 0, 4, kMaxRotors>;
using QpRotors = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxRotors, 1>;

/// mu = (A_F A_F^T)^{-1} rhs over the free columns: LDL^T when well
/// conditioned, the eigen-decomposition pseudo-inverse otherwise.
Eigen::Vector4d qp_solve_free(const QpColumns& A, const std::array<QpBound, kMaxRotors>& state,
                              const Eigen::Vector4d& rhs, double rcond_threshold) {
  Eigen::Matrix4d M = Eigen::Matrix4d::Zero();
  for (Eigen::Index i = 0; i < A.cols(); ++i) {
    if (state[static_cast<std::size_t>(i)] == QpBound::Free) M.noalias() += A.col(i) * A.col(i).transpose();
  }
  const Eigen::LDLT<Eigen::Matrix4d> ldlt(M);
  if (ldlt.info() == Eigen::Success && ldlt.isPositive() && ldlt.rcond() > rcond_threshold) {
    const Eigen::Vector4d mu = ldlt.solve(rhs);
    if (mu.allFinite()) return mu;
  }
  const Eigen::Vector4d mu = detail::pseudo_inverse_solve(M, rhs, rcond_threshold);
  return mu.allFinite() ? mu : Eigen::Vector4d::Zero();
}

Eigen::Vector4d qp_residual(const QpColumns& A, const Eigen::Vector4d& u_v, const QpRotors& x) {
  Eigen::Vector4d r = u_v;
  for (Eigen::Index i = 0; i < A.cols(); ++i) r -= A.col(i) * x[i];
  return r;
}

}  // namespace

const char* to_string(QuadraticAllocationStatus s) {
  switch (s) {
    case QuadraticAllocationStatus::Interior: return "interior";
    case QuadraticAllocationStatus::ActiveSet: return "active-set";
    case QuadraticAllocationStatus::Unattainable: return "unattainable";
  }
  return "?";
}

QuadraticAllocationReport bounded_quadratic_allocation(const Eigen::Ref<const EffectivenessMatrix>& B,
                                                       const Eigen::Vector4d& u_v,
                                                       const Eigen::Ref<const Eigen::VectorXd>& u_min,
                                                       const Eigen::Ref<const Eigen::VectorXd>& u_max,
                                                       const Eigen::Ref<const Eigen::VectorXd>& h,
                                                       const Eigen::Ref<const Eigen::VectorXd>& c,
                                                       Eigen::Ref<Eigen::VectorXd> u, double rcond_threshold) {
  const Eigen::Index n = B.cols();
  detail::check_bounded_problem(B, u_v, u_min, u_max, u.size(), rcond_threshold, kQpWho);
  if (h.size() != n || c.size() != n) {
    throw std::invalid_argument(std::string(kQpWho) + "h/c have " + std::to_string(h.size()) + "/" +
                                std::to_string(c.size()) + " entries, B_CA has " + std::to_string(n) + " columns");
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!(std::isfinite(h[i]) && h[i] > 0.0 && std::isfinite(c[i]))) {
      throw std::invalid_argument(std::string(kQpWho) + "rotor " + std::to_string(i + 1) +
                                  " needs a finite h > 0 and a finite c");
    }
  }

  // Scaled problem: x = sqrt(h) u, A = B H^{-1/2}, y = -H^{-1/2} c, bounds lo, hi.
  QpColumns A(4, n);
  QpRotors x(n), y(n), lo(n), hi(n), d(n), root(n);
  std::array<QpBound, kMaxRotors> state{};
  double bound_scale = 0.0, scale_x = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const std::size_t s = static_cast<std::size_t>(i);
    root[i] = std::sqrt(h[i]);
    A.col(i) = B.col(i) / root[i];
    y[i] = -c[i] / root[i];
    lo[i] = u_min[i] * root[i];
    hi[i] = u_max[i] * root[i];
    state[s] = (B.col(i).array() == 0.0).all() ? QpBound::Fixed : QpBound::Free;
    bound_scale += B.col(i).norm() * std::max(-u_min[i], u_max[i]);
    scale_x = std::max({scale_x, -lo[i], hi[i]});
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    if (state[static_cast<std::size_t>(i)] != QpBound::Fixed) scale_x = std::max(scale_x, std::abs(y[i]));
  }
  const double step_tol = 1e-10 * scale_x;
  const double attain_tol = 1e-9 * (u_v.norm() + bound_scale);
  const auto write_u = [&] {
    for (Eigen::Index i = 0; i < n; ++i) {
      const QpBound b = state[static_cast<std::size_t>(i)];
      u[i] = b == QpBound::Fixed   ? 0.0
             : b == QpBound::Lower ? u_min[i]
             : b == QpBound::Upper ? u_max[i]
                                   : std::clamp(x[i] / root[i], u_min[i], u_max[i]);
    }
  };

  QuadraticAllocationReport report;
  // 1. The equality-constrained minimiser x = y + A^T mu (fixed rotors at 0).
  for (Eigen::Index i = 0; i < n; ++i) x[i] = state[static_cast<std::size_t>(i)] == QpBound::Fixed ? 0.0 : y[i];
  {
    const Eigen::Vector4d mu = qp_solve_free(A, state, qp_residual(A, u_v, x), rcond_threshold);
    bool inside = true;
    for (Eigen::Index i = 0; i < n; ++i) {
      if (state[static_cast<std::size_t>(i)] == QpBound::Fixed) continue;
      x[i] += A.col(i).dot(mu);
      inside = inside && x[i] >= lo[i] && x[i] <= hi[i];
    }
    if (inside && qp_residual(A, u_v, x).norm() <= attain_tol) {
      write_u();
      report.status = QuadraticAllocationStatus::Interior;
      report.converged = true;
      return report;
    }
  }

  // 2. Feasible start: bounded least squares.
  const BoundedLeastSquaresReport bls = bounded_least_squares(B, u_v, u_min, u_max, u, rcond_threshold);
  report.bls_solves = bls.solves;
  {
    Eigen::Vector4d r = u_v;
    for (Eigen::Index i = 0; i < n; ++i) r -= B.col(i) * u[i];
    if (r.norm() > attain_tol) {
      report.status = QuadraticAllocationStatus::Unattainable;
      report.converged = bls.converged;
      return report;
    }
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    const std::size_t s = static_cast<std::size_t>(i);
    if (state[s] == QpBound::Fixed) {
      x[i] = 0.0;
    } else if (u[i] <= u_min[i]) {
      x[i] = lo[i];
      state[s] = QpBound::Lower;
    } else if (u[i] >= u_max[i]) {
      x[i] = hi[i];
      state[s] = QpBound::Upper;
    } else {
      x[i] = u[i] * root[i];
    }
  }

  // 3. Primal active set.
  report.status = QuadraticAllocationStatus::ActiveSet;
  const int max_iterations = 8 * static_cast<int>(n) + 16;
  for (int it = 0; it < max_iterations; ++it) {
    ++report.iterations;
    Eigen::Vector4d rhs = qp_residual(A, u_v, x);
    for (Eigen::Index i = 0; i < n; ++i) {
      if (state[static_cast<std::size_t>(i)] == QpBound::Free) rhs += A.col(i) * (x[i] - y[i]);
    }
    const Eigen::Vector4d mu = qp_solve_free(A, state, rhs, rcond_threshold);
    double d_max = 0.0;
    for (Eigen::Index i = 0; i < n; ++i) {
      d[i] = state[static_cast<std::size_t>(i)] == QpBound::Free ? -(x[i] - y[i]) + A.col(i).dot(mu) : 0.0;
      d_max = std::max(d_max, std::abs(d[i]));
    }
    if (d_max > step_tol) {
      double alpha = 1.0;
      Eigen::Index stop = -1;
      for (Eigen::Index i = 0; i < n; ++i) {
        if (state[static_cast<std::size_t>(i)] != QpBound::Free || d[i] == 0.0) continue;
        const double room = std::max(d[i] > 0.0 ? (hi[i] - x[i]) / d[i] : (lo[i] - x[i]) / d[i], 0.0);
        if (room < alpha) {
          alpha = room;
          stop = i;
        }
      }
      for (Eigen::Index i = 0; i < n; ++i) {
        const std::size_t s = static_cast<std::size_t>(i);
        if (state[s] != QpBound::Free) continue;
        x[i] += alpha * d[i];
        if (x[i] >= hi[i] || (i == stop && d[i] > 0.0)) {
          x[i] = hi[i];
          state[s] = QpBound::Upper;
        } else if (x[i] <= lo[i] || (i == stop && d[i] < 0.0)) {
          x[i] = lo[i];
          state[s] = QpBound::Lower;
        }
      }
      if (stop >= 0) continue;  // a bound was reached: new working set
    }
    // Full step taken (or none needed): the multipliers of the working set.
    Eigen::Index release = -1;
    double worst = step_tol;
    for (Eigen::Index j = 0; j < n; ++j) {
      const QpBound b = state[static_cast<std::size_t>(j)];
      if (b != QpBound::Lower && b != QpBound::Upper) continue;
      const double nu = (x[j] - y[j]) - A.col(j).dot(mu);
      const double violation = b == QpBound::Lower ? -nu : nu;
      if (violation > worst) {
        worst = violation;
        release = j;
      }
    }
    if (release < 0) {
      report.converged = true;
      break;
    }
    state[static_cast<std::size_t>(release)] = QpBound::Free;
  }
  write_u();
  return report;
}

}  // namespace hamr::allocation
