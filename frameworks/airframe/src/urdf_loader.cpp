/// @file urdf_loader.cpp
/// URDF + RotorS motor blocks -> hamr::Airframe.
///
/// Pipeline (each step throws hamr::InputError "FILE: ELEMENT: PROBLEM"):
///  1. tinyxml2 parse (well-formedness, line numbers), root must be <robot>;
///  2. strict check of every numeric attribute urdfdom will read for the
///     mass model and the kinematics (origins, axes, masses, inertias), so
///     that NaN / inf / garbage is reported with its element and line;
///  3. urdfdom parse (kinematic tree), console_bridge output captured and
///     folded into our one-line message;
///  4. RotorS motor blocks read with tinyxml2 (urdfdom ignores <gazebo>);
///  5. link frames composed from the root, composite mass properties,
///     rotors, numbering, hover check, Airframe::finalize().
///
/// Exactness: frames with an identity rotation (rpy = 0 0 0) are composed
/// without any multiplication, and the mass sum, the mass-weighted position
/// sums and the inertia entries are summed exactly (hamr::exact::exact_sum)
/// and rounded once, so a symmetric airframe written with symmetric decimal
/// values gets an exactly zero CoM offset and exactly symmetric B_str columns.

#include "hamr/airframe/urdf_loader.hpp"

#include <console_bridge/console.h>
#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <optional>
#include <sstream>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "hamr/core/error.hpp"
#include "hamr/exact/exact_predicates.hpp"

namespace hamr {
namespace {

using tinyxml2::XMLElement;

// ---------------------------------------------------------------------------
// Small text helpers
// ---------------------------------------------------------------------------

std::string fmt(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

std::string_view trim(std::string_view s) {
  const char* ws = " \t\r\n";
  const auto b = s.find_first_not_of(ws);
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(ws);
  return s.substr(b, e - b + 1);
}

/// One line: newlines and tabs folded into spaces.
std::string one_line(std::string s) {
  for (char& c : s) {
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
  }
  return s;
}

/// Strict real: the whole (trimmed) string must be one finite decimal number.
/// "nan", "inf", "1e999" (overflow), "1.0abc", "" are rejected.
std::optional<double> parse_real(std::string_view s) {
  s = trim(s);
  if (!s.empty() && s.front() == '+') {
    s.remove_prefix(1);
    if (!s.empty() && (s.front() == '-' || s.front() == '+')) return std::nullopt;
  }
  if (s.empty()) return std::nullopt;
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || ptr != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

/// Strict non-negative integer (digits only, optional surrounding blanks).
std::optional<long> parse_count(std::string_view s) {
  s = trim(s);
  if (s.empty()) return std::nullopt;
  long v = 0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || ptr != s.data() + s.size()) return std::nullopt;
  return v;
}

std::vector<std::string_view> split_blanks(std::string_view s) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && std::strchr(" \t\r\n", s[i]) != nullptr) ++i;
    std::size_t j = i;
    while (j < s.size() && std::strchr(" \t\r\n", s[j]) == nullptr) ++j;
    if (j > i) out.push_back(s.substr(i, j - i));
    i = j;
  }
  return out;
}

std::string at_line(const XMLElement* e) { return " (line " + std::to_string(e->GetLineNum()) + ")"; }

// ---------------------------------------------------------------------------
// Step 2: strict numeric attribute check on the XML tree
// ---------------------------------------------------------------------------

/// Checks attribute `attr` of `e` (if present) holds `count` finite numbers.
void check_numbers(const std::string& file, const std::string& element, const XMLElement* e,
                   const char* attr, std::size_t count) {
  const char* text = e->Attribute(attr);
  if (text == nullptr) return;  // urdfdom applies the URDF default
  const auto parts = split_blanks(text);
  if (parts.size() != count) {
    throw InputError(file, element + at_line(e),
                     std::string(attr) + " '" + text + "' must have " + std::to_string(count) +
                         (count == 1 ? " number" : " numbers"));
  }
  for (const auto& p : parts) {
    if (!parse_real(p)) {
      throw InputError(file, element + at_line(e),
                       std::string(attr) + " '" + text + "': '" + std::string(p) +
                           "' is not a finite number");
    }
  }
}

