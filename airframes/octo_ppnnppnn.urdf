<?xml version="1.0"?>
<!--
  octo_ppnnppnn: the reference octorotor of Salazar et al. 2020 (Fig. 1, Table 1, eq. (29)).
  Flat PPNNPPNN octorotor, arm l = 0.4 m, rotor 1 on +x, rotors numbered clockwise seen from above,
  45 deg apart: rotor i at angle -(i-1)*45 deg (rotor 3 on -y). P rotors (1, 2, 5, 6) spin clockwise
  seen from above (RotorS 'cw': +k_d/k_b yaw torque per newton), N rotors (3, 4, 7, 8) 'ccw'.
  Numbers (Table 1 and docs/readings.md):
    composite mass m = 8 kg, composite inertia diag(Jxx, Jyy, Jzz) = diag(0.15, 0.15, 0.4) kg m^2,
    J_p = 104e-6 kg m^2, k_b = 54.2e-6 N s^2 (motorConstant), k_d = 813e-9 N m s^2, i.e.
    momentConstant = k_d/k_b = 0.015 m, max rotor speed 670 rad/s (not in the paper, docs/readings.md "The rotor thrust limit"):
    u_max = k_b 670^2 = 24.33 N per rotor, thrust-to-weight 2.480.
  Mass split (a modelling choice that keeps the composite exact): each rotor link (propeller + motor
  bell) is a thin disc of 0.05 kg with izz = J_p, ixx = iyy = J_p/2; the base link carries the rest,
  with the rotor discs and their parallel-axis terms m_r (y^2, x^2, x^2 + y^2) subtracted, so that
  the composite is exactly m = 8 and diag(0.15, 0.15, 0.4) (up to rounding).
  Positions: 0.4 cos/sin written as the correctly rounded doubles (17 significant digits) of the
  exact values, symmetric entries exactly equal / negated.
