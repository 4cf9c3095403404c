#include "hamr/autopilot/stock_frames.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <string>

#include "export_text.hpp"
#include "hamr/core/error.hpp"

namespace hamr::autopilot {
namespace {

constexpr Spin CW = Spin::CW;
constexpr Spin CCW = Spin::CCW;
constexpr Level S = Level::Single;
constexpr Level U = Level::Upper;
constexpr Level L = Level::Lower;

// PX4: the motor order and spins of its multirotor geometries
// (src/lib/mixer/MultirotorMixer/geometries/quad_x.toml, quad_plus.toml,
// hex_x.toml, hex_plus.toml, octa_x.toml, octa_plus.toml, octa_cox.toml,
// hex_cox.toml), which its airframes 4001 ... 12001 keep as motor 1 .. n.
// Positions there are FRD (y right): the clockwise angle is atan2(y, x).
std::vector<StockFrame> px4_frames() {
  const Autopilot P = Autopilot::PX4;
  const char* src = "PX4 src/lib/mixer/MultirotorMixer/geometries/";
  return {
      {P,
       "quad X",
       "SYS_AUTOSTART 4001 (Generic Quadcopter)",
       src,
       -1,
       -1,
       "",
       true,
       false,
       {{45, CCW, S, 0}, {-135, CCW, S, 0}, {-45, CW, S, 0}, {135, CW, S, 0}}},
      {P,
       "quad +",
       "SYS_AUTOSTART 5001 (Generic Quadcopter +)",
       src,
       -1,
       -1,
       "",
       true,
       false,
       {{90, CCW, S, 0}, {-90, CCW, S, 0}, {0, CW, S, 0}, {180, CW, S, 0}}},
      {P,
       "hexa X",
       "SYS_AUTOSTART 6001 (Generic Hexarotor x)",
       src,
       -1,
       -1,
       "",
       true,
       false,
       {{90, CW, S, 0}, {-90, CCW, S, 0}, {-30, CW, S, 0}, {150, CCW, S, 0}, {30, CCW, S, 0}, {-150, CW, S, 0}}},
      {P,
       "hexa +",
       "SYS_AUTOSTART 7001 (Generic Hexarotor +)",
       src,
       -1,
       -1,
       "",
       true,
       false,
       {{0, CW, S, 0}, {180, CCW, S, 0}, {-120, CW, S, 0}, {60, CCW, S, 0}, {-60, CCW, S, 0}, {120, CW, S, 0}}},
      {P,
       "octo X",
       "SYS_AUTOSTART 8001 (Generic Octocopter x)",
       src,
       -1,
       -1,
       "",
       true,
       false,
       {{22.5, CW, S, 0},
        {-157.5, CW, S, 0},
        {67.5, CCW, S, 0},
        {157.5, CCW, S, 0},
        {-22.5, CCW, S, 0},
        {-112.5, CCW, S, 0},
        {-67.5, CW, S, 0},
        {112.5, CW, S, 0}}},
      {P,
       "octo +",
       "SYS_AUTOSTART 9001 (Generic Octocopter +)",
       src,
       -1,
       -1,
       "",
       true,
       false,
       {{0, CW, S, 0},
        {180, CW, S, 0},
        {45, CCW, S, 0},
        {135, CCW, S, 0},
        {-45, CCW, S, 0},
        {-135, CCW, S, 0},
        {-90, CW, S, 0},
        {90, CW, S, 0}}},
      {P,
       "coaxial X8",
       "SYS_AUTOSTART 12001 (Generic Octo coaxial)",
       src,
       -1,
       -1,
       "",
       true,
       false,
       {{45, CCW, U, 0},
        {-45, CW, U, 0},
        {-135, CCW, U, 0},
        {135, CW, U, 0},
        {-45, CCW, L, 0},
        {45, CW, L, 0},
        {135, CCW, L, 0},
        {-135, CW, L, 0}}},
      {P,
       "Y6",
       "SYS_AUTOSTART 11001 (Generic Hexarotor coaxial)",
       src,
       -1,
       -1,
       "",
       true,
       false,
       {{60, CW, U, 0}, {60, CCW, L, 0}, {180, CW, U, 0}, {180, CCW, L, 0}, {-60, CW, U, 0}, {-60, CCW, L, 0}}},
  };
}

// ArduPilot: libraries/AP_Motors/AP_MotorsMatrix.cpp setup_quad_matrix,
// setup_hexa_matrix, setup_octa_matrix, setup_octaquad_matrix,
// setup_y6_matrix (angle, AP_MOTORS_MATRIX_YAW_FACTOR_CW/CCW, testing
// order); FRAME_CLASS / FRAME_TYPE: AP_Motors_Class.h. The source does not
// say which rotor of a coaxial pair is on top: the X8 numbering and spins
// are PX4's octa_cox (upper 1-4), Y6B's comment says its top motors spin
// clockwise.
std::vector<StockFrame> ardupilot_frames() {
  const Autopilot A = Autopilot::ArduPilot;
  const char* src = "ArduPilot libraries/AP_Motors/AP_MotorsMatrix.cpp";
  return {
      {A,
       "quad X",
       "FRAME_CLASS 1 (QUAD), FRAME_TYPE 1 (X)",
       src,
       1,
       1,
       "",
       true,
       false,
       {{45, CCW, S, 1}, {-135, CCW, S, 3}, {-45, CW, S, 4}, {135, CW, S, 2}}},
      {A,
       "quad +",
       "FRAME_CLASS 1 (QUAD), FRAME_TYPE 0 (PLUS)",
       src,
       1,
       0,
       "",
       true,
       false,
       {{90, CCW, S, 2}, {-90, CCW, S, 4}, {0, CW, S, 1}, {180, CW, S, 3}}},
      {A,
       "quad H (quad X with every spin reversed)",
       "FRAME_CLASS 1 (QUAD), FRAME_TYPE 3 (H)",
       src,
       1,
       3,
       "",
       true,
       true,
       {{45, CW, S, 1}, {-135, CW, S, 3}, {-45, CCW, S, 4}, {135, CCW, S, 2}}},
      {A,
       "quad PLUSREV (quad + with every spin reversed)",
       "FRAME_CLASS 1 (QUAD), FRAME_TYPE 6 (PLUSREV)",
       src,
       1,
       6,
       "",
       true,
       true,
       {{90, CW, S, 2}, {-90, CW, S, 4}, {0, CCW, S, 1}, {180, CCW, S, 3}}},
      {A,
       "hexa X",
       "FRAME_CLASS 2 (HEXA), FRAME_TYPE 1 (X)",
       src,
       2,
       1,
       "",
       true,
       false,
       {{90, CW, S, 2}, {-90, CCW, S, 5}, {-30, CW, S, 6}, {150, CCW, S, 3}, {30, CCW, S, 1}, {-150, CW, S, 4}}},
      {A,
       "hexa +",
       "FRAME_CLASS 2 (HEXA), FRAME_TYPE 0 (PLUS)",
       src,
       2,
       0,
       "",
       true,
       false,
       {{0, CW, S, 1}, {180, CCW, S, 4}, {-120, CW, S, 5}, {60, CCW, S, 2}, {-60, CCW, S, 6}, {120, CW, S, 3}}},
      {A,
       "octo X",
       "FRAME_CLASS 3 (OCTA), FRAME_TYPE 1 (X)",
       src,
       3,
       1,
       "",
       true,
       false,
       {{22.5, CW, S, 1},
        {-157.5, CW, S, 5},
        {67.5, CCW, S, 2},
        {157.5, CCW, S, 4},
        {-22.5, CCW, S, 8},
        {-112.5, CCW, S, 6},
        {-67.5, CW, S, 7},
        {112.5, CW, S, 3}}},
      {A,
       "octo +",
       "FRAME_CLASS 3 (OCTA), FRAME_TYPE 0 (PLUS)",
       src,
       3,
       0,
       "",
       true,
       false,
       {{0, CW, S, 1},
        {180, CW, S, 5},
        {45, CCW, S, 2},
        {135, CCW, S, 4},
        {-45, CCW, S, 8},
        {-135, CCW, S, 6},
        {-90, CW, S, 7},
        {90, CW, S, 3}}},
      {A,
       "coaxial X8",
       "FRAME_CLASS 4 (OCTAQUAD), FRAME_TYPE 1 (X)",
       src,
       4,
       1,
       "",
       true,
       false,
       {{45, CCW, U, 1},
        {-45, CW, U, 7},
        {-135, CCW, U, 5},
        {135, CW, U, 3},
        {-45, CCW, L, 8},
        {45, CW, L, 2},
        {135, CCW, L, 4},
        {-135, CW, L, 6}}},
      {A,
       "Y6",
       "FRAME_CLASS 5 (Y6), FRAME_TYPE 10 (Y6B)",
       src,
       5,
       10,
       "",
       true,
       false,
       {{60, CW, U, 1}, {60, CCW, L, 2}, {180, CW, U, 3}, {180, CCW, L, 4}, {-60, CW, U, 5}, {-60, CCW, L, 6}}},
  };
}

// Betaflight: src/main/flight/mixer_init.c (mixerQuadX, mixerQuadP,
// mixerHex6X, mixerHex6P, mixerY6, mixerOctoX8, mixerOctoFlatP,
// mixerOctoFlatX; yaw -1 = CW as mixerY4 says), mixer names of
// src/main/cli/cli.c mixerNames. The arm angle of a row: roll = y, pitch = -x
// (autopilot_frames.hpp).
std::vector<StockFrame> betaflight_frames() {
  const Autopilot B = Autopilot::Betaflight;
  const char* src = "Betaflight src/main/flight/mixer_init.c";
  return {
      {B,
       "quad X",
       "mixer QUADX",
       src,
       -1,
       -1,
       "QUADX",
       true,
       false,
       {{135, CW, S, 0}, {45, CCW, S, 0}, {-135, CCW, S, 0}, {-45, CW, S, 0}}},
      {B,
       "quad +",
       "mixer QUADP",
       src,
       -1,
       -1,
       "QUADP",
       true,
       false,
       {{180, CW, S, 0}, {90, CCW, S, 0}, {-90, CCW, S, 0}, {0, CW, S, 0}}},
      {B,
       "hexa X",
       "mixer HEX6X",
       src,
       -1,
       -1,
       "HEX6X",
       true,
       false,
       {{150, CCW, S, 0}, {30, CCW, S, 0}, {-150, CW, S, 0}, {-30, CW, S, 0}, {90, CW, S, 0}, {-90, CCW, S, 0}}},
      {B,
       "hexa +",
       "mixer HEX6",
       src,
       -1,
       -1,
       "HEX6",
       true,
       false,
       {{120, CCW, S, 0}, {60, CW, S, 0}, {-120, CCW, S, 0}, {-60, CW, S, 0}, {0, CCW, S, 0}, {180, CW, S, 0}}},
      {B,
       "octo X",
       "mixer OCTOFLATX",
       src,
       -1,
       -1,
       "OCTOFLATX",
       true,
       false,
       {{-67.5, CCW, S, 0},
        {22.5, CCW, S, 0},
        {112.5, CCW, S, 0},
        {-157.5, CCW, S, 0},
        {-22.5, CW, S, 0},
        {67.5, CW, S, 0},
        {157.5, CW, S, 0},
        {-112.5, CW, S, 0}}},
      {B,
       "octo +",
       "mixer OCTOFLATP",
       src,
       -1,
       -1,
       "OCTOFLATP",
       true,
       false,
       {{-45, CCW, S, 0},
        {45, CCW, S, 0},
        {135, CCW, S, 0},
        {-135, CCW, S, 0},
        {0, CW, S, 0},
        {90, CW, S, 0},
        {180, CW, S, 0},
        {-90, CW, S, 0}}},
      {B,
       "coaxial X8",
       "mixer OCTOX8",
       src,
       -1,
       -1,
       "OCTOX8",
       true,
       false,
       {{135, CW, U, 0},
        {45, CCW, U, 0},
        {-135, CCW, U, 0},
        {-45, CW, U, 0},
        {135, CCW, L, 0},
        {45, CW, L, 0},
        {-135, CW, L, 0},
        {-45, CCW, L, 0}}},
      {B,
       "Y6",
       "mixer Y6",
       src,
       -1,
       -1,
       "Y6",
       false,
       false,
       {{180, CCW, U, 0}, {60, CW, U, 0}, {-60, CW, U, 0}, {180, CW, L, 0}, {60, CCW, L, 0}, {-60, CCW, L, 0}}},
  };
}

std::string list1(const std::vector<int>& v) {  // 0-based -> "{1,3}"
  std::string s = "{";
  for (std::size_t k = 0; k < v.size(); ++k) {
    if (k > 0) s += ',';
    s += std::to_string(v[k] + 1);
  }
  return s + "}";
}

/// One frame tried: assignment, deviation, spin relation.
struct Trial {
  bool assigned = false;
  std::vector<int> motor_of_rotor, rotor_of_motor;
  double deviation = 0.0;
  bool all_equal = false, all_opposite = false;
  std::vector<int> spin_differs;  ///< rotors (0-based)
  std::vector<int> level_swapped;
  std::string problem;
};

Trial try_frame(const Airframe& a, const StockFrame& f, double common_dev, double arm) {
  Trial t;
  const int n = a.rotor_count();
  bool coax = false;
  for (const StockMotor& m : f.motors) coax = coax || m.level != Level::Single;
  t.motor_of_rotor.assign(static_cast<std::size_t>(n), -1);
  t.rotor_of_motor.assign(static_cast<std::size_t>(n), -1);
  double dev = common_dev;
  for (int i = 0; i < n; ++i) {
    const Rotor& r = a.rotors[static_cast<std::size_t>(i)];
    const Eigen::Vector2d p = (r.position - a.com).head<2>() / arm;
    double best = 1e300;
    for (const StockMotor& m : f.motors) best = std::min(best, (stock_position(m) - p).norm());
    int chosen = -1;
    for (int j = 0; j < n; ++j) {
      const StockMotor& m = f.motors[static_cast<std::size_t>(j)];
      if ((stock_position(m) - p).norm() > best + kStockPrecision) continue;  // not at the nearest place
      if (coax && m.spin != r.spin) continue;                                 // a coaxial pair: by spin
      chosen = j;
      break;
    }
    if (chosen < 0) {
      t.problem = "rotor " + std::to_string(i + 1) + ": no motor of that spin at its place";
      return t;
    }
    if (t.rotor_of_motor[static_cast<std::size_t>(chosen)] >= 0) {
      t.problem = "rotors " + std::to_string(t.rotor_of_motor[static_cast<std::size_t>(chosen)] + 1) + " and " +
                  std::to_string(i + 1) + " both at the place of motor " + std::to_string(chosen + 1);
      return t;
    }
    t.rotor_of_motor[static_cast<std::size_t>(chosen)] = i;
    t.motor_of_rotor[static_cast<std::size_t>(i)] = chosen;
    dev = std::max(dev, best);
  }
  t.assigned = true;
  t.deviation = dev;
  int equal = 0;
  for (int i = 0; i < n; ++i) {
    const StockMotor& m = f.motors[static_cast<std::size_t>(t.motor_of_rotor[static_cast<std::size_t>(i)])];
    if (m.spin == a.rotors[static_cast<std::size_t>(i)].spin) {
      ++equal;
    } else {
      t.spin_differs.push_back(i);
    }
  }
  t.all_equal = equal == n;
  t.all_opposite = equal == 0;
  if (coax) {  // levels: the higher rotor of the pair at one stock place is the upper one
    for (int j = 0; j < n; ++j) {
      const StockMotor& m = f.motors[static_cast<std::size_t>(j)];
      for (int k = 0; k < n; ++k) {
        const StockMotor& o = f.motors[static_cast<std::size_t>(k)];
        if (k == j || (stock_position(o) - stock_position(m)).norm() > kStockPrecision) continue;
        const double zj =
            a.rotors[static_cast<std::size_t>(t.rotor_of_motor[static_cast<std::size_t>(j)])].position.z();
        const double zk =
            a.rotors[static_cast<std::size_t>(t.rotor_of_motor[static_cast<std::size_t>(k)])].position.z();
        if (std::fabs(zj - zk) <= kStockPrecision * arm) continue;  // level not decided by the data
        const Level level = zj > zk ? Level::Upper : Level::Lower;
        if (level != m.level) t.level_swapped.push_back(j);
      }
    }
  }
  return t;
}

bool within(double deviation) { return deviation < kStockTolerance - kStockPrecision; }

}  // namespace

const char* to_string(MotorOrder o) { return o == MotorOrder::Stock ? "stock" : "urdf"; }

MotorOrder parse_motor_order(const std::string& name) {
  if (name == "stock") return MotorOrder::Stock;
  if (name == "urdf") return MotorOrder::Urdf;
  throw InputError("", "--motor-order " + name, "unknown motor order (stock or urdf)");
}

const std::vector<StockFrame>& stock_frames(Autopilot autopilot) {
  static const std::vector<StockFrame> px4 = px4_frames();
  static const std::vector<StockFrame> ardupilot = ardupilot_frames();
  static const std::vector<StockFrame> betaflight = betaflight_frames();
  switch (autopilot) {
    case Autopilot::PX4: return px4;
    case Autopilot::ArduPilot: return ardupilot;
    case Autopilot::Betaflight: return betaflight;
  }
  return px4;
}

Eigen::Vector2d stock_position(const StockMotor& m) {
  const double t = m.angle_deg * std::numbers::pi / 180.0;
  return {std::cos(t), -std::sin(t)};  // clockwise seen from above = negative about z up
}

StockMatch match_stock_frame(const Airframe& a, Autopilot autopilot, bool allow_mirrored) {
  StockMatch out;
  const int n = a.rotor_count();
  // 1. vertical, equal rotors; the mean arm length.
  double common = 0.0, arm = 0.0, u = 0.0, kappa = 0.0;
  std::string common_problem;
  for (const Rotor& r : a.rotors) {
    arm += (r.position - a.com).head<2>().norm() / n;
    u += r.u_max / n;
    kappa += r.yaw_ratio / n;
  }
  for (int i = 0; i < n; ++i) {
    const Rotor& r = a.rotors[static_cast<std::size_t>(i)];
    const double tilt = r.axis.z() > 0.0 ? r.axis.head<2>().norm() : 2.0;  // downward: never a stock rotor
    const double d = std::max({tilt, std::fabs(r.u_max / u - 1.0), std::fabs(r.yaw_ratio / kappa - 1.0)});
    if (d > common && d > kStockTolerance && common_problem.empty()) {
      common_problem =
          "rotor " + std::to_string(i + 1) +
          (tilt > kStockTolerance ? " is not vertical" : " differs from the others in thrust or momentConstant");
    }
    common = std::max(common, d);
  }
  if (!(arm > 0.0)) {
    out.why_not = "no arm length";
    return out;
  }
  // 2., 3. every frame of n motors.
  struct Candidate {
    const StockFrame* frame;
    Trial trial;
  };
  std::vector<Candidate> tried;
  for (const StockFrame& f : stock_frames(autopilot)) {
    if (static_cast<int>(f.motors.size()) != n) continue;
    tried.push_back({&f, try_frame(a, f, common, arm)});
  }
  auto accept = [&](const Candidate& c, bool mirrored) {
    out.frame = c.frame;
    out.mirrored = mirrored;
    out.motor_of_rotor = c.trial.motor_of_rotor;
    out.rotor_of_motor = c.trial.rotor_of_motor;
    out.level_swapped = c.trial.level_swapped;
    out.deviation = c.trial.deviation;
    out.exact = c.trial.deviation <= kStockPrecision;
  };
  for (const Candidate& c : tried) {  // a direct match of a plain frame
    if (!c.frame->reversed && c.trial.assigned && c.trial.all_equal && within(c.trial.deviation)) {
      accept(c, false);
      return out;
    }
  }
  for (const Candidate& c : tried) {  // the mirror of a plain frame
    if (c.frame->reversed || !c.trial.assigned || !c.trial.all_opposite || !within(c.trial.deviation)) continue;
    if (allow_mirrored) {  // ArduPilot's own reversed variant, where it has one
      for (const Candidate& r : tried) {
        if (r.frame->reversed && r.trial.assigned && r.trial.all_equal && within(r.trial.deviation)) {
          accept(r, true);
          return out;
        }
      }
    }
    accept(c, true);
    return out;
  }
  // Custom: the closest frame and why it is not that one.
  const Candidate* best = nullptr;
  for (const Candidate& c : tried) {
    if (c.frame->reversed) continue;
    if (best == nullptr || (c.trial.assigned && (!best->trial.assigned || c.trial.deviation < best->trial.deviation))) {
      best = &c;
    }
  }
  if (best == nullptr) {
    out.why_not = std::string("no stock frame of ") + display_name(autopilot) + std::string(" has ") +
                  std::to_string(n) + " motors";
    return out;
  }
  out.closest = best->frame;
  const Trial& t = best->trial;
  if (!t.assigned) {
    out.why_not = t.problem;
  } else {
    out.deviation = t.deviation;
    out.boundary = std::fabs(t.deviation - kStockTolerance) <= kStockPrecision;
    if (t.deviation >= kStockTolerance - kStockPrecision) {
      out.why_not = (common_problem.empty() ? std::string("the rotor positions deviate") : common_problem) +
                    " (deviation " + detail::fixed_text(t.deviation, 6) + (out.boundary ? ", on" : ", beyond") +
                    " the tolerance " + detail::fixed_text(kStockTolerance, 2) +
                    (out.boundary ? " within the data's precision" : "") + ")";
    } else {
      out.why_not = "the spins differ from its spins at rotors " + list1(t.spin_differs);
    }
  }
  return out;
}

std::vector<int> clockwise_testing_order(const Airframe& a) {
  const int n = a.rotor_count();
  std::vector<double> angle(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d r = a.rotors[static_cast<std::size_t>(i)].position - a.com;
    double t = std::atan2(-r.y(), r.x());  // clockwise from the nose seen from above
    if (t < 0.0) t += 2.0 * std::numbers::pi;
    if (t > 2.0 * std::numbers::pi - kStockPrecision) t = 0.0;
    angle[static_cast<std::size_t>(i)] = t;
  }
  std::vector<int> idx(static_cast<std::size_t>(n));
  std::iota(idx.begin(), idx.end(), 0);
  std::stable_sort(idx.begin(), idx.end(), [&](int p, int q) {
    const double ap = angle[static_cast<std::size_t>(p)], aq = angle[static_cast<std::size_t>(q)];
    if (std::fabs(ap - aq) > kStockPrecision) return ap < aq;
    return a.rotors[static_cast<std::size_t>(p)].position.z() > a.rotors[static_cast<std::size_t>(q)].position.z();
  });
  std::vector<int> order(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) order[static_cast<std::size_t>(idx[static_cast<std::size_t>(k)])] = k + 1;
  return order;
}

MotorPlan plan_motors(const Airframe& a, Autopilot autopilot, const ExportOptions& options) {
  MotorPlan plan;
  plan.order = options.motor_order;
  plan.match = match_stock_frame(a, autopilot, options.allow_mirrored);
  plan.rotor_of_motor.resize(static_cast<std::size_t>(a.rotor_count()));
  std::iota(plan.rotor_of_motor.begin(), plan.rotor_of_motor.end(), 0);
  if (plan.order != MotorOrder::Stock || plan.match.frame == nullptr) return plan;
  if (plan.match.mirrored && !options.allow_mirrored) {
    throw InputError(a.source_file, "--motor-order stock",
                     std::string("the spins are the mirror of ") + display_name(autopilot) + "'s " +
                         plan.match.frame->name + ", " + plan.match.frame->builtin +
                         ": every rotor spins the other way, so a stock-wired frame would yaw the wrong way; check "
                         "the URDF's turningDirection, or pass --mirrored-spins to export it in " +
                         display_name(autopilot) + "'s motor order anyway");
  }
  plan.rotor_of_motor = plan.match.rotor_of_motor;
  return plan;
}

Airframe in_motor_order(const Airframe& a, const MotorPlan& plan) {
  Airframe out = a;
  for (std::size_t k = 0; k < plan.rotor_of_motor.size(); ++k) {
    out.rotors[k] = a.rotors[static_cast<std::size_t>(plan.rotor_of_motor[k])];
  }
  out.finalize();
  return out;
}

std::string motor_table_comment(const Airframe& a, Autopilot autopilot, const MotorPlan& plan,
                                const std::string& prefix) {
  std::string s;
  auto line = [&](const std::string& text) { detail::comment_line(s, prefix, text); };
  const StockMatch& m = plan.match;
  const std::string ap = display_name(autopilot);
  const std::string tol = "within " + detail::fixed_text(100.0 * kStockTolerance, 0) +
                          "% of the arm length (positions about the centre of mass), thrust and momentConstant";
  if (m.frame != nullptr) {
    line("Stock frame: this airframe is " + ap + "'s " + m.frame->name + " (" + m.frame->builtin + ", " +
         m.frame->source + "),");
    line(m.exact ? "equal within the data's precision (" + detail::fixed_text(kStockPrecision, 5) + ")."
                 : "deviation " + detail::fixed_text(m.deviation, 6) + ", " + tol + ".");
    if (m.mirrored) {
      line(std::string("Spins: the mirror of ") + ap +
           "'s stock frame (every rotor spins the other way), exported as "
           "asked (--mirrored-spins).");
    }
    if (!m.level_swapped.empty()) {
      line("Coaxial pairs: upper and lower rotors swapped relative to " + ap + "'s diagram at motors " +
           list1(m.level_swapped) + ":");
      line("the mix does not see the height, so it is the same; wire each motor to the rotor of this table.");
    }
  } else {
    line("Custom airframe: not one of " + ap + "'s stock frames" +
         (m.closest ? std::string(" (closest: ") + m.closest->name + ": " + m.why_not + ")" : " (" + m.why_not + ")") +
         ".");
    line("Stock frames are recognised " + tol + ".");
  }
  if (plan.stock()) {
    line("Motor order: " + ap + "'s own (--motor-order stock, the default).");
  } else if (m.frame != nullptr) {
    line("Motor order: the URDF's (--motor-order urdf); --motor-order stock numbers the motors as " + ap + " does.");
  } else {
    line("Motor order: the URDF's (no stock numbering for a custom airframe).");
  }
  std::vector<int> testing;
  if (autopilot == Autopilot::ArduPilot) {
    if (plan.stock()) {
      for (const StockMotor& sm : m.frame->motors) testing.push_back(sm.testing_order);
    } else {
      const std::vector<int> cw = clockwise_testing_order(a);
      for (int r : plan.rotor_of_motor) testing.push_back(cw[static_cast<std::size_t>(r)]);
    }
  }
  const char* output = autopilot == Autopilot::PX4 ? "MAIN" : autopilot == Autopilot::ArduPilot ? "SERVO" : "motor ";
  line(std::string("  URDF rotor  ") + ap + " motor  output" +
       (testing.empty() ? "" : "  testing order (clockwise from the front)"));
  for (std::size_t k = 0; k < plan.rotor_of_motor.size(); ++k) {
    const Rotor& r = a.rotors[static_cast<std::size_t>(plan.rotor_of_motor[k])];
    auto padded = [](const std::string& text, std::size_t width) {
      return std::string(text.size() < width ? width - text.size() : 0, ' ') + text;
    };
    std::string row = "  " + padded(std::to_string(r.number), 10) + "  " +
                      padded(std::to_string(k + 1), ap.size() + 6) + "  " + output + std::to_string(k + 1);
    if (!testing.empty())
      row += padded(std::to_string(testing[k]),
                    8 - std::min<std::size_t>(8, std::to_string(k + 1).size() + std::string(output).size()) + 2 + 2);
    line(row);
  }
  return s;
}

}  // namespace hamr::autopilot
