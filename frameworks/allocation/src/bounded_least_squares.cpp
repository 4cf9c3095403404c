#include "hamr/allocation/bounded_least_squares.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

#include "hamr/core/rotor_set.hpp"

namespace hamr::allocation {

namespace {

constexpr const char* kWho = "bounded least squares: ";

enum class Bound : std::uint8_t { Free, Lower, Upper, Fixed };

/// Minimum-norm least-squares step of the free rotors: delta_F = B_F^T M^+ r,
/// M = B_F B_F^T, small eigenvalues dropped. Writes delta (0 outside F).
void min_norm_step(const Eigen::Ref<const EffectivenessMatrix>& B, const std::array<Bound, kMaxRotors>& state,
                   const Eigen::Vector4d& r, double rcond_threshold, Eigen::Ref<Eigen::VectorXd> delta) {
  const Eigen::Index n = B.cols();
  Eigen::Matrix4d M = Eigen::Matrix4d::Zero();
  for (Eigen::Index i = 0; i < n; ++i) {
    if (state[i] == Bound::Free) M.noalias() += B.col(i) * B.col(i).transpose();
  }
  const Eigen::Vector4d lambda = detail::pseudo_inverse_solve(M, r, rcond_threshold);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double d = state[i] == Bound::Free ? B.col(i).dot(lambda) : 0.0;
    delta[i] = std::isfinite(d) ? d : 0.0;
  }
}

Eigen::Vector4d residual(const Eigen::Ref<const EffectivenessMatrix>& B, const Eigen::Vector4d& u_v,
                         const Eigen::Ref<const Eigen::VectorXd>& u) {
  Eigen::Vector4d r = u_v;
  for (Eigen::Index i = 0; i < B.cols(); ++i) r -= B.col(i) * u[i];
  return r;
}

}  // namespace

namespace detail {

Eigen::Vector4d pseudo_inverse_solve(const Eigen::Matrix4d& M, const Eigen::Vector4d& rhs, double rcond_threshold) {
  Eigen::Vector4d x = Eigen::Vector4d::Zero();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eig(M);
  if (eig.info() != Eigen::Success) return x;
  const Eigen::Vector4d& ev = eig.eigenvalues();  // ascending
  const double cutoff = rcond_threshold * ev[3];
  for (int k = 0; k < 4; ++k) {
    if (ev[k] > cutoff && ev[k] > 0.0) {
      const Eigen::Vector4d v = eig.eigenvectors().col(k);
      x += (v.dot(rhs) / ev[k]) * v;
    }
  }
  return x;
}

void check_rotor_bounds(Eigen::Index n, const Eigen::Ref<const Eigen::VectorXd>& u_min,
                        const Eigen::Ref<const Eigen::VectorXd>& u_max, Eigen::Index u_size, const char* who) {
  const auto w = [who] { return std::string(who); };  // built only for a message: no allocation otherwise
  if (n < 1 || n > kMaxRotors) {
    throw std::invalid_argument(w() + "rotor count " + std::to_string(n) + " outside [1, " +
                                std::to_string(kMaxRotors) + "]");
  }
  const bool with_u = u_size >= 0;
  if (u_min.size() != n || u_max.size() != n || (with_u && u_size != n)) {
    throw std::invalid_argument(w() + (with_u ? "u_min/u_max/u have " : "u_min/u_max have ") +
                                std::to_string(u_min.size()) + "/" + std::to_string(u_max.size()) +
                                (with_u ? "/" + std::to_string(u_size) : std::string()) + " entries, B_CA has " +
                                std::to_string(n) + " columns");
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!(std::isfinite(u_min[i]) && std::isfinite(u_max[i]) && u_min[i] <= 0.0 && u_max[i] >= 0.0 &&
          u_min[i] < u_max[i])) {
      throw std::invalid_argument(w() + "bounds of rotor " + std::to_string(i + 1) +
                                  " must be finite with u_min <= 0 <= u_max, u_min < u_max");
    }
  }
}

void check_bounded_problem(const Eigen::Ref<const EffectivenessMatrix>& B, const Eigen::Vector4d& u_v,
                           const Eigen::Ref<const Eigen::VectorXd>& u_min,
                           const Eigen::Ref<const Eigen::VectorXd>& u_max, Eigen::Index u_size, double rcond_threshold,
                           const char* who) {
  check_rotor_bounds(B.cols(), u_min, u_max, u_size, who);
  const auto w = [who] { return std::string(who); };
  if (!u_v.allFinite() || !B.allFinite()) throw std::invalid_argument(w() + "u_v or B_CA is not finite");
  if (!(rcond_threshold > 0.0 && rcond_threshold < 1.0)) {
    throw std::invalid_argument(w() + "rcond_threshold must be in (0, 1)");
  }
}

}  // namespace detail