void check_origin(const std::string& file, const std::string& element, const XMLElement* parent) {
  for (const XMLElement* o = parent->FirstChildElement("origin"); o; o = o->NextSiblingElement("origin")) {
    check_numbers(file, element + " <origin>", o, "xyz", 3);
    check_numbers(file, element + " <origin>", o, "rpy", 3);
  }
}

/// The joints' parent/child links must form a tree before urdfdom sees them:
/// no joint whose child is its own parent, no link that is the child of two
/// joints, no loop of joints. (urdfdom rejects such files too, but links the
/// loop into shared_ptr cycles first and leaks the whole model.) Joints
/// without both links are left to urdfdom's own error.
void prevalidate_tree(const std::string& file, const XMLElement* robot) {
  std::map<std::string, std::pair<std::string, const XMLElement*>> parent_of;  // child -> (parent, joint)
  for (const XMLElement* j = robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    const XMLElement* p = j->FirstChildElement("parent");
    const XMLElement* c = j->FirstChildElement("child");
    const char* parent = p ? p->Attribute("link") : nullptr;
    const char* child = c ? c->Attribute("link") : nullptr;
    if (!parent || !child) continue;
    const std::string element = "joint '" + std::string(j->Attribute("name") ? j->Attribute("name") : "") + "'" + at_line(j);
    if (std::string_view(parent) == child) {
      throw InputError(file, element, "connects link '" + std::string(child) + "' to itself");
    }
    const auto [it, inserted] = parent_of.emplace(child, std::make_pair(std::string(parent), j));
    if (!inserted) {
      throw InputError(file, element, "makes link '" + std::string(child) + "' the child of a second joint (also the child of" +
                                          at_line(it->second.second) + "); the links must form a tree");
    }
  }
  for (const auto& [start, pj] : parent_of) {
    std::string link = start;
    for (std::size_t steps = 0; parent_of.count(link); ++steps) {
      if (steps > parent_of.size()) {
        throw InputError(file, "joint" + at_line(pj.second),
                         "is part of a loop of joints through link '" + start + "'; the links must form a tree");
      }
      link = parent_of.at(link).first;
    }
  }
}

void prevalidate_numbers(const std::string& file, const XMLElement* robot) {
  for (const XMLElement* l = robot->FirstChildElement("link"); l; l = l->NextSiblingElement("link")) {
    const std::string name = "link '" + std::string(l->Attribute("name") ? l->Attribute("name") : "") + "'";
    for (const XMLElement* in = l->FirstChildElement("inertial"); in; in = in->NextSiblingElement("inertial")) {
      const std::string el = name + " <inertial>";
      check_origin(file, el, in);
      for (const XMLElement* m = in->FirstChildElement("mass"); m; m = m->NextSiblingElement("mass")) {
        check_numbers(file, el + " <mass>", m, "value", 1);
      }
      for (const XMLElement* i = in->FirstChildElement("inertia"); i; i = i->NextSiblingElement("inertia")) {
        for (const char* a : {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"}) {
          check_numbers(file, el + " <inertia>", i, a, 1);
        }
      }
    }
  }
  for (const XMLElement* j = robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    const std::string name = "joint '" + std::string(j->Attribute("name") ? j->Attribute("name") : "") + "'";
    check_origin(file, name, j);
    for (const XMLElement* a = j->FirstChildElement("axis"); a; a = a->NextSiblingElement("axis")) {
      check_numbers(file, name + " <axis>", a, "xyz", 3);
    }
  }
}

// ---------------------------------------------------------------------------
// Step 3: urdfdom with console_bridge captured
// ---------------------------------------------------------------------------

/// Collects console_bridge errors instead of printing them.
class CapturingOutputHandler final : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) errors.push_back(one_line(text));
  }
  std::vector<std::string> errors;
};

/// Installs a capturing handler for the scope. console_bridge's handler is
/// process-global: loads are serialised by a mutex (they are rare and short).
class ConsoleCapture {
 public:
  explicit ConsoleCapture(CapturingOutputHandler* handler)
      : lock_(mutex()),
        previous_(console_bridge::getOutputHandler()),
        level_(console_bridge::getLogLevel()) {
    console_bridge::useOutputHandler(handler);
    console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_ERROR);
  }
  ~ConsoleCapture() {
    console_bridge::useOutputHandler(previous_);
    console_bridge::setLogLevel(level_);
  }
  ConsoleCapture(const ConsoleCapture&) = delete;
  ConsoleCapture& operator=(const ConsoleCapture&) = delete;

 private:
  static std::mutex& mutex() {
    static std::mutex m;
    return m;
  }
  std::lock_guard<std::mutex> lock_;
  console_bridge::OutputHandler* previous_;
  console_bridge::LogLevel level_;
};

