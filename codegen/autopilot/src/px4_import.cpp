#include "hamr/autopilot/px4_import.hpp"

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "hamr/airframe/urdf_loader.hpp"
#include "hamr/autopilot/autopilot_frames.hpp"
#include "hamr/autopilot/px4_parameters.hpp"
#include "hamr/core/error.hpp"
#include "hamr/core/file_names.hpp"
#include "hamr/core/input_limits.hpp"
#include "hamr/core/number.hpp"

namespace hamr::autopilot {
namespace {

/// The per-rotor parameters, in the order they are read and reported.
constexpr const char* kRotorSuffixes[] = {"PX", "PY", "PZ", "AX", "AY", "AZ", "CT", "KM"};

/// A rotor as PX4 gives it (FRD).
struct Px4Rotor {
  Eigen::Vector3d position, axis;
  double ct = 0.0, km = 0.0;
};

std::string rotor_parameter(int i, const char* suffix) { return "CA_ROTOR" + std::to_string(i) + "_" + suffix; }

/// CA_ROTOR_COUNT when present and a whole number in [1, kPx4MaxRotors].
std::optional<int> rotor_count_of(const Px4ParameterSet& p) {
  const auto it = p.find("CA_ROTOR_COUNT");
  if (it == p.end()) return std::nullopt;
  const double v = it->second;
  if (!(std::isfinite(v) && v == std::floor(v) && v >= 1.0 && v <= kPx4MaxRotors)) return std::nullopt;
  return static_cast<int>(v);
}

/// Text for a number in the URDF: shortest round trip, never "-0".
std::string urdf_number(double v) { return number_text(v == 0.0 ? 0.0 : v); }

std::string urdf_vector(const Eigen::Vector3d& v) {
  return urdf_number(v.x()) + " " + urdf_number(v.y()) + " " + urdf_number(v.z());
}

/// motorConstant = CT / w^2 as text. For w a power of ten (the default 1000
/// rad/s) CT's own shortest decimal with its exponent moved ("7.36" ->
/// "7.36e-6"), exact in decimal, so the file reads u_max = CT at a glance;
/// otherwise the quotient's shortest decimal.
std::string motor_constant_text(double ct, double w) {
  const double j = std::round(std::log10(w));
  if (std::pow(10.0, j) != w) return urdf_number(ct / (w * w));
  std::string t = number_text(ct);
  int e = 0;
  if (const std::size_t p = t.find('e'); p != std::string::npos) {
    e = std::stoi(t.substr(p + 1));
    t.erase(p);
  }
  return t + "e" + std::to_string(e - 2 * static_cast<int>(j));
}

class Importer {
 public:
  Importer(const Px4ParameterSet& p, const std::string& source, const Px4ImportOptions& o)
      : p_(p), source_(source), o_(o) {}

  ImportedAirframe run();

 private:
  [[noreturn]] void refuse(const std::string& element, const std::string& problem) const {
    throw InputError(source_, element, problem);
  }
  /// The value of a present parameter, finite and within b (module.yaml's range).
  double value(const std::string& name, const Bounds& b, const std::string& range) const;
  void check_airframe_type() const;
  int rotor_count() const;
  void require_present() const;
  Px4Rotor rotor(int i) const;
  double mass(const std::vector<Px4Rotor>& rotors) const;
  Eigen::Matrix3d inertia(const std::vector<Px4Rotor>& rotors, double m) const;
  std::string name() const;
  std::string urdf(const std::string& robot, const std::vector<Px4Rotor>& rotors, double m,
                   const Eigen::Matrix3d& I) const;

