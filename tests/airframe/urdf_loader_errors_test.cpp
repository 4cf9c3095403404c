/// One test per malformed input: each asserts the one-line InputError message
/// "FILE: ELEMENT: PROBLEM" names the file, the element and the problem.

#include <gtest/gtest.h>

#include <string>

#include "airframe_test_paths.hpp"
#include "hamr/airframe/urdf_loader.hpp"
#include "hamr/core/error.hpp"
#include "test_urdf.hpp"

namespace hamr {
namespace {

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
    EXPECT_NE(std::string(e.what()).find("is a directory"), std::string::npos) << e.what();
  }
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

TEST(LoaderErrors, EmptyDocument) {
  expect_input_error("", {"not well-formed XML", "XML_ERROR_EMPTY_DOCUMENT"});
}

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
  expect_input_error(with(quad_urdf(), "<turningDirection>ccw</turningDirection>", "<turningDirection>CCW</turningDirection>"),
                     {"plugin 'motor_1'", "unknown turningDirection 'CCW' (expected 'cw' or 'ccw')"});
}

TEST(LoaderErrors, DuplicateRotorOnSameJoint) {
  expect_input_error(with(quad_urdf(), "<jointName>rotor_3_joint</jointName>", "<jointName>rotor_1_joint</jointName>"),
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
                     {"plugin 'motor_2'", "motorNumber '2.0' is not an integer"});
}

TEST(LoaderErrors, MotorNumberInSomeBlocksOnly) {
  expect_input_error(with(quad_urdf(), "<motorNumber>2</motorNumber>", ""),
                     {"plugin 'motor_2'", "motorNumber must be given in every motor plugin block or in none"});
}

// Strict numbers: the whole text must be one finite positive number.
TEST(LoaderErrors, BadMotorConstants) {
  struct Case {
    const char* text;
    const char* problem;
  };
  const Case cases[] = {{"nan", "is not a finite number"},  {"NaN", "is not a finite number"},
                        {"inf", "is not a finite number"},  {"-inf", "is not a finite number"},
                        {"1e999", "is not a finite number"}, {"1.0x", "is not a finite number"},
                        {"1e-5 2", "is not a finite number"}, {"0x10", "is not a finite number"},
                        {"0", "must be positive"},          {"-0", "must be positive"},
                        {"-1e-5", "must be positive"},      {"  ", "is empty"}};
  const std::pair<std::string, std::string> constants[] = {{"motorConstant", "1e-5"},
                                                           {"momentConstant", "0.016"},
                                                           {"maxRotVelocity", "1000"}};
  for (const auto& [tag, good] : constants) {
    for (const Case& c : cases) {
      SCOPED_TRACE(tag + " = '" + c.text + "'");
      const std::string xml =
          with(quad_urdf(), "<" + tag + ">" + good + "</" + tag + ">", "<" + tag + ">" + c.text + "</" + tag + ">");
      if (std::string(c.problem) == "is empty") {
        expect_input_error(xml, {"plugin 'motor_0'", "<" + tag + "> is empty"});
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
    for (const char* bad : {"0", "-0.01", "nan", "0.01s"}) {
      SCOPED_TRACE(tag + " = '" + bad + "'");
      const std::string xml =
          with(base, "<maxRotVelocity>1000</maxRotVelocity>", "<maxRotVelocity>1000</maxRotVelocity>" + element(bad));
      expect_input_error(xml, {"plugin 'motor_0'", tag});
    }
    const std::string twice = with(base, "<maxRotVelocity>1000</maxRotVelocity>",
                                   "<maxRotVelocity>1000</maxRotVelocity>" + element("0.01") + element("0.01"));
    expect_input_error(twice, {"plugin 'motor_0'", "has more than one <" + tag + ">"});
  }
}

TEST(LoaderErrors, ThrustLimitOverflows) {
  expect_input_error(with(quad_urdf(), "<maxRotVelocity>1000</maxRotVelocity>", "<maxRotVelocity>1e200</maxRotVelocity>"),
                     {"plugin 'motor_0'", "thrust limit", "is not a positive finite number"});
}

TEST(LoaderErrors, LinkNameIsNotTheJointChild) {
  expect_input_error(with(quad_urdf(), "<linkName>rotor_1</linkName>", "<linkName>rotor_2</linkName>"),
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
  expect_input_error(with(quad_urdf(), "<axis xyz=\"0 0 1\"/>", ""),
                     {"joint 'rotor_0_joint'", "has no <axis>"});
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
  expect_input_error(with(quad_urdf(), "<origin xyz=\"0 0.2 0\" rpy=\"0 0 0\"", "<origin xyz=\"0 0.2 0\" rpy=\"0 1e999 0\""),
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

TEST(LoaderErrors, NegativeLinkMass) {
  expect_input_error(with(quad_urdf(), "<mass value=\"0.01\"/>", "<mass value=\"-0.01\"/>"),
                     {"link 'rotor_0' (line ", "<inertial>", "mass must be non-negative"});
}

TEST(LoaderErrors, InertiaNotPositiveSemidefinite) {
  expect_input_error(with(quad_urdf(), "ixy=\"0\" ixz=\"0\" iyy=\"0.01\"", "ixy=\"0.05\" ixz=\"0\" iyy=\"0.01\""),
                     {"link 'base_link' (line ", "<inertial>", "not positive semi-definite"});
}

TEST(LoaderErrors, NonPositiveCompositeMass) {
  std::string xml = with(quad_urdf(), "<mass value=\"1.0\"/>", "<mass value=\"0\"/>");
  xml = test::with_all(xml, "<mass value=\"0.01\"/>", "<mass value=\"0\"/>");
  expect_input_error(xml, {"robot 'test_quad'", "composite mass of all links must be positive (got 0 kg)"});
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
  const std::string msg = input_error_of(kFuzzRegressions + "joint_loop_leak.urdf");
  EXPECT_NE(msg.find("loop of joints"), std::string::npos) << msg;
}

TEST(LoaderErrors, LinkChildOfTwoJoints) {
  const std::string xml = with(quad_urdf(), "</robot>",
                               "<joint name=\"extra\" type=\"fixed\"><parent link=\"base_link\"/>"
                               "<child link=\"rotor_1\"/></joint></robot>");
  expect_input_error(xml, {"joint 'extra'", "child of a second joint"});
}

}  // namespace
}  // namespace hamr