urdf::ModelInterfaceSharedPtr parse_with_urdfdom(const std::string& xml, const std::string& file,
                                                 const std::string& robot_element) {
  CapturingOutputHandler handler;
  urdf::ModelInterfaceSharedPtr model;
  std::string exception_text;
  {
    ConsoleCapture capture(&handler);
    try {
      model = urdf::parseURDF(xml);
    } catch (const std::exception& e) {
      exception_text = one_line(e.what());
    }
  }
  if (!model) {
    std::string why;
    for (const auto& e : handler.errors) why += (why.empty() ? "" : "; ") + e;
    if (!exception_text.empty()) why += (why.empty() ? "" : "; ") + exception_text;
    if (why.empty()) why = "unknown error";
    throw InputError(file, robot_element, "not a valid URDF (urdfdom: " + why + ")");
  }
  return model;
}

// ---------------------------------------------------------------------------
// Step 5: frames and mass properties
// ---------------------------------------------------------------------------

/// Rigid transform base <- frame. `identity` marks an exactly unrotated frame:
/// composition then only adds translations, so decimal symmetry survives.
struct Frame {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  bool identity = true;

  Eigen::Vector3d apply_rotation(const Eigen::Vector3d& v) const { return identity ? v : Eigen::Vector3d(R * v); }
};

/// urdf::Pose (xyz + quaternion from rpy, R = Rz(yaw) Ry(pitch) Rx(roll)).
Frame to_frame(const urdf::Pose& pose) {
  Frame f;
  f.p = {pose.position.x, pose.position.y, pose.position.z};
  const auto& q = pose.rotation;
  if (!(q.x == 0.0 && q.y == 0.0 && q.z == 0.0)) {
    f.R = Eigen::Quaterniond(q.w, q.x, q.y, q.z).normalized().toRotationMatrix();
    f.identity = false;
  }
  return f;
}

/// a * b: the frame b expressed in a's parent.
Frame compose(const Frame& a, const Frame& b) {
  Frame c;
  c.p = a.p + a.apply_rotation(b.p);
  c.identity = a.identity && b.identity;
  if (!c.identity) c.R = a.identity ? b.R : (b.identity ? a.R : Eigen::Matrix3d(a.R * b.R));
  return c;
}

Eigen::Matrix3d inertia_matrix(const urdf::Inertial& in) {
  Eigen::Matrix3d I;
  I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  return I;
}

/// Inertia of one link about its own CoM, in the axes of `frame`'s parent.
Eigen::Matrix3d rotate_inertia(const Frame& frame, const Eigen::Matrix3d& I) {
  return frame.identity ? I : Eigen::Matrix3d(frame.R * I * frame.R.transpose());
}

struct MassProperties {
  double mass = 0.0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
};

struct LinkMass {
  std::string name;
  double m;
  Eigen::Vector3d c;   ///< CoM in the base frame
  Eigen::Matrix3d I;   ///< about its CoM, base axes
};

/// Composite of rigid bodies: M = sum m_i, c = sum m_i c_i / M,
/// I = sum [ I_i + m_i (|d_i|^2 E - d_i d_i^T) ], d_i = c_i - c
/// (parallel-axis theorem). Every sum is exact, rounded once.
MassProperties composite(const std::vector<LinkMass>& links) {
  MassProperties mp;
  std::vector<double> terms;
  terms.reserve(links.size());
  for (const auto& l : links) terms.push_back(l.m);
  mp.mass = exact::exact_sum(terms);
  if (!(mp.mass > 0.0)) return mp;  // caller reports
  for (int k = 0; k < 3; ++k) {
    terms.clear();
    for (const auto& l : links) terms.push_back(l.m * l.c(k));
    mp.com(k) = exact::exact_sum(terms) / mp.mass;
  }
  // Per-link contribution matrices, then entry-wise exact sums.
  std::vector<Eigen::Matrix3d> contrib;
  contrib.reserve(links.size());
  for (const auto& l : links) {
    const Eigen::Vector3d d = l.c - mp.com;
    Eigen::Matrix3d A = l.I;
    if (l.m != 0.0) A += l.m * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
    contrib.push_back(A);
  }
  for (int r = 0; r < 3; ++r) {
    for (int c = r; c < 3; ++c) {
      terms.clear();
      for (const auto& A : contrib) terms.push_back(r == c ? A(r, c) : 0.5 * (A(r, c) + A(c, r)));
      mp.inertia(r, c) = mp.inertia(c, r) = exact::exact_sum(terms);
    }
  }
  return mp;
}

