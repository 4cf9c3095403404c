/// One test per malformed input: each asserts the one-line InputError message
/// "FILE: ELEMENT: PROBLEM" names the file, the element and the problem.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <string>

#include "airframe_test_paths.hpp"
#include "chain_urdf.hpp"
#include "hamr/airframe/urdf_loader.hpp"
#include "hamr/core/error.hpp"
#include "hamr/core/input_limits.hpp"
#include "test_files.hpp"
#include "test_urdf.hpp"

namespace hamr {
namespace {

using test::kAirframes;
using test::kData;

using test::expect_input_error;
using test::quad_urdf;
using test::with;

TEST(LoaderErrors, ValidTemplateLoads) {
  // The bad inputs below are one edit away from this file.
  const Airframe af = load_airframe_from_string(quad_urdf(), "good.urdf");
  EXPECT_EQ(af.rotor_count(), 4);
  EXPECT_NEAR(af.mass, 1.04, 1e-15);
}

// ----------------------------------------------------------------- files

TEST(LoaderErrors, MissingFile) {
  const std::string path = kData + "no_such_airframe.urdf";
  try {
    (void)load_airframe(path);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": file: cannot be opened (No such file or directory)");
    EXPECT_EQ(e.file(), path);
  }
}

TEST(LoaderErrors, DirectoryIsNotAFile) {
  try {
    (void)load_airframe(kData);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), kData + ": file: is a directory, not a regular file");
  }
}

/// The one-line message of load_airframe(path), which must throw InputError naming path.
std::string file_error(const std::string& path) {
  try {
    (void)load_airframe(path);
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.element(), "file");
    return e.what();
  }
  ADD_FAILURE() << path << " loaded";
  return "";
}

// Devices are refused before a byte is read: /dev/zero and /dev/urandom
// would otherwise fill memory without end.
TEST(LoaderErrors, DevicesAreNotFiles) {
  EXPECT_EQ(file_error("/dev/zero"), "/dev/zero: file: is a character device, not a regular file");
  EXPECT_EQ(file_error("/dev/urandom"), "/dev/urandom: file: is a character device, not a regular file");
  EXPECT_EQ(file_error("/dev/null"), "/dev/null: file: is a character device, not a regular file");
}

// A FIFO without a writer: opened without blocking (O_NONBLOCK), then refused.
TEST(LoaderErrors, FifoIsRefusedWithoutBlocking) {
  hamr::test::TempDir dir("fifo");
  const std::string path = (dir / "airframe.urdf").string();
  ASSERT_EQ(::mkfifo(path.c_str(), 0600), 0);
  EXPECT_EQ(file_error(path), path + ": file: is a FIFO (named pipe), not a regular file");
}

TEST(LoaderErrors, SocketIsRefused) {
  hamr::test::TempDir dir("sock");
  const std::string path = (dir / "airframe.urdf").string();
  const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
  ASSERT_GE(fd, 0);
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  ASSERT_LT(path.size(), sizeof addr.sun_path);
  std::memcpy(addr.sun_path, path.c_str(), path.size() + 1);
  ASSERT_EQ(::bind(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof addr), 0);
  EXPECT_EQ(file_error(path), path + ": file: is a socket, not a regular file");
  ::close(fd);
}

// limits::kAirframeFile: 64 MiB. A sparse file one byte larger is refused by
// its size, before it is read.
TEST(LoaderErrors, FileLargerThanTheLimit) {
  hamr::test::TempDir dir("big");
  const std::string path = (dir / "big.urdf").string();
  const int fd = ::open(path.c_str(), O_CREAT | O_WRONLY, 0600);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::ftruncate(fd, static_cast<off_t>(limits::kAirframeFile.max_bytes + 1)), 0);
  ::close(fd);
  EXPECT_EQ(file_error(path), path +
                                  ": file: is larger than the limit of 67108864 bytes for a URDF airframe (it has "
                                  "67108865 bytes)");
}

