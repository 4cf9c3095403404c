#!/usr/bin/env python3
"""Writes the stock-frame test airframes of tests/autopilot/data (run once; the
files are committed): the autopilots' standard frames in hamr's own numbering
(rotor 1 the first arm clockwise from the nose, then clockwise seen from above;
coaxial frames: the upper rotors first, rotor k+m under rotor k), with the spins
of PX4's and ArduPilot's stock frames and the motor constants of a shipped
airframe. Positions are Python repr of arm*cos/sin, as xacro prints them, so the
exactly symmetric geometry is rounded differently per rotor."""
import math
import pathlib

HERE = pathlib.Path(__file__).parent

ROTOR = """
  <joint name="rotor_{i}_joint" type="continuous">
    <origin xyz="{x!r} {y!r} {z!r}" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="base_link"/>
    <child link="rotor_{i}"/>
  </joint>
  <link name="rotor_{i}">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="{m_r}"/>
      <inertia ixx="{jt}" ixy="0" ixz="0" iyy="{jt}" iyz="0" izz="{jp}"/>
    </inertial>
  </link>
  <gazebo>
    <plugin name="rotor_{i}_motor_model" filename="librotors_gazebo_motor_model.so">
      <jointName>rotor_{i}_joint</jointName>
      <linkName>rotor_{i}</linkName>
      <turningDirection>{spin}</turningDirection>
      <motorConstant>{k_b}</motorConstant>
      <momentConstant>{kappa}</momentConstant>
      <maxRotVelocity>{w}</maxRotVelocity>
      <motorNumber>{n}</motorNumber>
    </plugin>
  </gazebo>
"""


def write(name, comment, rotors, mass, inertia, k_b, kappa, w, m_r, jp):
    """rotors: (clockwise angle from the nose [deg], z, 'cw'|'ccw'), arm from the caller."""
    body = mass - m_r * len(rotors)
    text = f'<?xml version="1.0"?>\n<!--\n  {name}: {comment}\n  Written by tests/autopilot/data/make_stock_frames.py.\n-->\n'
    text += f'<robot name="{name}">\n  <link name="base_link">\n    <inertial>\n      <origin xyz="0 0 0" rpy="0 0 0"/>\n'
    text += f'      <mass value="{body!r}"/>\n'
    text += f'      <inertia ixx="{inertia[0]}" ixy="0" ixz="0" iyy="{inertia[1]}" iyz="0" izz="{inertia[2]}"/>\n'
    text += '    </inertial>\n  </link>\n'
    for i, (x, y, z, spin) in enumerate(rotors):
        text += ROTOR.format(i=i + 1, n=i, x=x, y=y, z=z, spin=spin, k_b=k_b, kappa=kappa, w=w, m_r=m_r,
                             jt=jp / 2, jp=jp)
    text += '</robot>\n'
    (HERE / f"{name}.urdf").write_text(text)


def at(arm, angle_cw, z, spin):
    a = math.radians(-angle_cw)  # clockwise seen from above = negative about z up
    return (arm * math.cos(a), arm * math.sin(a), z, spin)


# quad_x's numbers (arm 0.225, 1.5 kg, k_b 1.15e-5, kappa 0.016, 800 rad/s), PX4's quad X spins
write("stock_quad_x", "quad X with the spins of PX4's and ArduPilot's quad X (front-right ccw), quad_x.urdf's numbers",
      [at(0.225, a, 0.0, s) for a, s in [(45, "ccw"), (135, "cw"), (225, "ccw"), (315, "cw")]],
      1.5, (0.0279275, 0.0279275, 0.052855), 1.15e-5, 0.016, 800, 0.01, 3e-5)
# hexa_pnpnpn's numbers (arm 0.3, 2.4 kg, k_b 1.4e-5, 750 rad/s)
write("stock_hexa_x", "hexa X with the spins of PX4's and ArduPilot's hexa X (front-right ccw), hexa_pnpnpn.urdf's numbers",
      [at(0.3, a, 0.0, s) for a, s in [(30, "ccw"), (90, "cw"), (150, "ccw"), (210, "cw"), (270, "ccw"), (330, "cw")]],
      2.4, (0.06, 0.06, 0.11), 1.4e-5, 0.016, 750, 0.012, 4e-5)
# octo_x's numbers (arm 0.4, 8 kg, k_b 54.2e-6, kappa 0.015, 670 rad/s)
write("stock_octo_x", "octo X with the spins of PX4's and ArduPilot's octo X (front-right cw), octo_x.urdf's numbers",
      [at(0.4, 22.5 + 45 * k, 0.0, "cw" if k % 2 == 0 else "ccw") for k in range(8)],
      8.0, (0.15, 0.15, 0.4), 54.2e-6, 0.015, 670, 0.05, 104e-6)
# octoquad_x8's numbers (arm 0.3, z +-0.05, 3 kg, k_b 1.2e-5, 800 rad/s); PX4's octa_cox spins (upper front-right ccw)
upper = [(45, "ccw"), (135, "cw"), (225, "ccw"), (315, "cw")]
write("stock_x8", "coaxial X8 with the spins of PX4's octa_cox (upper front-right ccw), rotors 1-4 upper, k+4 under k, "
      "octoquad_x8.urdf's numbers",
      [at(0.3, a, 0.05, s) for a, s in upper] + [at(0.3, a, -0.05, "cw" if s == "ccw" else "ccw") for a, s in upper],
      3.0, (0.07, 0.07, 0.12), 1.2e-5, 0.016, 800, 0.01, 3.5e-5)
# Y6: octoquad_x8's rotors on three arms at 60, 180, 300 deg clockwise; PX4's hex_cox spins (upper cw), 2.25 kg
write("stock_y6", "Y6 (three coaxial arms at 60, 180, 300 deg clockwise from the nose) with the spins of PX4's hex_cox "
      "and ArduPilot's Y6B (upper cw), rotors 1-3 upper, k+3 under k, octoquad_x8.urdf's rotors, 2.25 kg",
      [at(0.3, a, 0.05, "cw") for a in (60, 180, 300)] + [at(0.3, a, -0.05, "ccw") for a in (60, 180, 300)],
      2.25, (0.05, 0.05, 0.09), 1.2e-5, 0.016, 800, 0.01, 3.5e-5)
