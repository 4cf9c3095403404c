/// Betaflight export (hamr::autopilot::betaflight_cli): the CLI commands read
/// back (src/main/cli/cli.c cliMotorMix), the mix Betaflight applies
/// (src/main/flight/mixer.c: mix = roll R_i + pitch P_i + yaw_cmd Y_i with
/// yaw_cmd = -yaw PID sum for yaw_motors_reversed = OFF, plus throttle T_i)
/// producing each axis alone on the literal effectiveness, literal factors,
/// Betaflight's own mixerQuadX and mixerHex6X tables (src/main/flight/
/// mixer_init.c) reproduced, and the motor limit refused.

#include <gtest/gtest.h>

#include <string>

#include "autopilot_reference.hpp"
#include "codegen_test_util.hpp"
#include "expect_input_error.hpp"
#include "hamr/autopilot/betaflight_cli.hpp"
#include "hamr/compiler/compiled_airframe.hpp"
#include "test_airframes.hpp"

namespace hamr {
namespace {

using test::LiteralAirframe;
using test::Mix;

/// Written with 6 decimals.
constexpr double kBetaflightSixDecimals = 5e-7;

/// The effectiveness per unit command in the axes of Betaflight's mix, from
/// the literal B_str: [T, tau_x, tau_y, -tau_z]. mixerQuadX gives the rear
/// right motor roll -1 (right side: tau_x = y < 0) and pitch +1 (rear:
/// tau_y = -x > 0); the yaw column multiplies -PID (mixer.c), and mixerY4
/// gives its CW motor (tau_z > 0) yaw -1.
Eigen::Matrix<double, 4, Eigen::Dynamic> betaflight_axes(const LiteralAirframe& a) {
  return Eigen::Vector4d(1, 1, 1, -1).asDiagonal() * a.B * a.u_max;
}

Mix betaflight_mix_of(const CompiledAirframe& c) { return test::read_betaflight(autopilot::betaflight_cli(c)); }

TEST(BetaflightCli, MixCommandsEachAxisAloneOnThreeAirframes) {
  for (const LiteralAirframe& lit : test::literal_airframes()) {
    SCOPED_TRACE(lit.name);
    const Mix M = betaflight_mix_of(compile_airframe_file(test::airframe_path(lit.name)));
    ASSERT_EQ(M.rows(), lit.B.cols());
    EXPECT_GT(M.col(0).minCoeff(), 0.0);  // mixer_init.c ends a custom mix at throttle 0
    EXPECT_NEAR(M.col(0).maxCoeff(), 1.0, kBetaflightSixDecimals);
    EXPECT_NEAR(M.middleCols<2>(1).cwiseAbs().maxCoeff(), 1.0, kBetaflightSixDecimals);
    EXPECT_NEAR(M.col(3).cwiseAbs().maxCoeff(), 1.0, kBetaflightSixDecimals);
    const Eigen::Matrix4d W = betaflight_axes(lit) * M;
    const Eigen::Matrix4d off = W - Eigen::Matrix4d(W.diagonal().asDiagonal());
    EXPECT_LT(off.cwiseAbs().maxCoeff(), 1e-5 * W.diagonal().maxCoeff()) << "E M =\n" << W;
    EXPECT_GT(W.diagonal().minCoeff(), 0.0) << "E M =\n" << W;
  }
}

TEST(BetaflightCli, LiteralFactors) {
  const double h = 0.707107;
  // Reference octorotor: roll y / 0.4, pitch -x / 0.4, yaw -1 for the P (cw) rotors; rotor 1
  // (front, cw) is mixerOctoFlatP's FRONT {1, 0, -1, -1}.
  Mix octo(8, 4);
  octo << 1, 0, -1, -1,  //
      1, -h, -h, -1,     //
      1, -1, 0, 1,       //
      1, -h, h, 1,       //
      1, 0, 1, -1,       //
      1, h, h, -1,       //
      1, 1, 0, 1,        //
      1, h, -h, 1;
  const Mix M = betaflight_mix_of(compile_airframe_file(test::airframe_path("octo_ppnnppnn")));
  EXPECT_LT((M - octo).cwiseAbs().maxCoeff(), kBetaflightSixDecimals) << M;
  Mix quad(4, 4);
  quad << 1, -1, -1, -1,  //
      1, -1, 1, 1,        //
      1, 1, 1, -1,        //
      1, 1, -1, 1;
  const Mix Q = betaflight_mix_of(compile_airframe_file(test::airframe_path("quad_x")));
  EXPECT_LT((Q - quad).cwiseAbs().maxCoeff(), kBetaflightSixDecimals) << Q;
  // Tilted hexarotor: yaw follows the tilt's torque, not the spin (rotor 1 'cw' gets +1).
  const double s = 0.866025;
  Mix hexa(6, 4);
  hexa << 1, 0, -1, 1,  //
      1, -s, -0.5, -1,  //
      1, -s, 0.5, 1,    //
      1, 0, 1, -1,      //
      1, s, 0.5, 1,     //
      1, s, -0.5, -1;
  const Mix H = betaflight_mix_of(compile_airframe_file(test::airframe_path("hexa_tilted")));
  EXPECT_LT((H - hexa).cwiseAbs().maxCoeff(), kBetaflightSixDecimals) << H;
}

/// An airframe with Betaflight's motor layout: positions from the roll and
/// pitch factors of a table (roll = y / l, pitch = -x / l), spins from yaw
/// (-1 = CW, mixerY4), so that the export must give the table back.
Airframe from_betaflight_table(const Mix& table) {
  std::vector<Eigen::Vector3d> positions;
  std::vector<Spin> spins;
  for (Eigen::Index i = 0; i < table.rows(); ++i) {
    positions.emplace_back(-0.25 * table(i, 2), 0.25 * table(i, 1), 0.0);
    spins.push_back(table(i, 3) < 0 ? Spin::CW : Spin::CCW);
  }
  return test::vertical_rotor_airframe("betaflight_table", positions, spins);
}

TEST(BetaflightCli, ReproducesBetaflightTables) {
  Mix quad_x(4, 4);        // mixerQuadX: REAR_R, FRONT_R, REAR_L, FRONT_L
  quad_x << 1, -1, 1, -1,  //
      1, -1, -1, 1,        //
      1, 1, 1, 1,          //
      1, 1, -1, -1;
  const Mix Q = betaflight_mix_of(compile_airframe(from_betaflight_table(quad_x)));
  EXPECT_LT((Q - quad_x).cwiseAbs().maxCoeff(), kBetaflightSixDecimals) << Q;
  Mix hex6x(6, 4);                // mixerHex6X: REAR_R, FRONT_R, REAR_L, FRONT_L, RIGHT, LEFT
  hex6x << 1, -0.5, 0.866025, 1,  //
      1, -0.5, -0.866025, 1,      //
      1, 0.5, 0.866025, -1,       //
      1, 0.5, -0.866025, -1,      //
      1, -1, 0, -1,               //
      1, 1, 0, 1;
  // The table's 0.866025 is sqrt(3)/2 rounded: place the rotors exactly on the hexagon.
  Airframe hexa = from_betaflight_table(hex6x);
  for (Rotor& r : hexa.rotors) r.position *= 1.0 / r.position.head<2>().norm() * 0.25;
  hexa.finalize();
  const Mix H = betaflight_mix_of(compile_airframe(hexa));
  EXPECT_LT((H - hex6x).cwiseAbs().maxCoeff(), 1e-6) << H;
}

TEST(BetaflightCli, RefusesMoreThanEightMotors) {
  const CompiledAirframe c = compile_airframe_file(test::airframe_path("dodeca_y12"));
  const InputError e = test::expect_input_error([&] { autopilot::betaflight_cli(c); });
  EXPECT_EQ(e.file(), test::airframe_path("dodeca_y12"));
  EXPECT_EQ(e.element(), "--format betaflight");
  EXPECT_EQ(e.problem(), "12 rotors: Betaflight takes at most 8 (MAX_SUPPORTED_MOTORS)");
}

}  // namespace
}  // namespace hamr