// A symbolic link to a regular file is a normal input (the target is read);
// one to a directory or a device is refused like its target, named by the link.
TEST(LoaderErrors, SymbolicLinksAreFollowed) {
  hamr::test::TempDir dir("link");
  const std::filesystem::path good = dir / "quad.urdf", to_dir = dir / "dir.urdf", to_zero = dir / "zero.urdf";
  std::filesystem::create_symlink(kAirframes + "quad_x.urdf", good);
  std::filesystem::create_symlink(kData, to_dir);
  std::filesystem::create_symlink("/dev/zero", to_zero);
  EXPECT_EQ(load_airframe(good.string()).rotor_count(), 4);
  EXPECT_EQ(file_error(to_dir.string()), to_dir.string() + ": file: is a directory, not a regular file");
  EXPECT_EQ(file_error(to_zero.string()), to_zero.string() + ": file: is a character device, not a regular file");
}

TEST(LoaderErrors, NotXmlReportsTinyxml2ErrorWithLine) {
  const std::string path = kData + "not_xml.urdf";
  try {
    (void)load_airframe(path);
    FAIL();
  } catch (const InputError& e) {
    const std::string m = e.what();
    // tinyxml2 reports the line of the element left open (<link> on line 4).
    EXPECT_EQ(m.rfind(path + ": line 4: not well-formed XML", 0), 0u) << m;
    EXPECT_NE(m.find("XML_ERROR_MISMATCHED_ELEMENT"), std::string::npos) << m;
    EXPECT_NE(m.find("name=link"), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos);
  }
}

TEST(LoaderErrors, EmptyDocument) { expect_input_error("", {"not well-formed XML", "XML_ERROR_EMPTY_DOCUMENT"}); }

TEST(LoaderErrors, NotUrdfRootElement) {
  const std::string path = kData + "not_urdf.sdf";
  try {
    (void)load_airframe(path);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": <sdf> (line 3): not a URDF: the root element must be <robot>");
  }
}

// urdfdom's own failure, reported on one line, and nothing printed by console_bridge.
TEST(LoaderErrors, UrdfdomFailureIsCapturedAndSilenced) {
  const std::string xml = with(quad_urdf(), "<parent link=\"base_link\"/>", "<parent link=\"nowhere\"/>");
  testing::internal::CaptureStderr();
  testing::internal::CaptureStdout();
  expect_input_error(xml, {"robot 'test_quad'", "not a valid URDF (urdfdom:", "nowhere"});
  EXPECT_EQ(testing::internal::GetCapturedStdout(), "");
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
}

TEST(LoaderErrors, UrdfdomMissingRobotName) {
  expect_input_error(with(quad_urdf(), "<robot name=\"test_quad\">", "<robot>"), {"robot ''", "urdfdom"});
}

// ----------------------------------------------------------------- motor blocks

TEST(LoaderErrors, MotorBlockNamesMissingJoint) {
  expect_input_error(with(quad_urdf(), "<jointName>rotor_2_joint</jointName>", "<jointName>rotor_9_joint</jointName>"),
                     {"plugin 'motor_2' (line ", "jointName 'rotor_9_joint' names no joint"});
}

TEST(LoaderErrors, MotorBlockMissingRequiredChild) {
  for (const std::string tag : {"jointName", "turningDirection", "motorConstant", "momentConstant", "maxRotVelocity"}) {
    const std::string xml = quad_urdf();
    const auto b = xml.find("<" + tag + ">", xml.find("motor_1"));
    const auto e = xml.find("</" + tag + ">", b) + tag.size() + 3;
    std::string bad = xml;
    bad.erase(b, e - b);
    SCOPED_TRACE(tag);
    expect_input_error(bad, {"plugin 'motor_1'", "missing required <" + tag + ">"});
  }
}

TEST(LoaderErrors, MotorBlockRepeatedChild) {
  expect_input_error(with(quad_urdf(), "<motorConstant>1e-5</motorConstant>",
                          "<motorConstant>1e-5</motorConstant><motorConstant>2e-5</motorConstant>"),
                     {"plugin 'motor_0'", "more than one <motorConstant>"});
}

