#pragma once
/// @file ring_urdf.hpp
/// A flat ring of n rotors (alternating cw/ccw, 0.3 m arms, 10 N each) on a
/// 1 kg body, robot name "ring": an airframe of any rotor count, for the
/// estimate of a run's cost (16 rotors: 56 833 terms of the polynomial (40),
/// evaluated by the structure function's decision diagram). Header-only.

#include <cmath>
#include <string>

namespace hamr::test {

/// A flat ring of n rotors (alternating cw/ccw, 0.3 m arms, 10 N each) on a 1 kg body.
inline std::string ring_urdf(int n) {
  std::string s =
      "<?xml version=\"1.0\"?>\n<robot name=\"ring\">\n"
      "  <link name=\"base_link\"><inertial><origin xyz=\"0 0 0\" rpy=\"0 0 0\"/>"
      "<mass value=\"1.0\"/><inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" "
      "izz=\"0.02\"/></inertial></link>\n";
  for (int k = 0; k < n; ++k) {
    const std::string i = std::to_string(k);
    const double a = -2.0 * 3.14159265358979 * k / n;
    s += "  <joint name=\"j" + i + "\" type=\"continuous\"><origin xyz=\"" + std::to_string(0.3 * std::cos(a)) + " " +
         std::to_string(0.3 * std::sin(a)) +
         " 0\" rpy=\"0 0 0\"/><axis xyz=\"0 0 1\"/><parent link=\"base_link\"/><child link=\"r" + i +
         "\"/></joint>\n  <link name=\"r" + i +
         "\"><inertial><mass value=\"0.01\"/><inertia ixx=\"1e-5\" ixy=\"0\" ixz=\"0\" iyy=\"1e-5\" "
         "iyz=\"0\" izz=\"2e-5\"/></inertial></link>\n  <gazebo><plugin name=\"m" +
         i + "\" filename=\"librotors_gazebo_motor_model.so\"><jointName>j" + i + "</jointName><turningDirection>" +
         (k % 2 == 0 ? "cw" : "ccw") +
         "</turningDirection><motorConstant>1e-5</motorConstant><momentConstant>0.016</momentConstant>"
         "<maxRotVelocity>1000</maxRotVelocity></plugin></gazebo>\n";
  }
  return s + "</robot>\n";
}

}  // namespace hamr::test
