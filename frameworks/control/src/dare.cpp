#include "hamr/control/dare.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include "hamr/core/error.hpp"

namespace hamr::control {
namespace {

constexpr double kSymmetryTol = 1e-10;      // relative to the largest entry
constexpr double kSemidefiniteTol = 1e-10;  // relative to max(1, ||Q||_2)
constexpr int kMaxIterations = 100;
constexpr double kConvergenceTol = 1e-13;  // relative change of H_k in the 1-norm
constexpr double kResidualTol = 1e-8;      // relative residual of the DARE

double sqrt_eps() { return std::sqrt(std::numeric_limits<double>::epsilon()); }

std::string dims(const Eigen::MatrixXd& M) { return std::to_string(M.rows()) + "x" + std::to_string(M.cols()); }

[[noreturn]] void fail(const std::string& what) { throw std::invalid_argument("solve_dare: " + what); }

bool is_symmetric(const Eigen::MatrixXd& M) {
  const double scale = std::max(1.0, M.cwiseAbs().maxCoeff());
  return (M - M.transpose()).cwiseAbs().maxCoeff() <= kSymmetryTol * scale;
}

// Eigenvalues of A on or outside the unit circle (with a sqrt(eps) margin).
Eigen::VectorXcd critical_eigenvalues(const Eigen::MatrixXd& A) {
  Eigen::EigenSolver<Eigen::MatrixXd> es(A, /*computeEigenvectors=*/false);
  if (es.info() != Eigen::Success) {
    throw NumericalError("solve_dare: eigenvalue computation of A failed");
  }
  const Eigen::VectorXcd& ev = es.eigenvalues();
  Eigen::VectorXcd out(ev.size());
  Eigen::Index k = 0;
  for (Eigen::Index i = 0; i < ev.size(); ++i) {
    if (std::abs(ev[i]) >= 1.0 - sqrt_eps()) out[k++] = ev[i];
  }
  out.conservativeResize(k);
  return out;
}

// rank [lambda I - A, B] == n, judged by the n-th singular value. The complex
// matrix M = Mr + i Mi is replaced by its real form [Mr -Mi; Mi Mr], whose
// singular values are those of M, each twice: so the n-th of M is the 2n-th
// of the real form (a real SVD: the complex one is slow to compile).
bool pbh_full_rank(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, std::complex<double> lambda) {
  const Eigen::Index n = A.rows(), m = B.cols();
  Eigen::MatrixXd Mr(n, n + m), Mi = Eigen::MatrixXd::Zero(n, n + m);
  Mr.leftCols(n) = lambda.real() * Eigen::MatrixXd::Identity(n, n) - A;
  Mr.rightCols(m) = B;
  Mi.leftCols(n).diagonal().setConstant(lambda.imag());
  Eigen::MatrixXd M(2 * n, 2 * (n + m));
  M << Mr, -Mi, Mi, Mr;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(M);
  const Eigen::VectorXd& sv = svd.singularValues();
  return sv[2 * n - 1] > sqrt_eps() * std::max(1.0, sv[0]);
}

bool stabilizable_unchecked(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B) {
  const Eigen::VectorXcd lambdas = critical_eigenvalues(A);
  for (Eigen::Index i = 0; i < lambdas.size(); ++i) {
    if (!pbh_full_rank(A, B, lambdas[i])) return false;
  }
  return true;
}

void check_pair(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const char* fn) {
  if (A.rows() == 0 || A.rows() != A.cols() || B.rows() != A.rows() || B.cols() == 0) {
    throw std::invalid_argument(std::string(fn) + ": size mismatch (A " + dims(A) + ", second matrix " + dims(B) + ")");
  }
  if (!A.allFinite() || !B.allFinite()) {
    throw std::invalid_argument(std::string(fn) + ": non-finite entry");
  }
}

}  // namespace

bool is_stabilizable_discrete(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B) {
  check_pair(A, B, "is_stabilizable_discrete");
  return stabilizable_unchecked(A, B);
}

bool is_detectable_discrete(const Eigen::MatrixXd& A, const Eigen::MatrixXd& C) {
  if (C.cols() != A.cols()) {
    throw std::invalid_argument("is_detectable_discrete: size mismatch (A " + dims(A) + ", C " + dims(C) + ")");
  }
  // Duality: (A, C) detectable <=> (A^T, C^T) stabilisable (same eigenvalues).
  const Eigen::MatrixXd At = A.transpose();
  const Eigen::MatrixXd Ct = C.transpose();
  check_pair(At, Ct, "is_detectable_discrete");
  return stabilizable_unchecked(At, Ct);
}

Eigen::MatrixXd dare_residual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                              const Eigen::MatrixXd& R, const Eigen::MatrixXd& P) {
  const Eigen::Index n = A.rows(), m = B.cols();
  if (A.cols() != n || B.rows() != n || Q.rows() != n || Q.cols() != n || R.rows() != m || R.cols() != m ||
      P.rows() != n || P.cols() != n) {
    throw std::invalid_argument("dare_residual: size mismatch");
  }
  const Eigen::MatrixXd BtPA = B.transpose() * P * A;
  const Eigen::MatrixXd S = R + B.transpose() * P * B;
  return A.transpose() * P * A - P - BtPA.transpose() * S.partialPivLu().solve(BtPA) + Q;
}