TEST(LoaderErrors, UnnamedPluginIsNamedByIndex) {
  expect_input_error(with(with(quad_urdf(), "<plugin name=\"motor_0\" ", "<plugin "), "<turningDirection>cw<",
                          "<turningDirection>up<"),
                     {"motor plugin #1 (line ", "unknown turningDirection 'up'"});
}

TEST(LoaderErrors, UnknownTurningDirection) {
  expect_input_error(
      with(quad_urdf(), "<turningDirection>ccw</turningDirection>", "<turningDirection>CCW</turningDirection>"),
      {"plugin 'motor_1'", "unknown turningDirection 'CCW' (expected 'cw' or 'ccw')"});
}

TEST(LoaderErrors, DuplicateRotorOnSameJoint) {
  expect_input_error(
      with(quad_urdf(), "<jointName>rotor_3_joint</jointName>", "<jointName>rotor_1_joint</jointName>"),
      {"plugin 'motor_3'", "duplicate rotor: joint 'rotor_1_joint' already carries the rotor of plugin 'motor_1'"});
}

TEST(LoaderErrors, DuplicateMotorNumber) {
  expect_input_error(with(quad_urdf(), "<motorNumber>3</motorNumber>", "<motorNumber>1</motorNumber>"),
                     {"plugin 'motor_3'", "duplicate rotor: motorNumber 1 is also used by plugin 'motor_1'"});
}

TEST(LoaderErrors, MotorNumberOutOfRangeOrGap) {
  // 0, 1, 2, 4: a gap at 3, and 4 is out of range for 4 rotors.
  expect_input_error(with(quad_urdf(), "<motorNumber>3</motorNumber>", "<motorNumber>4</motorNumber>"),
                     {"plugin 'motor_3'", "motorNumber 4 is out of range", "0..3 without gaps"});
  expect_input_error(with(quad_urdf(), "<motorNumber>0</motorNumber>", "<motorNumber>-1</motorNumber>"),
                     {"plugin 'motor_0'", "motorNumber -1 is out of range"});
}

TEST(LoaderErrors, MotorNumberNotAnInteger) {
  expect_input_error(with(quad_urdf(), "<motorNumber>2</motorNumber>", "<motorNumber>2.0</motorNumber>"),
                     {"plugin 'motor_2'", "motorNumber '2.0' is not a whole number"});
}

TEST(LoaderErrors, MotorNumberInSomeBlocksOnly) {
  expect_input_error(with(quad_urdf(), "<motorNumber>2</motorNumber>", ""),
                     {"plugin 'motor_2'", "motorNumber must be given in every motor plugin block or in none"});
}

// Strict numbers (hamr/core/number.hpp): the whole text must be one finite
// number, within the constant's plausibility limit (hamr/core/input_limits.hpp).
TEST(LoaderErrors, BadMotorConstants) {
  struct Case {
    const char* text;
    const char* problem;  ///< "must lie in" is completed with the constant's limit
  };
  const Case cases[] = {{"nan", "'nan' is not a finite number"},
                        {"NaN", "'NaN' is not a finite number"},
                        {"inf", "'inf' is not a finite number"},
                        {"-inf", "'-inf' is not a finite number"},
                        {"1e999", "'1e999' is not a finite number"},
                        {"1.0x", "'1.0x' is not a number"},
                        {"1e-5 2", "'1e-5 2' is not a number"},
                        {"0x10", "'0x10' is not a number"},
                        {"1e-400", "'1e-400' is too small"},
                        {"0", "must lie in"},
                        {"-0", "must lie in"},
                        {"-1e-5", "must lie in"},
                        {"1e6", "must lie in"},
                        {"  ", "is empty"}};
  struct Constant {
    std::string tag, good, limit;
  };
  const Constant constants[] = {{"motorConstant", "1e-5", "[1e-12, 1000] N s^2"},
                                {"momentConstant", "0.016", "[1e-12, 1000] m"},
                                {"maxRotVelocity", "1000", "[0.001, 1e+05] rad/s"}};
  for (const auto& [tag, good, limit] : constants) {
    for (const Case& c : cases) {
      SCOPED_TRACE(tag + " = '" + c.text + "'");
      const std::string xml =
          with(quad_urdf(), "<" + tag + ">" + good + "</" + tag + ">", "<" + tag + ">" + c.text + "</" + tag + ">");
      if (std::string(c.problem) == "is empty") {
        expect_input_error(xml, {"plugin 'motor_0'", "<" + tag + "> is empty"});
      } else if (std::string(c.problem) == "must lie in") {
        expect_input_error(xml, {"plugin 'motor_0'", tag + " must lie in " + limit + ", got "});
      } else {
        expect_input_error(xml, {"plugin 'motor_0'", tag, c.problem});
      }
    }
  }
}

