/// ArduPilot export (hamr::autopilot::ardupilot_script): the Lua script read
/// back through the MotorsMatrix bindings it calls, ArduPilot's own
/// normalise_rpy_factors (libraries/AP_Motors/AP_MotorsMatrix.cpp) leaving
/// the factors unchanged, the mix ArduPilot applies (output_armed_stabilizing:
/// u_i = throttle T_i + roll R_i + pitch P_i + yaw Y_i) producing each axis
/// alone on the literal effectiveness in ArduPilot's axes, literal factors,
/// and ArduPilot's own quad X (setup_quad_matrix, add_motor) reproduced.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "autopilot_reference.hpp"
#include "codegen_test_util.hpp"
#include "expect_input_error.hpp"
#include "hamr/autopilot/ardupilot_script.hpp"
#include "hamr/compiler/compiled_airframe.hpp"
#include "test_airframes.hpp"

namespace hamr {
namespace {

using test::LiteralAirframe;
using test::Mix;

/// Factors are written as float32: 1e-7 absolute on values of at most 1.
constexpr double kArduPilotFloat32Tolerance = 1e-7;

/// The effectiveness per unit command in ArduPilot's axes, from the literal
/// B_str: [T, roll, pitch, yaw] = [T, tau_x, -tau_y, -tau_z] (add_motor:
/// roll = cos(angle + 90) is the left lever arm, pitch = cos(angle) the
/// forward one, yaw +1 for counter-clockwise motors, whose tau_z is < 0).
Eigen::Matrix<double, 4, Eigen::Dynamic> ardupilot_axes(const LiteralAirframe& a) {
  return Eigen::Vector4d(1, 1, -1, -1).asDiagonal() * a.B * a.u_max;
}

Mix ardupilot_mix_of(const CompiledAirframe& c, int& init_count, std::vector<int>& order) {
  return test::read_ardupilot(autopilot::ardupilot_script(c), init_count, order);
}

TEST(ArduPilotScript, MixCommandsEachAxisAloneOnThreeAirframes) {
  for (const LiteralAirframe& lit : test::literal_airframes()) {
    SCOPED_TRACE(lit.name);
    int init_count = 0;
    std::vector<int> order;
    const Mix M = ardupilot_mix_of(compile_airframe_file(test::airframe_path(lit.name)), init_count, order);
    const int n = static_cast<int>(lit.B.cols());
    ASSERT_EQ(M.rows(), n);
    EXPECT_EQ(init_count, n);
    for (int i = 0; i < n; ++i) EXPECT_EQ(order[static_cast<std::size_t>(i)], i + 1);
    // ArduPilot's init() normalises again: nothing may change.
    EXPECT_LT((test::ardupilot_normalise_rpy_factors(M) - M).cwiseAbs().maxCoeff(), kArduPilotFloat32Tolerance);
    EXPECT_LE(M.col(0).maxCoeff(), 1.0);
    for (int k = 1; k < 4; ++k) EXPECT_NEAR(M.col(k).cwiseAbs().maxCoeff(), 0.5, kArduPilotFloat32Tolerance);
    // The wrench of a unit command on each axis: that axis only, positive.
    const Eigen::Matrix4d W = ardupilot_axes(lit) * M;
    const Eigen::Matrix4d off = W - Eigen::Matrix4d(W.diagonal().asDiagonal());
    EXPECT_LT(off.cwiseAbs().maxCoeff(), 1e-6 * W.diagonal().maxCoeff()) << "E M =\n" << W;
    EXPECT_GT(W.diagonal().minCoeff(), 0.0) << "E M =\n" << W;
  }
}

TEST(ArduPilotScript, LiteralFactors) {
  const double h = 0.35355339059327379;  // 0.5 cos 45 deg
  int init_count = 0;
  std::vector<int> order;
  // Reference octorotor: roll = 0.5 y / 0.4, pitch = 0.5 x / 0.4, yaw -0.5 for the P (cw) rotors.
  Mix octo(8, 4);
  octo << 1, 0, 0.5, -0.5,  //
      1, -h, h, -0.5,       //
      1, -0.5, 0, 0.5,      //
      1, -h, -h, 0.5,       //
      1, 0, -0.5, -0.5,     //
      1, h, -h, -0.5,       //
      1, 0.5, 0, 0.5,       //
      1, h, h, 0.5;
  const Mix M = ardupilot_mix_of(compile_airframe_file(test::airframe_path("octo_ppnnppnn")), init_count, order);
  EXPECT_LT((M - octo).cwiseAbs().maxCoeff(), kArduPilotFloat32Tolerance) << M;
  // Quad X: rotor 1 front-right cw ... rotor 4 front-left ccw.
  Mix quad(4, 4);
  quad << 1, -0.5, 0.5, -0.5,  //
      1, -0.5, -0.5, 0.5,      //
      1, 0.5, -0.5, -0.5,      //
      1, 0.5, 0.5, 0.5;
  const Mix Q = ardupilot_mix_of(compile_airframe_file(test::airframe_path("quad_x")), init_count, order);
  EXPECT_LT((Q - quad).cwiseAbs().maxCoeff(), kArduPilotFloat32Tolerance) << Q;
  // Tilted hexarotor: the tilt's yaw torque (L sin 15 = 0.078 N m per newton) outweighs the drag
  // torque (0.015): rotor 1, a 'cw' rotor, gets yaw +0.5, the sign of a ccw rotor in ArduPilot.
  Mix hexa(6, 4);
  hexa << 1, 0, 0.5, 0.5,   //
      1, -0.5, 0.25, -0.5,  //
      1, -0.5, -0.25, 0.5,  //
      1, 0, -0.5, -0.5,     //
      1, 0.5, -0.25, 0.5,   //
      1, 0.5, 0.25, -0.5;
  const Mix H = ardupilot_mix_of(compile_airframe_file(test::airframe_path("hexa_tilted")), init_count, order);
  EXPECT_LT((H - hexa).cwiseAbs().maxCoeff(), kArduPilotFloat32Tolerance) << H;
}

TEST(ArduPilotScript, ReproducesArduPilotQuadX) {
  // AP_MotorsMatrix::setup_quad_matrix, MOTOR_FRAME_TYPE_X: {45, CCW, 1}, {-135, CCW, 3},
  // {-45, CW, 4}, {135, CW, 2}; add_motor(angle) = add_motor_raw(cos(angle + 90), cos(angle),
  // yaw), angles clockwise from the nose; YAW_FACTOR_CW = -1, CCW = +1 (the Lua examples).
  const double angle[4] = {45, -135, -45, 135};
  const double yaw[4] = {1, 1, -1, -1};
  std::vector<Eigen::Vector3d> positions;
  std::vector<Spin> spins;
  Mix ardupilot(4, 4);
  for (int i = 0; i < 4; ++i) {
    // Clockwise from the nose seen from above = -angle in hamr's frame (z up).
    const double rad = angle[i] * std::numbers::pi / 180.0;
    const auto [c, s] = test::planar_direction(-angle[i]);
    positions.emplace_back(0.25 * c, 0.25 * s, 0.0);
    spins.push_back(yaw[i] > 0 ? Spin::CCW : Spin::CW);
    ardupilot.row(i) << 1.0, std::cos(rad + std::numbers::pi / 2), std::cos(rad), yaw[i];
  }
  int init_count = 0;
  std::vector<int> order;
  const Mix M = ardupilot_mix_of(compile_airframe(test::vertical_rotor_airframe("ardupilot_quad_x", positions, spins)),
                                 init_count, order);
  EXPECT_LT((M - test::ardupilot_normalise_rpy_factors(ardupilot)).cwiseAbs().maxCoeff(), kArduPilotFloat32Tolerance)
      << M;
}

TEST(ArduPilotScript, ThrottleFactorWhenRotorsDiffer) {
  // Rotors 1 and 3 (front, rear) give 10 N, rotors 2 and 4 (right, left) 5 N. Throttle alone
  // must leave every torque zero, i.e. equal thrusts: the strong rotors get half the command.
  Airframe a = test::planar_multirotor("mixed", "PNPN", 1.0, 9.81, 0.25, 0.016, 10.0);
  a.rotors[1].u_max = a.rotors[3].u_max = 5.0;
  a.finalize();
  int init_count = 0;
  std::vector<int> order;
  const Mix M = ardupilot_mix_of(compile_airframe(a), init_count, order);
  EXPECT_NEAR(M(0, 0), 0.5, kArduPilotFloat32Tolerance);
  EXPECT_NEAR(M(1, 0), 1.0, kArduPilotFloat32Tolerance);
  EXPECT_NEAR(M(2, 0), 0.5, kArduPilotFloat32Tolerance);
  EXPECT_NEAR(M(3, 0), 1.0, kArduPilotFloat32Tolerance);
  EXPECT_NE(autopilot::ardupilot_script(compile_airframe(a)).find("MotorsMatrix:set_throttle_factor(0, 0.5)"),
            std::string::npos);
}

TEST(ArduPilotScript, RefusesAnAirframeWithoutFourIndependentAxes) {
  // Every rotor on the x axis: no roll torque, rank 3.
  const CompiledAirframe c = compile_airframe(test::vertical_rotor_airframe(
      "inline", {{0.4, 0, 0}, {0.2, 0, 0}, {-0.2, 0, 0}, {-0.4, 0, 0}}, {Spin::CW, Spin::CCW, Spin::CW, Spin::CCW}));
  const InputError e = test::expect_input_error([&] { autopilot::ardupilot_script(c); });
  EXPECT_EQ(e.element(), "--format ardupilot");
  EXPECT_NE(e.problem().find("rank < 4"), std::string::npos) << e.problem();
}

TEST(ArduPilotScript, RefusesANegativeThrottleFactor) {
  // A fifth rotor at the centre blowing downwards: to climb, the mix must slow it down.
  Airframe a = test::quadrotor_x();
  Rotor down = test::vertical_rotor(5, 0.0, 0.0, 0.0, Spin::CW, 1e-5, 0.016, 2.0);
  down.axis = -Eigen::Vector3d::UnitZ();
  a.rotors.push_back(down);
  a.finalize();
  const CompiledAirframe c = compile_airframe(a);
  const InputError e = test::expect_input_error([&] { autopilot::ardupilot_script(c); });
  EXPECT_NE(e.problem().find("rotor 5: the decoupled mix gives it a throttle factor <= 0"), std::string::npos)
      << e.problem();
}

}  // namespace
}  // namespace hamr
