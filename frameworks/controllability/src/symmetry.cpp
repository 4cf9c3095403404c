// The symmetry group of an airframe's controllability (see symmetry.hpp).
#include "hamr/controllability/symmetry.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>
#include <string>

namespace hamr::controllability {
namespace {

/// The orthonormal frame (e1, e2, e3) of u and v: e1 along u, e2 in the plane of u, v, e3 = e1 x e2.
Eigen::Matrix3d frame(const Eigen::Vector3d& u, const Eigen::Vector3d& v, double sign) {
  const Eigen::Vector3d e1 = u.normalized();
  const Eigen::Vector3d e2 = (v - v.dot(e1) * e1).normalized();
  Eigen::Matrix3d F;
  F.col(0) = e1;
  F.col(1) = e2;
  F.col(2) = sign * e1.cross(e2);
  return F;
}

std::vector<int> compose(const std::vector<int>& p, const std::vector<int>& q) {  // p after q
  std::vector<int> r(p.size());
  for (std::size_t k = 0; k < p.size(); ++k) r[k] = p[static_cast<std::size_t>(q[k])];
  return r;
}

}  // namespace

RotorSymmetry::RotorSymmetry(int n) : n_(n) {
  if (n < 0 || n > kMaxRotors) {
    throw std::invalid_argument("RotorSymmetry: rotor count " + std::to_string(n) + " outside [0, 31]");
  }
  std::vector<int> identity(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) identity[static_cast<std::size_t>(k)] = k;
  add_tables(identity);
}

void RotorSymmetry::add_tables(const std::vector<int>& perm) {
  perms_.push_back(perm);
  const std::size_t base = byte_images_.size();
  byte_images_.resize(base + 4 * 256, 0);
  for (int byte = 0; byte < 4; ++byte) {
    for (int v = 0; v < 256; ++v) {
      RotorSet img = 0;
      for (int bit = 0; bit < 8; ++bit) {
        const int k = 8 * byte + bit;
        if (((v >> bit) & 1) != 0 && k < n_) img |= RotorSet{1} << perm[static_cast<std::size_t>(k)];
      }
      byte_images_[base + static_cast<std::size_t>(byte * 256 + v)] = img;
    }
  }
}

RotorSet RotorSymmetry::image(std::size_t g, RotorSet s) const {
  const RotorSet* t = byte_images_.data() + g * 1024;
  return t[s & 255u] | t[256 + ((s >> 8) & 255u)] | t[512 + ((s >> 16) & 255u)] | t[768 + (s >> 24)];
}

RotorSet RotorSymmetry::canonical(RotorSet s) const {
  RotorSet best = s;
  for (std::size_t g = 1; g < perms_.size(); ++g) best = std::min(best, image(g, s));
  return best;
}

std::vector<RotorSet> RotorSymmetry::orbit(RotorSet s) const {
  std::vector<RotorSet> out;
  out.reserve(perms_.size());
  for (std::size_t g = 0; g < perms_.size(); ++g) out.push_back(image(g, s));
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

RotorSymmetry RotorSymmetry::of(const Airframe& airframe, const VerdictBand& band) {
  const int n = airframe.rotor_count();
  RotorSymmetry sym(n);
  const double delta = band.volume / kVolumePerPrecision;
  if (!(delta > 0.0) || n < 2 || airframe.B_str.cols() != n) return sym;

  const auto N = static_cast<std::size_t>(n);
  std::vector<Eigen::Vector3d> tau(N);
  std::vector<double> thrust(N), u(N), tol(N);
  for (std::size_t k = 0; k < N; ++k) {
    const auto c = static_cast<Eigen::Index>(k);
    tau[k] = airframe.B_str.block<3, 1>(1, c);
    thrust[k] = airframe.B_str(0, c);
    u[k] = airframe.rotors[k].u_max;
    tol[k] = 6.0 * delta * airframe.B_str.col(c).norm();
  }
  const auto same_rotor_data = [&](std::size_t k, std::size_t m) {
    return std::abs(thrust[k] - thrust[m]) <= tol[k] + tol[m] && std::abs(u[k] - u[m]) <= 3.0 * delta * (u[k] + u[m]);
  };
  // Reference rotors: a with the longest torque column, b spanning the widest plane with it.
  std::size_t a = 0, b = 0;
  for (std::size_t k = 1; k < N; ++k) {
    if (tau[k].norm() > tau[a].norm()) a = k;
  }
  double widest = 0.0;
  for (std::size_t k = 0; k < N; ++k) {
    const double w = tau[a].cross(tau[k]).norm();
    if (w > widest) widest = w, b = k;
  }
  if (!(widest > 1e-3 * tau[a].norm() * tau[b].norm()) || tau[a].norm() <= tol[a]) return sym;
  const Eigen::Matrix3d F = frame(tau[a], tau[b], 1.0);

  std::set<std::vector<int>> found;
  found.insert(sym.perms_.front());
  std::vector<int> perm(N);
  std::vector<char> used(N);
  for (std::size_t a2 = 0; a2 < N; ++a2) {
    if (!same_rotor_data(a, a2) || std::abs(tau[a].norm() - tau[a2].norm()) > tol[a] + tol[a2]) continue;
    for (std::size_t b2 = 0; b2 < N; ++b2) {
      if (b2 == a2 || !same_rotor_data(b, b2) || std::abs(tau[b].norm() - tau[b2].norm()) > tol[b] + tol[b2] ||
          std::abs(tau[a].dot(tau[b]) - tau[a2].dot(tau[b2])) >
              tol[a] * tau[b].norm() + tol[b] * tau[a].norm() + tol[a2] * tau[b2].norm() + tol[b2] * tau[a2].norm()) {
        continue;
      }
      for (double sign : {1.0, -1.0}) {
        const Eigen::Matrix3d Q = frame(tau[a2], tau[b2], sign) * F.transpose();
        std::fill(used.begin(), used.end(), 0);
        bool ok = true;
        for (std::size_t k = 0; k < N && ok; ++k) {
          const Eigen::Vector3d image = Q * tau[k];
          ok = false;
          for (std::size_t m = 0; m < N; ++m) {
            if (used[m] == 0 && same_rotor_data(k, m) && (image - tau[m]).norm() <= tol[k] + tol[m]) {
              perm[k] = static_cast<int>(m);
              used[m] = 1;
              ok = true;
              break;
            }
          }
        }
        if (ok) found.insert(perm);
      }
    }
  }
  // Close under composition (a group), within the cap.
  std::vector<std::vector<int>> group(found.begin(), found.end());
  for (std::size_t i = 0; i < group.size(); ++i) {
    for (std::size_t j = 0; j < group.size() && group.size() <= kMaxSymmetryGroup; ++j) {
      std::vector<int> c = compose(group[i], group[j]);
      if (found.insert(c).second) group.push_back(std::move(c));
    }
    if (group.size() > kMaxSymmetryGroup) return sym;
  }
  for (const std::vector<int>& p : group) {
    if (p != sym.perms_.front()) sym.add_tables(p);
  }
  return sym;
}

}  // namespace hamr::controllability
