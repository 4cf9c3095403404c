/// @file urdf_loader.cpp
/// URDF + RotorS motor blocks -> hamr::Airframe.
///
/// load_airframe_from_string() runs these steps, in this order, each a
/// function below; each throws hamr::InputError "FILE: ELEMENT: PROBLEM":
///  1. parse_xml: tinyxml2 parse (well-formedness, line numbers), the root
///     must be <robot>; at most LoadOptions::max_links links and joints; the
///     robot name and every link and joint name by the one name rule
///     (hamr::check_name: printable, at most 200 bytes, no control or
///     bidirectional formatting character); motor plugin names in step 5;
///  2. check_numbers: every numeric attribute urdfdom will read for the mass
///     model and the kinematics (origins, axes, masses, inertias) in the
///     strict syntax of hamr/core/number.hpp and within its plausibility
///     limit (hamr/core/input_limits.hpp), reported with its element and
///     line; an element urdfdom reads once (<origin>, <axis>, <inertial>,
///     <mass>, ...) may appear once;
///  3. check_tree: the joints' links form a tree (no self-loop, no link with
///     two parents, no loop of joints), in time linear in the joints;
///  4. parse_with_urdfdom: the kinematic tree, console_bridge output captured
///     and folded into the one-line message;
///  5. read_motor_blocks: the RotorS motor blocks, read with tinyxml2
///     (urdfdom ignores <gazebo>);
///  6. compose_link_frames: every link frame in the root frame, one
///     composition per joint (linear in the chain depth), each position
///     within limits::kPosition;
///  7. composite_mass: mass, centre of mass and inertia of all links;
///  8. make_rotors: position, axis, constants, u_max and J_p of each rotor;
///  9. number_rotors: motorNumber + 1, or the file order;
/// 10. check_hover: the rotors can lift the airframe;
/// then Airframe::finalize().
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
#include <cmath>
#include <cstring>
#include <mutex>
#include <optional>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "hamr/core/error.hpp"
#include "hamr/core/input_file.hpp"
#include "hamr/core/input_limits.hpp"
#include "hamr/core/names.hpp"
#include "hamr/core/number.hpp"
#include "hamr/core/rotor_set.hpp"
#include "hamr/core/text.hpp"
#include "hamr/exact/exact_predicates.hpp"

