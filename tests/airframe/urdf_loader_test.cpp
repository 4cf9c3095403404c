/// Loader semantics on hand-checkable inputs: the reference airframe against
/// eq. (29) and Table 1, frame composition (tilted rotors, intermediate
/// joints), composite mass properties, numbering, RotorS files.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <string>

#include "airframe_test_paths.hpp"
#include "chain_urdf.hpp"
#include "hamr/airframe/urdf_loader.hpp"
#include "table1.hpp"
#include "test_urdf.hpp"

namespace hamr {
namespace {

using test::kAirframes;
using test::kData;
using test::kPi;

using test::quad_urdf;
using test::with;

double deg(double d) { return d * kPi / 180.0; }

// ----------------------------------------------------------------- reference

// Salazar et al. 2020, eq. (29): B_str of the PPNNPPNN octorotor, printed as
// two 4x4 halves (columns 1-4, then 5-8), l = 0.4 m, k_d/k_b = 0.015 m.
TEST(ReferenceOctorotor, BstrEqualsEq29) {
  const Airframe af = load_airframe(kAirframes + "octo_ppnnppnn.urdf");
  const double l = hamr::test::table1::kArm, s45 = std::sqrt(2.0) / 2.0, c45 = std::sqrt(2.0) / 2.0,
               k = hamr::test::table1::kYawRatio;
  Eigen::Matrix<double, 4, 8> eq29;
  eq29 << 1, 1, 1, 1, 1, 1, 1, 1,                         //
      0, -l * s45, -l, -l * s45, 0, l * s45, l, l * s45,  //
      -l, -l * c45, 0, l * c45, l, l * c45, 0, -l * c45,  //
      +k, +k, -k, -k, +k, +k, -k, -k;
  ASSERT_EQ(af.B_str.rows(), 4);
  ASSERT_EQ(af.B_str.cols(), 8);
  EXPECT_LE((af.B_str - eq29).cwiseAbs().maxCoeff(), 1e-12) << af.B_str;
  EXPECT_EQ(af.name, "octo_ppnnppnn");
}

// Symmetric entries of eq. (29) must be exactly equal / negated in double:
// the controllability verdicts are decided exactly on these values.
TEST(ReferenceOctorotor, SymmetricColumnsAreExact) {
  const Airframe af = load_airframe(kAirframes + "octo_ppnnppnn.urdf");
  const auto& B = af.B_str;
  for (int i = 0; i < 4; ++i) {  // rotor i+5 is opposite rotor i+1
    EXPECT_EQ(B(1, i + 4), -B(1, i));
    EXPECT_EQ(B(2, i + 4), -B(2, i));
    EXPECT_EQ(B(3, i + 4), B(3, i));
  }
  EXPECT_EQ(B(1, 1), B(1, 3));   // -l s45 twice
  EXPECT_EQ(B(2, 1), -B(2, 3));  // -l c45, +l c45
  EXPECT_EQ(B(1, 1), B(2, 1));   // l s45 == l c45
  for (int i = 0; i < 8; ++i) EXPECT_EQ(B(0, i), 1.0);
  EXPECT_EQ(B(1, 0), 0.0);
  EXPECT_EQ(B(2, 2), 0.0);
}

// Table 1: m = 8 kg, Jxx = Jyy = 0.15, Jzz = 0.4 kg m^2, J_p = 104e-6 kg m^2,
// k_b = 54.2e-6 N s^2, k_d/k_b = 0.015 m; u_max = k_b 670^2 (tests/support/table1.hpp).
TEST(ReferenceOctorotor, Table1MassPropertiesAndRotorConstants) {
  namespace t1 = hamr::test::table1;
  const Airframe af = load_airframe(kAirframes + "octo_ppnnppnn.urdf");
  EXPECT_NEAR(af.mass, t1::kMass, 1e-12);
  Eigen::Matrix3d J = Eigen::Vector3d(t1::kJxx, t1::kJxx, t1::kJzz).asDiagonal();
  EXPECT_LE((af.inertia - J).cwiseAbs().maxCoeff(), 1e-12) << af.inertia;
  EXPECT_EQ(af.com, Eigen::Vector3d::Zero()) << af.com.transpose();
  EXPECT_DOUBLE_EQ(af.gravity, 9.81);
  for (const Rotor& r : af.rotors) {
    EXPECT_DOUBLE_EQ(r.J_p, t1::kJp);
    EXPECT_DOUBLE_EQ(r.k_b, t1::kKb);
    EXPECT_DOUBLE_EQ(r.yaw_ratio, 0.015);
    EXPECT_DOUBLE_EQ(r.u_max, t1::kKb * (t1::kOmegaMax * t1::kOmegaMax));
    EXPECT_NEAR(r.u_max, 24.33, 0.005);
    EXPECT_EQ(r.axis, Eigen::Vector3d::UnitZ());
  }
  // P rotors 1, 2, 5, 6 = RotorS cw; N rotors 3, 4, 7, 8 = ccw.
  const Spin expected[8] = {Spin::CW, Spin::CW, Spin::CCW, Spin::CCW, Spin::CW, Spin::CW, Spin::CCW, Spin::CCW};
  for (int i = 0; i < 8; ++i) {
    EXPECT_EQ(af.rotors[static_cast<std::size_t>(i)].number, i + 1);
    EXPECT_EQ(af.rotors[static_cast<std::size_t>(i)].spin, expected[i]) << "rotor " << i + 1;
  }
  // Rotor 3 on -y (docs/conventions.md "Numbering": numbered clockwise seen from above).
  EXPECT_EQ(af.rotors[2].position, Eigen::Vector3d(0.0, -0.4, 0.0));
}

// ----------------------------------------------------------------- tilted

// hexa_tilted: rotor joint rpy = (+-15 deg, 0, arm angle), R = Rz(arm) Rx(tilt).
// Hand computation: a = Rz(theta) (0, -sin(alpha), cos(alpha)), torque column
// r x a + s kappa a (docs/conventions.md "The effectiveness matrix B_str"), r = p - c with c = 0 (symmetric hexarotor).
TEST(TiltedRotors, AxisAndTorqueColumnMatchHandComputation) {
  const Airframe af = load_airframe(kAirframes + "hexa_tilted.urdf");
  ASSERT_EQ(af.rotor_count(), 6);
  EXPECT_EQ(af.com, Eigen::Vector3d::Zero());
  for (int i = 0; i < 6; ++i) {
    const Rotor& r = af.rotors[static_cast<std::size_t>(i)];
    const double theta = deg(-60.0 * i), alpha = deg(i % 2 == 0 ? 15.0 : -15.0);
    const Eigen::Vector3d a(std::sin(theta) * std::sin(alpha), -std::cos(theta) * std::sin(alpha), std::cos(alpha));
    const Eigen::Vector3d p(0.3 * std::cos(theta), 0.3 * std::sin(theta), 0.0);
    const double s = (i % 2 == 0) ? 1.0 : -1.0;  // P N P N P N
    EXPECT_LE((r.axis - a).norm(), 1e-12) << "rotor " << i + 1 << ": " << r.axis.transpose();
    EXPECT_LE((r.position - p).norm(), 1e-12);
    const Eigen::Vector3d tau = p.cross(a) + s * 0.016 * a;
    EXPECT_LE((af.wrench.col(i).head<3>() - a).norm(), 1e-12);
    EXPECT_LE((af.wrench.col(i).tail<3>() - tau).norm(), 1e-12) << "rotor " << i + 1;
    EXPECT_NEAR(af.B_str(0, i), std::cos(deg(15.0)), 1e-12);
  }
  // Rotor 2 spelled out: theta = -60, alpha = -15 deg:
  // a = (sin60 sin15, cos60 sin15, cos15), p = (0.15, -0.3 sin60, 0), s = -1.
  const double s60 = std::sqrt(3.0) / 2.0, s15 = std::sin(deg(15.0)), c15 = std::cos(deg(15.0));
  const Eigen::Vector3d a2(s60 * s15, 0.5 * s15, c15), p2(0.15, -0.3 * s60, 0.0);
  const Eigen::Vector3d t2(p2.y() * a2.z(), -p2.x() * a2.z(), p2.x() * a2.y() - p2.y() * a2.x());
  EXPECT_LE((af.rotors[1].axis - a2).norm(), 1e-12);
  EXPECT_LE((af.B_str.col(1).tail<3>() - (t2 - 0.016 * a2)).norm(), 1e-12);
}

// ----------------------------------------------------------------- chains

/// Quad whose rotors hang on arm links: base --fixed(xyz = 0.05 (c, s, 0),
/// rpy = (0, 0, theta))--> arm_k --continuous(xyz = (0.2, 0, 0.03),
/// rpy = (0, beta, 0))--> rotor_k. Arms are massless.
std::string chain_quad(double beta) {
  std::string s =
      "<robot name=\"chain\">\n"
      "  <link name=\"base_link\"><inertial><mass value=\"1\"/>"
      "<inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" izz=\"0.02\"/></inertial></link>\n";
  for (int k = 0; k < 4; ++k) {
    const double th = deg(-90.0 * k);
    const std::string n = std::to_string(k);
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  "  <joint name=\"arm_%d_joint\" type=\"fixed\"><origin xyz=\"%.17g %.17g 0\" rpy=\"0 0 %.17g\"/>"
                  "<parent link=\"base_link\"/><child link=\"arm_%d\"/></joint>\n"
                  "  <link name=\"arm_%d\"/>\n"
                  "  <joint name=\"rotor_%d_joint\" type=\"continuous\"><origin xyz=\"0.2 0 0.03\" rpy=\"0 %.17g 0\"/>"
                  "<axis xyz=\"0 0 1\"/><parent link=\"arm_%d\"/><child link=\"rotor_%d\"/></joint>\n",
                  k, 0.05 * std::cos(th), 0.05 * std::sin(th), th, k, k, k, beta, k, k);
    s += buf;
    s += "  <link name=\"rotor_" + n +
         "\"><inertial><mass value=\"0\"/>"
         "<inertia ixx=\"0\" ixy=\"0\" ixz=\"0\" iyy=\"0\" iyz=\"0\" izz=\"0\"/></inertial></link>\n"
         "  <gazebo><plugin name=\"m" +
         n +
         "\" filename=\"librotors_gazebo_motor_model.so\">"
         "<jointName>rotor_" +
         n + "_joint</jointName><turningDirection>" + (k % 2 ? "ccw" : "cw") +
         "</turningDirection><motorConstant>1e-5</motorConstant><momentConstant>0.02</momentConstant>"
         "<maxRotVelocity>1000</maxRotVelocity></plugin></gazebo>\n";
  }
  return s + "</robot>\n";
}

// Position = o_arm + R_arm o_rotor = 0.25 (c, s, 0) + (0, 0, 0.03);
// axis = Rz(theta) Ry(beta) e_z = (c sin(beta), s sin(beta), cos(beta)).
TEST(KinematicChain, RotorThroughIntermediateFixedJointComposes) {
  const double beta = deg(10.0);
  const Airframe af = load_airframe_from_string(chain_quad(beta), "chain.urdf");
  ASSERT_EQ(af.rotor_count(), 4);
  for (int k = 0; k < 4; ++k) {
    const double th = deg(-90.0 * k), c = std::cos(th), s = std::sin(th);
    const Rotor& r = af.rotors[static_cast<std::size_t>(k)];
    EXPECT_EQ(r.number, k + 1);  // no motorNumber: file order
    EXPECT_EQ(r.link, "rotor_" + std::to_string(k));
    EXPECT_LE((r.position - Eigen::Vector3d(0.25 * c, 0.25 * s, 0.03)).norm(), 1e-15) << r.position.transpose();
    EXPECT_LE((r.axis - Eigen::Vector3d(c * std::sin(beta), s * std::sin(beta), std::cos(beta))).norm(), 1e-15)
        << r.axis.transpose();
    EXPECT_DOUBLE_EQ(r.J_p, 0.0);
  }
}

// An untilted chain keeps symmetric decimal positions exactly symmetric.
TEST(KinematicChain, UntiltedChainIsExact) {
  const Airframe af = load_airframe_from_string(chain_quad(0.0), "chain.urdf");
  EXPECT_EQ(af.rotors[0].axis, Eigen::Vector3d::UnitZ());
  EXPECT_EQ(af.rotors[0].position.x(), -af.rotors[2].position.x());
  EXPECT_EQ(af.rotors[1].position.y(), -af.rotors[3].position.y());
  EXPECT_EQ(af.rotors[0].position.z(), 0.03);
}

// ----------------------------------------------------------------- mass model

// Two rigid bodies: base (m = 1, I = diag(1, 2, 3) at 0) and a fixed child at
// x = 1 yawed by 90 deg (m = 1, I = diag(4, 5, 6) in its own axes, i.e.
// diag(5, 4, 6) in base axes). Composite: M = 2, c = (0.5, 0, 0), parallel
// axis m d^2 = 0.25 per body on yy and zz: I = diag(6, 6.5, 9.5).
// A deep chain (tests/support/chain_urdf.hpp): the rotors hang from the end
// of 9 990 fixed joints at the origin (with the rotors' 4 joints just under
// limits::kMaxLinks), so the airframe is the flat quadrotor's exactly. The loader composes each link frame once (linear
// in the depth; bench_airframe BM_LoadChain measures it up to 100 000 links).
TEST(KinematicChain, DeepChainLoadsAsTheFlatAirframe) {
  const Airframe flat = load_airframe_from_string(test::chain_urdf(0), "flat.urdf");
  const Airframe deep = load_airframe_from_string(test::chain_urdf(9'990), "deep.urdf");
  EXPECT_EQ(deep.B_str, flat.B_str);
  EXPECT_EQ(deep.mass, flat.mass);
  EXPECT_EQ(deep.com, flat.com);
  EXPECT_EQ(deep.inertia, flat.inertia);
  EXPECT_NEAR(flat.mass, 1.04, 1e-15);
  // With 1 mg on each of 1000 chain links (at the root's origin) the mass
  // grows by exactly the sum and the centre of mass stays exactly at 0.
  const Airframe heavy = load_airframe_from_string(test::chain_urdf(1000, 1e-6), "heavy.urdf");
  EXPECT_DOUBLE_EQ(heavy.mass, 1.04 + 1000 * 1e-6);
  EXPECT_EQ(heavy.com, Eigen::Vector3d::Zero());
}

TEST(MassModel, CompositeByParallelAxisTheorem) {
  std::string xml = quad_urdf();
  xml = with(xml, "<mass value=\"1.0\"/>", "<mass value=\"1\"/>");
  xml = with(xml, "ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" izz=\"0.02\"",
             "ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"2\" iyz=\"0\" izz=\"3\"");
  xml = test::with_all(xml, "<mass value=\"0.01\"/>", "<mass value=\"0\"/>");
  xml = test::with_all(xml, "ixx=\"1e-5\" ixy=\"0\" ixz=\"0\" iyy=\"1e-5\" iyz=\"0\" izz=\"2e-5\"",
                       "ixx=\"0\" ixy=\"0\" ixz=\"0\" iyy=\"0\" iyz=\"0\" izz=\"0\"");
  xml = with(xml, "</robot>",
             "  <joint name=\"payload_joint\" type=\"fixed\"><origin xyz=\"1 0 0\" rpy=\"0 0 1.5707963267948966\"/>"
             "<parent link=\"base_link\"/><child link=\"payload\"/></joint>\n"
             "  <link name=\"payload\"><inertial><mass value=\"1\"/>"
             "<inertia ixx=\"4\" ixy=\"0\" ixz=\"0\" iyy=\"5\" iyz=\"0\" izz=\"6\"/></inertial></link>\n</robot>");
  const Airframe af = load_airframe_from_string(xml, "two_bodies.urdf");
  EXPECT_DOUBLE_EQ(af.mass, 2.0);
  EXPECT_LE((af.com - Eigen::Vector3d(0.5, 0, 0)).norm(), 1e-15);
  const Eigen::Matrix3d expected = Eigen::Vector3d(6.0, 6.5, 9.5).asDiagonal();
  EXPECT_LE((af.inertia - expected).cwiseAbs().maxCoeff(), 1e-12) << af.inertia;
  // Torques are about the composite CoM: rotor 1 at x = 0.2 is 0.3 m behind it.
  EXPECT_NEAR(af.B_str(2, 0), 0.3, 1e-15);
}

// The inertial's own origin (xyz and rpy) is composed: a link whose CoM is
// offset by (0, 0, 0.5) and whose principal axes are rolled by 90 deg.
TEST(MassModel, InertialOriginIsComposed) {
  std::string xml = quad_urdf();
  xml = with(xml, "<origin xyz=\"0 0 0\" rpy=\"0 0 0\"/>\n      <mass value=\"1.0\"/>",
             "<origin xyz=\"0 0 0.5\" rpy=\"1.5707963267948966 0 0\"/>\n      <mass value=\"1.0\"/>");
  xml = with(xml, "ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" izz=\"0.02\"",
             "ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.02\" iyz=\"0\" izz=\"0.03\"");
  const Airframe af = load_airframe_from_string(xml, "offset.urdf");
  const double M = 1.04, cz = 0.5 / M;
  EXPECT_NEAR(af.mass, M, 1e-15);
  EXPECT_NEAR(af.com.z(), cz, 1e-15);
  EXPECT_EQ(af.com.x(), 0.0);
  EXPECT_EQ(af.com.y(), 0.0);
  // Base body: Rx(90) diag(0.01, 0.02, 0.03) Rx^T = diag(0.01, 0.03, 0.02), at z = 0.5.
  // Rotors: 4 x 0.01 kg at (+-0.2, 0, 0), (0, +-0.2, 0), discs diag(1e-5, 1e-5, 2e-5).
  const double db = 0.5 - cz, dr = -cz;
  const double Ixx = 0.01 + 1.0 * db * db + 4 * 1e-5 + 0.01 * (2 * (dr * dr) + 2 * (0.04 + dr * dr));
  const double Iyy = 0.03 + 1.0 * db * db + 4 * 1e-5 + 0.01 * (2 * (0.04 + dr * dr) + 2 * (dr * dr));
  const double Izz = 0.02 + 4 * 2e-5 + 0.01 * 4 * 0.04;
  EXPECT_NEAR(af.inertia(0, 0), Ixx, 1e-15);
  EXPECT_NEAR(af.inertia(1, 1), Iyy, 1e-15);
  EXPECT_NEAR(af.inertia(2, 2), Izz, 1e-15);
  EXPECT_NEAR(af.inertia(0, 1), 0.0, 1e-16);  // rounding of the 90 deg rotation
  EXPECT_NEAR(af.inertia(1, 2), 0.0, 1e-16);
  // Pitch torque of rotor 1 at (0.2, 0, 0) about c = (0, 0, cz): r x e_z = (0, -0.2, 0).
  EXPECT_NEAR(af.B_str(2, 0), -0.2, 1e-15);
}

// J_p = a^T I a with the rotor inertial rolled by 90 deg: Rx(90) diag(a, b, c)
// Rx^T = diag(a, c, b), so the inertia about the spin axis z is b.
TEST(MassModel, JpIsInertiaAboutTheAxis) {
  std::string xml = quad_urdf();
  xml = with(xml,
             "<inertial>\n      <mass value=\"0.01\"/>\n      <inertia ixx=\"1e-5\" ixy=\"0\" ixz=\"0\" iyy=\"1e-5\"",
             "<inertial>\n      <origin xyz=\"0 0 0\" rpy=\"1.5707963267948966 0 0\"/>\n      <mass value=\"0.01\"/>\n"
             "      <inertia ixx=\"1e-5\" ixy=\"0\" ixz=\"0\" iyy=\"3e-5\"");
  xml = with(xml, "<axis xyz=\"0 0 1\"/>", "<axis xyz=\"0 0 2\"/>");  // normalised
  const Airframe af = load_airframe_from_string(xml, "jp.urdf");
  EXPECT_NEAR(af.rotors[0].J_p, 3e-5, 1e-18);
  EXPECT_EQ(af.rotors[0].axis, Eigen::Vector3d::UnitZ());
  EXPECT_DOUBLE_EQ(af.rotors[1].J_p, 2e-5);
}

// ----------------------------------------------------------------- numbering

// Rotor number = motorNumber + 1, rotors sorted by number whatever the file order.
TEST(Numbering, MotorNumberOrdersRotors) {
  std::string xml = quad_urdf();
  xml = with(xml, "<motorNumber>0</motorNumber>", "<motorNumber>2</motorNumber>");
  xml = with(xml, "<motorNumber>2</motorNumber>\n    </plugin>\n  </gazebo>\n  <joint name=\"rotor_3",
             "<motorNumber>0</motorNumber>\n    </plugin>\n  </gazebo>\n  <joint name=\"rotor_3");
  const Airframe af = load_airframe_from_string(xml, "renumbered.urdf");
  EXPECT_EQ(af.rotors[0].joint, "rotor_2_joint");
  EXPECT_EQ(af.rotors[2].joint, "rotor_0_joint");
  EXPECT_EQ(af.rotors[1].joint, "rotor_1_joint");
  for (int i = 0; i < 4; ++i) EXPECT_EQ(af.rotors[static_cast<std::size_t>(i)].number, i + 1);
  EXPECT_EQ(af.rotors[0].position, Eigen::Vector3d(-0.2, 0, 0));
}

TEST(Numbering, FileOrderWithoutMotorNumber) {
  std::string xml = quad_urdf();
  for (int k = 0; k < 4; ++k) {
    xml = with(xml, "<motorNumber>" + std::to_string(k) + "</motorNumber>", "");
  }
  const Airframe af = load_airframe_from_string(xml, "unnumbered.urdf");
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(af.rotors[static_cast<std::size_t>(i)].number, i + 1);
    EXPECT_EQ(af.rotors[static_cast<std::size_t>(i)].joint, "rotor_" + std::to_string(i) + "_joint");
  }
}

// ----------------------------------------------------------------- misc

TEST(Loader, RevoluteRotorJointAndGravityOption) {
  std::string xml = with(quad_urdf(), "type=\"continuous\"", "type=\"revolute\"");
  xml = with(xml, "<axis xyz=\"0 0 1\"/>",
             "<axis xyz=\"0 0 1\"/><limit effort=\"1\" lower=\"0\" upper=\"0\" velocity=\"1\"/>");
  LoadOptions opt;
  opt.gravity = 3.71;
  const Airframe af = load_airframe_from_string(xml, "mars.urdf", opt);
  EXPECT_EQ(af.gravity, 3.71);
  EXPECT_EQ(af.rotor_count(), 4);
  EXPECT_EQ(af.source_file, "mars.urdf");
  opt.gravity = std::nan("");
  EXPECT_THROW((void)load_airframe_from_string(xml, "x.urdf", opt), std::invalid_argument);
}

// Rotors are selected by the RotorS motor plugin, never by joint type: a
// continuous joint without a motor block is not a rotor.
TEST(Loader, ContinuousJointWithoutMotorBlockIsNotARotor) {
  const std::string xml = with(quad_urdf(), "</robot>",
                               "<joint name=\"gimbal\" type=\"continuous\"><axis xyz=\"0 0 1\"/>"
                               "<parent link=\"base_link\"/><child link=\"cam\"/></joint>"
                               "<link name=\"cam\"/></robot>");
  EXPECT_EQ(load_airframe_from_string(xml, "gimbal.urdf").rotor_count(), 4);
}

// ----------------------------------------------------------------- RotorS

// The motor time constants are optional: absent, RotorS's defaults 1/80 s
// (up) and 1/40 s (down) of gazebo_motor_model.h; present, the file's values
// (the test quadrotor gives timeConstantUp 0.0125 s and no timeConstantDown).
TEST(RotorS, MotorTimeConstantsDefaultAndOverride) {
  const Airframe plain = load_airframe_from_string(test::quad_urdf(), "quad.urdf");
  for (const Rotor& r : plain.rotors) {
    EXPECT_EQ(r.time_constant_up, 0.0125);
    EXPECT_EQ(r.time_constant_down, 1.0 / 40.0);
  }
  const Airframe none = load_airframe_from_string(
      test::with_all(test::quad_urdf(), "<timeConstantUp>0.0125</timeConstantUp>", ""), "quad.urdf");
  EXPECT_EQ(none.rotors[2].time_constant_up, 1.0 / 80.0);
  const std::string xml = with(test::quad_urdf(), "<timeConstantUp>0.0125</timeConstantUp>",
                               "<timeConstantUp>0.02</timeConstantUp><timeConstantDown>0.05</timeConstantDown>");
  const Airframe timed = load_airframe_from_string(xml, "quad.urdf");
  EXPECT_EQ(timed.rotors[0].time_constant_up, 0.02);
  EXPECT_EQ(timed.rotors[0].time_constant_down, 0.05);
  EXPECT_EQ(timed.rotors[1].time_constant_up, 0.0125);
  EXPECT_EQ(timed.rotors[1].time_constant_down, 1.0 / 40.0);
}

// A RotorS firefly after xacro expansion (tests/airframe/data) loads unchanged:
// namespaced names, empty base_link + fixed base_link_inertia, IMU on a
// revolute joint, other Gazebo plugins and the extra motor-model children.
TEST(RotorS, FireflyLoadsUnchanged) {
  const Airframe af = load_airframe(kData + "rotors_firefly.urdf");
  EXPECT_EQ(af.name, "firefly");
  ASSERT_EQ(af.rotor_count(), 6);
  const double c = 0.866025403784 * 0.215, s = 0.5 * 0.215, a = 0.215;
  const Eigen::Vector3d pos[6] = {{c, s, 0.037},   {0, a, 0.037},  {-c, s, 0.037},
                                  {-c, -s, 0.037}, {0, -a, 0.037}, {c, -s, 0.037}};
  const Spin spin[6] = {Spin::CCW, Spin::CW, Spin::CCW, Spin::CW, Spin::CCW, Spin::CW};
  for (int k = 0; k < 6; ++k) {
    const Rotor& r = af.rotors[static_cast<std::size_t>(k)];
    EXPECT_EQ(r.number, k + 1);
    EXPECT_EQ(r.joint, "firefly/rotor_" + std::to_string(k) + "_joint");
    EXPECT_EQ(r.link, "firefly/rotor_" + std::to_string(k));
    EXPECT_EQ(r.position, pos[k]);
    EXPECT_EQ(r.axis, Eigen::Vector3d::UnitZ());
    EXPECT_EQ(r.spin, spin[k]);
    EXPECT_EQ(r.k_b, 8.54858e-06);
    EXPECT_EQ(r.yaw_ratio, 0.016);
    EXPECT_EQ(r.max_rot_velocity, 838.0);
    EXPECT_DOUBLE_EQ(r.u_max, 8.54858e-06 * 838.0 * 838.0);
    EXPECT_DOUBLE_EQ(r.J_p, 0.005 / 12.0 * (0.1 * 0.1 + 0.015 * 0.015));  // box inertia, z
    EXPECT_EQ(r.time_constant_up, 0.0125);                                // <timeConstantUp> of the file
    EXPECT_EQ(r.time_constant_down, 0.025);                               // <timeConstantDown>
  }
  // Composite: body 1.5 + 6 rotors 0.005 (at z = 0.037) + IMU 0.015.
  EXPECT_NEAR(af.mass, 1.545, 1e-15);
  EXPECT_EQ(af.com.x(), 0.0);
  EXPECT_EQ(af.com.y(), 0.0);
  EXPECT_NEAR(af.com.z(), 6 * 0.005 * 0.037 / 1.545, 1e-16);
}

}  // namespace
}  // namespace hamr