BoundedLeastSquaresReport bounded_least_squares(const Eigen::Ref<const EffectivenessMatrix>& B,
                                                const Eigen::Vector4d& u_v,
                                                const Eigen::Ref<const Eigen::VectorXd>& u_min,
                                                const Eigen::Ref<const Eigen::VectorXd>& u_max,
                                                Eigen::Ref<Eigen::VectorXd> u, double rcond_threshold) {
  const Eigen::Index n = B.cols();
  detail::check_bounded_problem(B, u_v, u_min, u_max, u.size(), rcond_threshold, kWho);

  // Start: the clamped minimum-norm solution; rotors with a zero column fixed at 0.
  std::array<Bound, kMaxRotors> state{};
  double column_scale = 0.0, bound_scale = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    state[i] = (B.col(i).array() == 0.0).all() ? Bound::Fixed : Bound::Free;
    column_scale = std::max(column_scale, B.col(i).norm());
    bound_scale += B.col(i).norm() * std::max(-u_min[i], u_max[i]);
  }
  BoundedLeastSquaresReport report;
  min_norm_step(B, state, u_v, rcond_threshold, u);
  ++report.solves;
  for (Eigen::Index i = 0; i < n; ++i) {
    if (state[i] == Bound::Fixed) continue;
    if (u[i] <= u_min[i]) {
      u[i] = u_min[i];
      state[i] = Bound::Lower;
    } else if (u[i] >= u_max[i]) {
      u[i] = u_max[i];
      state[i] = Bound::Upper;
    }
  }
  const double g_tol = 1e-12 * column_scale * (u_v.norm() + bound_scale);

  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxRotors, 1> delta(n);
  const int max_outer = 8 * static_cast<int>(n) + 16;
  for (int outer = 0; outer < max_outer; ++outer) {
    // Inner loop: least squares on the free rotors, stopped by the box.
    for (Eigen::Index inner = 0; inner <= n; ++inner) {
      min_norm_step(B, state, residual(B, u_v, u), rcond_threshold, delta);
      ++report.solves;
      double alpha = 1.0;
      Eigen::Index stop = -1;  // the rotor that limits the step
      for (Eigen::Index i = 0; i < n; ++i) {
        if (state[i] != Bound::Free || delta[i] == 0.0) continue;
        const double room = std::max(delta[i] > 0.0 ? (u_max[i] - u[i]) / delta[i] : (u_min[i] - u[i]) / delta[i], 0.0);
        if (room < alpha) {
          alpha = room;
          stop = i;
        }
      }
      bool blocked = false;
      for (Eigen::Index i = 0; i < n; ++i) {
        if (state[i] != Bound::Free) continue;
        u[i] += alpha * delta[i];
        if (u[i] >= u_max[i] || (i == stop && delta[i] > 0.0)) {
          u[i] = u_max[i];
          state[i] = Bound::Upper;
          blocked = true;
        } else if (u[i] <= u_min[i] || (i == stop && delta[i] < 0.0)) {
          u[i] = u_min[i];
          state[i] = Bound::Lower;
          blocked = true;
        }
      }
      if (!blocked) break;
    }
    // Outer step: free the active rotor whose bound most hinders the fit.
    const Eigen::Vector4d r = residual(B, u_v, u);
    Eigen::Index release = -1;
    double best = g_tol;
    for (Eigen::Index i = 0; i < n; ++i) {
      const double g = -B.col(i).dot(r);  // df/du_i
      const bool hindered = (state[i] == Bound::Lower && g < -best) || (state[i] == Bound::Upper && g > best);
      if (hindered) {
        best = std::abs(g);
        release = i;
      }
    }
    if (release < 0) {
      report.converged = true;
      break;
    }
    state[release] = Bound::Free;
  }
  for (Eigen::Index i = 0; i < n; ++i) u[i] = state[i] == Bound::Fixed ? 0.0 : std::clamp(u[i], u_min[i], u_max[i]);
  return report;
}

}  // namespace hamr::allocation
