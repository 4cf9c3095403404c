#!/usr/bin/env python3
"""Writes the large airframes of issue 25 (URDF with RotorS motor blocks) and,
for each, the reference mission (examples/octorotor_reference/mission.yaml)
flown with it: one fault-free Nominal run of 684 s.

    /usr/bin/python3 tests/data/large_airframes/generate.py     (rewrites the files here)

Every airframe: flat rotors (thrust axis +z), rotor k of a ring of m rotors at
-(k-1) 360/m deg (clockwise seen from above, rotor 1 on +x), spins alternating
cw/ccw around each ring (coaxial: the lower rotor spins opposite to the upper),
k_b = 1.6e-5 N s^2, momentConstant 0.016 m, rotor links 0.015 kg with
J_p = 6e-5 kg m^2, composite mass 1 kg per rotor; maxRotVelocity sets the
stated total thrust-to-weight ratio (u_max = T/W m g / n, g = 9.81).
Positions are Python repr of r cos, r sin (symmetric to rounding only)."""
import math
import pathlib
import re

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parents[2]
K_B, KAPPA, ROTOR_MASS, J_P, G = 1.6e-5, 0.016, 0.015, 6e-5, 9.81


def ring(m, radius, z=0.0, first_spin=0, offset=0.0):
    """(x, y, z, spin) of a ring of m rotors; spin 0 = cw, 1 = ccw."""
    out = []
    for k in range(m):
        a = math.radians(offset - 360.0 * k / m)
        out.append((radius * math.cos(a), radius * math.sin(a), z, (k + first_spin) % 2))
    return out


def coaxial(arms, radius, dz):
    out = []
    for k in range(arms):
        a = math.radians(-360.0 * k / arms)
        x, y = radius * math.cos(a), radius * math.sin(a)
        out.append((x, y, dz, k % 2))
        out.append((x, y, -dz, (k + 1) % 2))
    return out


AIRFRAMES = {
    # name: (description, rotors, thrust-to-weight)
    "ring16_tw33": ("16-rotor ring, 0.9 m radius, thrust-to-weight 3.3", ring(16, 0.9), 3.3),
    "coax16_8arms": ("coaxial 16: 8 arms (0.7 m), an upper (z = +0.06 m) and a lower (z = -0.06 m) rotor on each, "
                     "rotor 2a-1 upper and 2a lower on arm a, thrust-to-weight 3.0", coaxial(8, 0.7, 0.06), 3.0),
    "ring18_tw25": ("18-rotor ring, 1.0 m radius, thrust-to-weight 2.5", ring(18, 1.0), 2.5),
    "tworing18_6_12": ("18 rotors on two rings: rotors 1-6 on an inner ring (0.5 m), rotors 7-18 on an outer "
                       "ring (1.1 m, rotor 7 at 15 deg), thrust-to-weight 2.5",
                       ring(6, 0.5) + ring(12, 1.1, offset=15.0), 2.5),
    "ring20_tw5": ("20-rotor ring, 1.1 m radius, thrust-to-weight 5", ring(20, 1.1), 5.0),
}


