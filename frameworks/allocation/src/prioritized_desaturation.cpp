#include "hamr/allocation/prioritized_desaturation.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "hamr/allocation/bounded_least_squares.hpp"
#include "hamr/core/rotor_set.hpp"

namespace hamr::allocation {

namespace {

constexpr const char* kPrioritizedWho = "prioritized desaturation: ";

enum class RotorBound : std::uint8_t { Free, Lower, Upper, Fixed };
using RotorBounds = std::array<RotorBound, kMaxRotors>;

/// Pseudo-inverse of a symmetric positive semi-definite 4 x 4 matrix through
/// its eigen-decomposition; eigenvalues <= cutoff (or <= 0) are dropped.
Eigen::Matrix4d psd_pseudo_inverse(const Eigen::Matrix4d& M, double cutoff) {
  Eigen::Matrix4d P = Eigen::Matrix4d::Zero();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eig(M);
  if (eig.info() != Eigen::Success) return P;
  for (int k = 0; k < 4; ++k) {
    const double ev = eig.eigenvalues()[k];
    if (ev > cutoff && ev > 0.0) {
      const Eigen::Vector4d v = eig.eigenvectors().col(k);
      P.noalias() += (1.0 / ev) * v * v.transpose();
    }
  }
  return P;
}

/// An orthonormal basis of the row space of the equality rows on the free
/// rotors: with the kept eigenpairs (lambda_k, v_k) of M_E = B_{E,F} B_{E,F}^T,
/// w_k = B_{E,F}^T v_k / sqrt(lambda_k) (n-vectors, orthonormal), so that
/// P = I - sum_k w_k w_k^T. Working with w_k instead of forming
/// M_L = B_L B_L^T - C M_E^+ C^T keeps M_L positive semi-definite and free of
/// the cancellation that a nearly singular M_E would cause.
struct EqualityBasis {
  int rank = 0;
  Eigen::Matrix4d v = Eigen::Matrix4d::Zero();  ///< columns v_k, k < rank
  Eigen::Vector4d inv_sqrt_lambda = Eigen::Vector4d::Zero();
  Eigen::Matrix<double, Eigen::Dynamic, 4, 0, kMaxRotors, 4> w;  ///< columns w_k, k < rank
};

void equality_basis(const Eigen::Ref<const EffectivenessMatrix>& B, const RotorBounds& state, const Eigen::Vector4d& E,
                    double rcond_threshold, EqualityBasis& basis) {
  const Eigen::Index n = B.cols();
  Eigen::Matrix4d gram = Eigen::Matrix4d::Zero();
  for (Eigen::Index i = 0; i < n; ++i) {
    if (state[static_cast<std::size_t>(i)] != RotorBound::Free) continue;
    const Eigen::Vector4d bE = E.cwiseProduct(B.col(i));
    gram.noalias() += bE * bE.transpose();
  }
  basis.rank = 0;
  basis.w.setZero(n, 4);
  if (gram.isZero(0.0)) return;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eig(gram);
  if (eig.info() != Eigen::Success) return;
  const double cutoff = rcond_threshold * eig.eigenvalues()[3];
  for (int k = 3; k >= 0; --k) {
    const double ev = eig.eigenvalues()[k];
    if (!(ev > cutoff && ev > 0.0)) break;
    const int col = basis.rank++;
    basis.v.col(col) = eig.eigenvectors().col(k);
    basis.inv_sqrt_lambda[col] = 1.0 / std::sqrt(ev);
    for (Eigen::Index i = 0; i < n; ++i) {
      if (state[static_cast<std::size_t>(i)] != RotorBound::Free) continue;
      basis.w(i, col) = E.cwiseProduct(B.col(i)).dot(basis.v.col(col)) * basis.inv_sqrt_lambda[col];
    }
  }
}

/// The multipliers mu = M_E^+ B_{E,F} (B_{L,F}^T r_L) of the equality rows.
Eigen::Vector4d equality_multipliers(const Eigen::Ref<const EffectivenessMatrix>& B, const RotorBounds& state,
                                     const Eigen::Vector4d& L, const Eigen::Vector4d& r_L, const EqualityBasis& basis) {
  Eigen::Vector4d mu = Eigen::Vector4d::Zero();
  for (int k = 0; k < basis.rank; ++k) {
    double s = 0.0;  // w_k . (B_L^T r_L)
    for (Eigen::Index i = 0; i < B.cols(); ++i) {
      if (state[static_cast<std::size_t>(i)] == RotorBound::Free)
        s += basis.w(i, k) * L.cwiseProduct(B.col(i)).dot(r_L);
    }
    mu += (s * basis.inv_sqrt_lambda[k]) * basis.v.col(k);
  }
  return mu;
}

/// The step d on the free rotors (0 elsewhere): the minimum-norm solution of
/// min |r_L - B_L d|^2 subject to B_E d = r_E (file comment of the header).
/// Entries of magnitude <= step_tol are rounding noise and set to 0: a freed
/// rotor that the equality rows do not let move alone gets exactly 0, so it
/// is not pushed out of the box and blocked again by a step of 1e-17 N.
void constrained_step(const Eigen::Ref<const EffectivenessMatrix>& B, const RotorBounds& state,
                      const Eigen::Vector4d& E, const Eigen::Vector4d& L, const Eigen::Vector4d& r,
                      double rcond_threshold, double step_tol, EqualityBasis& basis,
                      Eigen::Ref<Eigen::VectorXd> delta) {
  const Eigen::Index n = B.cols();
  equality_basis(B, state, E, rcond_threshold, basis);
  const Eigen::Vector4d r_E = E.cwiseProduct(r);
  // d_1 = B_E^T M_E^+ r_E = sum_k w_k (v_k . r_E) / sqrt(lambda_k).
  Eigen::Vector4d coef = Eigen::Vector4d::Zero();
  for (int k = 0; k < basis.rank; ++k) coef[k] = basis.v.col(k).dot(r_E) * basis.inv_sqrt_lambda[k];
  // B_L w_k, then the projected columns c_i = b_L,i - sum_k (B_L w_k) w_k,i.
  Eigen::Matrix4d BLw = Eigen::Matrix4d::Zero();
  Eigen::Matrix4d gram_L = Eigen::Matrix4d::Zero(), projected_L = Eigen::Matrix4d::Zero();
  Eigen::Vector4d r_L = L.cwiseProduct(r);
  for (Eigen::Index i = 0; i < n; ++i) {
    if (state[static_cast<std::size_t>(i)] != RotorBound::Free) continue;
    const Eigen::Vector4d bL = L.cwiseProduct(B.col(i));
    gram_L.noalias() += bL * bL.transpose();
    double d1 = 0.0;
    for (int k = 0; k < basis.rank; ++k) {
      BLw.col(k) += bL * basis.w(i, k);
      d1 += basis.w(i, k) * coef[k];
    }
    r_L -= bL * d1;
    delta[i] = d1;
  }
  const auto projected_column = [&](Eigen::Index i) {
    Eigen::Vector4d c = L.cwiseProduct(B.col(i));
    for (int k = 0; k < basis.rank; ++k) c -= BLw.col(k) * basis.w(i, k);
    return c;
  };
  for (Eigen::Index i = 0; i < n; ++i) {
    if (state[static_cast<std::size_t>(i)] != RotorBound::Free) continue;
    const Eigen::Vector4d c = projected_column(i);
    projected_L.noalias() += c * c.transpose();
  }
  const Eigen::Vector4d y = psd_pseudo_inverse(projected_L, rcond_threshold * gram_L.trace()) * r_L;
  for (Eigen::Index i = 0; i < n; ++i) {
    double d = 0.0;
    if (state[static_cast<std::size_t>(i)] == RotorBound::Free) d = delta[i] + projected_column(i).dot(y);
    delta[i] = std::isfinite(d) && std::abs(d) > step_tol ? d : 0.0;
  }
}

Eigen::Vector4d residual_of(const Eigen::Ref<const EffectivenessMatrix>& B, const Eigen::Vector4d& v,
                            const Eigen::Ref<const Eigen::VectorXd>& u) {
  Eigen::Vector4d r = v;
  for (Eigen::Index i = 0; i < B.cols(); ++i) r -= B.col(i) * u[i];
  return r;
}

/// One stage of (PBLS): rows E held at v_E, rows L fitted to v_L, from the
/// feasible start u with its bound state. Returns whether the KKT conditions
/// were met before the iteration cap; adds its steps to `solves`.
bool solve_stage(const Eigen::Ref<const EffectivenessMatrix>& B, const Eigen::Vector4d& v, const Eigen::Vector4d& E,
                 const Eigen::Vector4d& L, const Eigen::Ref<const Eigen::VectorXd>& u_min,
                 const Eigen::Ref<const Eigen::VectorXd>& u_max, Eigen::Ref<Eigen::VectorXd> u, RotorBounds& state,
                 double rcond_threshold, double g_tol, double step_tol, int& solves) {
  const Eigen::Index n = B.cols();
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxRotors, 1> delta(n);
  EqualityBasis basis;
  const int max_outer = 8 * static_cast<int>(n) + 16;
  // Rotors freed without effect: the step after freeing them was blocked by
  // their own bound at once (alpha = 0). Their reduced gradient came from
  // multipliers that are not unique (B_{E,F} rank deficient), so they are not
  // freed again until some step makes progress.
  RotorSet stuck = 0;
  Eigen::Index freed = -1;
  for (int outer = 0; outer < max_outer; ++outer) {
    // Inner loop: the constrained least-squares step on the free rotors, cut by the box.
    for (Eigen::Index inner = 0; inner <= n; ++inner) {
      constrained_step(B, state, E, L, residual_of(B, v, u), rcond_threshold, step_tol, basis, delta);
      ++solves;
      double alpha = 1.0;
      Eigen::Index stop = -1;
      for (Eigen::Index i = 0; i < n; ++i) {
        if (state[static_cast<std::size_t>(i)] != RotorBound::Free || delta[i] == 0.0) continue;
        const double room = std::max(delta[i] > 0.0 ? (u_max[i] - u[i]) / delta[i] : (u_min[i] - u[i]) / delta[i], 0.0);
        if (room < alpha) {
          alpha = room;
          stop = i;
        }
      }
      if (alpha > 0.0 && delta.cwiseAbs().maxCoeff() > 0.0) {
        stuck = 0;
      } else if (stop >= 0 && stop == freed) {
        stuck |= RotorSet{1} << stop;
      }
      freed = -1;
      bool blocked = false;
      for (Eigen::Index i = 0; i < n; ++i) {
        RotorBound& s = state[static_cast<std::size_t>(i)];
        if (s != RotorBound::Free) continue;
        u[i] += alpha * delta[i];
        // Only a rotor moving onto a bound is blocked: a freed rotor that the
        // equality rows hold still (step 0) stays free where it is.
        if (delta[i] > 0.0 && (u[i] >= u_max[i] || i == stop)) {
          u[i] = u_max[i];
          s = RotorBound::Upper;
          blocked = true;
        } else if (delta[i] < 0.0 && (u[i] <= u_min[i] || i == stop)) {
          u[i] = u_min[i];
          s = RotorBound::Lower;
          blocked = true;
        }
      }
      if (!blocked) break;
    }
    // Multipliers of the equality rows, reduced gradients of the active rotors.
    equality_basis(B, state, E, rcond_threshold, basis);
    const Eigen::Vector4d r_L = L.cwiseProduct(residual_of(B, v, u));
    const Eigen::Vector4d mu = equality_multipliers(B, state, L, r_L, basis);
    Eigen::Index release = -1;
    double best = g_tol;
    for (Eigen::Index j = 0; j < n; ++j) {
      const RotorBound s = state[static_cast<std::size_t>(j)];
      if ((s != RotorBound::Lower && s != RotorBound::Upper) || contains(stuck, static_cast<int>(j))) continue;
      const double g = -L.cwiseProduct(B.col(j)).dot(r_L) + E.cwiseProduct(B.col(j)).dot(mu);
      if ((s == RotorBound::Lower && g < -best) || (s == RotorBound::Upper && g > best)) {
        best = std::abs(g);
        release = j;
      }
    }
    if (release < 0) return true;
    state[static_cast<std::size_t>(release)] = RotorBound::Free;
    freed = release;
  }
  return false;
}

}  // namespace

PrioritizedReport prioritized_bounded_least_squares(const Eigen::Ref<const EffectivenessMatrix>& B,
                                                    const Eigen::Vector4d& u_v,
                                                    const Eigen::Ref<const Eigen::VectorXd>& u_min,
                                                    const Eigen::Ref<const Eigen::VectorXd>& u_max,
                                                    Eigen::Ref<Eigen::VectorXd> u, const RowPriorities& priorities,
                                                    double rcond_threshold) {
  detail::check_bounded_problem(B, u_v, u_min, u_max, u.size(), rcond_threshold, kPrioritizedWho);
  for (int row = 0; row < 4; ++row) {
    if (priorities[static_cast<std::size_t>(row)] < 0 || priorities[static_cast<std::size_t>(row)] > 3) {
      throw std::invalid_argument(std::string(kPrioritizedWho) + "priority of row " + std::to_string(row) +
                                  " outside [0, 3]");
    }
  }
  const Eigen::Index n = B.cols();
  RotorBounds state{};
  double column_scale = 0.0, bound_scale = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    state[static_cast<std::size_t>(i)] = (B.col(i).array() == 0.0).all() ? RotorBound::Fixed : RotorBound::Free;
    column_scale = std::max(column_scale, B.col(i).norm());
    bound_scale += B.col(i).norm() * std::max(-u_min[i], u_max[i]);
  }
  const double g_tol = 1e-12 * column_scale * (u_v.norm() + bound_scale);
  const double step_tol = 1e-12 * (u_max - u_min).maxCoeff();

