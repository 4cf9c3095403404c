#include "hamr/mission/run_ulog.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <limits>
#include <stdexcept>

#include "hamr/control/cascade_controller.hpp"
#include "hamr/core/error.hpp"
#include "hamr/core/escape.hpp"
#include "hamr/core/input_limits.hpp"
#include "hamr/core/number.hpp"
#include "hamr/flightlog/px4_topics.hpp"
#include "hamr/flightlog/ulog_writer.hpp"

namespace hamr::mission {
namespace {

using flightlog::FieldRef;
using flightlog::LogLevel;
using flightlog::Row;
using flightlog::UlogWriter;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// A mission time as a ULog timestamp [us].
std::uint64_t us(double t) { return static_cast<std::uint64_t>(std::llround(std::max(t, 0.0) * 1e6)); }

/// hamr's own topics (docs/assess.md).
flightlog::Format hamr_fault_status() {
  return flightlog::parse_format(
      "hamr_fault_status:uint64_t timestamp;float[12] effectiveness;uint16_t injected_mask;uint16_t declared_mask;"
      "uint16_t diagnosed_mask;uint8_t[2] _padding0;");
}
flightlog::Format hamr_reliability() {
  return flightlog::parse_format(
      "hamr_reliability:uint64_t timestamp;float[12] reliability;float system_reliability;uint8_t[4] _padding0;");
}

/// PX4's ver_sw_release of "MAJOR.MINOR.PATCH": 0xMMmmpp followed by 0xFF (a release).
std::optional<std::uint32_t> release_number(const std::string& version) {
  unsigned a = 0, b = 0, c = 0;
  char tail = 0;
  if (std::sscanf(version.c_str(), "%3u.%3u.%3u%c", &a, &b, &c, &tail) != 3 || a > 255 || b > 255 || c > 255) {
    return std::nullopt;
  }
  return (a << 24) | (b << 16) | (c << 8) | 0xFFu;
}

std::string rotors_text(RotorSet s) {
  std::string out;
  for (int i : numbers(s)) out += (out.empty() ? "" : ", ") + std::to_string(i);
  return "{" + out + "}";
}

/// One subscription: its id, a reusable row and its field references.
struct Topic {
  Topic(UlogWriter& w, const std::string& name)
      : id(w.subscribe(name)), row(w.row(id)), timestamp(row.field("timestamp")) {}
  FieldRef field(const std::string& path) const { return row.field(path); }
  void put(UlogWriter& w, std::uint64_t t) {
    row.set_uint(timestamp, t);
    w.append(row);
  }
  std::uint16_t id;
  Row row;
  FieldRef timestamp;
};

/// The writer of one run's log.
class RunLog {
 public:
  RunLog(const RunResult& r, const MissionModel& model, const RunUlogOptions& o)
      : r_(r), tr_(r.trace), n_(tr_.rotors), u_max_(model.airframe.airframe.u_max()), w_(0) {
    const MissionConfig& m = model.config;
    const Airframe& af = model.airframe.airframe;
    w_.add_info("sys_name", "hamr");
    w_.add_info("ver_sw", o.version);
    if (const auto release = release_number(o.version))
      w_.add_info("ver_sw_release", flightlog::InfoValue::of(*release));
    w_.add_info("sys_airframe", af.name);
    w_.add_info("hamr_mission", m.file);
    w_.add_info("hamr_scenario", r.scenario);
    w_.add_info("hamr_case", r.case_name);
    for (const auto& [name, value] : o.parameters) w_.add_parameter(name, value);
    for (const flightlog::Format& f : flightlog::px4::all_formats()) w_.add_format(f);
    w_.add_format(hamr_fault_status());
    w_.add_format(hamr_reliability());
    for (const ScenarioConfig& s : m.scenarios) {
      if (s.name == r.scenario) faults_ = s.faults;
    }
    xi_ = Eigen::VectorXd::Ones(n_);
  }