// The optional motor time constants are checked like the required constants.
TEST(LoaderErrors, BadMotorTimeConstants) {
  const std::string base = with(quad_urdf(), "<timeConstantUp>0.0125</timeConstantUp>", "");  // motor_0 has none
  for (const std::string tag : {"timeConstantUp", "timeConstantDown"}) {
    const auto element = [&](const char* v) { return "<" + tag + ">" + v + "</" + tag + ">"; };
    for (const char* bad : {"0", "-0.01", "2000", "nan", "0.01s"}) {
      SCOPED_TRACE(tag + " = '" + bad + "'");
      const std::string xml =
          with(base, "<maxRotVelocity>1000</maxRotVelocity>", "<maxRotVelocity>1000</maxRotVelocity>" + element(bad));
      const bool number = std::string(bad) != "nan" && std::string(bad) != "0.01s";
      expect_input_error(xml, {"plugin 'motor_0'", number ? tag + " must lie in [1e-06, 1000] s, got " : tag});
    }
    const std::string twice = with(base, "<maxRotVelocity>1000</maxRotVelocity>",
                                   "<maxRotVelocity>1000</maxRotVelocity>" + element("0.01") + element("0.01"));
    expect_input_error(twice, {"plugin 'motor_0'", "has more than one <" + tag + ">"});
  }
}

// Each constant within its limit, their product u_max = k_b w^2 too (1e3 N s^2 x (1e5 rad/s)^2 = 1e13 N).
TEST(LoaderErrors, ThrustLimitOutOfRange) {
  expect_input_error(
      with(with(quad_urdf(), "<maxRotVelocity>1000</maxRotVelocity>", "<maxRotVelocity>1e5</maxRotVelocity>"),
           "<motorConstant>1e-5</motorConstant>", "<motorConstant>1000</motorConstant>"),
      {"plugin 'motor_0'", "thrust limit motorConstant * maxRotVelocity^2 must lie in [1e-09, 1e+09] N, got 1e+13"});
  expect_input_error(
      with(quad_urdf(), "<maxRotVelocity>1000</maxRotVelocity>", "<maxRotVelocity>1e200</maxRotVelocity>"),
      {"plugin 'motor_0'", "maxRotVelocity must lie in [0.001, 1e+05] rad/s, got 1e+200"});
}

TEST(LoaderErrors, LinkNameIsNotTheJointChild) {
  expect_input_error(
      with(quad_urdf(), "<linkName>rotor_1</linkName>", "<linkName>rotor_2</linkName>"),
      {"plugin 'motor_1'", "linkName 'rotor_2' is not the child link 'rotor_1' of joint 'rotor_1_joint'"});
}

TEST(LoaderErrors, FewerThanFourRotors) {
  const std::string xml = quad_urdf();
  const auto b = xml.find("  <gazebo>", xml.find("rotor_3_joint"));
  const auto e = xml.find("</gazebo>\n", b) + 10;
  std::string bad = xml;
  bad.erase(b, e - b);
  expect_input_error(bad, {"robot 'test_quad'", "has 3 rotors", "at least 4 are needed"});
}

TEST(LoaderErrors, NoRotorsAtAll) {
  const std::string xml = test::with_all(quad_urdf(), "librotors_gazebo_motor_model.so", "libsomething_else.so");
  expect_input_error(xml, {"robot 'test_quad'", "has 0 rotors"});
}

