#include "hamr/autopilot/autopilot_frames.hpp"

#include <stdexcept>

#include "hamr/core/error.hpp"

namespace hamr::autopilot {

const char* to_string(Autopilot a) {
  switch (a) {
    case Autopilot::PX4: return "px4";
    case Autopilot::ArduPilot: return "ardupilot";
    case Autopilot::Betaflight: return "betaflight";
  }
  return "?";
}

const char* display_name(Autopilot a) {
  switch (a) {
    case Autopilot::PX4: return "PX4";
    case Autopilot::ArduPilot: return "ArduPilot";
    case Autopilot::Betaflight: return "Betaflight";
  }
  return "?";
}

Autopilot parse_autopilot(const std::string& name) {
  for (Autopilot a : {Autopilot::PX4, Autopilot::ArduPilot, Autopilot::Betaflight}) {
    if (name == to_string(a)) return a;
  }
  throw InputError("", "--format " + name, "unknown format (px4, ardupilot or betaflight)");
}

Eigen::Vector3d to_frd(const Eigen::Vector3d& v) { return {v.x(), -v.y(), -v.z()}; }

Eigen::Vector3d from_frd(const Eigen::Vector3d& v) { return to_frd(v); }

Eigen::Vector4d mixer_axes_signs(Autopilot autopilot) {
  switch (autopilot) {
    case Autopilot::ArduPilot: return {1.0, 1.0, -1.0, -1.0};
    case Autopilot::Betaflight: return {1.0, 1.0, 1.0, -1.0};
    case Autopilot::PX4: break;
  }
  throw std::invalid_argument("mixer_axes_signs: PX4 takes the rotor geometry, not mixer factors");
}

Eigen::Matrix<double, 4, Eigen::Dynamic> mixer_axes_effectiveness(const Airframe& a, Autopilot autopilot) {
  const Eigen::Vector4d s = mixer_axes_signs(autopilot);
  return s.asDiagonal() * a.B_str * a.u_max().asDiagonal();
}

}  // namespace hamr::autopilot
