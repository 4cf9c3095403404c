/// PX4 export (hamr::autopilot::px4_parameters): the parameter file read as
/// QGroundControl reads it, PX4's effectiveness recomputed from it with the
/// formula of ActuatorEffectivenessRotors::computeEffectivenessMatrix
/// (PX4 src/modules/control_allocator/ActuatorEffectiveness/
/// ActuatorEffectivenessRotors.cpp) and compared with the literal B_str of
/// the reference octorotor (eq. (29)), the quad X and the tilted hexarotor
/// in FRD; PX4's own SITL Iris geometry reproduced; the limits refused.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "autopilot_reference.hpp"
#include "codegen_test_util.hpp"
#include "expect_input_error.hpp"
#include "hamr/autopilot/px4_parameters.hpp"
#include "hamr/compiler/compiled_airframe.hpp"
#include "test_airframes.hpp"

namespace hamr {
namespace {

using test::LiteralAirframe;

/// float32 storage: 6e-8 relative per value; the effectiveness adds a cross
/// product and a product, so 1e-6 of the largest entry bounds the difference.
constexpr double kPx4Float32Tolerance = 1e-6;

TEST(Px4Parameters, LiteralEffectivenessOfThreeAirframes) {
  for (const LiteralAirframe& lit : test::literal_airframes()) {
    SCOPED_TRACE(lit.name);
    const CompiledAirframe c = compile_airframe_file(test::airframe_path(lit.name));
    // The compiled B_str is the literal one (eq. (29) for the octorotor).
    ASSERT_EQ(c.airframe.B_str.cols(), lit.B.cols());
    EXPECT_LT((c.airframe.B_str - lit.B).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LT((c.airframe.wrench.topRows<2>() - lit.F_xy).cwiseAbs().maxCoeff(), 1e-9);

    const test::Px4File f = test::read_px4(autopilot::px4_parameters(c));
    EXPECT_EQ(f.value.at("CA_AIRFRAME"), 0.0);  // Multirotor (module.yaml)
    EXPECT_EQ(f.value.at("CA_ROTOR_COUNT"), static_cast<double>(lit.B.cols()));
    EXPECT_EQ(f.value.at("CA_FAILURE_MODE"), 1.0);
    for (const char* p : {"CA_AIRFRAME", "CA_ROTOR_COUNT", "CA_FAILURE_MODE"}) EXPECT_EQ(f.type.at(p), 6) << p;
    for (const auto& [name, type] : f.type) {
      if (name.rfind("CA_ROTOR", 0) == 0 && name != "CA_ROTOR_COUNT") {
        EXPECT_EQ(type, 9) << name;  // REAL32
      }
    }
    // CA_AIRFRAME, CA_FAILURE_MODE, CA_ROTOR_COUNT, MAV_TYPE, FD_ACT_EN, PWM_MAIN_FUNC1..n, 8 per rotor.
    const std::size_t n = static_cast<std::size_t>(lit.B.cols());
    EXPECT_EQ(f.value.size(), 5u + n + 8u * n);
    EXPECT_EQ(f.value.at("FD_ACT_EN"), 1.0);
    EXPECT_EQ(f.value.at("MAV_TYPE"), n == 4 ? 2.0 : n == 6 ? 13.0 : 14.0);  // mavlink_params.c MAV_TYPE values
    for (std::size_t k = 1; k <= n; ++k) {
      // output_functions.yaml: Motor start 101; pwm_out / px4io param_prefix PWM_MAIN, _FUNC<n>
      EXPECT_EQ(f.value.at("PWM_MAIN_FUNC" + std::to_string(k)), 100.0 + static_cast<double>(k));
      EXPECT_EQ(f.type.at("PWM_MAIN_FUNC" + std::to_string(k)), 6);
    }

    const Eigen::MatrixXd px4 = test::px4_effectiveness(f);
    const Eigen::MatrixXd expected = test::in_px4_frame(lit);
    EXPECT_LT((px4 - expected).cwiseAbs().maxCoeff(), kPx4Float32Tolerance * expected.cwiseAbs().maxCoeff())
        << "PX4 effectiveness\n"
        << px4 << "\nexpected\n"
        << expected;
  }
}

TEST(Px4Parameters, ReferenceOctorotorNumbers) {
  // Rotor 1 on +x, rotor 3 on -y = PX4's +y (right): PY 0.4; P rotors (cw) get KM < 0.
  const test::Px4File f =
      test::read_px4(autopilot::px4_parameters(compile_airframe_file(test::airframe_path("octo_ppnnppnn"))));
  EXPECT_EQ(f.value.at("CA_ROTOR0_PX"), 0.4);
  EXPECT_EQ(f.value.at("CA_ROTOR0_PY"), 0.0);
  EXPECT_EQ(f.value.at("CA_ROTOR2_PY"), 0.4);
  EXPECT_EQ(f.value.at("CA_ROTOR6_PY"), -0.4);
  for (int i = 0; i < 8; ++i) {
    const std::string p = "CA_ROTOR" + std::to_string(i) + "_";
    EXPECT_EQ(f.value.at(p + "AZ"), -1.0);  // module.yaml's default upward axis
    EXPECT_EQ(f.value.at(p + "CT"), 24.33038);
    EXPECT_EQ(f.value.at(p + "KM"), (i % 4 < 2) ? -0.015 : 0.015) << p;  // PPNNPPNN
  }
}

TEST(Px4Parameters, ReproducesPx4IrisGeometry) {
  // PX4's own SITL Iris (ROMFS/px4fmu_common/init.d-posix/airframes/10015_gazebo-classic_iris):
  // CA_ROTOR0 PX 0.1515 PY 0.245 KM 0.05, ROTOR1 -0.1515 -0.1875 0.05, ROTOR2 0.1515 -0.245 -0.05,
  // ROTOR3 -0.1515 0.1875 -0.05, in FRD (y right); KM > 0 = counter-clockwise (module.yaml).
  const double px[4] = {0.1515, -0.1515, 0.1515, -0.1515};
  const double py[4] = {0.245, -0.1875, -0.245, 0.1875};
  const double km[4] = {0.05, 0.05, -0.05, -0.05};
  std::vector<Eigen::Vector3d> positions;
  std::vector<Spin> spins;
  for (int i = 0; i < 4; ++i) {
    positions.emplace_back(px[i], -py[i], 0.0);  // hamr: y left
    spins.push_back(km[i] > 0 ? Spin::CCW : Spin::CW);
  }
  const Airframe a = test::vertical_rotor_airframe("iris", positions, spins, 0.05);
  const test::Px4File f = test::read_px4(autopilot::px4_parameters(compile_airframe(a)));
  for (int i = 0; i < 4; ++i) {
    const std::string p = "CA_ROTOR" + std::to_string(i) + "_";
    EXPECT_FLOAT_EQ(f.value.at(p + "PX"), px[i]);
    EXPECT_FLOAT_EQ(f.value.at(p + "PY"), py[i]);
    EXPECT_FLOAT_EQ(f.value.at(p + "KM"), km[i]);
  }
}

TEST(Px4Parameters, PositionsAreAboutTheCentreOfMass) {
  Airframe a = test::quadrotor_x();
  for (Rotor& r : a.rotors) r.position.z() = 0.1;  // rotors 0.1 m above the body
  a.com = Eigen::Vector3d(0.02, 0.0, 0.0);         // centre of mass 2 cm forward
  a.finalize();
  const test::Px4File f = test::read_px4(autopilot::px4_parameters(compile_airframe(a)));
  EXPECT_FLOAT_EQ(f.value.at("CA_ROTOR0_PX"), a.rotors[0].position.x() - 0.02);
  EXPECT_FLOAT_EQ(f.value.at("CA_ROTOR0_PZ"), -0.1);  // above the CoM = negative z in FRD
}

TEST(Px4Parameters, RefusesWhatPx4CannotHold) {
  // 13 rotors: PX4 takes at most 12 (ActuatorEffectivenessRotors::NUM_ROTORS_MAX).
  const Airframe many = test::planar_multirotor("thirteen", "PNPNPNPNPNPNP", 2.0, 9.81, 0.5, 0.016, 5.0);
  const InputError e = test::expect_input_error([&] { autopilot::px4_parameters(compile_airframe(many)); });
  EXPECT_EQ(e.element(), "--format px4");
  EXPECT_EQ(e.problem(),
            "13 rotors: PX4 takes at most 12 (CA_ROTOR_COUNT, ActuatorEffectivenessRotors::NUM_ROTORS_MAX)");
  // CT above module.yaml's maximum of 100.
  const Airframe strong = test::planar_multirotor("strong", "PNPN", 20.0, 9.81, 0.5, 0.016, 150.0);
  const InputError ct = test::expect_input_error([&] { autopilot::px4_parameters(compile_airframe(strong)); });
  EXPECT_NE(ct.problem().find("CA_ROTOR*_CT maximum of 100"), std::string::npos) << ct.problem();
  // 12 rotors are fine.
  EXPECT_NO_THROW(autopilot::px4_parameters(compile_airframe_file(test::airframe_path("dodeca_y12"))));
}

}  // namespace
}  // namespace hamr