  PrioritizedReport report;
  report.converged = true;
  Eigen::Vector4d E = Eigen::Vector4d::Zero();  // rows of the earlier levels
  Eigen::Vector4d v = u_v;                      // demand; rows of E replaced by what they reached
  for (int level = 0; level <= 3; ++level) {
    Eigen::Vector4d L = Eigen::Vector4d::Zero();
    for (int row = 0; row < 4; ++row) L[row] = priorities[static_cast<std::size_t>(row)] == level ? 1.0 : 0.0;
    if (L.isZero()) continue;
    if (report.stages == 0) {
      // Start: the clamped minimum-norm solution of the first level's rows.
      u.setZero();
      EqualityBasis basis;
      constrained_step(B, state, E, L, L.cwiseProduct(u_v), rcond_threshold, step_tol, basis, u);
      ++report.solves;
      for (Eigen::Index i = 0; i < n; ++i) {
        RotorBound& s = state[static_cast<std::size_t>(i)];
        if (s == RotorBound::Fixed) continue;
        if (u[i] <= u_min[i]) {
          u[i] = u_min[i];
          s = RotorBound::Lower;
        } else if (u[i] >= u_max[i]) {
          u[i] = u_max[i];
          s = RotorBound::Upper;
        }
      }
    }
    report.converged =
        solve_stage(B, v, E, L, u_min, u_max, u, state, rcond_threshold, g_tol, step_tol, report.solves) &&
        report.converged;
    ++report.stages;
    // The rows of this level are kept from now on at the values reached.
    const Eigen::Vector4d reached = u_v - residual_of(B, u_v, u);
    for (int row = 0; row < 4; ++row) {
      if (L[row] != 0.0) {
        E[row] = 1.0;
        v[row] = reached[row];
      }
    }
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    u[i] = state[static_cast<std::size_t>(i)] == RotorBound::Fixed ? 0.0 : std::clamp(u[i], u_min[i], u_max[i]);
  }
  return report;
}

}  // namespace hamr::allocation
