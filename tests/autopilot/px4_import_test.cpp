/// PX4 import (hamr::autopilot::import_px4_airframe, parse_qgc_parameters):
///  - the round trip export -> parameter file -> import -> load -> compile of
///    every shipped airframe the PX4 export accepts gives the same B_str (to
///    1e-6), thrust limits, spins and every controllability verdict (all
///    rotors, single and double failures, controllable quadrotors, minimal
///    path and cut sets rated and unbounded);
///  - the mass from MPC_THR_HOVER (m g = h sum CT a_z) for vertical and tilted
///    rotors;
///  - PX4's own SITL x500 parameter set imported and checked against its
///    geometry, and PX4's effectiveness formula on it (autopilot_reference.hpp)
///    against the imported B_str;
///  - every refusal of the import and of the parameter file reader.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "autopilot_reference.hpp"
#include "codegen_test_util.hpp"
#include "expect_input_error.hpp"
#include "hamr/airframe/urdf_loader.hpp"
#include "hamr/autopilot/px4_import.hpp"
#include "hamr/autopilot/px4_parameters.hpp"
#include "hamr/autopilot/qgc_parameter_file.hpp"
#include "hamr/compiler/compiled_airframe.hpp"
#include "hamr/controllability/acai.hpp"

namespace hamr {
namespace {

namespace fs = std::filesystem;
using autopilot::import_px4_airframe;
using autopilot::parse_qgc_parameters;
using autopilot::Px4ImportOptions;
using autopilot::Px4ParameterSet;

/// PX4 stores float32: 6e-8 relative per value.
constexpr double kFloat32 = 1e-7;

/// The verdict of one rotor set, as the compiler's rule gives it.
struct Verdict {
  bool controllable, boundary;
  bool operator==(const Verdict&) const = default;
};

Verdict verdict(const CompiledAirframe& c, RotorSet healthy) {
  const controllability::Assessment a =
      controllability::assess(c.airframe, healthy, controllability::ThrustLimit::Rated, c.band);
  return {a.controllable, a.boundary};
}

/// Export -> read back -> import with the original mass and gravity.
autopilot::ImportedAirframe round_trip(const CompiledAirframe& c) {
  const Px4ParameterSet p = parse_qgc_parameters(autopilot::px4_parameters(c), "exported.params");
  Px4ImportOptions o;
  o.mass = c.airframe.mass;
  o.gravity = c.airframe.gravity;
  return import_px4_airframe(p, "exported.params", o);
}

TEST(Px4Import, RoundTripOfEveryShippedAirframe) {
  int round_trips = 0;
  for (const fs::path& file : test::all_airframe_files()) {
    SCOPED_TRACE(file.filename().string());
    const CompiledAirframe c = compile_airframe_file(file.string());
    try {
      autopilot::px4_parameters(c);
    } catch (const InputError& e) {
      ADD_FAILURE() << "the PX4 export refuses a shipped airframe: " << e.what();  // none does today
      continue;
    }
    const autopilot::ImportedAirframe imported = round_trip(c);
    // The URDF text is what the loader reads: load it again as `hamr compile` would.
    const Airframe& a = imported.airframe;
    EXPECT_EQ(load_airframe_from_string(imported.urdf, "x.urdf").rotor_count(), c.rotor_count());
    const CompiledAirframe d = compile_airframe(a);
    ++round_trips;

    ASSERT_EQ(a.rotor_count(), c.rotor_count());
    EXPECT_EQ(a.mass, c.airframe.mass);
    EXPECT_TRUE(a.com.isZero(0.0)) << a.com.transpose();
    EXPECT_LT((a.B_str - c.airframe.B_str).cwiseAbs().maxCoeff(), 1e-6) << "imported\n"
                                                                        << a.B_str << "\noriginal\n"
                                                                        << c.airframe.B_str;
    EXPECT_LT((a.wrench - c.airframe.wrench).cwiseAbs().maxCoeff(), 1e-6);  // tilted rotors' lateral force too
    for (int i = 0; i < a.rotor_count(); ++i) {
      const Rotor& r = a.rotors[static_cast<std::size_t>(i)];
      const Rotor& o = c.airframe.rotors[static_cast<std::size_t>(i)];
      EXPECT_EQ(r.number, i + 1);
      EXPECT_EQ(r.spin, o.spin) << "rotor " << i + 1;
      EXPECT_NEAR(r.u_max, o.u_max, kFloat32 * o.u_max) << "rotor " << i + 1;
      EXPECT_NEAR(r.yaw_ratio, o.yaw_ratio, kFloat32 * o.yaw_ratio) << "rotor " << i + 1;
      EXPECT_EQ(r.J_p, 0.0);
    }

    // Every verdict: all rotors, each single and each double failure.
    const int n = c.rotor_count();
    const RotorSet all = all_rotors(n);
    EXPECT_EQ(verdict(d, all), verdict(c, all));
    EXPECT_EQ(d.healthy.controllable, c.healthy.controllable);
    for (int i = 0; i < n; ++i) {
      const auto& s = d.single_failure[static_cast<std::size_t>(i)];
      const auto& t = c.single_failure[static_cast<std::size_t>(i)];
      EXPECT_EQ(s.controllable, t.controllable) << "without rotor " << i + 1;
      EXPECT_EQ(s.boundary, t.boundary) << "without rotor " << i + 1;
      for (int j = i + 1; j < n; ++j) {
        const RotorSet left = all & ~((RotorSet{1} << i) | (RotorSet{1} << j));
        EXPECT_EQ(verdict(d, left), verdict(c, left)) << "without rotors " << i + 1 << ", " << j + 1;
      }
    }
    EXPECT_EQ(d.controllable_quadrotors, c.controllable_quadrotors);
    EXPECT_EQ(d.rated.min_path_sets, c.rated.min_path_sets);
    EXPECT_EQ(d.rated.min_cut_sets, c.rated.min_cut_sets);
    EXPECT_EQ(d.unbounded.min_path_sets, c.unbounded.min_path_sets);
    EXPECT_EQ(d.unbounded.min_cut_sets, c.unbounded.min_cut_sets);
    EXPECT_EQ(d.rbd_source, c.rbd_source);
  }
  EXPECT_EQ(round_trips, static_cast<int>(test::all_airframe_files().size()));
  EXPECT_GE(round_trips, 12);  // the twelve shipped airframes
}

TEST(Px4Import, RoundTripKeepsTheReferenceOctorotorsVerdicts) {
  // The paper's octorotor: every single failure controllable, cut sets pairs and triples ((47)):
  // so the comparison above compares non-trivial lists.
  const CompiledAirframe c = compile_airframe_file(test::airframe_path("octo_ppnnppnn"));
  const CompiledAirframe d = compile_airframe(round_trip(c).airframe);
  for (const auto& s : d.single_failure) EXPECT_TRUE(s.controllable);
  ASSERT_FALSE(d.rated.min_cut_sets.empty());
  for (RotorSet cut : d.rated.min_cut_sets) EXPECT_GE(set_size(cut), 2);
  EXPECT_EQ(d.rated.min_cut_sets, c.rated.min_cut_sets);
}

TEST(Px4Import, MassFromHoverThrust) {
  // m g = MPC_THR_HOVER * sum CT_i a_z,i: quad_x (vertical, 4 x 7.36 N, 1.5 kg) and
  // hexa_tilted (6 x 7.875 N at +-15 deg, a_z = cos 15 deg, 2.4 kg).
  for (const char* name : {"quad_x", "hexa_tilted"}) {
    SCOPED_TRACE(name);
    const CompiledAirframe c = compile_airframe_file(test::airframe_path(name));
    Px4ParameterSet p = parse_qgc_parameters(autopilot::px4_parameters(c), "e.params");
    double lift = 0.0;
    for (const Rotor& r : c.airframe.rotors) lift += r.u_max * r.axis.z();
    const double h = c.airframe.mass * 9.81 / lift;
    p["MPC_THR_HOVER"] = h;
    const autopilot::ImportedAirframe a = import_px4_airframe(p, "e.params");
    EXPECT_TRUE(a.mass_from_hover_thrust);
    EXPECT_NEAR(a.airframe.mass, c.airframe.mass, 1e-6 * c.airframe.mass);
    // Half the hover thrust, half the mass.
    p["MPC_THR_HOVER"] = h / 2.0;
    EXPECT_NEAR(import_px4_airframe(p, "e.params").airframe.mass, c.airframe.mass / 2.0, 1e-6 * c.airframe.mass);
  }
}

TEST(Px4Import, InertiaFromTheOptionOrTheEstimate) {
  const CompiledAirframe c = compile_airframe_file(test::airframe_path("quad_x"));
  const Px4ParameterSet p = parse_qgc_parameters(autopilot::px4_parameters(c), "e.params");
  Px4ImportOptions o;
  o.mass = 1.5;
  // Estimate: 4 point masses of 0.375 kg at 0.225 m: Izz = 1.5 0.225^2, Ixx = Iyy = Izz / 2.
  const autopilot::ImportedAirframe est = import_px4_airframe(p, "e.params", o);
  EXPECT_TRUE(est.inertia_estimated);
  const double izz = 1.5 * 0.225 * 0.225;
  EXPECT_NEAR(est.airframe.inertia(2, 2), izz, 1e-6 * izz);
  EXPECT_NEAR(est.airframe.inertia(0, 0), izz / 2, 1e-6 * izz);
  EXPECT_NEAR(est.airframe.inertia(1, 1), izz / 2, 1e-6 * izz);
  EXPECT_NEAR(est.airframe.inertia(0, 1), 0.0, 1e-12);
  o.inertia = Eigen::Vector3d(0.029, 0.031, 0.055);
  const autopilot::ImportedAirframe given = import_px4_airframe(p, "e.params", o);
  EXPECT_FALSE(given.inertia_estimated);
  EXPECT_EQ(given.airframe.inertia, Eigen::Matrix3d(Eigen::Vector3d(0.029, 0.031, 0.055).asDiagonal()));
  // The inertia changes neither B_str nor a verdict.
  EXPECT_EQ(given.airframe.B_str, est.airframe.B_str);
  const CompiledAirframe a = compile_airframe(est.airframe), b = compile_airframe(given.airframe);
  EXPECT_EQ(a.rated.min_path_sets, b.rated.min_path_sets);
  EXPECT_EQ(a.healthy.acai, b.healthy.acai);
}

/// PX4's SITL x500 (PX4/PX4-Autopilot, ROMFS/px4fmu_common/init.d-posix/airframes/4001_gz_x500 at
/// commit 00d281a512d1d91250511f8ff810dbbda41fe216): CA_AIRFRAME 0, CA_ROTOR_COUNT 4,
/// CA_ROTOR0 PX 0.13 PY 0.22 KM 0.05, ROTOR1 -0.13 -0.20 0.05, ROTOR2 0.13 -0.22 -0.05,
/// ROTOR3 -0.13 0.20 -0.05, MPC_THR_HOVER 0.60. The parameters the file leaves at their
/// defaults take module.yaml's (src/modules/control_allocator/module.yaml at commit
/// 00f285ea45e2318a4e9e7e8d8f29184a4ff7beea): PZ 0, AX 0, AY 0, AZ -1, CT 6.5.
/// As QGroundControl would save them (vehicle 1, component 1).
std::string x500_params() {
  std::string s = "# Onboard parameters for Vehicle 1\n#\n# Vehicle-Id Component-Id Name Value Type\n";
  auto line = [&s](const std::string& name, const std::string& value, int type) {
    s += "1\t1\t" + name + "\t" + value + "\t" + std::to_string(type) + "\n";
  };
  line("CA_AIRFRAME", "0", 6);
  line("CA_ROTOR_COUNT", "4", 6);
  const char* px[4] = {"0.13", "-0.13", "0.13", "-0.13"};
  const char* py[4] = {"0.22", "-0.2", "-0.22", "0.2"};
  const char* km[4] = {"0.05", "0.05", "-0.05", "-0.05"};
  for (int i = 0; i < 4; ++i) {
    const std::string p = "CA_ROTOR" + std::to_string(i) + "_";
    line(p + "PX", px[i], 9);
    line(p + "PY", py[i], 9);
    line(p + "PZ", "0", 9);
    line(p + "AX", "0", 9);
    line(p + "AY", "0", 9);
    line(p + "AZ", "-1", 9);
    line(p + "CT", "6.5", 9);
    line(p + "KM", km[i], 9);
  }
  line("MPC_THR_HOVER", "0.6", 9);
  return s;
}

TEST(Px4Import, Px4SitlX500) {
  const Px4ParameterSet p = parse_qgc_parameters(x500_params(), "4001_gz_x500.params");
  EXPECT_EQ(p.size(), 2u + 32u + 1u);
  const autopilot::ImportedAirframe imp = import_px4_airframe(p, "4001_gz_x500.params");
  EXPECT_EQ(imp.name, "4001_gz_x500");
  EXPECT_EQ(imp.file_name, "4001_gz_x500.urdf");
  const Airframe& a = imp.airframe;
  ASSERT_EQ(a.rotor_count(), 4);
  // hamr's frame: y left = -PX4's PY. Front right (0.13, -0.22) and rear left ccw (KM > 0),
  // front left and rear right cw.
  const Eigen::Vector3d expected[4] = {{0.13, -0.22, 0}, {-0.13, 0.2, 0}, {0.13, 0.22, 0}, {-0.13, -0.2, 0}};
  const Spin spins[4] = {Spin::CCW, Spin::CCW, Spin::CW, Spin::CW};
  for (int i = 0; i < 4; ++i) {
    const Rotor& r = a.rotors[static_cast<std::size_t>(i)];
    EXPECT_EQ(r.position, expected[i]) << "rotor " << i + 1;
    EXPECT_EQ(r.axis, Eigen::Vector3d(0, 0, 1));
    EXPECT_EQ(r.spin, spins[i]) << "rotor " << i + 1;
    EXPECT_NEAR(r.u_max, 6.5, 1e-12);
    EXPECT_EQ(r.yaw_ratio, 0.05);
    EXPECT_EQ(r.max_rot_velocity, 1000.0);
  }
  // m g = 0.6 * 4 * 6.5 N.
  EXPECT_DOUBLE_EQ(a.mass, 0.6 * 26.0 / 9.81);
  EXPECT_TRUE(imp.mass_from_hover_thrust);
  // The literal B_str (docs/conventions.md: a vertical rotor at (x, y) is [1, y, -x, s kappa],
  // s = +1 for cw).
  Eigen::Matrix<double, 4, 4> B;
  B << 1, 1, 1, 1,               //
      -0.22, 0.2, 0.22, -0.2,    //
      -0.13, 0.13, -0.13, 0.13,  //
      -0.05, -0.05, 0.05, 0.05;
  EXPECT_LT((a.B_str - B).cwiseAbs().maxCoeff(), 1e-15) << a.B_str;
  // PX4's own effectiveness from these parameters (computeEffectivenessMatrix) is the imported
  // airframe's wrench per unit command in FRD.
  test::Px4File f;
  f.value = p;
  const test::LiteralAirframe lit{"x500", a.B_str, a.wrench.topRows<2>(), 6.5};
  EXPECT_LT((test::px4_effectiveness(f) - test::in_px4_frame(lit)).cwiseAbs().maxCoeff(), 1e-6);
  // A quadrotor: controllable with all four rotors, not after any single failure.
  const CompiledAirframe c = compile_airframe(a);
  EXPECT_TRUE(c.healthy.controllable);
  for (const auto& s : c.single_failure) EXPECT_FALSE(s.controllable);
  EXPECT_EQ(c.rated.min_path_sets, std::vector<RotorSet>{all_rotors(4)});
}

TEST(Px4Import, NameFromTheOptionThroughTheOneNameRule) {
  const Px4ParameterSet p = parse_qgc_parameters(x500_params(), "/some/dir/x 500.params");
  EXPECT_EQ(import_px4_airframe(p, "/some/dir/x 500.params").name, "x_500");
  Px4ImportOptions o;
  o.name = "../evil\"name<robot>\n--";
  const autopilot::ImportedAirframe a = import_px4_airframe(p, "x.params", o);
  EXPECT_EQ(a.name, "___evil_name_robot__--");
  EXPECT_EQ(a.airframe.name, a.name);
  EXPECT_NE(a.urdf.find("<robot name=\"___evil_name_robot__--\">"), std::string::npos);
  EXPECT_EQ(import_px4_airframe(p, "").name, "px4_airframe");
  o.name = std::string(65, 'a');
  const InputError e = test::expect_input_error([&] { import_px4_airframe(p, "x.params", o); });
  EXPECT_EQ(e.element(), "--name");
}

TEST(Px4Import, MissingParameters) {
  Px4ParameterSet p = parse_qgc_parameters(x500_params(), "x.params");
  EXPECT_TRUE(autopilot::px4_missing_parameters(p).empty());
  p.erase("CA_ROTOR2_CT");
  p.erase("MPC_THR_HOVER");
  EXPECT_EQ(autopilot::px4_missing_parameters(p), (std::vector<std::string>{"CA_ROTOR2_CT", "MPC_THR_HOVER"}));
  Px4ImportOptions o;
  o.mass = 1.6;
  EXPECT_EQ(autopilot::px4_missing_parameters(p, o), std::vector<std::string>{"CA_ROTOR2_CT"});
  p.erase("CA_ROTOR_COUNT");
  EXPECT_EQ(autopilot::px4_missing_parameters(p, o), std::vector<std::string>{"CA_ROTOR_COUNT"});
  EXPECT_EQ(autopilot::px4_missing_parameters({}), (std::vector<std::string>{"CA_ROTOR_COUNT", "MPC_THR_HOVER"}));
  // A rotor count that is no count names no rotor parameters (the import refuses the count).
  p["CA_ROTOR_COUNT"] = 13;
  EXPECT_TRUE(autopilot::px4_missing_parameters(p, o).empty());
  // Every rotor's eight parameters.
  const Px4ParameterSet count_only{{"CA_ROTOR_COUNT", 4}};
  EXPECT_EQ(autopilot::px4_missing_parameters(count_only, o).size(), 32u);
}

TEST(Px4Import, RefusesWhatIsNotAHamrAirframe) {
  const Px4ParameterSet good = parse_qgc_parameters(x500_params(), "x.params");
  ASSERT_NO_THROW(import_px4_airframe(good, "x.params"));
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  struct Case {
    std::string name;  ///< parameter to change
    double value;      ///< its new value
    bool erase;        ///< remove it instead
    std::string element, problem;
  };
  const std::vector<Case> cases = {
      {"CA_AIRFRAME", 1, false, "CA_AIRFRAME",
       "1 (Fixed-wing) is not a multirotor: hamr imports CA_AIRFRAME 0 (Multirotor, module.yaml)"},
      {"CA_AIRFRAME", 8, false, "CA_AIRFRAME",
       "8 (Multirotor with Tilt) is not a multirotor: hamr imports CA_AIRFRAME 0 (Multirotor, module.yaml)"},
      {"CA_ROTOR_COUNT", 0, true, "CA_ROTOR_COUNT", "missing: the parameter set has no rotor count"},
      {"CA_ROTOR_COUNT", 0, false, "CA_ROTOR_COUNT",
       "0 is not a rotor count: PX4 takes a whole number in [1, 12] (ActuatorEffectivenessRotors::NUM_ROTORS_MAX)"},
      {"CA_ROTOR_COUNT", 13, false, "CA_ROTOR_COUNT",
       "13 is not a rotor count: PX4 takes a whole number in [1, 12] (ActuatorEffectivenessRotors::NUM_ROTORS_MAX)"},
      {"CA_ROTOR_COUNT", 4.5, false, "CA_ROTOR_COUNT",
       "4.5 is not a rotor count: PX4 takes a whole number in [1, 12] (ActuatorEffectivenessRotors::NUM_ROTORS_MAX)"},
      {"CA_ROTOR_COUNT", nan, false, "CA_ROTOR_COUNT",
       "nan is not a rotor count: PX4 takes a whole number in [1, 12] (ActuatorEffectivenessRotors::NUM_ROTORS_MAX)"},
      {"CA_ROTOR_COUNT", 3, false, "CA_ROTOR_COUNT", "3 rotors: a hamr airframe has at least 4"},
      {"CA_ROTOR_COUNT", 5, false, "CA_ROTOR4_PX",
       "missing from the parameter set (and 7 more: CA_ROTOR4_PY CA_ROTOR4_PZ CA_ROTOR4_AX CA_ROTOR4_AY ...)"},
      {"CA_ROTOR1_KM", 0, true, "CA_ROTOR1_KM", "missing from the parameter set"},
      {"MPC_THR_HOVER", 0, true, "MPC_THR_HOVER",
       "missing: the mass comes from the hover thrust MPC_THR_HOVER or from --mass"},
      {"CA_ROTOR0_PX", nan, false, "CA_ROTOR0_PX", "nan is not a finite number"},
      {"CA_ROTOR3_PZ", -inf, false, "CA_ROTOR3_PZ", "-inf is not a finite number"},
      {"CA_ROTOR0_PY", 150, false, "CA_ROTOR0_PY", "must lie in [-100, 100] m, got 150 (PX4's module.yaml range)"},
      {"CA_ROTOR2_AX", -101, false, "CA_ROTOR2_AX", "must lie in [-100, 100], got -101 (PX4's module.yaml range)"},
      {"CA_ROTOR0_CT", 100.5, false, "CA_ROTOR0_CT", "must lie in [0, 100] N, got 100.5 (PX4's module.yaml range)"},
      {"CA_ROTOR0_CT", -1, false, "CA_ROTOR0_CT", "must lie in [0, 100] N, got -1 (PX4's module.yaml range)"},
      {"CA_ROTOR0_CT", 0, false, "CA_ROTOR0_CT", "0: a rotor without thrust (CT must be positive)"},
      {"CA_ROTOR0_CT", 1e-7, false, "CA_ROTOR0_CT",
       "1e-07 N is below the smallest thrust limit hamr represents at maxRotVelocity 1000 rad/s (1e-06 N)"},
      {"CA_ROTOR1_KM", 1.5, false, "CA_ROTOR1_KM", "must lie in [-1, 1] m, got 1.5 (PX4's module.yaml range)"},
      {"CA_ROTOR1_KM", 0, false, "CA_ROTOR1_KM",
       "0: a rotor without reaction torque has no spin direction (KM > 0 for counter-clockwise, < 0 for clockwise "
       "rotors)"},
      {"CA_ROTOR2_AZ", 0, false, "CA_ROTOR2_AX/AY/AZ",
       "(0, 0, 0) is a zero axis: a rotor's thrust needs a direction (length at least 1e-06)"},
      {"MPC_THR_HOVER", 0.9, false, "MPC_THR_HOVER",
       "must lie in [0.1, 0.8], got 0.9 (PX4's multicopter_position_control_params.yaml range)"},
      {"MPC_THR_HOVER", nan, false, "MPC_THR_HOVER", "nan is not a finite number"},
      {"THR_MDL_FAC", 1.5, false, "THR_MDL_FAC", "must lie in [0, 1], got 1.5 (PX4's motor_params range)"},
  };
  for (const Case& k : cases) {
    SCOPED_TRACE(k.name + " -> " + (k.erase ? std::string("erased") : number_text(k.value)));
    Px4ParameterSet p = good;
    if (k.erase) {
      p.erase(k.name);
    } else {
      p[k.name] = k.value;
    }
    const InputError e = test::expect_input_error([&] { import_px4_airframe(p, "x.params"); });
    EXPECT_EQ(e.file(), "x.params");
    EXPECT_EQ(e.element(), k.element);
    EXPECT_EQ(e.problem(), k.problem);
  }
}

TEST(Px4Import, RefusesABadMassOrInertia) {
  const Px4ParameterSet p = parse_qgc_parameters(x500_params(), "x.params");
  Px4ImportOptions o;
  o.mass = 2.66;  // 26 N of full thrust lift at most 2.650 kg
  InputError e = test::expect_input_error([&] { import_px4_airframe(p, "x.params", o); });
  EXPECT_EQ(e.element(), "--mass");
  EXPECT_EQ(e.problem(),
            "cannot hover: at full thrust the rotors give 26 N upward but the weight m g is 26.0946 N "
            "(m = 2.66 kg)");
  o.mass = 2.65;
  EXPECT_NO_THROW(import_px4_airframe(p, "x.params", o));
  o.mass = 0.0;
  e = test::expect_input_error([&] { import_px4_airframe(p, "x.params", o); });
  EXPECT_EQ(e.element(), "--mass");
  EXPECT_EQ(e.problem(), "must lie in [0.001, 1e+06] kg, got 0");
  o.mass = 1.0;
  o.inertia = Eigen::Vector3d(0.03, -0.01, 0.05);
  e = test::expect_input_error([&] { import_px4_airframe(p, "x.params", o); });
  EXPECT_EQ(e.element(), "--inertia");
  EXPECT_EQ(e.problem(), "iyy must lie in [0, 1e+12] kg m^2, got -0.01");
  // Options that are not input: a programming error.
  Px4ImportOptions g;
  g.gravity = 0.0;
  EXPECT_THROW(import_px4_airframe(p, "x.params", g), std::invalid_argument);
  Px4ImportOptions w;
  w.max_rot_velocity = 1e6;
  EXPECT_THROW(import_px4_airframe(p, "x.params", w), std::invalid_argument);
}

TEST(Px4Import, TheUrdfNamesNumbersOnly) {
  // motorConstant is CT with its exponent moved (u_max = CT at 1000 rad/s), the axis is
  // converted from FRD, the header comment holds no text from the parameter set.
  const autopilot::ImportedAirframe a =
      import_px4_airframe(parse_qgc_parameters(x500_params(), "x.params"), "x.params");
  EXPECT_NE(a.urdf.find("<motorConstant>6.5e-6</motorConstant>"), std::string::npos);
  EXPECT_NE(a.urdf.find("<axis xyz=\"0 0 1\"/>"), std::string::npos);
  EXPECT_NE(a.urdf.find("<origin xyz=\"0.13 -0.22 0\" rpy=\"0 0 0\"/>"), std::string::npos);
  EXPECT_NE(a.urdf.find("Mass " + number_text(0.6 * 26.0 / 9.81) + " kg from MPC_THR_HOVER 0.6"), std::string::npos)
      << a.urdf;
  EXPECT_EQ(a.urdf.find("x.params"), std::string::npos);
}

// ------------------------------------------------------------ the reader --

TEST(QgcParameterFile, ReadsWhatTheExportWrites) {
  const CompiledAirframe c = compile_airframe_file(test::airframe_path("octo_ppnnppnn"));
  const std::string text = autopilot::px4_parameters(c);
  const Px4ParameterSet p = parse_qgc_parameters(text, "o.params");
  const test::Px4File f = test::read_px4(text);  // the tests' own reader (autopilot_reference.hpp)
  EXPECT_EQ(p, f.value);
  EXPECT_EQ(p.at("CA_ROTOR_COUNT"), 8.0);
  EXPECT_EQ(p.at("CA_ROTOR0_CT"), 24.33038);
  // CR LF line ends, a byte order mark, blank lines and other components are fine.
  std::string crlf = "\xEF\xBB\xBF";
  for (const std::string& line : test::lines_of(text)) crlf += line + "\r\n\r\n";
  crlf += "1\t154\tMNT_MODE_IN\t-1\t6\n";
  Px4ParameterSet q = parse_qgc_parameters(crlf, "o.params");
  EXPECT_EQ(q.at("MNT_MODE_IN"), -1.0);
  q.erase("MNT_MODE_IN");
  EXPECT_EQ(q, p);
}

TEST(QgcParameterFile, RefusesEveryBadLine) {
  const std::string head = "# Onboard parameters for Vehicle 1\n1\t1\tCA_ROTOR_COUNT\t4\t6\n";
  struct Case {
    std::string line;  ///< the third line of the file
    std::string element, problem;
  };
  const std::vector<Case> cases = {
      {"1 1 CA_AIRFRAME 0 6", "line 3",
       "expected 5 fields separated by tabs (VEHICLE_ID COMPONENT_ID NAME VALUE TYPE), found 1"},
      {"1\t1\tCA_AIRFRAME\t0", "line 3",
       "expected 5 fields separated by tabs (VEHICLE_ID COMPONENT_ID NAME VALUE TYPE), found 4"},
      {"1\t1\tCA_AIRFRAME\t0\t6\t", "line 3",
       "expected 5 fields separated by tabs (VEHICLE_ID COMPONENT_ID NAME VALUE TYPE), found 6"},
      {"0\t1\tCA_AIRFRAME\t0\t6", "line 3: VEHICLE_ID", "must lie in [1, 255], got 0"},
      {"x\t1\tCA_AIRFRAME\t0\t6", "line 3: VEHICLE_ID", "'x' is not a number"},
      {"2\t1\tCA_AIRFRAME\t0\t6", "line 3: VEHICLE_ID",
       "2 differs from line 2's 1 (a parameter file holds the parameters of one vehicle)"},
      {"1\t256\tCA_AIRFRAME\t0\t6", "line 3: COMPONENT_ID", "must lie in [0, 255], got 256"},
      {"1\t1\tCA AIRFRAME\t0\t6", "line 3: NAME",
       "'CA AIRFRAME' is not a parameter name (1 to 16 characters A-Z a-z 0-9 _)"},
      {"1\t1\t\t0\t6", "line 3: NAME", "'' is not a parameter name (1 to 16 characters A-Z a-z 0-9 _)"},
      {"1\t1\tCA_ROTOR0_PX_LONGER\t0\t9", "line 3: NAME",
       "'CA_ROTOR0_PX_LONGER' is not a parameter name (1 to 16 characters A-Z a-z 0-9 _)"},
      {"1\t1\tCA_ROTOR_COUNT\t4\t6", "line 3: CA_ROTOR_COUNT", "repeated: the parameter is also on line 2"},
      {"1\t1\tCA_AIRFRAME\t0\t4", "line 3: CA_AIRFRAME: TYPE", "4 is not a PX4 parameter type (6: INT32, 9: REAL32)"},
      {"1\t1\tCA_AIRFRAME\t0\tREAL", "line 3: CA_AIRFRAME: TYPE", "'REAL' is not a number"},
      {"1\t1\tCA_AIRFRAME\t0.5\t6", "line 3: CA_AIRFRAME", "'0.5' is not a whole number"},
      {"1\t1\tCA_AIRFRAME\t2147483648\t6", "line 3: CA_AIRFRAME",
       "must lie in [-2147483648, 2147483647], got 2147483648"},
      {"1\t1\tCA_ROTOR0_PX\tnan\t9", "line 3: CA_ROTOR0_PX", "'nan' is not a finite number"},
      {"1\t1\tCA_ROTOR0_PX\t0x10\t9", "line 3: CA_ROTOR0_PX", "'0x10' is not a number"},
      {"1\t1\tCA_ROTOR0_PX\t 0.1\t9", "line 3: CA_ROTOR0_PX", "' 0.1' is not a number"},
      {"1\t1\tCA_ROTOR0_PX\t1e39\t9", "line 3: CA_ROTOR0_PX",
       "must lie in [-3.4028234663852886e+38, 3.4028234663852886e+38], got 1e+39"},
      {"1\t1\tCA_ROTOR0_PX\t\t9", "line 3: CA_ROTOR0_PX", "is empty, expected a number"},
  };
  for (const Case& k : cases) {
    SCOPED_TRACE(k.line);
    const InputError e = test::expect_input_error([&] { parse_qgc_parameters(head + k.line + "\n", "p.params"); });
    EXPECT_EQ(e.file(), "p.params");
    EXPECT_EQ(e.element(), k.element);
    EXPECT_EQ(e.problem(), k.problem);
  }
  for (const std::string& empty : {std::string(""), std::string("# only a comment\n\n")}) {
    const InputError e = test::expect_input_error([&] { parse_qgc_parameters(empty, "p.params"); });
    EXPECT_EQ(e.element(), "file");
    EXPECT_EQ(e.problem(), "holds no parameter line (VEHICLE_ID<TAB>COMPONENT_ID<TAB>NAME<TAB>VALUE<TAB>TYPE)");
  }
}

TEST(QgcParameterFile, ReadsOnlyRegularFiles) {
  test::TempDir tmp;
  const InputError dir = test::expect_input_error([&] { autopilot::read_qgc_parameter_file(tmp.path().string()); });
  EXPECT_EQ(dir.element(), "file");
  const InputError missing =
      test::expect_input_error([&] { autopilot::read_qgc_parameter_file((tmp / "none.params").string()); });
  EXPECT_EQ(missing.element(), "file");
  test::write_text(tmp / "x500.params", x500_params());
  EXPECT_EQ(autopilot::read_qgc_parameter_file((tmp / "x500.params").string()).size(), 35u);
}

}  // namespace
}  // namespace hamr
