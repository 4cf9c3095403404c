<?xml version="1.0"?>
<!--
  stock_quad_x: quad X with the spins of PX4's and ArduPilot's quad X (front-right ccw), quad_x.urdf's numbers
  Written by tests/autopilot/data/make_stock_frames.py.
-->
<robot name="stock_quad_x">
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.46"/>
      <inertia ixx="0.0279275" ixy="0" ixz="0" iyy="0.0279275" iyz="0" izz="0.052855"/>
    </inertial>
  </link>

  <joint name="rotor_1_joint" type="continuous">
    <origin xyz="0.1590990257669732 -0.15909902576697318 0.0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="base_link"/>
    <child link="rotor_1"/>
  </joint>
  <link name="rotor_1">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="1.5e-05" ixy="0" ixz="0" iyy="1.5e-05" iyz="0" izz="3e-05"/>
    </inertial>
  </link>
  <gazebo>
    <plugin name="rotor_1_motor_model" filename="librotors_gazebo_motor_model.so">
      <jointName>rotor_1_joint</jointName>
      <linkName>rotor_1</linkName>
      <turningDirection>ccw</turningDirection>
      <motorConstant>1.15e-05</motorConstant>
      <momentConstant>0.016</momentConstant>
      <maxRotVelocity>800</maxRotVelocity>
      <motorNumber>0</motorNumber>
    </plugin>
  </gazebo>

  <joint name="rotor_2_joint" type="continuous">
    <origin xyz="-0.15909902576697318 -0.1590990257669732 0.0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="base_link"/>
    <child link="rotor_2"/>
  </joint>
  <link name="rotor_2">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="1.5e-05" ixy="0" ixz="0" iyy="1.5e-05" iyz="0" izz="3e-05"/>
    </inertial>
  </link>
  <gazebo>
    <plugin name="rotor_2_motor_model" filename="librotors_gazebo_motor_model.so">
      <jointName>rotor_2_joint</jointName>
      <linkName>rotor_2</linkName>
      <turningDirection>cw</turningDirection>
      <motorConstant>1.15e-05</motorConstant>
      <momentConstant>0.016</momentConstant>
      <maxRotVelocity>800</maxRotVelocity>
      <motorNumber>1</motorNumber>
    </plugin>
  </gazebo>

  <joint name="rotor_3_joint" type="continuous">
    <origin xyz="-0.15909902576697324 0.15909902576697318 0.0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="base_link"/>
    <child link="rotor_3"/>
  </joint>
  <link name="rotor_3">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="1.5e-05" ixy="0" ixz="0" iyy="1.5e-05" iyz="0" izz="3e-05"/>
    </inertial>
  </link>
  <gazebo>
    <plugin name="rotor_3_motor_model" filename="librotors_gazebo_motor_model.so">
      <jointName>rotor_3_joint</jointName>
      <linkName>rotor_3</linkName>
      <turningDirection>ccw</turningDirection>
      <motorConstant>1.15e-05</motorConstant>
      <momentConstant>0.016</momentConstant>
      <maxRotVelocity>800</maxRotVelocity>
      <motorNumber>2</motorNumber>
    </plugin>
  </gazebo>

  <joint name="rotor_4_joint" type="continuous">
    <origin xyz="0.15909902576697316 0.15909902576697324 0.0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="base_link"/>
    <child link="rotor_4"/>
  </joint>
  <link name="rotor_4">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="1.5e-05" ixy="0" ixz="0" iyy="1.5e-05" iyz="0" izz="3e-05"/>
    </inertial>
  </link>
  <gazebo>
    <plugin name="rotor_4_motor_model" filename="librotors_gazebo_motor_model.so">
      <jointName>rotor_4_joint</jointName>
      <linkName>rotor_4</linkName>
      <turningDirection>cw</turningDirection>
      <motorConstant>1.15e-05</motorConstant>
      <momentConstant>0.016</momentConstant>
      <maxRotVelocity>800</maxRotVelocity>
      <motorNumber>3</motorNumber>
    </plugin>
  </gazebo>
</robot>