// ----------------------------------------------------------------- rotor joints

// Decision: a rotor joint must be continuous or revolute. A fixed joint has
// no spin axis (urdfdom drops its <axis>), so it cannot carry a rotor.
TEST(LoaderErrors, FixedRotorJoint) {
  expect_input_error(with(quad_urdf(), "<joint name=\"rotor_2_joint\" type=\"continuous\">",
                          "<joint name=\"rotor_2_joint\" type=\"fixed\">"),
                     {"joint 'rotor_2_joint' (line ", "must be 'continuous' or 'revolute'", "plugin 'motor_2'"});
}

TEST(LoaderErrors, ZeroAxis) {
  const std::string xml = quad_urdf();
  const auto at = xml.find("<axis xyz=\"0 0 1\"/>", xml.find("rotor_1_joint"));
  std::string bad = xml;
  bad.replace(at, 19, "<axis xyz=\"0 0 0\"/>");
  expect_input_error(bad, {"joint 'rotor_1_joint'", "axis is zero"});
}

TEST(LoaderErrors, MissingAxis) {
  expect_input_error(with(quad_urdf(), "<axis xyz=\"0 0 1\"/>", ""), {"joint 'rotor_0_joint'", "has no <axis>"});
}

TEST(LoaderErrors, RotorLinkWithoutInertial) {
  const std::string xml = quad_urdf();
  const auto b = xml.find("<inertial>", xml.find("<link name=\"rotor_3\">"));
  const auto e = xml.find("</inertial>", b) + 11;
  std::string bad = xml;
  bad.erase(b, e - b);
  expect_input_error(bad, {"link 'rotor_3'", "has no <inertial>", "J_p"});
}

// ----------------------------------------------------------------- numbers in the tree

TEST(LoaderErrors, NanInJointOrigin) {
  expect_input_error(with(quad_urdf(), "<origin xyz=\"0 -0.2 0\"", "<origin xyz=\"0 nan 0\""),
                     {"joint 'rotor_1_joint' <origin> (line ", "xyz '0 nan 0': 'nan' is not a finite number"});
}

TEST(LoaderErrors, OverflowInJointRpy) {
  expect_input_error(
      with(quad_urdf(), "<origin xyz=\"0 0.2 0\" rpy=\"0 0 0\"", "<origin xyz=\"0 0.2 0\" rpy=\"0 1e999 0\""),
      {"joint 'rotor_3_joint' <origin>", "'1e999' is not a finite number"});
}

TEST(LoaderErrors, WrongCountInAxis) {
  expect_input_error(with(quad_urdf(), "<axis xyz=\"0 0 1\"/>", "<axis xyz=\"0 1\"/>"),
                     {"joint 'rotor_0_joint' <axis>", "must have 3 numbers"});
}

TEST(LoaderErrors, NanInInertia) {
  expect_input_error(with(quad_urdf(), "ixx=\"0.01\"", "ixx=\"nan\""),
                     {"link 'base_link' <inertial> <inertia>", "ixx 'nan'", "not a finite number"});
}

TEST(LoaderErrors, InfInMass) {
  expect_input_error(with(quad_urdf(), "<mass value=\"1.0\"/>", "<mass value=\"inf\"/>"),
                     {"link 'base_link' <inertial> <mass>", "value 'inf'", "not a finite number"});
}

TEST(LoaderErrors, NanInInertialOrigin) {
  expect_input_error(with(quad_urdf(), "<origin xyz=\"0 0 0\" rpy=\"0 0 0\"/>\n      <mass",
                          "<origin xyz=\"0 0 0\" rpy=\"0 -nan 0\"/>\n      <mass"),
                     {"link 'base_link' <inertial> <origin>", "rpy '0 -nan 0'"});
}

// ----------------------------------------------------------------- plausibility limits
// Finite but huge numbers (a joint at 1e160 .. 1e200 m) used to reach the
// exact arithmetic as inf products and crash every command with SIGFPE; every
// number now has a limit (hamr/core/input_limits.hpp), checked at load.

