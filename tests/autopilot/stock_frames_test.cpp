/// Stock frames (hamr::autopilot::stock_frames.hpp): the standard frames of
/// PX4, ArduPilot and Betaflight, written as URDFs in hamr's own numbering
/// (tests/autopilot/data/stock_*.urdf from make_stock_frames.py, and the
/// shipped quad_plus, hexa_pnpnpn and octo_x, which are the + frames), export
/// in each autopilot's own motor order and equal its own mix, checked against
/// literal tables from the autopilots' sources:
///  - PX4: PX4/PX4-Autopilot src/lib/mixer/MultirotorMixer/geometries/
///    quad_x.toml (commit 3bd9fdb10a6670554737d9bf3d9e20403ddd706b),
///    quad_plus.toml (7b33eed4741d5a4bf9db21cb790e4772374da7b7), hex_x.toml,
///    hex_plus.toml, octa_plus.toml (adac39bfea9bdc992897f4c35e20d52f0e39f548),
///    octa_cox.toml (8ab295e86874bd16b8900cb971bda5b28a7b482a), hex_cox.toml
///    (1981e0fcfe12b722bed3a3155b2a1dd78ee8b9db); octa_x.toml from the fork
///    dmitry1945/Firmware, same path (04d06dbac0386d4429a63f5ae1f4ec9f112ed20b).
///    Positions FRD (y right), in motor order; output functions:
///    src/lib/mixer_module/output_functions.yaml (Motor start 101).
///  - ArduPilot: ArduPilot/ardupilot libraries/AP_Motors/AP_MotorsMatrix.cpp
///    (commit 0189a4b1937118d69c43b8d171f93d28b6681e8f), setup_quad_matrix,
///    setup_hexa_matrix, setup_octa_matrix, setup_octaquad_matrix,
///    setup_y6_matrix: {angle, yaw factor, testing order} or, for Y6B, {roll,
///    pitch, yaw, testing order}; FRAME_CLASS / FRAME_TYPE of
///    libraries/AP_Motors/AP_Motors_Class.h; SERVOn_FUNCTION Motor1 = 33
///    (libraries/SRV_Channel/SRV_Channel.h).
///  - Betaflight: betaflight/betaflight src/main/flight/mixer_init.c (commit
///    0088eb5f21b2198b7d5b3331e60cd9b307539a2f), {throttle, roll, pitch, yaw}
///    rows; names of src/main/cli/cli.c mixerNames.
/// Also: mirrored spins refused unless asked, a custom airframe, the
/// tolerance and precision of the decision, symmetric inputs.

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <regex>
#include <string>
#include <vector>

#include "autopilot_reference.hpp"
#include "codegen_test_util.hpp"
#include "expect_input_error.hpp"
#include "hamr/autopilot/ardupilot_script.hpp"
#include "hamr/autopilot/betaflight_cli.hpp"
#include "hamr/autopilot/export.hpp"
#include "hamr/autopilot/px4_parameters.hpp"
#include "hamr/autopilot/stock_frames.hpp"
#include "hamr/compiler/compiled_airframe.hpp"
#include "test_airframes.hpp"