  std::string write() {
    Topic armed(w_, "actuator_armed"), land(w_, "vehicle_land_detected"), motors(w_, "actuator_motors"),
        position(w_, "vehicle_local_position"), attitude(w_, "vehicle_attitude"),
        detector(w_, "failure_detector_status"), faults(w_, "hamr_fault_status"), health(w_, "hamr_reliability");
    const std::size_t N = tr_.samples();
    const double t_end = static_cast<double>(N) * tr_.dt;

    w_.log(LogLevel::Info, 0,
           "hamr: scenario '" + printable(r_.scenario) + "', case '" + printable(r_.case_name) + "': take-off");
    set_flags(armed, {"armed", "prearmed", "ready_to_arm"}, true);
    armed.put(w_, 0);
    set_flags(land, {"landed", "maybe_landed", "ground_contact"}, false);
    land.put(w_, 0);
    put_detector(detector, 0, 0);
    put_faults(faults, 0);

    // The flight in time order: faults and FDD changes, the reliability
    // samples, then the inner sample itself.
    std::size_t next_fault = 0, next_fdd = 0, next_health = 0;
    const FieldRef control = motors.field("control[0]");
    for (std::size_t k = 0; k < N; ++k) {
      const std::uint64_t t = us(grid_time(static_cast<double>(k + 1) * tr_.dt));
      for (;;) {
        const std::uint64_t tf = next_fault < faults_.size() ? us(faults_[next_fault].time) : UINT64_MAX;
        const std::uint64_t td = next_fdd < tr_.fdd.size() ? us(tr_.fdd[next_fdd].t) : UINT64_MAX;
        const std::uint64_t th = next_health < r_.samples.size() ? us(r_.samples[next_health].t) : UINT64_MAX;
        const std::uint64_t first = std::min({tf, td, th});
        if (first > t) break;
        if (first == tf) {
          inject(faults_[next_fault++], tf);
          put_faults(faults, tf);
        } else if (first == td) {
          const RunTrace::FddChange& c = tr_.fdd[next_fdd++];
          declare(c, td);
          put_detector(detector, td, c.declared);
          put_faults(faults, td);
        } else {
          put_health(health, r_.samples[next_health++], th);
        }
      }
      const float* u = tr_.u.data() + k * static_cast<std::size_t>(n_);
      const float* x = tr_.state.data() + k * 12;
      for (int i = 0; i < kUlogMotors; ++i) {
        motors.row.set(FieldRef{control.type, control.offset + 4u * static_cast<std::uint32_t>(i)},
                       i < n_ ? u[i] / u_max_(i) : kNaN);
      }
      motors.row.set_uint(motors.field("timestamp_sample"), t);
      motors.put(w_, t);
      put_position(position, x, t);
      put_attitude(attitude, x, t);
    }
    // Samples recorded after the last inner sample (none in a full run).
    for (; next_health < r_.samples.size(); ++next_health)
      put_health(health, r_.samples[next_health], us(r_.samples[next_health].t));

    const std::uint64_t end = us(grid_time(t_end));
    if (r_.lost_control_at) {
      w_.log(LogLevel::Error, us(*r_.lost_control_at),
             "hamr: lost control at " + number_text(*r_.lost_control_at) + " s (" + r_.lost_control_reason + ")");
    }
    set_flags(land, {"landed", "maybe_landed", "ground_contact"}, true);
    land.put(w_, end);
    set_flags(armed, {"armed"}, false);
    armed.put(w_, end);
    w_.log(LogLevel::Info, end, "hamr: end of the run at " + number_text(grid_time(t_end)) + " s");
    return w_.bytes();
  }

 private:
  static void set_flags(Topic& topic, std::initializer_list<const char*> names, bool v) {
    for (const char* name : names) topic.row.set(name, v ? 1.0 : 0.0);
  }

  void inject(const FaultConfig& f, std::uint64_t t) {
    const int i = f.rotor - 1;
    injected_ |= RotorSet{1} << i;
    xi_(i) = f.effectiveness;
    w_.log(LogLevel::Warning, t,
           "hamr: fault injected: rotor " + std::to_string(f.rotor) + ", effectiveness " +
               number_text(f.effectiveness) + " (" + sim::to_string(f.kind) + ")");
  }

  void declare(const RunTrace::FddChange& c, std::uint64_t t) {
    w_.log(LogLevel::Warning, t,
           "hamr: FDD declares rotors " + rotors_text(c.declared) + " faulty, diagnosis final for " +
               rotors_text(c.diagnosed));
    declared_ = c.declared;
    diagnosed_ = c.diagnosed;
  }

  void put_detector(Topic& topic, std::uint64_t t, RotorSet declared) {
    topic.row.set("motor_failure_mask", static_cast<double>(declared & 0xFFFu));
    topic.row.set("fd_motor", declared != 0 ? 1.0 : 0.0);
    topic.put(w_, t);
  }

  void put_faults(Topic& topic, std::uint64_t t) {
    for (int i = 0; i < kUlogMotors; ++i) {
      topic.row.set("effectiveness[" + std::to_string(i) + "]", i < n_ ? xi_(i) : kNaN);
    }
    topic.row.set("injected_mask", static_cast<double>(injected_));
    topic.row.set("declared_mask", static_cast<double>(declared_));
    topic.row.set("diagnosed_mask", static_cast<double>(diagnosed_));
    topic.put(w_, t);
  }

