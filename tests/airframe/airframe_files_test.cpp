/// Every airframe description in airframes/ loads and matches what its header
/// comment documents: rotor count, spins, geometry, composite mass and inertia,
/// rotor constants; B_str row 0 is the thrust axis z component (eq. (29) row 1
/// for vertical rotors).

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <ostream>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "airframe_test_paths.hpp"
#include "hamr/airframe/urdf_loader.hpp"

namespace hamr {
namespace {

using test::kAirframes;
using test::kPi;

/// What the header of each file states.
struct Documented {
  /// gtest prints the parameter by name (ctest lists the test names).
  friend void PrintTo(const Documented& d, std::ostream* os) { *os << d.name; }
  std::string name;
  std::string spins;       ///< P = cw, N = ccw, rotor 1 first
  double arm;              ///< hub distance from the z axis [m]
  double first_angle_deg;  ///< angle of rotor 1; rotors clockwise seen from above
  int arms;                ///< number of arms (n for flat, n/2 for coaxial)
  double z;                ///< |z| of the hubs (coaxial: + for the first half, - for the second)
  double mass;             ///< composite [kg]
  Eigen::Vector3d J;       ///< composite diagonal inertia; NaN when not documented
  double k_b, kappa, w;    ///< motorConstant, momentConstant, maxRotVelocity
  double J_p;
  double min_thrust_to_weight;
  /// Positions written as exactly symmetric decimals (CoM exactly 0, eq. (29) columns exactly
  /// [1, y, -x, s kappa]); false for the files written as Python repr of cos/sin products, whose
  /// CoM and columns are symmetric only to rounding (docs/verdict_rule.md).
  bool symmetric_decimals = true;
};

const double kNaN = std::nan("");

std::vector<Documented> documented() {
  return {
      {"octo_ppnnppnn", "PPNNPPNN", 0.4, 0, 8, 0, 8, {0.15, 0.15, 0.4}, 54.2e-6, 0.015, 670, 104e-6, 2.4},
      {"octo_x", "PNPNPNPN", 0.4, 0, 8, 0, 8, {0.15, 0.15, 0.4}, 54.2e-6, 0.015, 670, 104e-6, 2.4},
      {"quad_x", "PNPN", 0.225, -45, 4, 0, 1.5, {0.029, 0.029, 0.055}, 1.15e-5, 0.016, 800, 3e-5, 2.0},
      {"quad_plus", "PNPN", 0.225, 0, 4, 0, 1.5, {0.029, 0.029, 0.055}, 1.15e-5, 0.016, 800, 3e-5, 2.0},
      {"hexa_pnpnpn", "PNPNPN", 0.3, 0, 6, 0, 2.4, {0.06, 0.06, 0.11}, 1.4e-5, 0.016, 750, 4e-5, 2.0},
      {"hexa_ppnnpn", "PPNNPN", 0.3, 0, 6, 0, 2.4, {0.06, 0.06, 0.11}, 1.4e-5, 0.016, 750, 4e-5, 2.0},
      {"hexa_tilted", "PNPNPN", 0.3, 0, 6, 0, 2.4, {kNaN, kNaN, kNaN}, 1.4e-5, 0.016, 750, 4e-5, 1.9},
      {"du2015_hexarotor", "PNPNPN", 0.275, 0, 6, 0, 1.535, {0.0411, 0.0478, 0.0599}, 6.125e-6, 0.1, 1000, 2e-5, 2.4},
      {"octoquad_x8", "PNPNNPNP", 0.3, -45, 4, 0.05, 3.0, {0.07, 0.07, 0.12}, 1.2e-5, 0.016, 800, 3.5e-5, 2.0},
      {"dodeca_y12", "PNPNPNNPNPNP", 0.45, 0, 6, 0.06, 6.0, {0.25, 0.25, 0.45}, 1.6e-5, 0.016, 800, 6e-5, 2.0},
      {"hexa_pnpnpn_repr", "PNPNPN", 0.3, 0, 6, 0, 2.4, {0.06, 0.06, 0.11}, 1.4e-5, 0.016, 750, 4e-5, 2.0, false},
      {"coax_x8_repr", "PNPNNPNP", 0.3, -45, 4, 0.05, 3.0, {0.07, 0.07, 0.12}, 1.2e-5, 0.016, 800, 3.5e-5, 2.0, false},
  };
}

TEST(AirframeFiles, EveryFileIsDocumentedHere) {
  std::set<std::string> on_disk, listed;
  for (const auto& e : std::filesystem::directory_iterator(kAirframes)) {
    if (e.path().extension() == ".urdf") on_disk.insert(e.path().stem().string());
  }
  for (const auto& d : documented()) listed.insert(d.name);
  EXPECT_EQ(on_disk, listed);
}

class AirframeFile : public testing::TestWithParam<Documented> {};

TEST_P(AirframeFile, LoadsAsDocumented) {
  const Documented& d = GetParam();
  const Airframe af = load_airframe(kAirframes + d.name + ".urdf");
  const int n = static_cast<int>(d.spins.size());
  EXPECT_EQ(af.name, d.name);
  ASSERT_EQ(af.rotor_count(), n);
  ASSERT_EQ(af.B_str.cols(), n);
  EXPECT_NEAR(af.mass, d.mass, 1e-12);
  if (!std::isnan(d.J.x())) {
    const Eigen::Matrix3d J = d.J.asDiagonal();
    EXPECT_LE((af.inertia - J).cwiseAbs().maxCoeff(), 1e-12) << af.inertia;
  }
  // Symmetric layouts written with symmetric decimals: CoM exactly at the origin.
  if (d.symmetric_decimals) {
    EXPECT_EQ(af.com, Eigen::Vector3d::Zero()) << af.com.transpose();
  } else {
    EXPECT_LE(af.com.norm(), 1e-16) << af.com.transpose();
  }

  double lift = 0.0;
  for (int i = 0; i < n; ++i) {
    const Rotor& r = af.rotors[static_cast<std::size_t>(i)];
    SCOPED_TRACE("rotor " + std::to_string(i + 1));
    EXPECT_EQ(r.number, i + 1);
    EXPECT_EQ(r.joint, "rotor_" + std::to_string(i + 1) + "_joint");
    EXPECT_EQ(r.spin, d.spins[static_cast<std::size_t>(i)] == 'P' ? Spin::CW : Spin::CCW);
    // B_str row 0 (thrust, eq. (29) first row) is the axis z component.
    EXPECT_EQ(af.B_str(0, i), r.axis.z());
    if (d.name != "hexa_tilted") {
      EXPECT_EQ(r.axis, Eigen::Vector3d::UnitZ());
    }
    // Rotor i on arm (i mod arms) at first_angle - k * 360/arms, clockwise seen from above.
    const int arm = i % d.arms;
    const double ang = (d.first_angle_deg - 360.0 / d.arms * arm) * kPi / 180.0;
    const double z = (i < d.arms || d.z == 0.0) ? d.z : -d.z;
    EXPECT_LE((r.position - Eigen::Vector3d(d.arm * std::cos(ang), d.arm * std::sin(ang), z)).norm(), 1e-15)
        << r.position.transpose();
    EXPECT_EQ(r.k_b, d.k_b);
    EXPECT_EQ(r.yaw_ratio, d.kappa);
    EXPECT_EQ(r.max_rot_velocity, d.w);
    EXPECT_NEAR(r.J_p, d.J_p, 1e-20);
    EXPECT_EQ(r.u_max, d.k_b * (d.w * d.w));
    // Vertical rotors: the column is [1, y, -x, s kappa] exactly, eq. (29).
    if (r.axis == Eigen::Vector3d::UnitZ()) {
      EXPECT_EQ(af.B_str(3, i), (r.spin == Spin::CW ? 1.0 : -1.0) * d.kappa);
      const double tol = d.symmetric_decimals ? 0.0 : 1e-16;  // torques about the CoM
      EXPECT_NEAR(af.B_str(1, i), r.position.y(), tol);
      EXPECT_NEAR(af.B_str(2, i), -r.position.x(), tol);
    }
    lift += r.u_max * r.axis.z();
  }
  EXPECT_GE(lift / (af.mass * af.gravity), d.min_thrust_to_weight);
}

INSTANTIATE_TEST_SUITE_P(Airframes, AirframeFile, testing::ValuesIn(documented()),
                         [](const testing::TestParamInfo<Documented>& p) { return p.param.name; });

// Du et al. 2015 check case: u_max = K = 6.125 N exactly in double, k_mu = 0.1 m.
TEST(AirframeFiles, Du2015ThrustLimitIsExact) {
  const Airframe af = load_airframe(kAirframes + "du2015_hexarotor.urdf");
  for (const Rotor& r : af.rotors) {
    EXPECT_EQ(r.u_max, 6.125);
    EXPECT_EQ(r.yaw_ratio, 0.1);
  }
  EXPECT_DOUBLE_EQ(af.mass, 1.535);
}

// The quadrotors are realistic ~1.5 kg, thrust-to-weight about 2; the X8 is >= 2.
TEST(AirframeFiles, QuadThrustToWeightAboutTwo) {
  for (const char* f : {"quad_x", "quad_plus"}) {
    const Airframe af = load_airframe(kAirframes + f + ".urdf");
    const double tw = af.u_max().sum() / (af.mass * af.gravity);
    EXPECT_GT(tw, 1.9) << f;
    EXPECT_LT(tw, 2.2) << f;
  }
}

// Coaxial layouts: rotor k + arms sits exactly under rotor k with the opposite spin.
TEST(AirframeFiles, CoaxialPairsAreStackedWithOppositeSpins) {
  for (const auto& [f, arms] : {std::pair{"octoquad_x8", 4}, std::pair{"dodeca_y12", 6}}) {
    const Airframe af = load_airframe(kAirframes + f + ".urdf");
    for (int k = 0; k < arms; ++k) {
      const Rotor& up = af.rotors[static_cast<std::size_t>(k)];
      const Rotor& lo = af.rotors[static_cast<std::size_t>(k + arms)];
      EXPECT_EQ(up.position.head<2>(), lo.position.head<2>()) << f << " arm " << k + 1;
      EXPECT_EQ(up.position.z(), -lo.position.z());
      EXPECT_GT(up.position.z(), 0.0);
      EXPECT_NE(up.spin, lo.spin);
    }
  }
}

}  // namespace
}  // namespace hamr