-->
<robot name="octo_ppnnppnn">
  <!-- body: composite mass minus the 8 rotor links; inertia about its CoM -->
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="7.6"/>
      <inertia ixx="0.117584" ixy="0" ixz="0" iyy="0.117584" iyz="0" izz="0.335168"/>
    </inertial>
  </link>

  <!-- rotor 1: P (cw), arm angle 0 deg -->
  <joint name="rotor_1_joint" type="continuous">
    <origin xyz="0.4 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="base_link"/>
    <child link="rotor_1"/>
  </joint>
  <link name="rotor_1">
    <!-- propeller + motor bell: thin disc, inertia about the spin axis J_p -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="5.2e-05" ixy="0" ixz="0" iyy="5.2e-05" iyz="0" izz="0.000104"/>
    </inertial>
  </link>
  <gazebo>
    <plugin name="rotor_1_motor_model" filename="librotors_gazebo_motor_model.so">
      <jointName>rotor_1_joint</jointName>
      <linkName>rotor_1</linkName>
      <turningDirection>cw</turningDirection>
      <motorConstant>54.2e-6</motorConstant>
      <momentConstant>0.015</momentConstant>
      <maxRotVelocity>670</maxRotVelocity>
      <motorNumber>0</motorNumber>
    </plugin>
  </gazebo>

  <!-- rotor 2: P (cw), arm angle -45 deg -->
  <joint name="rotor_2_joint" type="continuous">
    <origin xyz="0.28284271247461901 -0.28284271247461901 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="base_link"/>
    <child link="rotor_2"/>
  </joint>
  <link name="rotor_2">
    <!-- propeller + motor bell: thin disc, inertia about the spin axis J_p -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="5.2e-05" ixy="0" ixz="0" iyy="5.2e-05" iyz="0" izz="0.000104"/>
    </inertial>
  </link>
  <gazebo>
    <plugin name="rotor_2_motor_model" filename="librotors_gazebo_motor_model.so">
      <jointName>rotor_2_joint</jointName>
      <linkName>rotor_2</linkName>
      <turningDirection>cw</turningDirection>
      <motorConstant>54.2e-6</motorConstant>
      <momentConstant>0.015</momentConstant>
      <maxRotVelocity>670</maxRotVelocity>
      <motorNumber>1</motorNumber>
    </plugin>
  </gazebo>

  <!-- rotor 3: N (ccw), arm angle -90 deg -->
  <joint name="rotor_3_joint" type="continuous">
    <origin xyz="0 -0.4 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="base_link"/>
    <child link="rotor_3"/>
  </joint>
  <link name="rotor_3">
    <!-- propeller + motor bell: thin disc, inertia about the spin axis J_p -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="5.2e-05" ixy="0" ixz="0" iyy="5.2e-05" iyz="0" izz="0.000104"/>
    </inertial>
  </link>
  <gazebo>
    <plugin name="rotor_3_motor_model" filename="librotors_gazebo_motor_model.so">
      <jointName>rotor_3_joint</jointName>
      <linkName>rotor_3</linkName>
      <turningDirection>ccw</turningDirection>
      <motorConstant>54.2e-6</motorConstant>
      <momentConstant>0.015</momentConstant>
      <maxRotVelocity>670</maxRotVelocity>
      <motorNumber>2</motorNumber>
    </plugin>
  </gazebo>

  <!-- rotor 4: N (ccw), arm angle -135 deg -->
  <joint name="rotor_4_joint" type="continuous">
    <origin xyz="-0.28284271247461901 -0.28284271247461901 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="base_link"/>
    <child link="rotor_4"/>
  </joint>
  <link name="rotor_4">
    <!-- propeller + motor bell: thin disc, inertia about the spin axis J_p -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="5.2e-05" ixy="0" ixz="0" iyy="5.2e-05" iyz="0" izz="0.000104"/>
    </inertial>
  </link>
  <gazebo>
    <plugin name="rotor_4_motor_model" filename="librotors_gazebo_motor_model.so">
      <jointName>rotor_4_joint</jointName>
      <linkName>rotor_4</linkName>
      <turningDirection>ccw</turningDirection>
      <motorConstant>54.2e-6</motorConstant>
      <momentConstant>0.015</momentConstant>
      <maxRotVelocity>670</maxRotVelocity>
      <motorNumber>3</motorNumber>
    </plugin>
  </gazebo>

  <!-- rotor 5: P (cw), arm angle -180 deg -->
  <joint name="rotor_5_joint" type="continuous">
    <origin xyz="-0.4 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="base_link"/>
    <child link="rotor_5"/>
  </joint>
  <link name="rotor_5">
    <!-- propeller + motor bell: thin disc, inertia about the spin axis J_p -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="5.2e-05" ixy="0" ixz="0" iyy="5.2e-05" iyz="0" izz="0.000104"/>
    </inertial>
  </link>
  <gazebo>
    <plugin name="rotor_5_motor_model" filename="librotors_gazebo_motor_model.so">
      <jointName>rotor_5_joint</jointName>
      <linkName>rotor_5</linkName>
      <turningDirection>cw</turningDirection>
      <motorConstant>54.2e-6</motorConstant>
      <momentConstant>0.015</momentConstant>
      <maxRotVelocity>670</maxRotVelocity>
      <motorNumber>4</motorNumber>
    </plugin>
  </gazebo>

  <!-- rotor 6: P (cw), arm angle -225 deg -->
  <joint name="rotor_6_joint" type="continuous">
    <origin xyz="-0.28284271247461901 0.28284271247461901 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="base_link"/>
    <child link="rotor_6"/>
  </joint>
  <link name="rotor_6">
    <!-- propeller + motor bell: thin disc, inertia about the spin axis J_p -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="5.2e-05" ixy="0" ixz="0" iyy="5.2e-05" iyz="0" izz="0.000104"/>
    </inertial>
  </link>
  <gazebo>
    <plugin name="rotor_6_motor_model" filename="librotors_gazebo_motor_model.so">
      <jointName>rotor_6_joint</jointName>
      <linkName>rotor_6</linkName>
      <turningDirection>cw</turningDirection>
      <motorConstant>54.2e-6</motorConstant>
      <momentConstant>0.015</momentConstant>
      <maxRotVelocity>670</maxRotVelocity>
      <motorNumber>5</motorNumber>
    </plugin>
  </gazebo>

  <!-- rotor 7: N (ccw), arm angle -270 deg -->
  <joint name="rotor_7_joint" type="continuous">
    <origin xyz="0 0.4 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="base_link"/>
    <child link="rotor_7"/>
  </joint>
  <link name="rotor_7">
    <!-- propeller + motor bell: thin disc, inertia about the spin axis J_p -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="5.2e-05" ixy="0" ixz="0" iyy="5.2e-05" iyz="0" izz="0.000104"/>
    </inertial>
  </link>
  <gazebo>
    <plugin name="rotor_7_motor_model" filename="librotors_gazebo_motor_model.so">
      <jointName>rotor_7_joint</jointName>
      <linkName>rotor_7</linkName>
      <turningDirection>ccw</turningDirection>
      <motorConstant>54.2e-6</motorConstant>
      <momentConstant>0.015</momentConstant>
      <maxRotVelocity>670</maxRotVelocity>
      <motorNumber>6</motorNumber>
    </plugin>
  </gazebo>

  <!-- rotor 8: N (ccw), arm angle -315 deg -->
  <joint name="rotor_8_joint" type="continuous">
    <origin xyz="0.28284271247461901 0.28284271247461901 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="base_link"/>
    <child link="rotor_8"/>
  </joint>
  <link name="rotor_8">
    <!-- propeller + motor bell: thin disc, inertia about the spin axis J_p -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="5.2e-05" ixy="0" ixz="0" iyy="5.2e-05" iyz="0" izz="0.000104"/>
    </inertial>
  </link>
  <gazebo>
    <plugin name="rotor_8_motor_model" filename="librotors_gazebo_motor_model.so">
      <jointName>rotor_8_joint</jointName>
      <linkName>rotor_8</linkName>
      <turningDirection>ccw</turningDirection>
      <motorConstant>54.2e-6</motorConstant>
      <momentConstant>0.015</momentConstant>
      <maxRotVelocity>670</maxRotVelocity>
      <motorNumber>7</motorNumber>
    </plugin>
  </gazebo>
</robot>