  void put_health(Topic& topic, const Sample& s, std::uint64_t t) {
    for (int i = 0; i < kUlogMotors; ++i)
      topic.row.set("reliability[" + std::to_string(i) + "]", i < n_ ? s.R(i) : kNaN);
    topic.row.set("system_reliability", s.R_S);
    topic.put(w_, t);
  }

  void put_position(Topic& topic, const float* x, std::uint64_t t) {
    Row& row = topic.row;
    row.set_uint(topic.field("timestamp_sample"), t);
    // hamr's world (x, y, z up) in NED: (x, -y, -z).
    row.set("x", x[sim::idx::x]).set("y", -x[sim::idx::y]).set("z", -x[sim::idx::z]);
    row.set("vx", x[sim::idx::vx]).set("vy", -x[sim::idx::vy]).set("vz", -x[sim::idx::vz]);
    row.set("z_deriv", -x[sim::idx::vz]);
    row.set("heading", control::wrap_to_pi(-static_cast<double>(x[sim::idx::psi])));
    row.set("dist_bottom", std::max(0.0f, x[sim::idx::z]));
    for (const char* unknown :
         {"ax", "ay", "az", "heading_var", "unaided_heading", "vxy_max", "vz_max", "hagl_min", "hagl_max", "ref_alt"}) {
      row.set(unknown, kNaN);
    }
    for (const char* valid :
         {"xy_valid", "z_valid", "v_xy_valid", "v_z_valid", "heading_good_for_control", "dist_bottom_valid"}) {
      row.set(valid, 1.0);
    }
    topic.put(w_, t);
  }

  void put_attitude(Topic& topic, const float* x, std::uint64_t t) {
    const Eigen::Quaterniond q = Eigen::AngleAxisd(x[sim::idx::psi], Eigen::Vector3d::UnitZ()) *
                                 Eigen::AngleAxisd(x[sim::idx::theta], Eigen::Vector3d::UnitY()) *
                                 Eigen::AngleAxisd(x[sim::idx::phi], Eigen::Vector3d::UnitX());
    // FLU body in the z-up world -> FRD body in NED: conjugation by diag(1, -1, -1).
    topic.row.set("q[0]", q.w()).set("q[1]", q.x()).set("q[2]", -q.y()).set("q[3]", -q.z());
    topic.row.set_uint(topic.field("timestamp_sample"), t);
    topic.put(w_, t);
  }

  const RunResult& r_;
  const RunTrace& tr_;
  int n_;
  Eigen::VectorXd u_max_, xi_;
  UlogWriter w_;
  std::vector<FaultConfig> faults_;
  RotorSet injected_ = 0, declared_ = 0, diagnosed_ = 0;
};

}  // namespace

void check_ulog(const MissionConfig& m, int rotor_count) {
  if (rotor_count > kUlogMotors) {
    throw InputError(m.file, "airframe",
                     "has " + std::to_string(rotor_count) + " rotors; a PX4 ULog (--ulog) holds at most " +
                         std::to_string(kUlogMotors) + " motors (actuator_motors.control[12])");
  }
  const double samples = m.trajectory.duration / m.controller.inner_sample;
  if (samples > limits::kMaxTraceSamples) {
    throw InputError(m.file, "trajectory.duration",
                     "gives " + number_text(std::round(samples)) + " inner samples per run, more than the " +
                         number_text(limits::kMaxTraceSamples) +
                         " --ulog records (a run's log would pass the "
                         "reader's 1 GiB)");
  }
}

std::string ulog_file_name(const std::string& csv_name) {
  const std::string ext = ".csv";
  if (csv_name.size() < ext.size() || csv_name.compare(csv_name.size() - ext.size(), ext.size(), ext) != 0) {
    throw std::invalid_argument("ulog_file_name: '" + csv_name + "' is not a run's CSV name");
  }
  return csv_name.substr(0, csv_name.size() - ext.size()) + ".ulg";
}

std::string run_ulog(const RunResult& r, const MissionModel& model, const RunUlogOptions& options) {
  if (r.trace.empty()) {
    throw std::invalid_argument("run_ulog: the run's trace was not recorded (FlyOptions::record_trace)");
  }
  if (r.trace.rotors > kUlogMotors) throw std::invalid_argument("run_ulog: more than 12 rotors");
  return RunLog(r, model, options).write();
}

}  // namespace hamr::mission