Eigen::MatrixXd solve_dare(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                           const Eigen::MatrixXd& R) {
  const Eigen::Index n = A.rows();
  const Eigen::Index m = B.cols();

  // --- Preconditions -------------------------------------------------------
  if (n == 0 || A.cols() != n) fail("A must be square and non-empty, got " + dims(A));
  if (m == 0 || B.rows() != n) fail("B must be " + std::to_string(n) + "xm with m >= 1, got " + dims(B));
  if (Q.rows() != n || Q.cols() != n)
    fail("Q must be " + std::to_string(n) + "x" + std::to_string(n) + ", got " + dims(Q));
  if (R.rows() != m || R.cols() != m)
    fail("R must be " + std::to_string(m) + "x" + std::to_string(m) + ", got " + dims(R));
  if (!A.allFinite()) fail("A has a non-finite entry");
  if (!B.allFinite()) fail("B has a non-finite entry");
  if (!Q.allFinite()) fail("Q has a non-finite entry");
  if (!R.allFinite()) fail("R has a non-finite entry");
  if (!is_symmetric(Q)) fail("Q is not symmetric");
  if (!is_symmetric(R)) fail("R is not symmetric");

  const Eigen::LLT<Eigen::MatrixXd> R_llt(R);
  if (R_llt.info() != Eigen::Success) fail("R is not positive definite (Cholesky factorisation failed)");

  {
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(Q, Eigen::EigenvaluesOnly);
    if (es.info() != Eigen::Success) throw NumericalError("solve_dare: eigenvalue computation of Q failed");
    const double q_norm = es.eigenvalues().cwiseAbs().maxCoeff();
    if (es.eigenvalues().minCoeff() < -kSemidefiniteTol * std::max(1.0, q_norm)) {
      std::ostringstream os;
      os << "Q is not positive semidefinite (smallest eigenvalue " << es.eigenvalues().minCoeff() << ")";
      fail(os.str());
    }
  }
  if (!stabilizable_unchecked(A, B)) {
    fail("(A, B) is not stabilisable (PBH rank test fails for an eigenvalue |lambda| >= 1)");
  }
  if (!stabilizable_unchecked(A.transpose(), Q)) {  // Q symmetric: [lambda I - A; Q]^T = [.. A^T, Q]
    fail("(A, Q) is not detectable (PBH rank test fails for an eigenvalue |lambda| >= 1)");
  }

  // --- Structure-preserving doubling --------------------------------------
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
  Eigen::MatrixXd Ak = A;
  Eigen::MatrixXd Gk = B * R_llt.solve(B.transpose());
  Gk = 0.5 * (Gk + Gk.transpose()).eval();
  Eigen::MatrixXd Hk = Q;
  Hk = 0.5 * (Hk + Hk.transpose()).eval();

  bool converged = false;
  for (int k = 0; k < kMaxIterations && !converged; ++k) {
    const Eigen::PartialPivLU<Eigen::MatrixXd> W(I + Gk * Hk);
    const Eigen::MatrixXd WiA = W.solve(Ak);  // W^{-1} A_k
    const Eigen::MatrixXd WiG = W.solve(Gk);  // W^{-1} G_k
    Eigen::MatrixXd H_next = Hk + Ak.transpose() * Hk * WiA;
    Eigen::MatrixXd G_next = Gk + Ak * WiG * Ak.transpose();
    Ak = (Ak * WiA).eval();
    H_next = 0.5 * (H_next + H_next.transpose()).eval();
    G_next = 0.5 * (G_next + G_next.transpose()).eval();
    if (!H_next.allFinite() || !G_next.allFinite() || !Ak.allFinite()) {
      throw NumericalError("solve_dare: doubling iteration produced non-finite values");
    }
    const double change = (H_next - Hk).cwiseAbs().colwise().sum().maxCoeff();
    const double size = H_next.cwiseAbs().colwise().sum().maxCoeff();
    converged = change <= kConvergenceTol * std::max(size, std::numeric_limits<double>::min());
    Hk = std::move(H_next);
    Gk = std::move(G_next);
  }
  if (!converged) {
    throw NumericalError("solve_dare: doubling iteration did not converge in " + std::to_string(kMaxIterations) +
                         " steps");
  }

  Eigen::MatrixXd P = 0.5 * (Hk + Hk.transpose());

  // --- Post-conditions ----------------------------------------------------
  const Eigen::MatrixXd BtPA = B.transpose() * P * A;
  const Eigen::MatrixXd S = R + B.transpose() * P * B;
  const Eigen::MatrixXd K = S.llt().solve(BtPA);
  const Eigen::MatrixXd AtPA = A.transpose() * P * A;
  const Eigen::MatrixXd correction = BtPA.transpose() * K;
  const Eigen::MatrixXd residual = AtPA - P - correction + Q;
  const double scale = Q.norm() + P.norm() + AtPA.norm() + correction.norm();
  if (!residual.allFinite() || residual.norm() > kResidualTol * std::max(scale, 1e-300)) {
    std::ostringstream os;
    os << "solve_dare: relative residual " << residual.norm() / scale << " exceeds " << kResidualTol;
    throw NumericalError(os.str());
  }
  Eigen::EigenSolver<Eigen::MatrixXd> cl(A - B * K, false);
  if (cl.info() != Eigen::Success || cl.eigenvalues().cwiseAbs().maxCoeff() >= 1.0) {
    throw NumericalError("solve_dare: the computed solution is not stabilising (rho(A - B K) >= 1)");
  }
  return P;
}

}  // namespace hamr::control
