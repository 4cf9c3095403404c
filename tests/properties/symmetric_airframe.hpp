#pragma once
/// @file symmetric_airframe.hpp
/// Symmetric airframes for the verdict property tests, written as URDF text
/// the way files are written in practice and loaded through the real loader
/// (hamr::load_airframe_from_string).
///
/// A layout has `arms` arms at angles offset - a 360/arms deg (a = 0..arms-1,
/// clockwise seen from above) of length `arm`, `levels` rotors per arm (2:
/// coaxial, upper z = +height and lower z = -height), rotor index a levels +
/// l. Arm a may be tilted about its own axis by +tilt (even a) or -tilt (odd
/// a): joint rpy = (+-tilt, 0, arm angle), thrust axis Rz(angle) (0, -sin t,
/// cos t) as in airframes/hexa_tilted.urdf. All rotors share k_b, the yaw
/// ratio and maxRotVelocity (u_max = k_b w^2).
///
/// Writings of the same airframe:
///  - Repr: every number the shortest decimal that reads back to the double
///    computed (Python repr, what xacro prints for ${arm*cos(radians(a))});
///  - SixDigits: every number with 6 significant digits (printf %.6g);
///  - Rotated: Repr of the same airframe turned by a yaw angle psi (arm
///    angles + psi): the same attainable sets, turned about the thrust axis;
///  - Perturbed: Repr with every number of the file (zeros too) moved by a
///    random whole number of ulps in [-8, 8].
///
/// Symmetries. A rotor permutation sigma is a symmetry of an airframe when an
/// orthogonal 3x3 Q maps every torque column onto that of the image rotor
/// (Q tau_k = tau_sigma(k)), the thrust row and u_max are equal on k and
/// sigma(k): then diag(1, Q) is an isometry of the virtual-control space fixing
/// G = [m g, 0, 0, 0] that maps the attainable set of S onto that of
/// sigma(S), so every verdict of S equals that of sigma(S). Candidates are the
/// dihedral group of the arms combined with swapping the levels; each is kept
/// only when the loaded data confirm it (orthogonal Procrustes, residual below
/// 1e-9 of the column scale).

#include <Eigen/SVD>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "hamr/airframe/urdf_loader.hpp"
#include "hamr/core/rotor_set.hpp"

namespace hamr::test {

struct SymmetricLayout {
  std::string name = "symmetric";
  int arms = 4;
  int levels = 1;            ///< 1: planar, 2: coaxial
  std::string spins;         ///< 'P' (cw) / 'N' (ccw) per rotor index a * levels + l
  double offset_deg = 0.0;   ///< angle of arm 0
  double tilt_deg = 0.0;     ///< alternate tilt of the arms about their axes
  double arm = 0.3;          ///< [m]
  double height = 0.05;      ///< coaxial z offset [m]
  double yaw_ratio = 0.016;  ///< momentConstant [m]
  double body_mass = 2.0;    ///< base link [kg]
  double rotor_mass = 0.01;  ///< each rotor link [kg]
  double k_b = 1e-5;         ///< motorConstant [N s^2]
  double omega_max = 1000;   ///< maxRotVelocity [rad/s]

  int rotor_count() const { return arms * levels; }
  double total_mass() const { return body_mass + rotor_count() * rotor_mass; }
};

enum class Writing { Repr, SixDigits, Rotated, Perturbed };

inline const char* to_string(Writing w) {
  switch (w) {
    case Writing::Repr: return "repr";
    case Writing::SixDigits: return "6 significant digits";
    case Writing::Rotated: return "rotated";
    case Writing::Perturbed: return "8-ulp perturbed";
  }
  return "?";
}

/// Formats the numbers of one writing (and perturbs them for Writing::Perturbed).
class NumberWriter {
 public:
  NumberWriter(Writing w, std::uint64_t seed) : writing_(w), rng_(seed) {}

  std::string operator()(double v) {
    if (writing_ == Writing::Perturbed) {
      const int steps = std::uniform_int_distribution<int>(-8, 8)(rng_);
      for (int k = 0; k < std::abs(steps); ++k) v = std::nextafter(v, steps > 0 ? HUGE_VAL : -HUGE_VAL);
    }
    char buf[64];
    if (writing_ == Writing::SixDigits) {
      std::snprintf(buf, sizeof buf, "%.6g", v);
      return buf;
    }
    const auto res = std::to_chars(buf, buf + sizeof buf, v);  // shortest round trip
    return std::string(buf, res.ptr);
  }

