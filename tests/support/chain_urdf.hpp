#pragma once
/// @file chain_urdf.hpp
/// A URDF whose joint tree is a deep chain, for the loader's linearity test
/// and benchmark: base_link (1 kg), then `links` links l1..lN on fixed joints
/// c1..cN (origin 0 0 0, so every link frame is the base frame), and the four
/// rotors of a "+" quadrotor (0.2 m arms, u_max = 10 N, cw ccw cw ccw) hung
/// from the last link of the chain. With `link_mass` > 0 every chain link
/// carries that mass (a point mass at its origin), so that the composite mass
/// sums links + 1 terms. Header-only, no test framework.

#include <initializer_list>
#include <string>
#include <string_view>

namespace hamr::test {

inline std::string chain_urdf(int links, double link_mass = 0.0) {
  // Built with append only: `"..." + std::string` trips GCC 12's false -Wrestrict.
  std::string s;
  s.reserve(static_cast<std::size_t>(links) * 160 + 4096);
  const auto add = [&s](std::initializer_list<std::string_view> parts) {
    for (std::string_view p : parts) s.append(p);
  };
  add({"<?xml version=\"1.0\"?>\n<robot name=\"chain\">\n<link name=\"base_link\"><inertial><mass value=\"1\"/>",
       "<inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" izz=\"0.02\"/></inertial></link>\n"});
  std::string mass;
  if (link_mass > 0.0) {
    mass.append("<inertial><mass value=\"").append(std::to_string(link_mass));
    mass.append("\"/><inertia ixx=\"0\" ixy=\"0\" ixz=\"0\" iyy=\"0\" iyz=\"0\" izz=\"0\"/></inertial>");
  }
  std::string last;  // number of the last chain link; empty: the chain is empty
  for (int k = 1; k <= links; ++k) {
    const std::string n = std::to_string(k);
    add({"<joint name=\"c", n, "\" type=\"fixed\"><origin xyz=\"0 0 0\"/><parent link=\"",
         last.empty() ? "base_link" : "l", last, "\"/><child link=\"l", n, "\"/></joint><link name=\"l", n, "\">", mass,
         "</link>\n"});
    last = n;
  }
  const char* xyz[4] = {"0.2 0 0", "0 -0.2 0", "-0.2 0 0", "0 0.2 0"};
  const char* spin[4] = {"cw", "ccw", "cw", "ccw"};
  for (int r = 0; r < 4; ++r) {
    const std::string n = std::to_string(r);
    add({"<joint name=\"rotor_",
         n,
         "_joint\" type=\"continuous\"><origin xyz=\"",
         xyz[r],
         "\"/><axis xyz=\"0 0 1\"/><parent link=\"",
         last.empty() ? "base_link" : "l",
         last,
         "\"/><child link=\"rotor_",
         n,
         "\"/></joint>\n",
         "<link name=\"rotor_",
         n,
         "\"><inertial><mass value=\"0.01\"/><inertia ixx=\"1e-5\" ixy=\"0\" ixz=\"0\" ",
         "iyy=\"1e-5\" iyz=\"0\" izz=\"2e-5\"/></inertial></link>\n",
         "<gazebo><plugin name=\"motor_",
         n,
         "\" filename=\"librotors_gazebo_motor_model.so\"><jointName>rotor_",
         n,
         "_joint</jointName><turningDirection>",
         spin[r],
         "</turningDirection><motorConstant>1e-5</motorConstant>",
         "<momentConstant>0.016</momentConstant><maxRotVelocity>1000</maxRotVelocity><motorNumber>",
         n,
         "</motorNumber></plugin></gazebo>\n"});
  }
  s.append("</robot>\n");
  return s;
}

}  // namespace hamr::test
