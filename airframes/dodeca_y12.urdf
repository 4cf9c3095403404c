<?xml version="1.0"?>
<!--
  dodeca_y12: coaxial hexarotor (12 rotors, Y12 / hexa-coax), the 12-rotor benchmark airframe.
  6 arms 60 deg apart, arm 1 on +x, arms numbered clockwise seen from above (arm i at -(i-1)*60 deg).
  Rotors 1-6: upper rotors (z = +0.06 m) on arms 1-6; rotors 7-12: lower rotors (z = -0.06 m) on arms
  1-6; rotor k+6 sits under rotor k with the opposite spin. Spins: upper P N P N P N, lower
  N P N P N P (P = 'cw', clockwise seen from above). All thrust axes +z.
  Numbers (chosen): composite mass 6 kg, composite inertia diag(0.25, 0.25, 0.45) kg m^2, arm 0.45 m,
  k_b = 1.6e-5 N s^2, momentConstant 0.016 m, maxRotVelocity 800 rad/s (u_max = 10.24 N per rotor,
  thrust-to-weight 2.088), J_p = 6e-5 kg m^2 (rotor link 0.015 kg).
-->
<robot name="dodeca_y12">
  <!-- body: composite mass minus the 12 rotor links; inertia about its CoM -->
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="5.82"/>
      <inertia ixx="0.230767" ixy="0" ixz="0" iyy="0.230767" iyz="0" izz="0.41283"/>
    </inertial>
  </link>

  <!-- rotor 1: P (cw), arm angle 0 deg -->
  <joint name="rotor_1_joint" type="continuous">
    <origin xyz="0.45 0 0.06" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="base_link"/>
    <child link="rotor_1"/>
  </joint>
  <link name="rotor_1">
    <!-- propeller + motor bell: thin disc, inertia about the spin axis J_p -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.015"/>
      <inertia ixx="3e-05" ixy="0" ixz="0" iyy="3e-05" iyz="0" izz="6e-05"/>
    </inertial>
  </link>
  <gazebo>
    <plugin name="rotor_1_motor_model" filename="librotors_gazebo_motor_model.so">
      <jointName>rotor_1_joint</jointName>
      <linkName>rotor_1</linkName>
      <turningDirection>cw</turningDirection>
      <motorConstant>1.6e-5</motorConstant>
      <momentConstant>0.016</momentConstant>
      <maxRotVelocity>800</maxRotVelocity>
      <motorNumber>0</motorNumber>
    </plugin>
  </gazebo>

  <!-- rotor 2: N (ccw), arm angle -60 deg -->
  <joint name="rotor_2_joint" type="continuous">
    <origin xyz="0.225 -0.38971143170299738 0.06" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="base_link"/>
    <child link="rotor_2"/>
  </joint>
  <link name="rotor_2">
    <!-- propeller + motor bell: thin disc, inertia about the spin axis J_p -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.015"/>
      <inertia ixx="3e-05" ixy="0" ixz="0" iyy="3e-05" iyz="0" izz="6e-05"/>
    </inertial>
  </link>
  <gazebo>
    <plugin name="rotor_2_motor_model" filename="librotors_gazebo_motor_model.so">
      <jointName>rotor_2_joint</jointName>
      <linkName>rotor_2</linkName>
      <turningDirection>ccw</turningDirection>
      <motorConstant>1.6e-5</motorConstant>
      <momentConstant>0.016</momentConstant>
      <maxRotVelocity>800</maxRotVelocity>
      <motorNumber>1</motorNumber>
    </plugin>
  </gazebo>

  <!-- rotor 3: P (cw), arm angle -120 deg -->
  <joint name="rotor_3_joint" type="continuous">
    <origin xyz="-0.225 -0.38971143170299738 0.06" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="base_link"/>
    <child link="rotor_3"/>
  </joint>
  <link name="rotor_3">
    <!-- propeller + motor bell: thin disc, inertia about the spin axis J_p -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.015"/>
      <inertia ixx="3e-05" ixy="0" ixz="0" iyy="3e-05" iyz="0" izz="6e-05"/>
    </inertial>
  </link>
  <gazebo>
    <plugin name="rotor_3_motor_model" filename="librotors_gazebo_motor_model.so">
      <jointName>rotor_3_joint</jointName>
      <linkName>rotor_3</linkName>
      <turningDirection>cw</turningDirection>
      <motorConstant>1.6e-5</motorConstant>
      <momentConstant>0.016</momentConstant>
      <maxRotVelocity>800</maxRotVelocity>
      <motorNumber>2</motorNumber>
    </plugin>
  </gazebo>

  <!-- rotor 4: N (ccw), arm angle -180 deg -->
  <joint name="rotor_4_joint" type="continuous">
    <origin xyz="-0.45 0 0.06" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="base_link"/>
    <child link="rotor_4"/>
  </joint>
  <link name="rotor_4">
    <!-- propeller + motor bell: thin disc, inertia about the spin axis J_p -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.015"/>
      <inertia ixx="3e-05" ixy="0" ixz="0" iyy="3e-05" iyz="0" izz="6e-05"/>
    </inertial>
  </link>
  <gazebo>
    <plugin name="rotor_4_motor_model" filename="librotors_gazebo_motor_model.so">
      <jointName>rotor_4_joint</jointName>
      <linkName>rotor_4</linkName>
      <turningDirection>ccw</turningDirection>
      <motorConstant>1.6e-5</motorConstant>
      <momentConstant>0.016</momentConstant>
      <maxRotVelocity>800</maxRotVelocity>
      <motorNumber>3</motorNumber>
    </plugin>
  </gazebo>

  <!-- rotor 5: P (cw), arm angle -240 deg -->
  <joint name="rotor_5_joint" type="continuous">
    <origin xyz="-0.225 0.38971143170299738 0.06" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="base_link"/>
    <child link="rotor_5"/>
  </joint>
  <link name="rotor_5">
    <!-- propeller + motor bell: thin disc, inertia about the spin axis J_p -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.015"/>
      <inertia ixx="3e-05" ixy="0" ixz="0" iyy="3e-05" iyz="0" izz="6e-05"/>
    </inertial>
  </link>
  <gazebo>
    <plugin name="rotor_5_motor_model" filename="librotors_gazebo_motor_model.so">
      <jointName>rotor_5_joint</jointName>
      <linkName>rotor_5</linkName>
      <turningDirection>cw</turningDirection>
      <motorConstant>1.6e-5</motorConstant>
      <momentConstant>0.016</momentConstant>
      <maxRotVelocity>800</maxRotVelocity>
      <motorNumber>4</motorNumber>
    </plugin>
  </gazebo>

  <!-- rotor 6: N (ccw), arm angle -300 deg -->
  <joint name="rotor_6_joint" type="continuous">
    <origin xyz="0.225 0.38971143170299738 0.06" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="base_link"/>
    <child link="rotor_6"/>
  </joint>
  <link name="rotor_6">
    <!-- propeller + motor bell: thin disc, inertia about the spin axis J_p -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.015"/>
      <inertia ixx="3e-05" ixy="0" ixz="0" iyy="3e-05" iyz="0" izz="6e-05"/>
    </inertial>
  </link>
  <gazebo>
    <plugin name="rotor_6_motor_model" filename="librotors_gazebo_motor_model.so">
      <jointName>rotor_6_joint</jointName>
      <linkName>rotor_6</linkName>
      <turningDirection>ccw</turningDirection>
      <motorConstant>1.6e-5</motorConstant>
      <momentConstant>0.016</momentConstant>
      <maxRotVelocity>800</maxRotVelocity>
      <motorNumber>5</motorNumber>
    </plugin>
  </gazebo>

  <!-- rotor 7: N (ccw), arm angle 0 deg -->
  <joint name="rotor_7_joint" type="continuous">
    <origin xyz="0.45 0 -0.06" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="base_link"/>
    <child link="rotor_7"/>
  </joint>
  <link name="rotor_7">
    <!-- propeller + motor bell: thin disc, inertia about the spin axis J_p -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.015"/>
      <inertia ixx="3e-05" ixy="0" ixz="0" iyy="3e-05" iyz="0" izz="6e-05"/>
    </inertial>
  </link>
  <gazebo>
    <plugin name="rotor_7_motor_model" filename="librotors_gazebo_motor_model.so">
      <jointName>rotor_7_joint</jointName>
      <linkName>rotor_7</linkName>
      <turningDirection>ccw</turningDirection>
      <motorConstant>1.6e-5</motorConstant>
      <momentConstant>0.016</momentConstant>
      <maxRotVelocity>800</maxRotVelocity>
      <motorNumber>6</motorNumber>
    </plugin>
  </gazebo>

  <!-- rotor 8: P (cw), arm angle -60 deg -->
  <joint name="rotor_8_joint" type="continuous">
    <origin xyz="0.225 -0.38971143170299738 -0.06" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="base_link"/>
    <child link="rotor_8"/>
  </joint>
  <link name="rotor_8">
    <!-- propeller + motor bell: thin disc, inertia about the spin axis J_p -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.015"/>
      <inertia ixx="3e-05" ixy="0" ixz="0" iyy="3e-05" iyz="0" izz="6e-05"/>
    </inertial>
  </link>
  <gazebo>
    <plugin name="rotor_8_motor_model" filename="librotors_gazebo_motor_model.so">
      <jointName>rotor_8_joint</jointName>
      <linkName>rotor_8</linkName>
      <turningDirection>cw</turningDirection>
      <motorConstant>1.6e-5</motorConstant>
      <momentConstant>0.016</momentConstant>
      <maxRotVelocity>800</maxRotVelocity>
      <motorNumber>7</motorNumber>
    </plugin>
  </gazebo>

  <!-- rotor 9: N (ccw), arm angle -120 deg -->
  <joint name="rotor_9_joint" type="continuous">
    <origin xyz="-0.225 -0.38971143170299738 -0.06" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="base_link"/>
    <child link="rotor_9"/>
  </joint>
  <link name="rotor_9">
    <!-- propeller + motor bell: thin disc, inertia about the spin axis J_p -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.015"/>
      <inertia ixx="3e-05" ixy="0" ixz="0" iyy="3e-05" iyz="0" izz="6e-05"/>
    </inertial>
  </link>
  <gazebo>
    <plugin name="rotor_9_motor_model" filename="librotors_gazebo_motor_model.so">
      <jointName>rotor_9_joint</jointName>
      <linkName>rotor_9</linkName>
      <turningDirection>ccw</turningDirection>
      <motorConstant>1.6e-5</motorConstant>
      <momentConstant>0.016</momentConstant>
      <maxRotVelocity>800</maxRotVelocity>
      <motorNumber>8</motorNumber>
    </plugin>
  </gazebo>

  <!-- rotor 10: P (cw), arm angle -180 deg -->
  <joint name="rotor_10_joint" type="continuous">
    <origin xyz="-0.45 0 -0.06" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="base_link"/>
    <child link="rotor_10"/>
  </joint>
  <link name="rotor_10">
    <!-- propeller + motor bell: thin disc, inertia about the spin axis J_p -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.015"/>
      <inertia ixx="3e-05" ixy="0" ixz="0" iyy="3e-05" iyz="0" izz="6e-05"/>
    </inertial>
  </link>
  <gazebo>
    <plugin name="rotor_10_motor_model" filename="librotors_gazebo_motor_model.so">
      <jointName>rotor_10_joint</jointName>
      <linkName>rotor_10</linkName>
      <turningDirection>cw</turningDirection>
      <motorConstant>1.6e-5</motorConstant>
      <momentConstant>0.016</momentConstant>
      <maxRotVelocity>800</maxRotVelocity>
      <motorNumber>9</motorNumber>
    </plugin>
  </gazebo>

  <!-- rotor 11: N (ccw), arm angle -240 deg -->
  <joint name="rotor_11_joint" type="continuous">
    <origin xyz="-0.225 0.38971143170299738 -0.06" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="base_link"/>
    <child link="rotor_11"/>
  </joint>
  <link name="rotor_11">
    <!-- propeller + motor bell: thin disc, inertia about the spin axis J_p -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.015"/>
      <inertia ixx="3e-05" ixy="0" ixz="0" iyy="3e-05" iyz="0" izz="6e-05"/>
    </inertial>
  </link>
  <gazebo>
    <plugin name="rotor_11_motor_model" filename="librotors_gazebo_motor_model.so">
      <jointName>rotor_11_joint</jointName>
      <linkName>rotor_11</linkName>
      <turningDirection>ccw</turningDirection>
      <motorConstant>1.6e-5</motorConstant>
      <momentConstant>0.016</momentConstant>
      <maxRotVelocity>800</maxRotVelocity>
      <motorNumber>10</motorNumber>
    </plugin>
  </gazebo>

  <!-- rotor 12: P (cw), arm angle -300 deg -->
  <joint name="rotor_12_joint" type="continuous">
    <origin xyz="0.225 0.38971143170299738 -0.06" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="base_link"/>
    <child link="rotor_12"/>
  </joint>
  <link name="rotor_12">
    <!-- propeller + motor bell: thin disc, inertia about the spin axis J_p -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.015"/>
      <inertia ixx="3e-05" ixy="0" ixz="0" iyy="3e-05" iyz="0" izz="6e-05"/>
    </inertial>
  </link>
  <gazebo>
    <plugin name="rotor_12_motor_model" filename="librotors_gazebo_motor_model.so">
      <jointName>rotor_12_joint</jointName>
      <linkName>rotor_12</linkName>
      <turningDirection>cw</turningDirection>
      <motorConstant>1.6e-5</motorConstant>
      <momentConstant>0.016</momentConstant>
      <maxRotVelocity>800</maxRotVelocity>
      <motorNumber>11</motorNumber>
    </plugin>
  </gazebo>
</robot>
