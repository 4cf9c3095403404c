#pragma once
/// @file test_urdf.hpp
/// A small valid URDF quadrotor ("test_quad") built as a string, and helpers
/// to derive bad inputs from it by replacing one piece of text.

#include <gtest/gtest.h>

#include <initializer_list>
#include <string>

#include "hamr/airframe/urdf_loader.hpp"
#include "hamr/core/error.hpp"

namespace hamr::test {

/// "+" quadrotor: base_link 1 kg, rotors rotor_k (k = 0..3) at 0.2 m on +x, -y, -x, +y on
/// continuous joints rotor_k_joint, plugin blocks motor_k with motorNumber k, spins cw ccw cw ccw,
/// k_b = 1e-5 N s^2, momentConstant 0.016 m, maxRotVelocity 1000 rad/s (u_max = 10 N),
/// rotor links 0.01 kg with izz = 2e-5. Composite mass 1.04 kg.
inline std::string quad_urdf() {
  const char* xyz[4] = {"0.2 0 0", "0 -0.2 0", "-0.2 0 0", "0 0.2 0"};
  const char* spin[4] = {"cw", "ccw", "cw", "ccw"};
  std::string s =
      "<?xml version=\"1.0\"?>\n"
      "<robot name=\"test_quad\">\n"
      "  <link name=\"base_link\">\n"
      "    <inertial>\n"
      "      <origin xyz=\"0 0 0\" rpy=\"0 0 0\"/>\n"
      "      <mass value=\"1.0\"/>\n"
      "      <inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" izz=\"0.02\"/>\n"
      "    </inertial>\n"
      "  </link>\n";
  for (int k = 0; k < 4; ++k) {
    const std::string n = std::to_string(k);
    s += "  <joint name=\"rotor_" + n +
         "_joint\" type=\"continuous\">\n"
         "    <origin xyz=\"" +
         xyz[k] +
         "\" rpy=\"0 0 0\"/>\n"
         "    <axis xyz=\"0 0 1\"/>\n"
         "    <parent link=\"base_link\"/>\n"
         "    <child link=\"rotor_" +
         n +
         "\"/>\n"
         "  </joint>\n"
         "  <link name=\"rotor_" +
         n +
         "\">\n"
         "    <inertial>\n"
         "      <mass value=\"0.01\"/>\n"
         "      <inertia ixx=\"1e-5\" ixy=\"0\" ixz=\"0\" iyy=\"1e-5\" iyz=\"0\" izz=\"2e-5\"/>\n"
         "    </inertial>\n"
         "  </link>\n"
         "  <gazebo>\n"
         "    <plugin name=\"motor_" +
         n +
         "\" filename=\"librotors_gazebo_motor_model.so\">\n"
         "      <robotNamespace>test</robotNamespace>\n"
         "      <jointName>rotor_" +
         n +
         "_joint</jointName>\n"
         "      <linkName>rotor_" +
         n +
         "</linkName>\n"
         "      <turningDirection>" +
         spin[k] +
         "</turningDirection>\n"
         "      <timeConstantUp>0.0125</timeConstantUp>\n"
         "      <motorConstant>1e-5</motorConstant>\n"
         "      <momentConstant>0.016</momentConstant>\n"
         "      <maxRotVelocity>1000</maxRotVelocity>\n"
         "      <motorNumber>" +
         n +
         "</motorNumber>\n"
         "    </plugin>\n"
         "  </gazebo>\n";
  }
  return s + "</robot>\n";
}

/// `s` with the first occurrence of `from` replaced by `to` (test failure if absent).
inline std::string with(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  if (at == std::string::npos) {
    ADD_FAILURE() << "test URDF does not contain '" << from << "'";
    return s;
  }
  return s.replace(at, from.size(), to);
}

/// `s` with every occurrence of `from` replaced by `to` (at least one).
inline std::string with_all(std::string s, const std::string& from, const std::string& to) {
  std::size_t at = s.find(from);
  if (at == std::string::npos) ADD_FAILURE() << "test URDF does not contain '" << from << "'";
  while (at != std::string::npos) {
    s.replace(at, from.size(), to);
    at = s.find(from, at + to.size());
  }
  return s;
}

/// Loading `xml` (named `file`) throws hamr::InputError whose one-line message
/// starts with "file: " and contains every one of `parts`.
inline void expect_input_error(const std::string& xml, std::initializer_list<std::string> parts,
                               const std::string& file = "bad_input.urdf") {
  try {
    (void)load_airframe_from_string(xml, file);
    ADD_FAILURE() << "no InputError for " << file;
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.find('\n'), std::string::npos) << "message is not one line: " << m;
    EXPECT_EQ(m.rfind(file + ": ", 0), 0u) << m;
    for (const auto& p : parts) EXPECT_NE(m.find(p), std::string::npos) << "'" << p << "' not in: " << m;
  }
}

}  // namespace hamr::test