TEST(LoaderErrors, HugeJointOrigin) {
  for (const char* v : {"1e160", "1e200", "-1e300", "1001"}) {
    SCOPED_TRACE(v);
    expect_input_error(with(quad_urdf(), "<origin xyz=\"0 -0.2 0\"", std::string("<origin xyz=\"0 ") + v + " 0\""),
                       {"joint 'rotor_1_joint' <origin> (line ",
                        std::string("xyz '0 ") + v + " 0': must lie in [-1000, 1000] m, got "});
  }
}

TEST(LoaderErrors, HugeInertialOrigin) {
  expect_input_error(with(quad_urdf(), "<origin xyz=\"0 0 0\" rpy=\"0 0 0\"/>\n      <mass",
                          "<origin xyz=\"1e200 0 0\" rpy=\"0 0 0\"/>\n      <mass"),
                     {"link 'base_link' <inertial> <origin> (line ", "must lie in [-1000, 1000] m, got 1e+200"});
}

TEST(LoaderErrors, HugeAngleMassInertiaAxis) {
  expect_input_error(
      with(quad_urdf(), "<origin xyz=\"0 0.2 0\" rpy=\"0 0 0\"", "<origin xyz=\"0 0.2 0\" rpy=\"0 0 1e4\""),
      {"joint 'rotor_3_joint' <origin>", "rpy '0 0 1e4': must lie in [-1000, 1000] rad, got 10000"});
  expect_input_error(with(quad_urdf(), "<mass value=\"1.0\"/>", "<mass value=\"2e6\"/>"),
                     {"link 'base_link' <inertial> <mass>", "must lie in [0, 1e+06] kg, got 2e+06"});
  expect_input_error(with(quad_urdf(), "izz=\"0.02\"", "izz=\"1e13\""),
                     {"link 'base_link' <inertial> <inertia>", "izz '1e13': must lie in [-1e+12, 1e+12] kg m^2"});
  expect_input_error(with(quad_urdf(), "<axis xyz=\"0 0 1\"/>", "<axis xyz=\"0 0 1e5\"/>"),
                     {"joint 'rotor_0_joint' <axis>", "must lie in [-1000, 1000], got 1e+05"});
  expect_input_error(with(quad_urdf(), "<axis xyz=\"0 0 1\"/>", "<axis xyz=\"0 0 1e-7\"/>"),
                     {"joint 'rotor_0_joint'", "rotor joint axis is zero or shorter than 1e-06"});
}

// Each origin within 1 km, but composed through the tree a link lies 1.8 km
// from the root: the joint that puts it there is named.
TEST(LoaderErrors, ComposedPositionBeyondTheLimit) {
  std::string xml = with(quad_urdf(), "<parent link=\"base_link\"/>\n    <child link=\"rotor_0\"/>",
                         "<parent link=\"far2\"/>\n    <child link=\"rotor_0\"/>");
  xml = with(xml, "</robot>",
             "<link name=\"far1\"/><link name=\"far2\"/>"
             "<joint name=\"out1\" type=\"fixed\"><origin xyz=\"900 0 0\"/><parent link=\"base_link\"/><child "
             "link=\"far1\"/></joint>"
             "<joint name=\"out2\" type=\"fixed\"><origin xyz=\"900 0 0\"/><parent link=\"far1\"/><child "
             "link=\"far2\"/></joint>"
             "</robot>");
  expect_input_error(xml, {"joint 'out2' (line ",
                           "places link 'far2' so that its coordinate x in the root frame must lie in "
                           "[-1000, 1000] m, got 1800"});
}