// ---------------------------------------------------------------------------
// Step 4: RotorS motor blocks
// ---------------------------------------------------------------------------

struct MotorBlock {
  const XMLElement* plugin = nullptr;
  std::string element;          ///< "plugin 'name' (line n)" for messages
  std::string joint;
  std::optional<std::string> link;
  Spin spin = Spin::CW;
  double k_b = 0.0;
  double moment_constant = 0.0;
  double max_rot_velocity = 0.0;
  double time_constant_up = kDefaultTimeConstantUp;
  double time_constant_down = kDefaultTimeConstantDown;
  std::optional<long> motor_number;
};

bool is_motor_plugin(const XMLElement* plugin) {
  const char* f = plugin->Attribute("filename");
  return f != nullptr && std::string_view(f).find("rotors_gazebo_motor_model") != std::string_view::npos;
}

/// The single child `tag` of the plugin; nullptr when absent; error when repeated.
const XMLElement* single_child(const std::string& file, const MotorBlock& b, const char* tag) {
  const XMLElement* c = b.plugin->FirstChildElement(tag);
  if (c && c->NextSiblingElement(tag)) {
    throw InputError(file, b.element, std::string("has more than one <") + tag + ">");
  }
  return c;
}

std::string required_text(const std::string& file, const MotorBlock& b, const char* tag) {
  const XMLElement* c = single_child(file, b, tag);
  if (!c) throw InputError(file, b.element, std::string("missing required <") + tag + ">");
  const char* t = c->GetText();
  const std::string text(trim(t ? t : ""));
  if (text.empty()) throw InputError(file, b.element, std::string("<") + tag + "> is empty");
  return text;
}

/// A RotorS constant: finite and strictly positive.
double positive_constant(const std::string& file, const MotorBlock& b, const char* tag, const char* unit) {
  const std::string text = required_text(file, b, tag);
  const auto v = parse_real(text);
  if (!v) throw InputError(file, b.element, std::string(tag) + " '" + text + "' is not a finite number");
  if (!(*v > 0.0)) {
    throw InputError(file, b.element, std::string(tag) + " must be positive (got " + text + " " + unit + ")");
  }
  return *v;
}

std::vector<MotorBlock> read_motor_blocks(const std::string& file, const XMLElement* robot) {
  std::vector<MotorBlock> blocks;
  int index = 0;
  for (const XMLElement* g = robot->FirstChildElement("gazebo"); g; g = g->NextSiblingElement("gazebo")) {
    for (const XMLElement* p = g->FirstChildElement("plugin"); p; p = p->NextSiblingElement("plugin")) {
      if (!is_motor_plugin(p)) continue;
      ++index;
      MotorBlock b;
      b.plugin = p;
      const char* name = p->Attribute("name");
      b.element = (name && *name ? "plugin '" + std::string(name) + "'" : "motor plugin #" + std::to_string(index)) +
                  at_line(p);
      b.joint = required_text(file, b, "jointName");
      if (const XMLElement* l = single_child(file, b, "linkName")) {
        const char* t = l->GetText();
        b.link = std::string(trim(t ? t : ""));
        if (b.link->empty()) throw InputError(file, b.element, "<linkName> is empty");
      }
      const std::string dir = required_text(file, b, "turningDirection");
      if (dir == "cw") {
        b.spin = Spin::CW;
      } else if (dir == "ccw") {
        b.spin = Spin::CCW;
      } else {
        throw InputError(file, b.element, "unknown turningDirection '" + dir + "' (expected 'cw' or 'ccw')");
      }
      b.k_b = positive_constant(file, b, "motorConstant", "N s^2");
      b.moment_constant = positive_constant(file, b, "momentConstant", "m");
      b.max_rot_velocity = positive_constant(file, b, "maxRotVelocity", "rad/s");
      // Optional: the first-order rotor-speed response (RotorS defaults when absent).
      if (single_child(file, b, "timeConstantUp")) b.time_constant_up = positive_constant(file, b, "timeConstantUp", "s");
      if (single_child(file, b, "timeConstantDown")) {
        b.time_constant_down = positive_constant(file, b, "timeConstantDown", "s");
      }
      if (const XMLElement* n = single_child(file, b, "motorNumber")) {
        const char* t = n->GetText();
        const std::string text(trim(t ? t : ""));
        b.motor_number = parse_count(text);
        if (!b.motor_number) {
          throw InputError(file, b.element, "motorNumber '" + text + "' is not an integer");
        }
      }
      blocks.push_back(std::move(b));
    }
  }
  return blocks;
}

