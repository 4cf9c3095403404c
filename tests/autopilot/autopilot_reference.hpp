#pragma once
/// @file autopilot_reference.hpp
/// What the export tests compare with: the literal effectiveness of three
/// shipped airframes in hamr's frame (x forward, y left, z up), written out
/// by hand from their files, and each autopilot's own formula transcribed
/// from its source (cited per function) to recompute the effectiveness or
/// the mix from the exported numbers.
///
/// Literal B_str per newton (rows T, tau_x, tau_y, tau_z; docs/conventions.md:
/// a vertical rotor at (x, y) gives [1, y, -x, s kappa], s = +1 for 'cw'):
///  - octo_ppnnppnn (eq. (29)): rotor i at -(i-1) 45 deg, arm 0.4 m,
///    PPNNPPNN, kappa 0.015, u_max = 54.2e-6 670^2 = 24.33038 N;
///  - quad_x: rotors at -45, -135, 135, 45 deg, arm 0.225 m (0.225 cos 45 =
///    0.15909903), PNPN, kappa 0.016, u_max = 1.15e-5 800^2 = 7.36 N;
///  - hexa_tilted: rotor k at arm angle phi = -(k-1) 60 deg, 0.3 m, tilted
///    by t = +15 deg (odd k) / -15 deg (even k) about the arm, so the axis is
///    Rz(phi) (0, -sin t, cos t) (the file's header); PNPNPN, kappa 0.016,
///    u_max = 1.4e-5 750^2 = 7.875 N. Then r x a = 0.3 (sin phi cos 15,
///    -cos phi cos 15, -sin t) and the column is
///    [cos 15, L sin phi, -L cos phi, -+Y] with L = 0.3 cos 15 + 0.016 sin 15
///    = 0.29391885 and Y = 0.3 sin 15 - 0.016 cos 15 = 0.06219090 (minus for
///    odd k), and the horizontal force per newton (sin phi sin t,
///    -cos phi sin t).

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "hamr/airframe/airframe.hpp"
#include "test_airframes.hpp"

