<?xml version="1.0"?>
<!--
  hexa_pnpnpn_repr: the standard PNPNPN hexarotor of hexa_pnpnpn.urdf (same numbers: composite mass
  2.4 kg, composite inertia diag(0.06, 0.06, 0.11) kg m^2, arm 0.3 m, k_b = 1.4e-5 N s^2,
  momentConstant 0.016 m, maxRotVelocity 750 rad/s, J_p = 4e-5 kg m^2), written the way a generator
  writes it: every rotor position is the Python repr of 0.3*cos(radians(a)) and 0.3*sin(radians(a))
  with a = -(i-1)*60 deg, exactly as xacro prints ${arm*cos(radians(a))} (so rotor 4 sits at
  y = -3.6739403974420595e-17, not 0, and symmetric coordinates differ in their last digits).
  Rotor 1 on +x, numbered clockwise seen from above; spins P N P N P N (P = 'cw').
  Du et al. 2015: survives no single rotor failure (ACAI 0 after any one). The verdicts must equal
  those of hexa_pnpnpn.urdf, whose positions are exactly symmetric decimals (docs/verdict_rule.md).
-->
<robot name="hexa_pnpnpn_repr">
  <!-- body: composite mass minus the 6 rotor links; inertia about its CoM -->
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="2.328"/>
      <inertia ixx="0.05664" ixy="0" ixz="0" iyy="0.05664" iyz="0" izz="0.10328"/>
    </inertial>
  </link>

  <!-- rotor 1: P (cw), arm angle 0 deg -->
  <joint name="rotor_1_joint" type="continuous">
    <origin xyz="0.3 0.0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="base_link"/>
    <child link="rotor_1"/>
  </joint>
  <link name="rotor_1">
    <!-- propeller + motor bell: thin disc, inertia about the spin axis J_p -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.012"/>
      <inertia ixx="2e-05" ixy="0" ixz="0" iyy="2e-05" iyz="0" izz="4e-05"/>
    </inertial>
  </link>
  <gazebo>
    <plugin name="rotor_1_motor_model" filename="librotors_gazebo_motor_model.so">
      <jointName>rotor_1_joint</jointName>
      <linkName>rotor_1</linkName>
      <turningDirection>cw</turningDirection>
      <motorConstant>1.4e-5</motorConstant>
      <momentConstant>0.016</momentConstant>
      <maxRotVelocity>750</maxRotVelocity>
      <motorNumber>0</motorNumber>
    </plugin>
  </gazebo>

  <!-- rotor 2: N (ccw), arm angle -60 deg -->
  <joint name="rotor_2_joint" type="continuous">
    <origin xyz="0.15000000000000002 -0.25980762113533157 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="base_link"/>
    <child link="rotor_2"/>
  </joint>
  <link name="rotor_2">
    <!-- propeller + motor bell: thin disc, inertia about the spin axis J_p -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.012"/>
      <inertia ixx="2e-05" ixy="0" ixz="0" iyy="2e-05" iyz="0" izz="4e-05"/>
    </inertial>
  </link>
  <gazebo>
    <plugin name="rotor_2_motor_model" filename="librotors_gazebo_motor_model.so">
      <jointName>rotor_2_joint</jointName>
      <linkName>rotor_2</linkName>
      <turningDirection>ccw</turningDirection>
      <motorConstant>1.4e-5</motorConstant>
      <momentConstant>0.016</momentConstant>
      <maxRotVelocity>750</maxRotVelocity>
      <motorNumber>1</motorNumber>
    </plugin>
  </gazebo>

  <!-- rotor 3: P (cw), arm angle -120 deg -->
  <joint name="rotor_3_joint" type="continuous">
    <origin xyz="-0.14999999999999994 -0.2598076211353316 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="base_link"/>
    <child link="rotor_3"/>
  </joint>
  <link name="rotor_3">
    <!-- propeller + motor bell: thin disc, inertia about the spin axis J_p -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.012"/>
      <inertia ixx="2e-05" ixy="0" ixz="0" iyy="2e-05" iyz="0" izz="4e-05"/>
    </inertial>
  </link>
  <gazebo>
    <plugin name="rotor_3_motor_model" filename="librotors_gazebo_motor_model.so">
      <jointName>rotor_3_joint</jointName>
      <linkName>rotor_3</linkName>
      <turningDirection>cw</turningDirection>
      <motorConstant>1.4e-5</motorConstant>
      <momentConstant>0.016</momentConstant>
      <maxRotVelocity>750</maxRotVelocity>
      <motorNumber>2</motorNumber>
    </plugin>
  </gazebo>

  <!-- rotor 4: N (ccw), arm angle -180 deg -->
  <joint name="rotor_4_joint" type="continuous">
    <origin xyz="-0.3 -3.6739403974420595e-17 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="base_link"/>
    <child link="rotor_4"/>
  </joint>
  <link name="rotor_4">
    <!-- propeller + motor bell: thin disc, inertia about the spin axis J_p -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.012"/>
      <inertia ixx="2e-05" ixy="0" ixz="0" iyy="2e-05" iyz="0" izz="4e-05"/>
    </inertial>
  </link>
  <gazebo>
    <plugin name="rotor_4_motor_model" filename="librotors_gazebo_motor_model.so">
      <jointName>rotor_4_joint</jointName>
      <linkName>rotor_4</linkName>
      <turningDirection>ccw</turningDirection>
      <motorConstant>1.4e-5</motorConstant>
      <momentConstant>0.016</momentConstant>
      <maxRotVelocity>750</maxRotVelocity>
      <motorNumber>3</motorNumber>
    </plugin>
  </gazebo>

  <!-- rotor 5: P (cw), arm angle -240 deg -->
  <joint name="rotor_5_joint" type="continuous">
    <origin xyz="-0.15000000000000013 0.2598076211353315 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="base_link"/>
    <child link="rotor_5"/>
  </joint>
  <link name="rotor_5">
    <!-- propeller + motor bell: thin disc, inertia about the spin axis J_p -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.012"/>
      <inertia ixx="2e-05" ixy="0" ixz="0" iyy="2e-05" iyz="0" izz="4e-05"/>
    </inertial>
  </link>
  <gazebo>
    <plugin name="rotor_5_motor_model" filename="librotors_gazebo_motor_model.so">
      <jointName>rotor_5_joint</jointName>
      <linkName>rotor_5</linkName>
      <turningDirection>cw</turningDirection>
      <motorConstant>1.4e-5</motorConstant>
      <momentConstant>0.016</momentConstant>
      <maxRotVelocity>750</maxRotVelocity>
      <motorNumber>4</motorNumber>
    </plugin>
  </gazebo>

  <!-- rotor 6: N (ccw), arm angle -300 deg -->
  <joint name="rotor_6_joint" type="continuous">
    <origin xyz="0.15000000000000002 0.25980762113533157 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="base_link"/>
    <child link="rotor_6"/>
  </joint>
  <link name="rotor_6">
    <!-- propeller + motor bell: thin disc, inertia about the spin axis J_p -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.012"/>
      <inertia ixx="2e-05" ixy="0" ixz="0" iyy="2e-05" iyz="0" izz="4e-05"/>
    </inertial>
  </link>
  <gazebo>
    <plugin name="rotor_6_motor_model" filename="librotors_gazebo_motor_model.so">
      <jointName>rotor_6_joint</jointName>
      <linkName>rotor_6</linkName>
      <turningDirection>ccw</turningDirection>
      <motorConstant>1.4e-5</motorConstant>
      <momentConstant>0.016</momentConstant>
      <maxRotVelocity>750</maxRotVelocity>
      <motorNumber>5</motorNumber>
    </plugin>
  </gazebo>
</robot>