namespace hamr {
namespace {

using tinyxml2::XMLElement;

// ---------------------------------------------------------------------------
// Small text helpers
// ---------------------------------------------------------------------------

/// A library message folded for readability: newlines and tabs as spaces, at most 400
/// characters (the CLI then escapes what is left: hamr::one_line).
std::string folded(std::string s) {
  for (char& c : s) {
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
  }
  if (s.size() > 400) s = s.substr(0, 400) + "...";
  return s;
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

std::string line_of(const XMLElement* e) { return "line " + std::to_string(e->GetLineNum()); }
std::string at_line(const XMLElement* e) { return " (" + line_of(e) + ")"; }

/// The name attribute for messages, abbreviated when long.
std::string name_of(const XMLElement* e) {
  const char* n = e->Attribute("name");
  return quote(n ? n : "");
}

/// The parsed document and what every later step needs to name elements.
struct UrdfDocument {
  std::string file;
  tinyxml2::XMLDocument xml;
  const XMLElement* robot = nullptr;
  std::string robot_element;  ///< "robot 'name'"
  /// By name (the first of a name); the keys point into `xml`.
  std::unordered_map<std::string_view, const XMLElement*> joints, links;

  std::string joint_element(const std::string& name) const {
    const auto it = joints.find(name);
    return "joint " + quote(name) + (it != joints.end() ? at_line(it->second) : std::string());
  }
  std::string link_element(const std::string& name) const {
    const auto it = links.find(name);
    return "link " + quote(name) + (it != links.end() ? at_line(it->second) : std::string());
  }
};

// ---------------------------------------------------------------------------
// Step 1: XML
// ---------------------------------------------------------------------------

void parse_xml(const std::string& text, std::size_t max_links, UrdfDocument& doc) {
  if (doc.xml.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS) {
    const char* s1 = doc.xml.ErrorStr();
    throw InputError(doc.file, "line " + std::to_string(doc.xml.ErrorLineNum()),
                     std::string("not well-formed XML (") + folded(s1 ? s1 : doc.xml.ErrorName()) + ")");
  }
  const XMLElement* robot = doc.xml.RootElement();
  if (!robot || std::string_view(robot->Name()) != "robot") {
    throw InputError(doc.file, robot ? "<" + folded(robot->Name()) + ">" + at_line(robot) : "document",
                     "not a URDF: the root element must be <robot>");
  }
  doc.robot = robot;
  // Every name of the file by the one rule (hamr/core/names.hpp), before any use.
  // (A missing name attribute is urdfdom's to report, in step 4.)
  if (const char* robot_name = robot->Attribute("name"))
    check_name(robot_name, doc.file, "robot name" + at_line(robot));
  doc.robot_element = "robot " + name_of(robot);
  for (const char* tag : {"joint", "link"}) {
    auto& by_name = std::string_view(tag) == "joint" ? doc.joints : doc.links;
    std::size_t count = 0;
    for (const XMLElement* e = robot->FirstChildElement(tag); e; e = e->NextSiblingElement(tag)) {
      if (++count > max_links) {
        throw InputError(doc.file, doc.robot_element,
                         "has more than " + std::to_string(max_links) + " <" + tag + "> elements (" + line_of(e) +
                             "; a multirotor has tens)");
      }
      if (const char* n = e->Attribute("name")) {
        check_name(n, doc.file, std::string("<").append(tag).append(">").append(at_line(e)));
        by_name.emplace(n, e);
      }
    }
  }
}

// ---------------------------------------------------------------------------
// Step 2: strict numeric attributes on the XML tree
// ---------------------------------------------------------------------------

/// An element's name for messages, "joint 'c1' <origin>", built only when a
/// message needs it (the checks below run for every link and joint).
struct ElementName {
  const char* kind;         ///< "link", "joint"
  const XMLElement* owner;  ///< the <link> or <joint>
  const char* path;         ///< "", " <inertial>", " <inertial> <mass>", ...
  std::string text() const { return std::string(kind) + " " + name_of(owner) + path; }
};

/// Checks attribute `attr` of `e` (if present) holds `count` numbers within b.
void check_numbers(const std::string& file, const ElementName& element, const XMLElement* e, const char* attr,
                   std::size_t count, const Bounds& b) {
  const char* text = e->Attribute(attr);
  if (text == nullptr) return;  // urdfdom applies the URDF default
  const auto fail = [&](const std::string& problem) {
    throw InputError(file, element.text() + at_line(e), std::string(attr) + " " + quote(text) + problem);
  };
  const auto parts = split_blanks(text);
  if (parts.size() != count) fail(" must have " + std::to_string(count) + (count == 1 ? " number" : " numbers"));
  for (const auto& p : parts) {
    const RealLiteral r = parse_real(p);
    if (!r.ok()) fail(": " + literal_problem(p, r.fault));
    if (!b.contains(r.value)) fail(": " + b.violation(r.value));
  }
}

/// The single child `tag` of `parent` (nullptr when absent); urdfdom would
/// read the first of several silently, so a repeat is an error.
const XMLElement* single_child(const std::string& file, const ElementName& element, const XMLElement* parent,
                               const char* tag) {
  const XMLElement* c = parent->FirstChildElement(tag);
  if (c) {
    if (const XMLElement* again = c->NextSiblingElement(tag)) {
      throw InputError(file, element.text() + at_line(parent),
                       std::string("has more than one <") + tag + "> (lines " + std::to_string(c->GetLineNum()) +
                           " and " + std::to_string(again->GetLineNum()) + ")");
    }
  }
  return c;
}

void check_origin(const std::string& file, const ElementName& element, const char* origin_path,
                  const XMLElement* parent) {
  if (const XMLElement* o = single_child(file, element, parent, "origin")) {
    const ElementName at{element.kind, element.owner, origin_path};
    check_numbers(file, at, o, "xyz", 3, limits::kPosition);
    check_numbers(file, at, o, "rpy", 3, limits::kAngle);
  }
}

void check_numbers(const UrdfDocument& doc) {
  const std::string& file = doc.file;
  for (const XMLElement* l = doc.robot->FirstChildElement("link"); l; l = l->NextSiblingElement("link")) {
    if (const XMLElement* in = single_child(file, {"link", l, ""}, l, "inertial")) {
      const ElementName el{"link", l, " <inertial>"};
      check_origin(file, el, " <inertial> <origin>", in);
      if (const XMLElement* m = single_child(file, el, in, "mass")) {
        check_numbers(file, {"link", l, " <inertial> <mass>"}, m, "value", 1, limits::kLinkMass);
      }
      if (const XMLElement* i = single_child(file, el, in, "inertia")) {
        for (const char* a : {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"}) {
          check_numbers(file, {"link", l, " <inertial> <inertia>"}, i, a, 1, limits::kInertia);
        }
      }
    }
  }
  for (const XMLElement* j = doc.robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    const ElementName name{"joint", j, ""};
    check_origin(file, name, " <origin>", j);
    if (const XMLElement* a = single_child(file, name, j, "axis")) {
      check_numbers(file, {"joint", j, " <axis>"}, a, "xyz", 3, limits::kAxisComponent);
    }
    (void)single_child(file, name, j, "parent");
    (void)single_child(file, name, j, "child");
  }
}

// ---------------------------------------------------------------------------
// Step 3: the joints' links form a tree
// ---------------------------------------------------------------------------

/// The joints' parent/child links must form a tree before urdfdom sees them:
/// no joint whose child is its own parent, no link that is the child of two
/// joints, no loop of joints. (urdfdom rejects such files too, but links the
/// loop into shared_ptr cycles first and leaks the whole model.) Joints
/// without both links are left to urdfdom's own error. From each joint's
/// child (in file order) the links are walked towards the root; a walk stops
/// at a link an earlier walk reached, so every link is walked once and the
/// work is linear in the joints however deep the tree.
void check_tree(const UrdfDocument& doc) {
  struct Parent {
    std::string_view link;
    const XMLElement* joint;
  };
  // child link -> (parent link, joint); the names point into doc.xml.
  std::unordered_map<std::string_view, Parent> parent_of;
  parent_of.reserve(doc.joints.size());
  for (const XMLElement* j = doc.robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    const XMLElement* p = j->FirstChildElement("parent");
    const XMLElement* c = j->FirstChildElement("child");
    const char* parent = p ? p->Attribute("link") : nullptr;
    const char* child = c ? c->Attribute("link") : nullptr;
    if (!parent || !child) continue;
    const auto element = [&] { return "joint " + name_of(j) + at_line(j); };
    if (std::string_view(parent) == child) {
      throw InputError(doc.file, element(), "connects link " + quote(child) + " to itself");
    }
    const auto [it, inserted] = parent_of.emplace(child, Parent{parent, j});
    if (!inserted) {
      throw InputError(doc.file, element(),
                       "makes link " + quote(child) + " the child of a second joint (also the child of joint " +
                           name_of(it->second.joint) + at_line(it->second.joint) + "); the links must form a tree");
    }
  }
  // 0 = not visited, 1 = on the current walk, 2 = reaches a link without parent.
  std::unordered_map<std::string_view, char> state;
  state.reserve(2 * parent_of.size());
  std::vector<std::string_view> walk;
  for (const XMLElement* j = doc.robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    const XMLElement* c = j->FirstChildElement("child");
    const char* start = c ? c->Attribute("link") : nullptr;
    if (!start || !parent_of.count(start)) continue;
    walk.clear();
    std::string_view link = start;
    for (;;) {
      char& s = state[link];
      if (s == 2) break;
      if (s == 1) {
        const Parent& p = parent_of.at(link);
        throw InputError(doc.file, "joint " + name_of(p.joint) + at_line(p.joint),
                         "is part of a loop of joints through link " + quote(link) + "; the links must form a tree");
      }
      s = 1;
      walk.push_back(link);
      const auto up = parent_of.find(link);
      if (up == parent_of.end()) break;
      link = up->second.link;
    }
    for (std::string_view l : walk) state[l] = 2;
  }
  // No loop, but a tree also has a root: a link that is no joint's child. Without one urdfdom
  // also ties the links into shared_ptr cycles before it fails (a loop whose
  // closing joint names a link the file does not have: leaked).
  if (!doc.links.empty() &&
      std::all_of(doc.links.begin(), doc.links.end(), [&](const auto& l) { return parent_of.count(l.first) > 0; })) {
    throw InputError(doc.file, doc.robot_element,
                     "has no root link: every link is the child of a joint; the links must form a tree");
  }
}

// ---------------------------------------------------------------------------
// Step 4: urdfdom with console_bridge captured
// ---------------------------------------------------------------------------

/// Collects console_bridge errors instead of printing them.
class CapturingOutputHandler final : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) errors.push_back(folded(text));
  }
  std::vector<std::string> errors;
};

/// Installs a capturing handler for the scope. console_bridge's handler is
/// process-global: loads are serialised by a mutex (they are rare and short).
class ConsoleCapture {
 public:
  explicit ConsoleCapture(CapturingOutputHandler* handler)
      : lock_(mutex()), previous_(console_bridge::getOutputHandler()), level_(console_bridge::getLogLevel()) {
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

urdf::ModelInterfaceSharedPtr parse_with_urdfdom(const std::string& xml, const UrdfDocument& doc) {
  CapturingOutputHandler handler;
  urdf::ModelInterfaceSharedPtr model;
  std::string exception_text;
  {
    ConsoleCapture capture(&handler);
    try {
      model = urdf::parseURDF(xml);
    } catch (const std::exception& e) {
      exception_text = folded(e.what());
    }
  }
  if (!model) {
    std::string why;
    for (const auto& e : handler.errors) why += (why.empty() ? "" : "; ") + e;
    if (!exception_text.empty()) why += (why.empty() ? "" : "; ") + exception_text;
    if (why.empty()) why = "unknown error";
    throw InputError(doc.file, doc.robot_element, "not a valid URDF (urdfdom: " + folded(why) + ")");
  }
  return model;
}

// ---------------------------------------------------------------------------
// Frames and mass properties (steps 6 and 7)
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
  Eigen::Vector3d c;  ///< CoM in the base frame
  Eigen::Matrix3d I;  ///< about its CoM, base axes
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
// Step 5: RotorS motor blocks
// ---------------------------------------------------------------------------

struct MotorBlock {
  const XMLElement* plugin = nullptr;
  std::string element;  ///< "plugin 'name' (line n)" for messages
  std::string joint;
  std::optional<std::string> link;
  Spin spin = Spin::CW;
  double k_b = 0.0;
  double moment_constant = 0.0;
  double max_rot_velocity = 0.0;
  double time_constant_up = kDefaultTimeConstantUp;
  double time_constant_down = kDefaultTimeConstantDown;
  std::optional<long long> motor_number;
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

/// A RotorS constant within its plausibility limit (all are positive).
double motor_constant(const std::string& file, const MotorBlock& b, const char* tag, const Bounds& bounds) {
  const std::string text = required_text(file, b, tag);
  const RealLiteral r = parse_real(text);
  if (!r.ok()) throw InputError(file, b.element, std::string(tag) + " " + literal_problem(text, r.fault));
  if (!bounds.contains(r.value)) throw InputError(file, b.element, std::string(tag) + " " + bounds.violation(r.value));
  return r.value;
}

std::vector<MotorBlock> read_motor_blocks(const UrdfDocument& doc) {
  const std::string& file = doc.file;
  std::vector<const XMLElement*> plugins;
  for (const XMLElement* g = doc.robot->FirstChildElement("gazebo"); g; g = g->NextSiblingElement("gazebo")) {
    for (const XMLElement* p = g->FirstChildElement("plugin"); p; p = p->NextSiblingElement("plugin")) {
      if (!is_motor_plugin(p)) continue;
      if (plugins.size() == static_cast<std::size_t>(kMaxRotors)) {
        throw InputError(file, doc.robot_element,
                         "has more than " + std::to_string(kMaxRotors) + " rotors (motor plugin blocks; the " +
                             std::to_string(kMaxRotors + 1) + "th on " + line_of(p) + ")");
      }
      plugins.push_back(p);
    }
  }
  std::vector<MotorBlock> blocks;
  int index = 0;
  for (const XMLElement* p : plugins) {
    ++index;
    MotorBlock b;
    b.plugin = p;
    const char* name = p->Attribute("name");
    if (name && *name) check_name(name, file, "motor plugin #" + std::to_string(index) + at_line(p));
    b.element = (name && *name ? "plugin " + quote(name) : "motor plugin #" + std::to_string(index)) + at_line(p);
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
      throw InputError(file, b.element, "unknown turningDirection " + quote(dir) + " (expected 'cw' or 'ccw')");
    }
    b.k_b = motor_constant(file, b, "motorConstant", limits::kMotorConstant);
    b.moment_constant = motor_constant(file, b, "momentConstant", limits::kMomentConstant);
    b.max_rot_velocity = motor_constant(file, b, "maxRotVelocity", limits::kMaxRotVelocity);
    // Optional: the first-order rotor-speed response (RotorS defaults when absent).
    if (single_child(file, b, "timeConstantUp")) {
      b.time_constant_up = motor_constant(file, b, "timeConstantUp", limits::kMotorTimeConstant);
    }
    if (single_child(file, b, "timeConstantDown")) {
      b.time_constant_down = motor_constant(file, b, "timeConstantDown", limits::kMotorTimeConstant);
    }
    if (const XMLElement* n = single_child(file, b, "motorNumber")) {
      const char* t = n->GetText();
      const std::string text(trim(t ? t : ""));
      const WholeLiteral w = parse_whole(text);
      if (!w.ok()) throw InputError(file, b.element, "motorNumber " + literal_problem(text, w.fault));
      b.motor_number = w.value;
    }
    blocks.push_back(std::move(b));
  }
  return blocks;
}

// ---------------------------------------------------------------------------
// Step 6: link frames
// ---------------------------------------------------------------------------

using LinkFrames = std::unordered_map<std::string, Frame>;

/// T_child = T_parent * T_joint origin for every joint, from the root down:
/// each link frame is composed once from its parent's (no walk to the root
/// per link), so the work is linear in the number of joints however deep
/// the chain. Every position must lie within limits::kPosition.
LinkFrames compose_link_frames(const UrdfDocument& doc, const urdf::ModelInterface& model) {
  const urdf::LinkConstSharedPtr root = model.getRoot();
  if (!root) throw InputError(doc.file, doc.robot_element, "has no root link");
  LinkFrames frames;
  frames.reserve(model.links_.size());
  frames.emplace(root->name, Frame{});
  std::vector<const urdf::Link*> stack{root.get()};
  while (!stack.empty()) {
    const urdf::Link* link = stack.back();
    stack.pop_back();
    const Frame parent = frames.at(link->name);
    for (const auto& j : link->child_joints) {
      const Frame f = compose(parent, to_frame(j->parent_to_joint_origin_transform));
      for (int k = 0; k < 3; ++k) {
        if (!limits::kPosition.contains(f.p(k))) {
          require_within(f.p(k), limits::kPosition, doc.file, doc.joint_element(j->name),
                         "places link " + quote(j->child_link_name) + " so that its coordinate " +
                             std::string(1, "xyz"[k]) + " in the root frame ");
        }
      }
      frames[j->child_link_name] = f;
    }
    for (const auto& c : link->child_links) stack.push_back(c.get());
  }
  return frames;
}

// ---------------------------------------------------------------------------
// Step 7: composite mass properties
// ---------------------------------------------------------------------------

MassProperties composite_mass(const UrdfDocument& doc, const urdf::ModelInterface& model, const LinkFrames& frames) {
  std::vector<LinkMass> masses;
  for (const auto& entry : model.links_) {
    const std::string& name = entry.first;  // not a structured binding: clang 14 cannot capture one
    if (!entry.second->inertial) continue;
    const urdf::Inertial& in = *entry.second->inertial;
    const auto el = [&] { return doc.link_element(name) + " <inertial>"; };
    const Eigen::Matrix3d I = inertia_matrix(in);
    if (!std::isfinite(in.mass) || !I.allFinite()) throw InputError(doc.file, el(), "mass or inertia is not finite");
    const double scale = I.cwiseAbs().maxCoeff();
    if (scale > 0.0) {
      const double lmin = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I, Eigen::EigenvaluesOnly).eigenvalues()(0);
      if (lmin < -1e-12 * scale) {
        throw InputError(
            doc.file, el(),
            "inertia tensor is not positive semi-definite (smallest principal moment " + approx_text(lmin) + ")");
      }
    }
    const auto lf = frames.find(name);
    if (lf == frames.end()) throw InputError(doc.file, doc.link_element(name), "is not connected to the root link");
    const Frame f = compose(lf->second, to_frame(in.origin));
    for (int k = 0; k < 3; ++k) {
      if (!limits::kPosition.contains(f.p(k))) {
        require_within(f.p(k), limits::kPosition, doc.file, el(),
                       "centre of mass coordinate " + std::string(1, "xyz"[k]) + " in the root frame ");
      }
    }
    masses.push_back({name, in.mass, f.p, rotate_inertia(f, I)});
  }
  const MassProperties mp = composite(masses);
  require_within(mp.mass, limits::kAirframeMass, doc.file, doc.robot_element, "composite mass of all links ");
  return mp;
}

// ---------------------------------------------------------------------------
// Step 8: rotors
// ---------------------------------------------------------------------------

std::vector<Rotor> make_rotors(const UrdfDocument& doc, const urdf::ModelInterface& model, const LinkFrames& frames,
                               const std::vector<MotorBlock>& blocks) {
  const std::string& file = doc.file;
  std::vector<Rotor> rotors;
  std::unordered_map<std::string, const MotorBlock*> by_joint;
  for (const MotorBlock& b : blocks) {
    const urdf::JointConstSharedPtr j = model.getJoint(b.joint);
    if (!j) throw InputError(file, b.element, "jointName " + quote(b.joint) + " names no joint of the URDF");
    if (const auto [it, fresh] = by_joint.emplace(b.joint, &b); !fresh) {
      throw InputError(
          file, b.element,
          "duplicate rotor: joint " + quote(b.joint) + " already carries the rotor of " + it->second->element);
    }
    const std::string jel = doc.joint_element(b.joint);
    if (j->type != urdf::Joint::CONTINUOUS && j->type != urdf::Joint::REVOLUTE) {
      throw InputError(file, jel,
                       "rotor joint (of " + b.element +
                           ") must be 'continuous' or 'revolute' (a rotor spins about "
                           "the joint axis; fixed, prismatic, planar and floating joints have no spin axis)");
    }
    const auto xit = doc.joints.find(b.joint);
    if (xit == doc.joints.end() || !xit->second->FirstChildElement("axis")) {
      throw InputError(file, jel,
                       "rotor joint has no <axis>; give the thrust axis explicitly (URDF would default to 1 0 0)");
    }
    if (b.link && *b.link != j->child_link_name) {
      throw InputError(file, b.element,
                       "linkName " + quote(*b.link) + " is not the child link " + quote(j->child_link_name) +
                           " of joint " + quote(b.joint));
    }
    const Eigen::Vector3d a_joint(j->axis.x, j->axis.y, j->axis.z);
    const double an = a_joint.norm();
    if (!(an >= limits::kMinAxisLength)) {
      throw InputError(file, jel, "rotor joint axis is zero or shorter than " + number_text(limits::kMinAxisLength));
    }
    const Eigen::Vector3d a_local = a_joint / an;

    const urdf::LinkConstSharedPtr child = model.getLink(j->child_link_name);
    const std::string lel = doc.link_element(j->child_link_name);
    if (!child || !child->inertial) {
      throw InputError(file, lel,
                       "rotor link (of " + jel + ") has no <inertial>; J_p is its inertia about the rotor axis");
    }
    const auto jfit = frames.find(j->child_link_name);
    if (jfit == frames.end()) throw InputError(file, jel, "is not connected to the root link");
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
    require_within(r.u_max, limits::kThrustLimit, file, b.element, "thrust limit motorConstant * maxRotVelocity^2 ");
    // J_p = a^T I a, the rotor link's inertia about its CoM, in its own frame.
    const Frame inertial_frame = to_frame(child->inertial->origin);
    const Eigen::Matrix3d I_link = rotate_inertia(inertial_frame, inertia_matrix(*child->inertial));
    r.J_p = a_local.dot(I_link * a_local);
    if (!(std::isfinite(r.J_p) && r.J_p >= 0.0)) {
      throw InputError(file, lel, "rotor inertia about the axis J_p = " + approx_text(r.J_p) + " must be non-negative");
    }
    rotors.push_back(std::move(r));
  }
  const int n = static_cast<int>(rotors.size());
  if (n < 4) {
    throw InputError(file, doc.robot_element,
                     "has " + std::to_string(n) +
                         " rotors (RotorS librotors_gazebo_motor_model plugin blocks); at least 4 are needed");
  }
  return rotors;
}

// ---------------------------------------------------------------------------
// Step 9: numbering
// ---------------------------------------------------------------------------

/// Rotor number = motorNumber + 1 for every block, or the file order when no
/// block has one; `rotors` (in block order) are then sorted by number.
void number_rotors(const UrdfDocument& doc, const std::vector<MotorBlock>& blocks, std::vector<Rotor>& rotors) {
  const int n = static_cast<int>(rotors.size());
  const auto numbered =
      std::count_if(blocks.begin(), blocks.end(), [](const MotorBlock& b) { return b.motor_number.has_value(); });
  if (numbered != 0 && numbered != n) {
    const auto it =
        std::find_if(blocks.begin(), blocks.end(), [](const MotorBlock& b) { return !b.motor_number.has_value(); });
    throw InputError(doc.file, it->element,
                     "motorNumber must be given in every motor plugin block or in none (" + std::to_string(numbered) +
                         " of " + std::to_string(n) + " have one)");
  }
  std::vector<const MotorBlock*> by_number(static_cast<std::size_t>(n), nullptr);
  for (int i = 0; i < n; ++i) {
    const MotorBlock& b = blocks[static_cast<std::size_t>(i)];
    long long k = i;
    if (numbered) {
      k = *b.motor_number;
      if (k < 0 || k >= n) {
        throw InputError(doc.file, b.element,
                         "motorNumber " + std::to_string(k) + " is out of range: " + std::to_string(n) +
                             " rotors must be numbered 0.." + std::to_string(n - 1) + " without gaps");
      }
      if (const MotorBlock* other = by_number[static_cast<std::size_t>(k)]) {
        throw InputError(doc.file, b.element,
                         "duplicate rotor: motorNumber " + std::to_string(k) + " is also used by " + other->element);
      }
    }
    by_number[static_cast<std::size_t>(k)] = &b;
    rotors[static_cast<std::size_t>(i)].number = static_cast<int>(k) + 1;
  }
  std::sort(rotors.begin(), rotors.end(), [](const Rotor& a, const Rotor& b) { return a.number < b.number; });
}

// ---------------------------------------------------------------------------
// Step 10: hover
// ---------------------------------------------------------------------------

/// sum_i u_max,i a_z,i >= m g (summed exactly).
void check_hover(const UrdfDocument& doc, const std::vector<Rotor>& rotors, const MassProperties& mp, double gravity) {
  std::vector<double> lift;
  for (const Rotor& r : rotors) lift.push_back(r.u_max * r.axis.z());
  const double max_lift = exact::exact_sum(lift);
  const double weight = mp.mass * gravity;
  if (max_lift < weight) {
    throw InputError(doc.file, doc.robot_element,
                     "cannot hover: at full speed the rotors give " + approx_text(max_lift) +
                         " N along body z (sum of u_max * axis_z) but the weight m g is " + approx_text(weight) +
                         " N (m = " + approx_text(mp.mass) + " kg)");
  }
}

}  // namespace

Airframe load_airframe(const std::string& path, const LoadOptions& options) {
  return load_airframe_from_string(read_input_file(path, limits::kAirframeFile), path, options);
}

Airframe load_airframe_from_string(const std::string& urdf_xml, const std::string& path, const LoadOptions& options) {
  if (!(std::isfinite(options.gravity) && limits::kGravity.contains(options.gravity))) {
    throw std::invalid_argument("load_airframe: LoadOptions::gravity " + limits::kGravity.violation(options.gravity));
  }
  UrdfDocument doc;
  doc.file = path;
  parse_xml(urdf_xml, options.max_links, doc);                                    // 1
  check_numbers(doc);                                                             // 2
  check_tree(doc);                                                                // 3
  const urdf::ModelInterfaceSharedPtr model = parse_with_urdfdom(urdf_xml, doc);  // 4
  const std::vector<MotorBlock> blocks = read_motor_blocks(doc);                  // 5
  const LinkFrames frames = compose_link_frames(doc, *model);                     // 6
  const MassProperties mp = composite_mass(doc, *model, frames);                  // 7
  std::vector<Rotor> rotors = make_rotors(doc, *model, frames, blocks);           // 8
  number_rotors(doc, blocks, rotors);                                             // 9
  check_hover(doc, rotors, mp, options.gravity);                                  // 10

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