 private:
  Writing writing_;
  std::mt19937_64 rng_;
};

/// The URDF text of the layout in the given writing (psi_deg: the yaw turn of Writing::Rotated).
inline std::string symmetric_urdf(const SymmetricLayout& L, Writing w, double psi_deg, std::uint64_t seed) {
  NumberWriter num(w, seed);
  const double turn = w == Writing::Rotated ? psi_deg : 0.0;
  const double tilt = L.tilt_deg * std::numbers::pi / 180.0;
  const double rj = L.rotor_mass * 1e-3;  // rotor link inertia (thin disc), irrelevant to verdicts
  const auto triple = [&](double a, double b, double c) { return num(a) + " " + num(b) + " " + num(c); };
  std::string s = "<?xml version=\"1.0\"?>\n<robot name=\"" + L.name + "\">\n";
  s += "  <link name=\"base_link\">\n    <inertial>\n      <origin xyz=\"" + triple(0, 0, 0) + "\" rpy=\"" +
       triple(0, 0, 0) + "\"/>\n      <mass value=\"" + num(L.body_mass) + "\"/>\n      <inertia ixx=\"" + num(0.05) +
       "\" ixy=\"" + num(0) + "\" ixz=\"" + num(0) + "\" iyy=\"" + num(0.05) + "\" iyz=\"" + num(0) + "\" izz=\"" +
       num(0.09) + "\"/>\n    </inertial>\n  </link>\n";
  for (int a = 0; a < L.arms; ++a) {
    const double deg = L.offset_deg + turn - 360.0 / L.arms * a;
    const double rad = deg * std::numbers::pi / 180.0;
    const double roll = L.tilt_deg == 0.0 ? 0.0 : (a % 2 == 0 ? tilt : -tilt);
    for (int l = 0; l < L.levels; ++l) {
      const int k = a * L.levels + l;
      const std::string n = std::to_string(k + 1);
      const double z = L.levels == 1 ? 0.0 : (l == 0 ? L.height : -L.height);
      const bool cw = L.spins.at(static_cast<std::size_t>(k)) == 'P';
      s += "  <joint name=\"rotor_" + n + "_joint\" type=\"continuous\">\n    <origin xyz=\"" +
           triple(L.arm * std::cos(rad), L.arm * std::sin(rad), z) + "\" rpy=\"" +
           triple(roll, 0, roll == 0.0 ? 0.0 : rad) + "\"/>\n    <axis xyz=\"" + triple(0, 0, 1) +
           "\"/>\n    <parent link=\"base_link\"/>\n    <child link=\"rotor_" + n + "\"/>\n  </joint>\n";
      s += "  <link name=\"rotor_" + n + "\">\n    <inertial>\n      <origin xyz=\"" + triple(0, 0, 0) + "\" rpy=\"" +
           triple(0, 0, 0) + "\"/>\n      <mass value=\"" + num(L.rotor_mass) + "\"/>\n      <inertia ixx=\"" +
           num(rj) + "\" ixy=\"" + num(0) + "\" ixz=\"" + num(0) + "\" iyy=\"" + num(rj) + "\" iyz=\"" + num(0) +
           "\" izz=\"" + num(2 * rj) + "\"/>\n    </inertial>\n  </link>\n";
      s += "  <gazebo>\n    <plugin name=\"rotor_" + n +
           "_motor_model\" filename=\"librotors_gazebo_motor_model.so\">\n      <jointName>rotor_" + n +
           "_joint</jointName>\n      <turningDirection>" + (cw ? "cw" : "ccw") +
           "</turningDirection>\n      <motorConstant>" + num(L.k_b) + "</motorConstant>\n      <momentConstant>" +
           num(L.yaw_ratio) + "</momentConstant>\n      <maxRotVelocity>" + num(L.omega_max) +
           "</maxRotVelocity>\n      <motorNumber>" + std::to_string(k) +
           "</motorNumber>\n    </plugin>\n  </gazebo>\n";
    }
  }
  return s + "</robot>\n";
}

/// Loads one writing through the real loader.
inline Airframe load_symmetric(const SymmetricLayout& L, Writing w, double psi_deg, std::uint64_t seed) {
  return load_airframe_from_string(symmetric_urdf(L, w, psi_deg, seed), L.name + " (" + to_string(w) + ")");
}

/// Rotor permutations of the layout's dihedral group (rotations and
/// reflections of the arms, each with and without swapping the levels), as
/// image tables perm[k] = sigma(k).
inline std::vector<std::vector<int>> candidate_permutations(const SymmetricLayout& L) {
  std::vector<std::vector<int>> out;
  const int n = L.rotor_count();
  for (int reflect = 0; reflect < 2; ++reflect) {
    for (int shift = 0; shift < L.arms; ++shift) {
      for (int swap = 0; swap < L.levels; ++swap) {
        std::vector<int> p(static_cast<std::size_t>(n));
        for (int a = 0; a < L.arms; ++a) {
          const int b = reflect ? ((shift - a) % L.arms + L.arms) % L.arms : (a + shift) % L.arms;
          for (int l = 0; l < L.levels; ++l) {
            p[static_cast<std::size_t>(a * L.levels + l)] = b * L.levels + (swap ? L.levels - 1 - l : l);
          }
        }
        out.push_back(p);
      }
    }
  }
  return out;
}

/// True when perm is a symmetry of the airframe's data (file comment).
inline bool is_symmetry(const Airframe& af, const std::vector<int>& perm) {
  const int n = af.rotor_count();
  Eigen::Matrix<double, 3, Eigen::Dynamic> T(3, n), Tp(3, n);
  double scale = 0.0;
  for (int k = 0; k < n; ++k) {
    const int m = perm[static_cast<std::size_t>(k)];
    if (std::abs(af.B_str(0, k) - af.B_str(0, m)) > 1e-9) return false;
    if (std::abs(af.rotors[static_cast<std::size_t>(k)].u_max - af.rotors[static_cast<std::size_t>(m)].u_max) >
        1e-9 * af.rotors[static_cast<std::size_t>(k)].u_max) {
      return false;
    }
    T.col(k) = af.B_str.block<3, 1>(1, k);
    Tp.col(k) = af.B_str.block<3, 1>(1, m);
    scale = std::max(scale, T.col(k).norm());
  }
  const Eigen::Matrix3d M = Tp * T.transpose();
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Matrix3d Q = svd.matrixU() * svd.matrixV().transpose();
  return (Q * T - Tp).cwiseAbs().maxCoeff() <= 1e-9 * scale;
}

/// The image of a rotor set under perm.
inline RotorSet permuted(RotorSet s, const std::vector<int>& perm) {
  RotorSet out = 0;
  for (int k = 0; k < static_cast<int>(perm.size()); ++k) {
    if (contains(s, k)) out |= RotorSet{1} << perm[static_cast<std::size_t>(k)];
  }
  return out;
}

}  // namespace hamr::test