namespace hamr::test {

/// Vertical rotors at the given positions (hamr frame) with the given spins,
/// 1.5 kg, k_b 1e-5, u_max 8 N, momentConstant `yaw_ratio`: an autopilot's
/// own frame definition rebuilt as a hamr airframe.
inline Airframe vertical_rotor_airframe(const std::string& name, const std::vector<Eigen::Vector3d>& positions,
                                        const std::vector<Spin>& spins, double yaw_ratio = 0.016) {
  Airframe a;
  a.name = name;
  a.mass = 1.5;
  a.inertia = Eigen::Vector3d(0.03, 0.03, 0.05).asDiagonal();
  for (std::size_t i = 0; i < positions.size(); ++i) {
    Rotor r = vertical_rotor(static_cast<int>(i) + 1, 0.0, 0.0, 0.0, spins.at(i), 1e-5, yaw_ratio, 8.0);
    r.position = positions[i];
    a.rotors.push_back(r);
  }
  return finalize_airframe(a);
}

struct LiteralAirframe {
  const char* name;
  Eigen::Matrix<double, 4, Eigen::Dynamic> B;     ///< B_str per newton
  Eigen::Matrix<double, 2, Eigen::Dynamic> F_xy;  ///< horizontal force per newton
  double u_max;                                   ///< [N], every rotor
};

inline LiteralAirframe literal_octo() {
  const double d = 0.28284271247461901;  // 0.4 cos 45 deg
  Eigen::Matrix<double, 4, 8> B;
  B << 1, 1, 1, 1, 1, 1, 1, 1,        //
      0, -d, -0.4, -d, 0, d, 0.4, d,  //
      -0.4, -d, 0, d, 0.4, d, 0, -d,  //
      0.015, 0.015, -0.015, -0.015, 0.015, 0.015, -0.015, -0.015;
  return {"octo_ppnnppnn", B, Eigen::Matrix<double, 2, 8>::Zero(), 24.33038};
}

inline LiteralAirframe literal_quad_x() {
  const double d = 0.15909902576697318;  // 0.225 cos 45 deg
  Eigen::Matrix<double, 4, 4> B;
  B << 1, 1, 1, 1,   //
      -d, -d, d, d,  //
      -d, d, d, -d,  //
      0.016, -0.016, 0.016, -0.016;
  return {"quad_x", B, Eigen::Matrix<double, 2, 4>::Zero(), 7.36};
}

inline LiteralAirframe literal_hexa_tilted() {
  const double c = 0.9659258263, L = 0.2939188526, Y = 0.0621909003;
  const double Ls = 0.2545411930, Lc = 0.1469594263;                    // L sin 60, L cos 60
  const double fs = 0.2241438680, fc = 0.1294095226, t = 0.2588190451;  // sin 15 (sin 60, cos 60, 1)
  Eigen::Matrix<double, 4, 6> B;
  Eigen::Matrix<double, 2, 6> F;
  B << c, c, c, c, c, c,        //
      0, -Ls, -Ls, 0, Ls, Ls,   //
      -L, -Lc, Lc, L, Lc, -Lc,  //
      -Y, Y, -Y, Y, -Y, Y;
  F << 0, fs, -fs, 0, fs, -fs,  //
      -t, fc, fc, -t, fc, fc;
  return {"hexa_tilted", B, F, 7.875};
}

inline std::vector<LiteralAirframe> literal_airframes() {
  return {literal_octo(), literal_quad_x(), literal_hexa_tilted()};
}

/// The lines of a text.
inline std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// ---------------------------------------------------------------- PX4 -----

/// A parameter file read the way QGroundControl reads it
/// (src/FactSystem/ParameterManager.cc readParametersFromStream): lines not
/// starting with '#' are split at tabs and must have 5 fields
/// (vehicle id, component id, name, value, MAV_PARAM_TYPE).
struct Px4File {
  std::map<std::string, double> value;
  std::map<std::string, int> type;
};

inline Px4File read_px4(const std::string& text) {
  Px4File f;
  for (const std::string& line : lines_of(text)) {
    if (line.rfind("#", 0) == 0) continue;
    std::vector<std::string> fields;
    std::string field;
    std::istringstream in(line);
    while (std::getline(in, field, '\t')) fields.push_back(field);
    EXPECT_EQ(fields.size(), 5u) << "line '" << line << "'";
    if (fields.size() != 5) continue;
    EXPECT_EQ(fields[0], "1") << line;  // vehicle id
    EXPECT_EQ(fields[1], "1") << line;  // component id (autopilot)
    EXPECT_EQ(f.value.count(fields[2]), 0u) << "repeated " << fields[2];
    f.value[fields[2]] = std::stod(fields[3]);
    f.type[fields[2]] = std::stoi(fields[4]);
  }
  return f;
}

/// PX4's effectiveness (6 x n: rows moment x, y, z, thrust x, y, z, FRD),
/// transcribed in float from ActuatorEffectivenessRotors::
/// computeEffectivenessMatrix (src/modules/control_allocator/
/// ActuatorEffectiveness/ActuatorEffectivenessRotors.cpp): axis normalised,
/// thrust = ct axis, moment = ct (position x axis) - ct km axis.
inline Eigen::Matrix<double, 6, Eigen::Dynamic> px4_effectiveness(const Px4File& f) {
  const int n = static_cast<int>(f.value.at("CA_ROTOR_COUNT"));
  Eigen::Matrix<double, 6, Eigen::Dynamic> E(6, n);
  for (int i = 0; i < n; ++i) {
    const std::string p = "CA_ROTOR" + std::to_string(i) + "_";
    auto get = [&](const char* k) { return static_cast<float>(f.value.at(p + k)); };
    const Eigen::Vector3f position(get("PX"), get("PY"), get("PZ"));
    Eigen::Vector3f axis(get("AX"), get("AY"), get("AZ"));
    axis /= axis.norm();
    const float ct = get("CT"), km = get("KM");
    const Eigen::Vector3f thrust = ct * axis;
    const Eigen::Vector3f moment = ct * position.cross(axis) - ct * km * axis;
    E.block<3, 1>(0, i) = moment.cast<double>();
    E.block<3, 1>(3, i) = thrust.cast<double>();
  }
  return E;
}

/// hamr's wrench per unit command (B_str rows and the horizontal force, per
/// newton, times u_max) in PX4's FRD rows [Mx, My, Mz, Fx, Fy, Fz]: FRD is
/// diag(1, -1, -1) of hamr's frame for torques and forces alike.
inline Eigen::Matrix<double, 6, Eigen::Dynamic> in_px4_frame(const LiteralAirframe& a) {
  const Eigen::Index n = a.B.cols();
  Eigen::Matrix<double, 6, Eigen::Dynamic> E(6, n);
  E.row(0) = a.B.row(1);
  E.row(1) = -a.B.row(2);
  E.row(2) = -a.B.row(3);
  E.row(3) = a.F_xy.row(0);
  E.row(4) = -a.F_xy.row(1);
  E.row(5) = -a.B.row(0);
  return E * a.u_max;
}

// ----------------------------------------------------- mixer-based -----

using Mix = Eigen::Matrix<double, Eigen::Dynamic, 4>;  ///< rows motors; throttle, roll, pitch, yaw

/// The ArduPilot script's motor factors: MotorsMatrix:add_motor_raw(motor,
/// roll, pitch, yaw, testing_order) (throttle factor 1 unless
/// MotorsMatrix:set_throttle_factor(motor, t) follows), the bindings of
/// libraries/AP_Scripting/generator/description/bindings.desc; `init_count`
/// receives the argument of MotorsMatrix:init(n), `testing_order` the orders.
inline Mix read_ardupilot(const std::string& text, int& init_count, std::vector<int>& testing_order) {
  const std::regex add(R"(^MotorsMatrix:add_motor_raw\((\d+), ([-0-9.e]+), ([-0-9.e]+), ([-0-9.e]+), (\d+)\)$)");
  const std::regex thr(R"(^MotorsMatrix:set_throttle_factor\((\d+), ([-0-9.e]+)\)$)");
  const std::regex init(R"(^assert\(MotorsMatrix:init\((\d+)\), "[^"]*"\)$)");
  std::vector<Eigen::Vector4d> rows;
  init_count = -1;
  testing_order.clear();
  for (const std::string& line : lines_of(text)) {
    std::smatch m;
    if (line.rfind("--", 0) == 0 || line.empty()) continue;
    if (std::regex_match(line, m, add)) {
      EXPECT_EQ(std::stoi(m[1]), static_cast<int>(rows.size())) << "motors in order";
      rows.emplace_back(1.0, std::stod(m[2]), std::stod(m[3]), std::stod(m[4]));
      testing_order.push_back(std::stoi(m[5]));
    } else if (std::regex_match(line, m, thr)) {
      rows.at(static_cast<std::size_t>(std::stoi(m[1])))(0) = std::stod(m[2]);
    } else if (std::regex_match(line, m, init)) {
      init_count = std::stoi(m[1]);
    } else {
      ADD_FAILURE() << "unexpected line in the ArduPilot script: '" << line << "'";
    }
  }
  Mix M(static_cast<Eigen::Index>(rows.size()), 4);
  for (std::size_t i = 0; i < rows.size(); ++i) M.row(static_cast<Eigen::Index>(i)) = rows[i].transpose();
  return M;
}

/// AP_MotorsMatrix::normalise_rpy_factors (libraries/AP_Motors/
/// AP_MotorsMatrix.cpp), transcribed in float: roll, pitch and yaw scaled
/// to max |.| 0.5 each, throttle to max 1, negatives clamped to 0.
inline Mix ardupilot_normalise_rpy_factors(const Mix& in) {
  Mix out = in;
  float roll_fac = 0, pitch_fac = 0, yaw_fac = 0, throttle_fac = 0;
  for (Eigen::Index i = 0; i < in.rows(); ++i) {
    roll_fac = std::max(roll_fac, std::fabs(static_cast<float>(in(i, 1))));
    pitch_fac = std::max(pitch_fac, std::fabs(static_cast<float>(in(i, 2))));
    yaw_fac = std::max(yaw_fac, std::fabs(static_cast<float>(in(i, 3))));
    throttle_fac = std::max(throttle_fac, std::max(0.0f, static_cast<float>(in(i, 0))));
  }
  for (Eigen::Index i = 0; i < in.rows(); ++i) {
    if (roll_fac != 0) out(i, 1) = 0.5f * static_cast<float>(in(i, 1)) / roll_fac;
    if (pitch_fac != 0) out(i, 2) = 0.5f * static_cast<float>(in(i, 2)) / pitch_fac;
    if (yaw_fac != 0) out(i, 3) = 0.5f * static_cast<float>(in(i, 3)) / yaw_fac;
    if (throttle_fac != 0) out(i, 0) = std::max(0.0f, static_cast<float>(in(i, 0)) / throttle_fac);
  }
  return out;
}

/// The Betaflight CLI's custom mix, in order: mixer CUSTOM, mmix reset,
/// "mmix i throttle roll pitch yaw" (src/main/cli/cli.c cliMotorMix), set
/// yaw_motors_reversed = OFF, save; '#' lines are comments.
inline Mix read_betaflight(const std::string& text) {
  const std::regex mmix(R"(^mmix (\d+) ([-0-9.]+) ([-0-9.]+) ([-0-9.]+) ([-0-9.]+)$)");
  std::vector<std::string> commands;
  std::vector<Eigen::Vector4d> rows;
  for (const std::string& line : lines_of(text)) {
    if (line.rfind("#", 0) == 0) continue;
    EXPECT_EQ(line.find('#'), std::string::npos) << "a '#' would cut the command: " << line;
    std::smatch m;
    if (std::regex_match(line, m, mmix)) {
      EXPECT_EQ(std::stoi(m[1]), static_cast<int>(rows.size())) << "motors in order";
      rows.emplace_back(std::stod(m[2]), std::stod(m[3]), std::stod(m[4]), std::stod(m[5]));
      commands.push_back("mmix");
    } else {
      commands.push_back(line);
    }
  }
  std::vector<std::string> expected = {"mixer CUSTOM", "mmix reset"};
  expected.insert(expected.end(), rows.size(), "mmix");
  expected.insert(expected.end(), {"set yaw_motors_reversed = OFF", "save"});
  EXPECT_EQ(commands, expected);
  Mix M(static_cast<Eigen::Index>(rows.size()), 4);
  for (std::size_t i = 0; i < rows.size(); ++i) M.row(static_cast<Eigen::Index>(i)) = rows[i].transpose();
  return M;
}

}  // namespace hamr::test
