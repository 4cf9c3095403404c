<?xml version="1.0"?>
<!--
  stock_y6: Y6 (three coaxial arms at 60, 180, 300 deg clockwise from the nose) with the spins of PX4's hex_cox and ArduPilot's Y6B (upper cw), rotors 1-3 upper, k+3 under k, octoquad_x8.urdf's rotors, 2.25 kg
  Written by tests/autopilot/data/make_stock_frames.py.
-->
<robot name="stock_y6">
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="2.19"/>
      <inertia ixx="0.05" ixy="0" ixz="0" iyy="0.05" iyz="0" izz="0.09"/>
    </inertial>
  </link>

  <joint name="rotor_1_joint" type="continuous">
    <origin xyz="0.15000000000000002 -0.25980762113533157 0.05" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="base_link"/>
    <child link="rotor_1"/>
  </joint>
  <link name="rotor_1">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="1.75e-05" ixy="0" ixz="0" iyy="1.75e-05" iyz="0" izz="3.5e-05"/>
    </inertial>
  </link>
  <gazebo>
    <plugin name="rotor_1_motor_model" filename="librotors_gazebo_motor_model.so">
      <jointName>rotor_1_joint</jointName>
      <linkName>rotor_1</linkName>
      <turningDirection>cw</turningDirection>
      <motorConstant>1.2e-05</motorConstant>
      <momentConstant>0.016</momentConstant>
      <maxRotVelocity>800</maxRotVelocity>
      <motorNumber>0</motorNumber>
    </plugin>
  </gazebo>

  <joint name="rotor_2_joint" type="continuous">
    <origin xyz="-0.3 -3.6739403974420595e-17 0.05" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="base_link"/>
    <child link="rotor_2"/>
  </joint>
  <link name="rotor_2">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="1.75e-05" ixy="0" ixz="0" iyy="1.75e-05" iyz="0" izz="3.5e-05"/>
    </inertial>
  </link>
  <gazebo>
    <plugin name="rotor_2_motor_model" filename="librotors_gazebo_motor_model.so">
      <jointName>rotor_2_joint</jointName>
      <linkName>rotor_2</linkName>
      <turningDirection>cw</turningDirection>
      <motorConstant>1.2e-05</motorConstant>
      <momentConstant>0.016</momentConstant>
      <maxRotVelocity>800</maxRotVelocity>
      <motorNumber>1</motorNumber>
    </plugin>
  </gazebo>

  <joint name="rotor_3_joint" type="continuous">
    <origin xyz="0.15000000000000002 0.25980762113533157 0.05" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="base_link"/>
    <child link="rotor_3"/>
  </joint>
  <link name="rotor_3">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="1.75e-05" ixy="0" ixz="0" iyy="1.75e-05" iyz="0" izz="3.5e-05"/>
    </inertial>
  </link>
  <gazebo>
    <plugin name="rotor_3_motor_model" filename="librotors_gazebo_motor_model.so">
      <jointName>rotor_3_joint</jointName>
      <linkName>rotor_3</linkName>
      <turningDirection>cw</turningDirection>
      <motorConstant>1.2e-05</motorConstant>
      <momentConstant>0.016</momentConstant>
      <maxRotVelocity>800</maxRotVelocity>
      <motorNumber>2</motorNumber>
    </plugin>
  </gazebo>

  <joint name="rotor_4_joint" type="continuous">
    <origin xyz="0.15000000000000002 -0.25980762113533157 -0.05" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="base_link"/>
    <child link="rotor_4"/>
  </joint>
  <link name="rotor_4">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="1.75e-05" ixy="0" ixz="0" iyy="1.75e-05" iyz="0" izz="3.5e-05"/>
    </inertial>
  </link>
  <gazebo>
    <plugin name="rotor_4_motor_model" filename="librotors_gazebo_motor_model.so">
      <jointName>rotor_4_joint</jointName>
      <linkName>rotor_4</linkName>
      <turningDirection>ccw</turningDirection>
      <motorConstant>1.2e-05</motorConstant>
      <momentConstant>0.016</momentConstant>
      <maxRotVelocity>800</maxRotVelocity>
      <motorNumber>3</motorNumber>
    </plugin>
  </gazebo>

  <joint name="rotor_5_joint" type="continuous">
    <origin xyz="-0.3 -3.6739403974420595e-17 -0.05" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="base_link"/>
    <child link="rotor_5"/>
  </joint>
  <link name="rotor_5">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="1.75e-05" ixy="0" ixz="0" iyy="1.75e-05" iyz="0" izz="3.5e-05"/>
    </inertial>
  </link>
  <gazebo>
    <plugin name="rotor_5_motor_model" filename="librotors_gazebo_motor_model.so">
      <jointName>rotor_5_joint</jointName>
      <linkName>rotor_5</linkName>
      <turningDirection>ccw</turningDirection>
      <motorConstant>1.2e-05</motorConstant>
      <momentConstant>0.016</momentConstant>
      <maxRotVelocity>800</maxRotVelocity>
      <motorNumber>4</motorNumber>
    </plugin>
  </gazebo>

  <joint name="rotor_6_joint" type="continuous">
    <origin xyz="0.15000000000000002 0.25980762113533157 -0.05" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="base_link"/>
    <child link="rotor_6"/>
  </joint>
  <link name="rotor_6">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="1.75e-05" ixy="0" ixz="0" iyy="1.75e-05" iyz="0" izz="3.5e-05"/>
    </inertial>
  </link>
  <gazebo>
    <plugin name="rotor_6_motor_model" filename="librotors_gazebo_motor_model.so">
      <jointName>rotor_6_joint</jointName>
      <linkName>rotor_6</linkName>
      <turningDirection>ccw</turningDirection>
      <motorConstant>1.2e-05</motorConstant>
      <momentConstant>0.016</momentConstant>
      <maxRotVelocity>800</maxRotVelocity>
      <motorNumber>5</motorNumber>
    </plugin>
  </gazebo>
</robot>