// ---------------------------------------------------------------------------

std::string read_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(path, "file", "is a directory, not a URDF file");
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int err = errno;
    throw InputError(path, "file", std::string("cannot be opened (") + std::strerror(err) + ")");
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw InputError(path, "file", "cannot be read");
  return ss.str();
}

}  // namespace

Airframe load_airframe(const std::string& path, const LoadOptions& options) {
  return load_airframe_from_string(read_file(path), path, options);
}

Airframe load_airframe_from_string(const std::string& urdf_xml, const std::string& path,
                                   const LoadOptions& options) {
  if (!(std::isfinite(options.gravity) && options.gravity > 0.0)) {
    throw std::invalid_argument("load_airframe: LoadOptions::gravity must be positive and finite");
  }
  const std::string& file = path;

  // 1. XML.
  tinyxml2::XMLDocument doc;
  if (doc.Parse(urdf_xml.data(), urdf_xml.size()) != tinyxml2::XML_SUCCESS) {
    const char* s1 = doc.ErrorStr();
    throw InputError(file, "line " + std::to_string(doc.ErrorLineNum()),
                     std::string("not well-formed XML (") + one_line(s1 ? s1 : doc.ErrorName()) + ")");
  }
  const XMLElement* robot = doc.RootElement();
  if (!robot || std::string_view(robot->Name()) != "robot") {
    throw InputError(file, robot ? "<" + std::string(robot->Name()) + ">" + at_line(robot) : "document",
                     "not a URDF: the root element must be <robot>");
  }
  const std::string robot_name = robot->Attribute("name") ? robot->Attribute("name") : "";
  const std::string robot_element = "robot '" + robot_name + "'";

  // 2. + 3. Numbers, then urdfdom.
  prevalidate_numbers(file, robot);
  prevalidate_tree(file, robot);
  const urdf::ModelInterfaceSharedPtr model = parse_with_urdfdom(urdf_xml, file, robot_element);

  std::unordered_map<std::string, const XMLElement*> joint_xml;
  for (const XMLElement* j = robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    if (const char* n = j->Attribute("name")) joint_xml.emplace(n, j);
  }
  std::unordered_map<std::string, const XMLElement*> link_xml;
  for (const XMLElement* l = robot->FirstChildElement("link"); l; l = l->NextSiblingElement("link")) {
    if (const char* n = l->Attribute("name")) link_xml.emplace(n, l);
  }
  auto joint_element = [&](const std::string& name) {
    const auto it = joint_xml.find(name);
    return "joint '" + name + "'" + (it != joint_xml.end() ? at_line(it->second) : std::string());
  };
  auto link_element = [&](const std::string& name) {
    const auto it = link_xml.find(name);
    return "link '" + name + "'" + (it != link_xml.end() ? at_line(it->second) : std::string());
  };

  // 5a. Link frames in the root (base) frame: T_child = T_parent * T_joint origin.
  const urdf::LinkConstSharedPtr root = model->getRoot();
  if (!root) throw InputError(file, robot_element, "has no root link");
  std::map<std::string, Frame> link_frame;
  {
    std::vector<urdf::LinkConstSharedPtr> stack{root};
    link_frame.emplace(root->name, Frame{});
    while (!stack.empty()) {
      const urdf::LinkConstSharedPtr link = stack.back();
      stack.pop_back();
      const Frame parent = link_frame.at(link->name);
      for (const auto& j : link->child_joints) {
        const Frame jf = to_frame(j->parent_to_joint_origin_transform);
        if (!jf.p.allFinite() || !jf.R.allFinite()) {
          throw InputError(file, joint_element(j->name), "origin is not finite");
        }
        link_frame[j->child_link_name] = compose(parent, jf);
      }
      for (const auto& c : link->child_links) stack.push_back(c);
    }
  }

  // 5b. Composite mass properties of all links.
  std::vector<LinkMass> masses;
  for (const auto& [name, link] : model->links_) {
    if (!link->inertial) continue;
    const urdf::Inertial& in = *link->inertial;
    const std::string el = link_element(name) + " <inertial>";
    const Eigen::Matrix3d I = inertia_matrix(in);
    if (!std::isfinite(in.mass) || !I.allFinite()) throw InputError(file, el, "mass or inertia is not finite");
    if (in.mass < 0.0) throw InputError(file, el, "mass must be non-negative (got " + fmt(in.mass) + ")");
    const double scale = I.cwiseAbs().maxCoeff();
    if (scale > 0.0) {
      const double lmin = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I, Eigen::EigenvaluesOnly).eigenvalues()(0);
      if (lmin < -1e-12 * scale) {
        throw InputError(file, el,
                         "inertia tensor is not positive semi-definite (smallest principal moment " + fmt(lmin) + ")");
      }
    }
    const auto lf = link_frame.find(name);
    if (lf == link_frame.end()) throw InputError(file, link_element(name), "is not connected to the root link");
    const Frame f = compose(lf->second, to_frame(in.origin));
    if (!f.p.allFinite() || !f.R.allFinite()) throw InputError(file, el, "origin is not finite");
    masses.push_back({name, in.mass, f.p, rotate_inertia(f, I)});
  }
  const MassProperties mp = composite(masses);
  if (!(mp.mass > 0.0)) {
    throw InputError(file, robot_element,
                     "composite mass of all links must be positive (got " + fmt(mp.mass) + " kg)");
  }

  // 4. + 5c. Rotors.
  const std::vector<MotorBlock> blocks = read_motor_blocks(file, robot);
  std::vector<Rotor> rotors;
  std::map<std::string, const MotorBlock*> by_joint;
  for (const MotorBlock& b : blocks) {
    const urdf::JointConstSharedPtr j = model->getJoint(b.joint);
    if (!j) throw InputError(file, b.element, "jointName '" + b.joint + "' names no joint of the URDF");
    if (const auto [it, fresh] = by_joint.emplace(b.joint, &b); !fresh) {
      throw InputError(file, b.element,
                       "duplicate rotor: joint '" + b.joint + "' already carries the rotor of " + it->second->element);
    }
    const std::string jel = joint_element(b.joint);
    if (j->type != urdf::Joint::CONTINUOUS && j->type != urdf::Joint::REVOLUTE) {
      throw InputError(file, jel,
                       "rotor joint (of " + b.element + ") must be 'continuous' or 'revolute' (a rotor spins about "
                       "the joint axis; fixed, prismatic, planar and floating joints have no spin axis)");
    }
    const auto xit = joint_xml.find(b.joint);
    if (xit == joint_xml.end() || !xit->second->FirstChildElement("axis")) {
      throw InputError(file, jel,
                       "rotor joint has no <axis>; give the thrust axis explicitly (URDF would default to 1 0 0)");
    }
    if (b.link && *b.link != j->child_link_name) {
      throw InputError(file, b.element,
                       "linkName '" + *b.link + "' is not the child link '" + j->child_link_name + "' of joint '" +
                           b.joint + "'");
    }
    const Eigen::Vector3d a_joint(j->axis.x, j->axis.y, j->axis.z);
    const double an = a_joint.norm();
    if (!std::isfinite(an) || an == 0.0) throw InputError(file, jel, "rotor joint axis is zero");
    const Eigen::Vector3d a_local = a_joint / an;

    const urdf::LinkConstSharedPtr child = model->getLink(j->child_link_name);
    const std::string lel = link_element(j->child_link_name);
    if (!child || !child->inertial) {
      throw InputError(file, lel,
                       "rotor link (of " + jel + ") has no <inertial>; J_p is its inertia about the rotor axis");
    }
    const auto jfit = link_frame.find(j->child_link_name);
    if (jfit == link_frame.end()) throw InputError(file, jel, "is not connected to the root link");
    const Frame& jf = jfit->second;  // joint frame == child link frame

    Rotor r;
    r.joint = b.joint;
    r.link = j->child_link_name;
    r.position = jf.p;
    r.axis = jf.apply_rotation(a_local);
    r.axis /= r.axis.norm();
    r.spin = b.spin;
    r.k_b = b.k_b;
    r.yaw_ratio = b.moment_constant;
    r.max_rot_velocity = b.max_rot_velocity;
    r.time_constant_up = b.time_constant_up;
    r.time_constant_down = b.time_constant_down;
    r.u_max = b.k_b * (b.max_rot_velocity * b.max_rot_velocity);
    if (!(std::isfinite(r.u_max) && r.u_max > 0.0)) {
      throw InputError(file, b.element,
                       "thrust limit motorConstant * maxRotVelocity^2 = " + fmt(r.u_max) + " N is not a positive "
                       "finite number");
    }
    // J_p = a^T I a, the rotor link's inertia about its CoM, in its own frame.
    const Frame inertial_frame = to_frame(child->inertial->origin);
    const Eigen::Matrix3d I_link = rotate_inertia(inertial_frame, inertia_matrix(*child->inertial));
    r.J_p = a_local.dot(I_link * a_local);
    if (!(std::isfinite(r.J_p) && r.J_p >= 0.0)) {
      throw InputError(file, lel, "rotor inertia about the axis J_p = " + fmt(r.J_p) + " must be non-negative");
    }
    rotors.push_back(std::move(r));
  }

  const int n = static_cast<int>(rotors.size());
  if (n < 4) {
    throw InputError(file, robot_element,
                     "has " + std::to_string(n) +
                         " rotors (RotorS librotors_gazebo_motor_model plugin blocks); at least 4 are needed");
  }

  // Numbering: motorNumber + 1 for every block, or file order for none.
  const auto numbered = std::count_if(blocks.begin(), blocks.end(), [](const MotorBlock& b) { return b.motor_number.has_value(); });
  if (numbered != 0 && numbered != n) {
    const auto it = std::find_if(blocks.begin(), blocks.end(),
                                 [](const MotorBlock& b) { return !b.motor_number.has_value(); });
    throw InputError(file, it->element,
                     "motorNumber must be given in every motor plugin block or in none (" + std::to_string(numbered) +
                         " of " + std::to_string(n) + " have one)");
  }
  std::vector<const MotorBlock*> by_number(static_cast<std::size_t>(n), nullptr);
  for (int i = 0; i < n; ++i) {
    const MotorBlock& b = blocks[static_cast<std::size_t>(i)];
    long k = i;
    if (numbered) {
      k = *b.motor_number;
      if (k < 0 || k >= n) {
        throw InputError(file, b.element,
                         "motorNumber " + std::to_string(k) + " is out of range: " + std::to_string(n) +
                             " rotors must be numbered 0.." + std::to_string(n - 1) + " without gaps");
      }
      if (const MotorBlock* other = by_number[static_cast<std::size_t>(k)]) {
        throw InputError(file, b.element,
                         "duplicate rotor: motorNumber " + std::to_string(k) + " is also used by " + other->element);
      }
    }
    by_number[static_cast<std::size_t>(k)] = &b;
    rotors[static_cast<std::size_t>(i)].number = static_cast<int>(k) + 1;
  }
  std::sort(rotors.begin(), rotors.end(), [](const Rotor& a, const Rotor& b) { return a.number < b.number; });

  // Hover: sum_i u_max,i a_z,i >= m g.
  std::vector<double> lift;
  for (const Rotor& r : rotors) lift.push_back(r.u_max * r.axis.z());
  const double max_lift = exact::exact_sum(lift);
  const double weight = mp.mass * options.gravity;
  if (max_lift < weight) {
    throw InputError(file, robot_element,
                     "cannot hover: at full speed the rotors give " + fmt(max_lift) +
                         " N along body z (sum of u_max * axis_z) but the weight m g is " + fmt(weight) + " N (m = " +
                         fmt(mp.mass) + " kg)");
  }

  Airframe af;
  af.name = model->getName();
  af.source_file = path;
  af.mass = mp.mass;
  af.com = mp.com;
  af.inertia = mp.inertia;
  af.gravity = options.gravity;
  af.rotors = std::move(rotors);
  af.finalize();
  return af;
}

}  // namespace hamr