// A 309-digit literal is quoted by its first digits and its length, never whole.
TEST(LoaderErrors, LongLiteralIsAbbreviated) {
  const std::string digits = "1" + std::string(308, '0');
  for (const std::string& bad : {digits, digits + "x", "1e" + digits}) {
    try {
      (void)load_airframe_from_string(with(quad_urdf(), "<origin xyz=\"0 -0.2 0\"", "<origin xyz=\"0 " + bad + " 0\""),
                                      "long.urdf");
      ADD_FAILURE() << "loaded";
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_LT(m.size(), 250u) << m;
      EXPECT_EQ(m.find("00000000000000000000000000000"), std::string::npos) << m;
      EXPECT_NE(m.find(" characters)"), std::string::npos) << m;
    }
  }
}

// Strict syntax accepts what a decimal number may look like.
TEST(LoaderErrors, PlainDecimalSpellingsLoad) {
  const Airframe a =
      load_airframe_from_string(with(quad_urdf(), "<origin xyz=\"0.2 0 0\"", "<origin xyz=\"+.2 0. -0\""), "ok.urdf");
  const Airframe b = load_airframe_from_string(quad_urdf(), "ok.urdf");
  EXPECT_EQ(a.B_str, b.B_str);
}

// urdfdom reads the first of two <origin>s (or <mass>es, ...) and ignores
// the rest silently: a repeat is an error naming both lines.
TEST(LoaderErrors, RepeatedSingleElements) {
  expect_input_error(with(quad_urdf(), "<origin xyz=\"0 -0.2 0\" rpy=\"0 0 0\"/>",
                          "<origin xyz=\"0 -0.2 0\" rpy=\"0 0 0\"/><origin xyz=\"0 -0.3 0\"/>"),
                     {"joint 'rotor_1_joint' (line ", "has more than one <origin> (lines "});
  expect_input_error(with(quad_urdf(), "<mass value=\"1.0\"/>", "<mass value=\"1.0\"/><mass value=\"2.0\"/>"),
                     {"link 'base_link' <inertial> (line ", "has more than one <mass>"});
  expect_input_error(with(quad_urdf(), "<axis xyz=\"0 0 1\"/>", "<axis xyz=\"0 0 1\"/><axis xyz=\"0 0 -1\"/>"),
                     {"joint 'rotor_0_joint' (line ", "has more than one <axis>"});
  expect_input_error(
      with(quad_urdf(), "    </inertial>\n  </link>\n  <joint name=\"rotor_0_joint\"",
           "    </inertial>\n<inertial><mass value=\"1\"/></inertial>  </link>\n  <joint name=\"rotor_0_joint\""),
      {"link 'base_link' (line ", "has more than one <inertial>"});
}

// kMaxRotors (31): the motor blocks are counted before anything else of them is read.
TEST(LoaderErrors, MoreRotorsThanARotorSetHolds) {
  std::string blocks;
  for (int k = 0; k < 32; ++k) {
    blocks +=
        "<gazebo><plugin name=\"m" + std::to_string(k) + "\" filename=\"librotors_gazebo_motor_model.so\"/></gazebo>";
  }
  expect_input_error(with(quad_urdf(), "</robot>", blocks + "</robot>"),
                     {"robot 'test_quad'", "has more than 31 rotors"});
}

// LoadOptions::max_links (limits::kMaxLinks by default): a document with more
// joints or links is refused after the XML parse.
TEST(LoaderErrors, MoreLinksThanTheLimit) {
  EXPECT_EQ(LoadOptions{}.max_links, limits::kMaxLinks);
  LoadOptions options;
  options.max_links = 100;
  const std::string xml = test::chain_urdf(100);  // 104 joints, 105 links
  try {
    (void)load_airframe_from_string(xml, "chain.urdf", options);
    ADD_FAILURE() << "loaded";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "chain.urdf: robot 'chain': has more than 100 <joint> elements (line 104; a "
              "multirotor has tens)");
  }
  options.max_links = 105;
  EXPECT_EQ(load_airframe_from_string(xml, "chain.urdf", options).rotor_count(), 4);
}

TEST(LoaderErrors, NegativeLinkMass) {
  expect_input_error(
      with(quad_urdf(), "<mass value=\"0.01\"/>", "<mass value=\"-0.01\"/>"),
      {"link 'rotor_0' <inertial> <mass> (line ", "value '-0.01': must lie in [0, 1e+06] kg, got -0.01"});
}