def urdf(name, text, rotors, tw):
    n = len(rotors)
    mass = 1.0 * n
    u_max = tw * mass * G / n
    w_max = math.sqrt(u_max / K_B)
    r2 = sum(x * x + y * y for x, y, _, _ in rotors) / n
    jxx = 0.5 * mass * r2 / 2.0 + 0.1 * mass * 0.05
    jzz = 0.5 * mass * r2 + 0.1 * mass * 0.05
    body = mass - n * ROTOR_MASS
    # body inertia: composite minus the rotor links (thin discs) at their hubs
    bxx = jxx - sum(ROTOR_MASS * (y * y + z * z) + J_P / 2 for x, y, z, _ in rotors)
    byy = jxx - sum(ROTOR_MASS * (x * x + z * z) + J_P / 2 for x, y, z, _ in rotors)
    bzz = jzz - sum(ROTOR_MASS * (x * x + y * y) + J_P for x, y, z, _ in rotors)
    s = ['<?xml version="1.0"?>', "<!--", f"  {name}: {text}.",
         f"  Written by tests/data/large_airframes/generate.py (issue 25's large airframes). {n} rotors,",
         f"  composite mass {mass:g} kg, k_b = {K_B} N s^2, momentConstant {KAPPA} m, maxRotVelocity {w_max!r} rad/s",
         f"  (u_max = {u_max!r} N per rotor), J_p = {J_P} kg m^2. Spins alternate cw/ccw around each ring.",
         "-->", f'<robot name="{name}">', '  <link name="base_link">', "    <inertial>",
         '      <origin xyz="0 0 0" rpy="0 0 0"/>', f'      <mass value="{body!r}"/>',
         f'      <inertia ixx="{bxx!r}" ixy="0" ixz="0" iyy="{byy!r}" iyz="0" izz="{bzz!r}"/>',
         "    </inertial>", "  </link>"]
    for k, (x, y, z, spin) in enumerate(rotors):
        i = k + 1
        turning = "cw" if spin == 0 else "ccw"
        s += ["", f"  <!-- rotor {i}: {'P' if spin == 0 else 'N'} ({turning}) -->",
              f'  <joint name="rotor_{i}_joint" type="continuous">',
              f'    <origin xyz="{x!r} {y!r} {z!r}" rpy="0 0 0"/>', '    <axis xyz="0 0 1"/>',
              '    <parent link="base_link"/>', f'    <child link="rotor_{i}"/>', "  </joint>",
              f'  <link name="rotor_{i}">', "    <inertial>", '      <origin xyz="0 0 0" rpy="0 0 0"/>',
              f'      <mass value="{ROTOR_MASS}"/>',
              f'      <inertia ixx="{J_P / 2}" ixy="0" ixz="0" iyy="{J_P / 2}" iyz="0" izz="{J_P}"/>',
              "    </inertial>", "  </link>", "  <gazebo>",
              f'    <plugin name="rotor_{i}_motor_model" filename="librotors_gazebo_motor_model.so">',
              f"      <jointName>rotor_{i}_joint</jointName>", f"      <linkName>rotor_{i}</linkName>",
              f"      <turningDirection>{turning}</turningDirection>",
              f"      <motorConstant>{K_B}</motorConstant>", f"      <momentConstant>{KAPPA}</momentConstant>",
              f"      <maxRotVelocity>{w_max!r}</maxRotVelocity>", f"      <motorNumber>{k}</motorNumber>",
              "    </plugin>", "  </gazebo>"]
    s.append("</robot>")
    return "\n".join(s) + "\n"


def mission(name, n):
    ref = (ROOT / "examples/octorotor_reference/mission.yaml").read_text()
    table3 = [0.83, 0.95, 0.89, 0.97, 0.94, 1.0, 1.0, 0.72]
    initial = ", ".join(repr(table3[k % 8]) for k in range(n))
    ref = re.sub(r"^# The reference mission.*?\n\n", f"# The reference mission (examples/octorotor_reference/mission.yaml) flown "
                 f"with {name}\n# (written by generate.py): one fault-free Nominal run.\n\n", ref, flags=re.S)
    ref = ref.replace("airframe: ../../airframes/octo_ppnnppnn.urdf", f"airframe: {name}.urdf")
    ref = re.sub(r"initial: \[[^\]]*\][^\n]*", f"initial: [{initial}]", ref)
    ref = ref[: ref.index("scenarios:")] + "scenarios:\n  fault_free:\n    faults: []\n    cases: [Nominal]\n"
    return ref


for name, (text, rotors, tw) in AIRFRAMES.items():
    (HERE / f"{name}.urdf").write_text(urdf(name, text, rotors, tw))
    (HERE / f"{name}_mission.yaml").write_text(mission(name, len(rotors)))