  const Px4ParameterSet& p_;
  const std::string& source_;
  const Px4ImportOptions& o_;
};

double Importer::value(const std::string& name, const Bounds& b, const std::string& range) const {
  const double v = p_.at(name);
  if (!std::isfinite(v)) refuse(name, number_text(v) + " is not a finite number");
  if (!b.contains(v)) refuse(name, b.violation(v) + " (" + range + ")");
  return v;
}

void Importer::check_airframe_type() const {
  const auto it = p_.find("CA_AIRFRAME");
  if (it == p_.end() || it->second == 0.0) return;
  static const char* const kTypes[] = {
      "Multirotor",        "Fixed-wing",           "Standard VTOL", "Tiltrotor VTOL",       "Tailsitter VTOL",
      "Rover (Ackermann)", "Rover (Differential)", "Motors (6DOF)", "Multirotor with Tilt", "Custom"};
  const double v = it->second;
  std::string what = number_text(v);
  if (v >= 0.0 && v < 10.0 && v == std::floor(v)) what += std::string(" (") + kTypes[static_cast<int>(v)] + ")";
  refuse("CA_AIRFRAME", what + " is not a multirotor: hamr imports CA_AIRFRAME 0 (Multirotor, module.yaml)");
}

int Importer::rotor_count() const {
  const auto it = p_.find("CA_ROTOR_COUNT");
  if (it == p_.end()) refuse("CA_ROTOR_COUNT", "missing: the parameter set has no rotor count");
  const std::optional<int> n = rotor_count_of(p_);
  if (!n) {
    refuse("CA_ROTOR_COUNT", number_text(it->second) + " is not a rotor count: PX4 takes a whole number in [1, " +
                                 std::to_string(kPx4MaxRotors) + "] (ActuatorEffectivenessRotors::NUM_ROTORS_MAX)");
  }
  if (*n < 4) {
    refuse("CA_ROTOR_COUNT", std::to_string(*n) + " rotors: a hamr airframe has at least 4");
  }
  return *n;
}

void Importer::require_present() const {
  const std::vector<std::string> missing = px4_missing_parameters(p_, o_);
  if (missing.empty()) return;
  if (missing.front() == "MPC_THR_HOVER") {
    refuse("MPC_THR_HOVER", "missing: the mass comes from the hover thrust MPC_THR_HOVER or from --mass");
  }
  std::string problem = "missing from the parameter set";
  if (missing.size() > 1) {
    problem += " (and " + std::to_string(missing.size() - 1) + " more:";
    constexpr std::size_t kListed = 4;
    for (std::size_t k = 1; k < missing.size() && k <= kListed; ++k) problem += " " + missing[k];
    if (missing.size() > kListed + 1) problem += " ...";
    problem += ")";
  }
  refuse(missing.front(), problem);
}

Px4Rotor Importer::rotor(int i) const {
  const std::string module = "PX4's module.yaml range";
  const Bounds position = closed(-kPx4MaxPosition, kPx4MaxPosition, "m");
  const Bounds axis = closed(-kPx4MaxAxisComponent, kPx4MaxAxisComponent);
  Px4Rotor r;
  for (int k = 0; k < 3; ++k) {
    r.position(k) = value(rotor_parameter(i, kRotorSuffixes[k]), position, module);
    r.axis(k) = value(rotor_parameter(i, kRotorSuffixes[3 + k]), axis, module);
  }
  if (!(r.axis.norm() >= limits::kMinAxisLength)) {
    refuse(rotor_parameter(i, "AX/AY/AZ"), "(" + number_text(r.axis.x()) + ", " + number_text(r.axis.y()) + ", " +
                                               number_text(r.axis.z()) +
                                               ") is a zero axis: a rotor's thrust needs a direction (length at "
                                               "least " +
                                               number_text(limits::kMinAxisLength) + ")");
  }
  const std::string ct = rotor_parameter(i, "CT");
  r.ct = value(ct, closed(0.0, kPx4MaxCt, "N"), module);
  if (!(r.ct > 0.0)) refuse(ct, "0: a rotor without thrust (CT must be positive)");
  const double w2 = o_.max_rot_velocity * o_.max_rot_velocity;
  if (r.ct / w2 < limits::kMotorConstant.lo) {
    refuse(ct, number_text(r.ct) + " N is below the smallest thrust limit hamr represents at maxRotVelocity " +
                   number_text(o_.max_rot_velocity) + " rad/s (" + approx_text(limits::kMotorConstant.lo * w2) + " N)");
  }
  const std::string km = rotor_parameter(i, "KM");
  r.km = value(km, closed(-kPx4MaxKm, kPx4MaxKm, "m"), module);
  if (!(std::fabs(r.km) >= limits::kMomentConstant.lo)) {
    refuse(km, number_text(r.km) +
                   ": a rotor without reaction torque has no spin direction (KM > 0 for "
                   "counter-clockwise, < 0 for clockwise rotors)");
  }
  return r;
}

double Importer::mass(const std::vector<Px4Rotor>& rotors) const {
  // The upward thrust at full command: sum CT_i a_z,i, a_z the hamr-up share of the unit axis.
  double lift = 0.0;
  for (const Px4Rotor& r : rotors) lift += r.ct * from_frd(r.axis).normalized().z();
  if (!(lift > 0.0)) {
    refuse("CA_ROTOR*_AZ", "the rotors give no upward thrust (sum of CT times the up share of the axis)");
  }
  const double g = o_.gravity;
  double m = 0.0;
  std::string element = "--mass";
  if (o_.mass) {
    m = *o_.mass;
    require_within(m, limits::kAirframeMass, source_, element);
  } else {
    element = "MPC_THR_HOVER";
    const double h = value(element, closed(kPx4MinHoverThrust, kPx4MaxHoverThrust),
                           "PX4's multicopter_position_control_params.yaml range");
    m = h * lift / g;
    require_within(m, limits::kAirframeMass, source_, element, "the mass MPC_THR_HOVER * lift / g ");
  }
  if (m * g > lift) {
    refuse(element, "cannot hover: at full thrust the rotors give " + approx_text(lift) +
                        " N upward but the weight m g is " + approx_text(m * g) + " N (m = " + approx_text(m) + " kg)");
  }
  if (const auto it = p_.find("THR_MDL_FAC"); it != p_.end()) {
    value("THR_MDL_FAC", closed(0.0, 1.0), "PX4's motor_params range");
  }
  return m;
}

Eigen::Matrix3d Importer::inertia(const std::vector<Px4Rotor>& rotors, double m) const {
  if (o_.inertia) {
    const char* axes[3] = {"ixx", "iyy", "izz"};
    for (int k = 0; k < 3; ++k) {
      require_within((*o_.inertia)(k), limits::kPrincipalInertia, source_, "--inertia", std::string(axes[k]) + " ");
    }
    return o_.inertia->asDiagonal();
  }
  Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
  const double share = m / static_cast<double>(rotors.size());
  for (const Px4Rotor& r : rotors) {
    const Eigen::Vector3d x = from_frd(r.position);
    I += share * (x.squaredNorm() * Eigen::Matrix3d::Identity() - x * x.transpose());
  }
  return I;
}

std::string Importer::name() const {
  if (o_.name) return file_name_part(*o_.name, source_, "--name");
  const std::string stem = std::filesystem::path(source_).stem().string();
  return file_name_part(stem.empty() ? std::string("px4_airframe") : stem, source_, "robot name (the file name)");
}

std::string Importer::urdf(const std::string& robot, const std::vector<Px4Rotor>& rotors, double m,
                           const Eigen::Matrix3d& I) const {
  const int n = static_cast<int>(rotors.size());
  const std::string w = urdf_number(o_.max_rot_velocity);
  std::string s = "<?xml version=\"1.0\"?>\n<!--\n";
  auto line = [&s](const std::string& text) { s += "  " + text + "\n"; };
  line("Imported by `hamr import --format px4` from PX4 control-allocation parameters (docs/export.md,");
  line("\"Import from PX4\"): CA_ROTOR_COUNT " + std::to_string(n) +
       ", rotor i+1 from CA_ROTOR<i>_PX/PY/PZ, _AX/AY/AZ, _CT, _KM.");
  line("Positions and axes converted from PX4's FRD (x forward, y right, z down) to x forward, y left,");
  line("z up: (x, y, z) -> (x, -y, -z), about the centre of mass (the origin). u_max = CT [N] =");
  line("motorConstant * maxRotVelocity^2 with maxRotVelocity " + w + " rad/s (chosen: PX4 has no rotor speed);");
  line("momentConstant = |KM| [m]; turningDirection ccw for KM > 0, cw for KM < 0.");
  if (o_.mass) {
    line("Mass " + urdf_number(m) + " kg: given (--mass).");
  } else {
    std::string fac = "THR_MDL_FAC not given";
    if (const auto it = p_.find("THR_MDL_FAC"); it != p_.end()) fac = "THR_MDL_FAC " + urdf_number(it->second);
    line("Mass " + urdf_number(m) + " kg from MPC_THR_HOVER " + urdf_number(p_.at("MPC_THR_HOVER")) +
         ": m g = MPC_THR_HOVER * sum CT_i a_z,i, g = " + urdf_number(o_.gravity) + " m/s^2;");
    line("it assumes PX4's thrust model holds (" + fac + "; see docs/export.md).");
  }
  line(std::string("Inertia ") +
       (o_.inertia ? "given (--inertia)." : "estimated: the mass as equal point masses at the rotor hubs."));
  line("The inertia changes neither B_str nor the controllability verdicts. Rotor links carry no mass");
  line("and no inertia (J_p = 0: PX4 has no propeller inertia).");
  s += "-->\n<robot name=\"" + robot + "\">\n";
  s += "  <link name=\"base_link\">\n    <inertial>\n      <origin xyz=\"0 0 0\" rpy=\"0 0 0\"/>\n";
  s += "      <mass value=\"" + urdf_number(m) + "\"/>\n";
  s += "      <inertia ixx=\"" + urdf_number(I(0, 0)) + "\" ixy=\"" + urdf_number(I(0, 1)) + "\" ixz=\"" +
       urdf_number(I(0, 2)) + "\" iyy=\"" + urdf_number(I(1, 1)) + "\" iyz=\"" + urdf_number(I(1, 2)) + "\" izz=\"" +
       urdf_number(I(2, 2)) + "\"/>\n";
  s += "    </inertial>\n  </link>\n";
  for (int i = 0; i < n; ++i) {
    const Px4Rotor& r = rotors[static_cast<std::size_t>(i)];
    const std::string k = std::to_string(i + 1);
    const std::string joint = "rotor_" + k + "_joint", link = "rotor_" + k;
    s += "\n  <!-- rotor " + k + ": CA_ROTOR" + std::to_string(i) + " -->\n";
    s += "  <joint name=\"" + joint + "\" type=\"continuous\">\n";
    s += "    <origin xyz=\"" + urdf_vector(from_frd(r.position)) + "\" rpy=\"0 0 0\"/>\n";
    s += "    <axis xyz=\"" + urdf_vector(from_frd(r.axis)) + "\"/>\n";
    s += "    <parent link=\"base_link\"/>\n    <child link=\"" + link + "\"/>\n  </joint>\n";
    s += "  <link name=\"" + link + "\">\n    <inertial>\n      <origin xyz=\"0 0 0\" rpy=\"0 0 0\"/>\n";
    s += "      <mass value=\"0\"/>\n";
    s += "      <inertia ixx=\"0\" ixy=\"0\" ixz=\"0\" iyy=\"0\" iyz=\"0\" izz=\"0\"/>\n";
    s += "    </inertial>\n  </link>\n";
    s += "  <gazebo>\n    <plugin name=\"rotor_" + k + "_motor_model\" filename=\"librotors_gazebo_motor_model.so\">\n";
    s += "      <jointName>" + joint + "</jointName>\n      <linkName>" + link + "</linkName>\n";
    s += std::string("      <turningDirection>") + to_string(px4_spin(r.km)) + "</turningDirection>\n";
    s += "      <motorConstant>" + motor_constant_text(r.ct, o_.max_rot_velocity) + "</motorConstant>\n";
    s += "      <momentConstant>" + urdf_number(std::fabs(r.km)) + "</momentConstant>\n";
    s += "      <maxRotVelocity>" + w + "</maxRotVelocity>\n";
    s += "      <motorNumber>" + std::to_string(i) + "</motorNumber>\n";
    s += "    </plugin>\n  </gazebo>\n";
  }
  return s + "</robot>\n";
}

ImportedAirframe Importer::run() {
  if (!(std::isfinite(o_.gravity) && limits::kGravity.contains(o_.gravity))) {
    throw std::invalid_argument("import_px4_airframe: gravity " + limits::kGravity.violation(o_.gravity));
  }
  if (!(std::isfinite(o_.max_rot_velocity) && limits::kMaxRotVelocity.contains(o_.max_rot_velocity))) {
    throw std::invalid_argument("import_px4_airframe: max_rot_velocity " +
                                limits::kMaxRotVelocity.violation(o_.max_rot_velocity));
  }
  check_airframe_type();
  const int n = rotor_count();
  require_present();
  std::vector<Px4Rotor> rotors;
  for (int i = 0; i < n; ++i) rotors.push_back(rotor(i));
  const double m = mass(rotors);
  const Eigen::Matrix3d I = inertia(rotors, m);

  ImportedAirframe out;
  out.name = name();
  out.file_name = out.name + ".urdf";
  out.urdf = urdf(out.name, rotors, m, I);
  out.mass_from_hover_thrust = !o_.mass.has_value();
  out.inertia_estimated = !o_.inertia.has_value();
  LoadOptions load;
  load.gravity = o_.gravity;
  out.airframe = load_airframe_from_string(out.urdf, source_, load);
  return out;
}

}  // namespace

std::vector<std::string> px4_missing_parameters(const Px4ParameterSet& params, const Px4ImportOptions& options) {
  std::vector<std::string> missing;
  if (params.find("CA_ROTOR_COUNT") == params.end()) {
    missing.emplace_back("CA_ROTOR_COUNT");
  } else if (const std::optional<int> n = rotor_count_of(params)) {
    for (int i = 0; i < *n; ++i) {
      for (const char* suffix : kRotorSuffixes) {
        std::string name = rotor_parameter(i, suffix);
        if (params.find(name) == params.end()) missing.push_back(std::move(name));
      }
    }
  }
  if (!options.mass && params.find("MPC_THR_HOVER") == params.end()) missing.emplace_back("MPC_THR_HOVER");
  return missing;
}

ImportedAirframe import_px4_airframe(const Px4ParameterSet& params, const std::string& source,
                                     const Px4ImportOptions& options) {
  return Importer(params, source, options).run();
}

}  // namespace hamr::autopilot