TEST(LoaderErrors, InertiaNotPositiveSemidefinite) {
  expect_input_error(with(quad_urdf(), "ixy=\"0\" ixz=\"0\" iyy=\"0.01\"", "ixy=\"0.05\" ixz=\"0\" iyy=\"0.01\""),
                     {"link 'base_link' (line ", "<inertial>", "not positive semi-definite"});
}

TEST(LoaderErrors, NonPositiveCompositeMass) {
  std::string xml = with(quad_urdf(), "<mass value=\"1.0\"/>", "<mass value=\"0\"/>");
  xml = test::with_all(xml, "<mass value=\"0.01\"/>", "<mass value=\"0\"/>");
  expect_input_error(xml, {"robot 'test_quad'", "composite mass of all links must lie in [0.001, 1e+06] kg, got 0"});
}

// sum_i u_max,i a_z,i < m g: 4 x 1e-7 x 1000^2 = 0.4 N against 1.04 x 9.81 = 10.2024 N.
TEST(LoaderErrors, CannotHover) {
  const std::string xml = test::with_all(quad_urdf(), "<motorConstant>1e-5<", "<motorConstant>1e-7<");
  expect_input_error(xml, {"robot 'test_quad'", "cannot hover", "0.4 N", "10.2024 N"});
}

// Upside-down rotors push down: they cannot lift the airframe either.
TEST(LoaderErrors, InvertedRotorsCannotHover) {
  const std::string xml = test::with_all(quad_urdf(), "<axis xyz=\"0 0 1\"/>", "<axis xyz=\"0 0 -1\"/>");
  expect_input_error(xml, {"robot 'test_quad'", "cannot hover", "-40 N"});
}

// ------------------------------------------- fuzz regressions (tests/fuzz)

const std::string kFuzzRegressions = std::string(HAMR_SOURCE_DIR) + "/tests/fuzz/regressions/fuzz_airframe/";

/// Message of the InputError thrown by load_airframe(path); fails if none is thrown.
std::string input_error_of(const std::string& path) {
  try {
    (void)load_airframe(path);
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    return e.what();
  }
  ADD_FAILURE() << path << " loaded without an InputError";
  return "";
}

TEST(LoaderErrors, FuzzJointWhoseChildIsItsParent) {
  // Found by fuzz_airframe as a LeakSanitizer report: urdfdom linked the link
  // into its own child list (a shared_ptr cycle) before rejecting the file.
  const std::string msg = input_error_of(kFuzzRegressions + "joint_child_is_parent_leak.urdf");
  EXPECT_NE(msg.find("joint 'i'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("connects link 'base_link' to itself"), std::string::npos) << msg;
}

TEST(LoaderErrors, FuzzLoopOfJoints) {
  // Joints ab: a -> b and ba: b -> a; the walk from ab's child b comes back to b.
  const std::string msg = input_error_of(kFuzzRegressions + "joint_loop_leak.urdf");
  EXPECT_NE(msg.find("joint 'ab' (line 4): is part of a loop of joints through link 'b'"), std::string::npos) << msg;
}

TEST(LoaderErrors, FuzzNoRootLink) {
  // Joints ab: a -> b and ba: "b&" -> a: no loop through the file's links, but
  // every link is a child, so there is no root (urdfdom leaked on it).
  const std::string msg = input_error_of(kFuzzRegressions + "no_root_dangling_parent_leak.urdf");
  EXPECT_NE(msg.find("robot 'loop': has no root link: every link is the child of a joint"), std::string::npos) << msg;
}

TEST(LoaderErrors, LinkChildOfTwoJoints) {
  const std::string xml = with(quad_urdf(), "</robot>",
                               "<joint name=\"extra\" type=\"fixed\"><parent link=\"base_link\"/>"
                               "<child link=\"rotor_1\"/></joint></robot>");
  expect_input_error(xml, {"joint 'extra'", "child of a second joint"});
}

}  // namespace
}  // namespace hamr