namespace hamr {
namespace {

using autopilot::Autopilot;
using test::Mix;

std::string stock_data_path(const std::string& name) { return std::string(HAMR_AUTOPILOT_DATA) + "/" + name + ".urdf"; }

/// A stock-frame test airframe: tests/autopilot/data/stock_* or a shipped one.
CompiledAirframe compile_named(const std::string& name) {
  const bool shipped = name.rfind("stock_", 0) != 0;
  return compile_airframe_file(shipped ? test::airframe_path(name) : stock_data_path(name));
}

autopilot::ExportOptions stock_order(bool mirrored = false) {
  autopilot::ExportOptions o;
  o.motor_order = autopilot::MotorOrder::Stock;
  o.allow_mirrored = mirrored;
  return o;
}

/// The header table "URDF rotor  motor  output  [testing order]": motor -> URDF rotor, testing order.
struct MotorTable {
  std::vector<int> rotor_of_motor;  // 1-based rotor numbers, index = motor - 1
  std::vector<int> testing;
};
MotorTable motor_table(const std::string& text) {
  const std::regex row(R"(^(?:#|--)\s+(\d+)\s+(\d+)\s+(?:MAIN|SERVO|motor )(\d+)(?:\s+(\d+))?$)");
  MotorTable t;
  for (const std::string& line : test::lines_of(text)) {
    std::smatch m;
    if (!std::regex_match(line, m, row)) continue;
    EXPECT_EQ(std::stoi(m[2]), static_cast<int>(t.rotor_of_motor.size()) + 1) << line;
    EXPECT_EQ(m[2], m[3]) << "motor k on output k: " << line;
    t.rotor_of_motor.push_back(std::stoi(m[1]));
    if (m[4].matched) t.testing.push_back(std::stoi(m[4]));
  }
  return t;
}

// ------------------------------------------------------------- PX4 ------

struct Px4Motor {
  double x, y;  // FRD
  bool ccw;
};
const std::map<std::string, std::vector<Px4Motor>>& px4_tables() {
  static const std::map<std::string, std::vector<Px4Motor>> t = {
      {"stock_quad_x",
       {{0.707107, 0.707107, true},
        {-0.707107, -0.707107, true},
        {0.707107, -0.707107, false},
        {-0.707107, 0.707107, false}}},
      {"quad_plus", {{0.0, 1.0, true}, {0.0, -1.0, true}, {1.0, 0.0, false}, {-1.0, 0.0, false}}},
      {"stock_hexa_x",
       {{0.0, 1.0, false},
        {0.0, -1.0, true},
        {0.866025, -0.5, false},
        {-0.866025, 0.5, true},
        {0.866025, 0.5, true},
        {-0.866025, -0.5, false}}},
      {"hexa_pnpnpn",
       {{1.0, 0.0, false},
        {-1.0, 0.0, true},
        {-0.5, -0.866025, false},
        {0.5, 0.866025, true},
        {0.5, -0.866025, true},
        {-0.5, 0.866025, false}}},
      {"stock_octo_x",
       {{0.9238795, 0.3826834, false},
        {-0.9238795, -0.3826834, false},
        {0.3826834, 0.9238795, true},
        {-0.9238795, 0.3826834, true},
        {0.9238795, -0.3826834, true},
        {-0.3826834, -0.9238795, true},
        {0.3826834, -0.9238795, false},
        {-0.3826834, 0.9238795, false}}},
      {"octo_x",
       {{1.0, 0.0, false},
        {-1.0, 0.0, false},
        {0.707107, 0.707107, true},
        {-0.707107, 0.707107, true},
        {0.707107, -0.707107, true},
        {-0.707107, -0.707107, true},
        {0.0, -1.0, false},
        {0.0, 1.0, false}}},
      {"stock_x8",
       {{0.707107, 0.707107, true},
        {0.707107, -0.707107, false},
        {-0.707107, -0.707107, true},
        {-0.707107, 0.707107, false},
        {0.707107, -0.707107, true},
        {0.707107, 0.707107, false},
        {-0.707107, 0.707107, true},
        {-0.707107, -0.707107, false}}},
      {"stock_y6",
       {{0.5, 0.866, false},
        {0.5, 0.866, true},
        {-1.0, 0.0, false},
        {-1.0, 0.0, true},
        {0.5, -0.866, false},
        {0.5, -0.866, true}}},
  };
  return t;
}

TEST(StockFrames, Px4ExportsInPx4sMotorOrder) {
  for (const auto& [name, table] : px4_tables()) {
    SCOPED_TRACE(name);
    const CompiledAirframe c = compile_named(name);
    const std::string text = autopilot::px4_parameters(c, stock_order());
    const test::Px4File f = test::read_px4(text);
    const int n = static_cast<int>(table.size());
    ASSERT_EQ(f.value.at("CA_ROTOR_COUNT"), n);
    EXPECT_NE(text.find("# Stock frame: this airframe is PX4's"), std::string::npos);
    const MotorTable h = motor_table(text);
    ASSERT_EQ(static_cast<int>(h.rotor_of_motor.size()), n);
    for (int k = 0; k < n; ++k) {
      const std::string p = "CA_ROTOR" + std::to_string(k) + "_";
      const Eigen::Vector2d pos(f.value.at(p + "PX"), f.value.at(p + "PY"));
      const Eigen::Vector2d lit(table[static_cast<std::size_t>(k)].x, table[static_cast<std::size_t>(k)].y);
      EXPECT_LT((pos.normalized() - lit.normalized()).norm(), 1e-4) << "motor " << k + 1 << ": " << pos.transpose();
      EXPECT_EQ(f.value.at(p + "KM") > 0, table[static_cast<std::size_t>(k)].ccw) << "motor " << k + 1;
      EXPECT_EQ(f.value.at("PWM_MAIN_FUNC" + std::to_string(k + 1)), 101.0 + k);
      // The header's URDF rotor is the one at that place.
      const Rotor& r = c.airframe.rotors[static_cast<std::size_t>(h.rotor_of_motor[static_cast<std::size_t>(k)] - 1)];
      EXPECT_FLOAT_EQ(static_cast<float>(r.position.x() - c.airframe.com.x()), static_cast<float>(pos.x()));
      EXPECT_FLOAT_EQ(static_cast<float>(-(r.position.y() - c.airframe.com.y())), static_cast<float>(pos.y()));
    }
  }
}

// ------------------------------------------------------- ArduPilot ------

struct ApMotor {
  double a;    // angle [deg] (add_motor), or roll factor for raw tables
  double b;    // yaw factor, or pitch factor for raw tables
  double yaw;  // raw tables only
  int order;
};
struct ApFrame {
  int frame_class, frame_type;
  bool raw;
  std::vector<ApMotor> motors;
};
const double CW = -1.0, CCW = 1.0;  // AP_MOTORS_MATRIX_YAW_FACTOR_CW / _CCW
const std::map<std::string, ApFrame>& ardupilot_tables() {
  static const std::map<std::string, ApFrame> t = {
      {"stock_quad_x", {1, 1, false, {{45, CCW, 0, 1}, {-135, CCW, 0, 3}, {-45, CW, 0, 4}, {135, CW, 0, 2}}}},
      {"quad_plus", {1, 0, false, {{90, CCW, 0, 2}, {-90, CCW, 0, 4}, {0, CW, 0, 1}, {180, CW, 0, 3}}}},
      {"stock_hexa_x",
       {2,
        1,
        false,
        {{90, CW, 0, 2}, {-90, CCW, 0, 5}, {-30, CW, 0, 6}, {150, CCW, 0, 3}, {30, CCW, 0, 1}, {-150, CW, 0, 4}}}},
      {"hexa_pnpnpn",
       {2,
        0,
        false,
        {{0, CW, 0, 1}, {180, CCW, 0, 4}, {-120, CW, 0, 5}, {60, CCW, 0, 2}, {-60, CCW, 0, 6}, {120, CW, 0, 3}}}},
      {"stock_octo_x",
       {3,
        1,
        false,
        {{22.5, CW, 0, 1},
         {-157.5, CW, 0, 5},
         {67.5, CCW, 0, 2},
         {157.5, CCW, 0, 4},
         {-22.5, CCW, 0, 8},
         {-112.5, CCW, 0, 6},
         {-67.5, CW, 0, 7},
         {112.5, CW, 0, 3}}}},
      {"octo_x",
       {3,
        0,
        false,
        {{0, CW, 0, 1},
         {180, CW, 0, 5},
         {45, CCW, 0, 2},
         {135, CCW, 0, 4},
         {-45, CCW, 0, 8},
         {-135, CCW, 0, 6},
         {-90, CW, 0, 7},
         {90, CW, 0, 3}}}},
      {"stock_x8",
       {4,
        1,
        false,
        {{45, CCW, 0, 1},
         {-45, CW, 0, 7},
         {-135, CCW, 0, 5},
         {135, CW, 0, 3},
         {-45, CCW, 0, 8},
         {45, CW, 0, 2},
         {135, CCW, 0, 4},
         {-135, CW, 0, 6}}}},
      {"stock_y6",
       {5,
        10,
        true,
        {{-1.0, 0.5, CW, 1},
         {-1.0, 0.5, CCW, 2},
         {0.0, -1.0, CW, 3},
         {0.0, -1.0, CCW, 4},
         {1.0, 0.5, CW, 5},
         {1.0, 0.5, CCW, 6}}}},
  };
  return t;
}

/// add_motor(angle, yaw) = add_motor_raw(cos(angle + 90), cos(angle), yaw), then normalise_rpy_factors.
Mix ardupilot_mix(const ApFrame& f) {
  Mix M(static_cast<Eigen::Index>(f.motors.size()), 4);
  for (std::size_t i = 0; i < f.motors.size(); ++i) {
    const ApMotor& m = f.motors[i];
    const auto k = static_cast<Eigen::Index>(i);
    if (f.raw) {
      M.row(k) << 1.0, m.a, m.b, m.yaw;
    } else {
      const double rad = m.a * std::numbers::pi / 180.0;
      M.row(k) << 1.0, std::cos(rad + std::numbers::pi / 2), std::cos(rad), m.b;
    }
  }
  return test::ardupilot_normalise_rpy_factors(M);
}

std::map<std::string, int> read_ardupilot_parm(const std::string& text) {
  std::map<std::string, int> p;
  const std::regex line_re(R"(^([A-Z0-9_]+) (-?\d+)$)");
  for (const std::string& line : test::lines_of(text)) {
    if (line.rfind("#", 0) == 0) continue;
    std::smatch m;
    EXPECT_TRUE(std::regex_match(line, m, line_re)) << line;
    if (m.size() == 3) p[m[1]] = std::stoi(m[2]);
  }
  return p;
}

TEST(StockFrames, ArduPilotIsItsOwnFrameWithoutScript) {
  for (const auto& [name, table] : ardupilot_tables()) {
    SCOPED_TRACE(name);
    const CompiledAirframe c = compile_named(name);
    const std::vector<autopilot::ExportedFile> files =
        autopilot::export_airframe(c, Autopilot::ArduPilot, stock_order());
    ASSERT_EQ(files.size(), 1u) << "a stock frame needs no script";
    const std::map<std::string, int> p = read_ardupilot_parm(files[0].text);
    EXPECT_EQ(p.at("FRAME_CLASS"), table.frame_class);
    EXPECT_EQ(p.at("FRAME_TYPE"), table.frame_type);
    EXPECT_EQ(p.count("SCR_ENABLE"), 0u);
    const int n = static_cast<int>(table.motors.size());
    for (int k = 1; k <= n; ++k) EXPECT_EQ(p.at("SERVO" + std::to_string(k) + "_FUNCTION"), 32 + k);  // Motor1 = 33
    // ArduPilot's own mix equals hamr's decoupled mix in ArduPilot's order (the script in stock order).
    int init_count = 0;
    std::vector<int> order;
    const Mix M = test::read_ardupilot(autopilot::ardupilot_script(c, stock_order()), init_count, order);
    const Mix lit = ardupilot_mix(table);
    EXPECT_LT((M - lit).cwiseAbs().maxCoeff(), 1e-6) << "hamr\n" << M << "\nArduPilot\n" << lit;
    const MotorTable h = motor_table(files[0].text);
    for (int k = 0; k < n; ++k) {
      EXPECT_EQ(order[static_cast<std::size_t>(k)], table.motors[static_cast<std::size_t>(k)].order)
          << "motor " << k + 1;
      EXPECT_EQ(h.testing.at(static_cast<std::size_t>(k)), table.motors[static_cast<std::size_t>(k)].order);
    }
  }
}

TEST(StockFrames, ArduPilotTestingOrderGoesClockwiseFromTheFront) {
  // Every stock table's testing order is the clockwise rule applied to its own geometry.
  for (const auto& [name, table] : ardupilot_tables()) {
    SCOPED_TRACE(name);
    const CompiledAirframe c = compile_named(name);
    const autopilot::MotorPlan plan = autopilot::plan_motors(c.airframe, Autopilot::ArduPilot, stock_order());
    const std::vector<int> cw = autopilot::clockwise_testing_order(c.airframe);
    for (std::size_t k = 0; k < table.motors.size(); ++k) {
      EXPECT_EQ(cw[static_cast<std::size_t>(plan.rotor_of_motor[k])], table.motors[k].order) << "motor " << k + 1;
    }
  }
  // hamr's own airframes are numbered clockwise from the front: 1 .. n.
  const std::vector<int> octo =
      autopilot::clockwise_testing_order(compile_airframe_file(test::airframe_path("octo_ppnnppnn")).airframe);
  EXPECT_EQ(octo, (std::vector<int>{1, 2, 3, 4, 5, 6, 7, 8}));
}

// ------------------------------------------------------ Betaflight ------

struct BfFrame {
  const char* mixer;
  Mix table;
  double tolerance;
};
Mix table_rows(std::initializer_list<std::array<double, 4>> r) {
  Mix M(static_cast<Eigen::Index>(r.size()), 4);
  Eigen::Index i = 0;
  for (const auto& row : r) M.row(i++) << row[0], row[1], row[2], row[3];
  return M;
}
const std::map<std::string, BfFrame>& betaflight_tables() {
  static const std::map<std::string, BfFrame> t = {
      {"stock_quad_x", {"QUADX", table_rows({{1, -1, 1, -1}, {1, -1, -1, 1}, {1, 1, 1, 1}, {1, 1, -1, -1}}), 5e-7}},
      {"quad_plus", {"QUADP", table_rows({{1, 0, 1, -1}, {1, -1, 0, 1}, {1, 1, 0, 1}, {1, 0, -1, -1}}), 5e-7}},
      {"stock_hexa_x",
       {"HEX6X",
        table_rows({{1, -0.5, 0.866025, 1},
                    {1, -0.5, -0.866025, 1},
                    {1, 0.5, 0.866025, -1},
                    {1, 0.5, -0.866025, -1},
                    {1, -1, 0, -1},
                    {1, 1, 0, 1}}),
        1e-6}},
      {"octo_x",
       {"OCTOFLATP",
        table_rows({{1, 0.707107, -0.707107, 1},
                    {1, -0.707107, -0.707107, 1},
                    {1, -0.707107, 0.707107, 1},
                    {1, 0.707107, 0.707107, 1},
                    {1, 0, -1, -1},
                    {1, -1, 0, -1},
                    {1, 0, 1, -1},
                    {1, 1, 0, -1}}),
        1e-6}},
      {"stock_x8",
       {"OCTOX8",
        table_rows({{1, -1, 1, -1},
                    {1, -1, -1, 1},
                    {1, 1, 1, 1},
                    {1, 1, -1, -1},
                    {1, -1, 1, 1},
                    {1, -1, -1, -1},
                    {1, 1, 1, -1},
                    {1, 1, -1, 1}}),
        5e-7}},
  };
  return t;
}

/// The commented mmix equivalent of a built-in mixer ("#   mmix i t r p y").
Mix commented_mmix(const std::string& text) {
  const std::regex re(R"(^#\s+mmix (\d+) ([-0-9.]+) ([-0-9.]+) ([-0-9.]+) ([-0-9.]+)$)");
  std::vector<Eigen::Vector4d> r;
  for (const std::string& line : test::lines_of(text)) {
    std::smatch m;
    if (std::regex_match(line, m, re))
      r.emplace_back(std::stod(m[2]), std::stod(m[3]), std::stod(m[4]), std::stod(m[5]));
  }
  Mix M(static_cast<Eigen::Index>(r.size()), 4);
  for (std::size_t i = 0; i < r.size(); ++i) M.row(static_cast<Eigen::Index>(i)) = r[i].transpose();
  return M;
}

std::vector<std::string> cli_commands(const std::string& text) {
  std::vector<std::string> c;
  for (const std::string& line : test::lines_of(text)) {
    if (line.rfind("#", 0) != 0) c.push_back(line);
  }
  return c;
}

TEST(StockFrames, BetaflightIsItsBuiltInMixer) {
  for (const auto& [name, frame] : betaflight_tables()) {
    SCOPED_TRACE(name);
    const CompiledAirframe c = compile_named(name);
    const std::string text = autopilot::betaflight_cli(c, stock_order());
    EXPECT_EQ(cli_commands(text),
              (std::vector<std::string>{std::string("mixer ") + frame.mixer, "set yaw_motors_reversed = OFF", "save"}));
    const Mix M = commented_mmix(text);
    ASSERT_EQ(M.rows(), frame.table.rows());
    EXPECT_LT((M - frame.table).cwiseAbs().maxCoeff(), frame.tolerance) << "hamr\n" << M;
  }
}

TEST(StockFrames, BetaflightY6IsDocumentedNotCopied) {
  // mixerY6 (MultiWii): REAR {1, 0, 1.333333, 1}, RIGHT {1, -1, -0.666667, -1}, LEFT {1, 1, -0.666667, -1},
  // UNDER_REAR {1, 0, 1.333333, -1}, UNDER_RIGHT {1, -1, -0.666667, 1}, UNDER_LEFT {1, 1, -0.666667, 1}: roll and
  // pitch are scaled apart. The export is in Y6's motor order with the geometry's mix: each column parallel to the
  // table's (roll 0.866 of it, pitch 0.75 of it), throttle and yaw equal.
  const Mix y6 = table_rows({{1, 0, 1.333333, 1},
                             {1, -1, -0.666667, -1},
                             {1, 1, -0.666667, -1},
                             {1, 0, 1.333333, -1},
                             {1, -1, -0.666667, 1},
                             {1, 1, -0.666667, 1}});
  const std::string text = autopilot::betaflight_cli(compile_airframe_file(stock_data_path("stock_y6")), stock_order());
  EXPECT_NE(text.find("scales roll and pitch apart"), std::string::npos);
  const Mix M = test::read_betaflight(text);
  ASSERT_EQ(M.rows(), 6);
  EXPECT_LT((M.col(0) - y6.col(0)).cwiseAbs().maxCoeff(), 5e-7);
  EXPECT_LT((M.col(1) - std::sqrt(3.0) / 2.0 * y6.col(1)).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_LT((M.col(2) - 0.75 * y6.col(2)).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_LT((M.col(3) - y6.col(3)).cwiseAbs().maxCoeff(), 5e-7);
}

// ------------------------------------------------- mirrored, custom ------

TEST(StockFrames, MirroredSpinsAreRefusedUnlessAsked) {
  // airframes/quad_x.urdf: rotor 1 front-right 'cw', the mirror of every autopilot's quad X.
  const std::string path = test::airframe_path("quad_x");
  const CompiledAirframe c = compile_airframe_file(path);
  for (Autopilot ap : {Autopilot::PX4, Autopilot::ArduPilot, Autopilot::Betaflight}) {
    SCOPED_TRACE(autopilot::to_string(ap));
    const InputError e = test::expect_input_error([&] { autopilot::export_airframe(c, ap, stock_order()); });
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.element(), "--motor-order stock");
    EXPECT_NE(e.problem().find("the spins are the mirror of"), std::string::npos) << e.problem();
    EXPECT_NO_THROW(autopilot::export_airframe(c, ap));  // the URDF's order: no stock frame claimed
  }
  // Asked: PX4 in its order, rotor 1 (front right) motor 1, rotor 3 (rear left) motor 2, 4 motor 3, 2 motor 4,
  // every KM the opposite of quad_x.toml's.
  const std::string px4 = autopilot::px4_parameters(c, stock_order(true));
  EXPECT_EQ(motor_table(px4).rotor_of_motor, (std::vector<int>{1, 3, 4, 2}));
  const test::Px4File f = test::read_px4(px4);
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(f.value.at("CA_ROTOR" + std::to_string(k) + "_KM") > 0, !px4_tables().at("stock_quad_x")[k].ccw);
  }
  // ArduPilot has the mirror built in: QUAD H ("same as X but motors spin in opposite directions"):
  // {45, CW, 1}, {-135, CW, 3}, {-45, CCW, 4}, {135, CCW, 2}.
  const auto ap = autopilot::export_airframe(c, Autopilot::ArduPilot, stock_order(true));
  ASSERT_EQ(ap.size(), 1u);
  const std::map<std::string, int> p = read_ardupilot_parm(ap[0].text);
  EXPECT_EQ(p.at("FRAME_CLASS"), 1);
  EXPECT_EQ(p.at("FRAME_TYPE"), 3);
  int init_count = 0;
  std::vector<int> order;
  const Mix M = test::read_ardupilot(autopilot::ardupilot_script(c, stock_order(true)), init_count, order);
  const ApFrame h{1, 3, false, {{45, CW, 0, 1}, {-135, CW, 0, 3}, {-45, CCW, 0, 4}, {135, CCW, 0, 2}}};
  EXPECT_LT((M - ardupilot_mix(h)).cwiseAbs().maxCoeff(), 1e-6) << M;
  // Betaflight: mixerQuadX with yaw_motors_reversed = ON (props out).
  const std::string bf = autopilot::betaflight_cli(c, stock_order(true));
  EXPECT_EQ(cli_commands(bf), (std::vector<std::string>{"mixer QUADX", "set yaw_motors_reversed = ON", "save"}));
  const Mix B = commented_mmix(bf);  // with OFF: the table's yaw reversed
  Mix quadx = betaflight_tables().at("stock_quad_x").table;
  quadx.col(3) *= -1.0;
  EXPECT_LT((B - quadx).cwiseAbs().maxCoeff(), 5e-7) << B;
  // The CLI: exit 2, one line, nothing written; --mirrored-spins writes.
  test::TempDir tmp;
  const auto out = tmp / "out";
  test::expect_bad_input(test::hamr_cli({"export", path, "-f", "px4", "-o", out.string()}, tmp),
                         "hamr: error: " + path + ": --motor-order stock: " +
                             test::expect_input_error([&] { autopilot::px4_parameters(c, stock_order()); }).problem() +
                             "\n",
                         out);
  EXPECT_EQ(test::hamr_cli({"export", path, "-f", "px4", "-o", out.string(), "--mirrored-spins"}, tmp).status, 0);
  EXPECT_EQ(test::hamr_cli({"export", path, "-f", "px4", "-o", out.string(), "--motor-order", "urdf"}, tmp).status, 0);
}

TEST(StockFrames, BetaflightOctoXAndHexaPlusSpinTheOtherWay) {
  // Betaflight's mixerOctoFlatX and mixerHex6P spin opposite to PX4's and ArduPilot's octo X and hexa +.
  for (const char* name : {"stock_octo_x", "hexa_pnpnpn"}) {
    SCOPED_TRACE(name);
    const std::string path = std::string(name) == "hexa_pnpnpn" ? test::airframe_path(name) : stock_data_path(name);
    const CompiledAirframe c = compile_airframe_file(path);
    EXPECT_NO_THROW(autopilot::px4_parameters(c, stock_order()));
    EXPECT_NO_THROW(autopilot::ardupilot_parameters(c, stock_order()));
    test::expect_input_error([&] { autopilot::betaflight_cli(c, stock_order()); });
  }
  // Asked: mixer OCTOFLATX with yaw_motors_reversed = ON; its table has 0.414178 where the geometry gives
  // tan 22.5 deg = 0.414214 (hence 4e-5).
  const Mix flatx = table_rows({{1, 1, -0.414178, 1},
                                {1, -0.414178, -1, 1},
                                {1, -1, 0.414178, 1},
                                {1, 0.414178, 1, 1},
                                {1, 0.414178, -1, -1},
                                {1, -1, -0.414178, -1},
                                {1, -0.414178, 1, -1},
                                {1, 1, 0.414178, -1}});
  const std::string bf =
      autopilot::betaflight_cli(compile_airframe_file(stock_data_path("stock_octo_x")), stock_order(true));
  EXPECT_EQ(cli_commands(bf), (std::vector<std::string>{"mixer OCTOFLATX", "set yaw_motors_reversed = ON", "save"}));
  Mix expected = flatx;
  expected.col(3) *= -1.0;
  EXPECT_LT((commented_mmix(bf) - expected).cwiseAbs().maxCoeff(), 4e-5);
}

TEST(StockFrames, CustomAirframeKeepsTheUrdfOrderWithTheTable) {
  const CompiledAirframe c = compile_airframe_file(test::airframe_path("octo_ppnnppnn"));
  for (Autopilot ap : {Autopilot::PX4, Autopilot::ArduPilot, Autopilot::Betaflight}) {
    SCOPED_TRACE(autopilot::to_string(ap));
    const auto files = autopilot::export_airframe(c, ap, stock_order());
    EXPECT_NE(files[0].text.find("Custom airframe: not one of"), std::string::npos);
    EXPECT_EQ(motor_table(files[0].text).rotor_of_motor, (std::vector<int>{1, 2, 3, 4, 5, 6, 7, 8}));
  }
  const auto ap = autopilot::export_airframe(c, Autopilot::ArduPilot, stock_order());
  ASSERT_EQ(ap.size(), 2u);
  const std::map<std::string, int> p = read_ardupilot_parm(ap[0].text);
  EXPECT_EQ(p.at("FRAME_CLASS"), 15);
  EXPECT_EQ(p.at("SCR_ENABLE"), 1);
  EXPECT_EQ(p.count("FRAME_TYPE"), 0u);
  EXPECT_EQ(ap[1].file_name, "octo_ppnnppnn_ardupilot.lua");
}

// ------------------------------------------ the decision itself ------

Airframe moved(const Airframe& a, int rotor, double fraction_of_arm) {
  Airframe b = a;
  Rotor& r = b.rotors[static_cast<std::size_t>(rotor)];
  const Eigen::Vector3d radial(r.position.x(), r.position.y(), 0.0);
  r.position += fraction_of_arm * radial;  // radially outward by that fraction of the arm
  b.finalize();
  return b;
}

TEST(StockFrames, ToleranceAndPrecisionAreReported) {
  const Airframe a = compile_airframe_file(stock_data_path("stock_quad_x")).airframe;
  const autopilot::StockMatch exact = autopilot::match_stock_frame(a, Autopilot::PX4);
  ASSERT_NE(exact.frame, nullptr);
  EXPECT_TRUE(exact.exact) << exact.deviation;  // repr-rounded coordinates: within the data's precision
  const autopilot::StockMatch near = autopilot::match_stock_frame(moved(a, 0, 0.004), Autopilot::PX4);
  ASSERT_NE(near.frame, nullptr);
  EXPECT_FALSE(near.exact);
  EXPECT_GT(near.deviation, 0.001);
  const autopilot::StockMatch far = autopilot::match_stock_frame(moved(a, 0, 0.03), Autopilot::PX4);
  EXPECT_EQ(far.frame, nullptr);
  EXPECT_FALSE(far.boundary);
  EXPECT_NE(far.why_not.find("beyond the tolerance"), std::string::npos) << far.why_not;
  // Rotor 1 moved so that the deviation is the tolerance itself: on the boundary, not a match.
  Airframe edge = a;
  const double arm = 0.225;
  // Moving one rotor by d changes the mean arm too: solve for the deviation of that rotor = tolerance.
  // deviation(d) = |(1 + d) / (1 + d/4) - 1| = (3d/4) / (1 + d/4) for the moved rotor (the others: d/4/(1+d/4)).
  const double d = autopilot::kStockTolerance / (0.75 - autopilot::kStockTolerance / 4.0);
  edge = moved(a, 0, d);
  const autopilot::StockMatch b = autopilot::match_stock_frame(edge, Autopilot::PX4);
  EXPECT_EQ(b.frame, nullptr);
  EXPECT_TRUE(b.boundary) << b.deviation << " arm " << arm;
  EXPECT_NE(b.why_not.find("on the tolerance"), std::string::npos) << b.why_not;
}

TEST(StockFrames, SymmetricInputsGiveSymmetricAnswers) {
  // The same quad X numbered from any rotor (a cyclic relabelling) is the same frame, each place on the same motor.
  const Airframe a = compile_airframe_file(stock_data_path("stock_quad_x")).airframe;
  for (int shift = 0; shift < 4; ++shift) {
    Airframe b = a;
    for (int i = 0; i < 4; ++i)
      b.rotors[static_cast<std::size_t>(i)] = a.rotors[static_cast<std::size_t>((i + shift) % 4)];
    b.finalize();
    for (Autopilot ap : {Autopilot::PX4, Autopilot::ArduPilot, Autopilot::Betaflight}) {
      const autopilot::StockMatch m = autopilot::match_stock_frame(b, ap);
      ASSERT_NE(m.frame, nullptr);
      const autopilot::StockMatch m0 = autopilot::match_stock_frame(a, ap);
      for (int k = 0; k < 4; ++k) {
        const int rb = m.rotor_of_motor[static_cast<std::size_t>(k)],
                  ra = m0.rotor_of_motor[static_cast<std::size_t>(k)];
        EXPECT_EQ(b.rotors[static_cast<std::size_t>(rb)].position, a.rotors[static_cast<std::size_t>(ra)].position);
      }
    }
  }
  // The mirror image (y -> -y) of a stock quad X has every spin mirrored: the same verdict for every autopilot.
  Airframe mirror = a;
  for (Rotor& r : mirror.rotors) r.position.y() = -r.position.y();
  mirror.finalize();
  for (Autopilot ap : {Autopilot::PX4, Autopilot::ArduPilot, Autopilot::Betaflight}) {
    const autopilot::StockMatch m = autopilot::match_stock_frame(mirror, ap);
    ASSERT_NE(m.frame, nullptr);
    EXPECT_TRUE(m.mirrored);
  }
}

TEST(StockFrames, ParsesTheMotorOrder) {
  EXPECT_EQ(autopilot::parse_motor_order("stock"), autopilot::MotorOrder::Stock);
  EXPECT_EQ(autopilot::parse_motor_order("urdf"), autopilot::MotorOrder::Urdf);
  const InputError e = test::expect_input_error([] { autopilot::parse_motor_order("px4"); });
  EXPECT_EQ(e.element(), "--motor-order px4");
}

}  // namespace
}  // namespace hamr
