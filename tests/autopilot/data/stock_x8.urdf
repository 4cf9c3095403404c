<?xml version="1.0"?>
<!--
  stock_x8: coaxial X8 with the spins of PX4's octa_cox (upper front-right ccw), rotors 1-4 upper, k+4 under k, octoquad_x8.urdf's numbers
  Written by tests/autopilot/data/make_stock_frames.py.
-->
<robot name="stock_x8">
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="2.92"/>
      <inertia ixx="0.07" ixy="0" ixz="0" iyy="0.07" iyz="0" izz="0.12"/>
    </inertial>
  </link>

  <joint name="rotor_1_joint" type="continuous">
    <origin xyz="0.21213203435596426 -0.21213203435596423 0.05" rpy="0 0 0"/>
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
      <turningDirection>ccw</turningDirection>
      <motorConstant>1.2e-05</motorConstant>
      <momentConstant>0.016</momentConstant>
      <maxRotVelocity>800</maxRotVelocity>
      <motorNumber>0</motorNumber>
    </plugin>
  </gazebo>

  <joint name="rotor_2_joint" type="continuous">
    <origin xyz="-0.21213203435596423 -0.21213203435596426 0.05" rpy="0 0 0"/>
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
    <origin xyz="-0.2121320343559643 0.21213203435596423 0.05" rpy="0 0 0"/>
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
      <turningDirection>ccw</turningDirection>
      <motorConstant>1.2e-05</motorConstant>
      <momentConstant>0.016</momentConstant>
      <maxRotVelocity>800</maxRotVelocity>
      <motorNumber>2</motorNumber>
    </plugin>
  </gazebo>

  <joint name="rotor_4_joint" type="continuous">
    <origin xyz="0.2121320343559642 0.2121320343559643 0.05" rpy="0 0 0"/>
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
      <turningDirection>cw</turningDirection>
      <motorConstant>1.2e-05</motorConstant>
      <momentConstant>0.016</momentConstant>
      <maxRotVelocity>800</maxRotVelocity>
      <motorNumber>3</motorNumber>
    </plugin>
  </gazebo>

  <joint name="rotor_5_joint" type="continuous">
    <origin xyz="0.21213203435596426 -0.21213203435596423 -0.05" rpy="0 0 0"/>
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
      <turningDirection>cw</turningDirection>
      <motorConstant>1.2e-05</motorConstant>
      <momentConstant>0.016</momentConstant>
      <maxRotVelocity>800</maxRotVelocity>
      <motorNumber>4</motorNumber>
    </plugin>
  </gazebo>

  <joint name="rotor_6_joint" type="continuous">
    <origin xyz="-0.21213203435596423 -0.21213203435596426 -0.05" rpy="0 0 0"/>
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

  <joint name="rotor_7_joint" type="continuous">
    <origin xyz="-0.2121320343559643 0.21213203435596423 -0.05" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="base_link"/>
    <child link="rotor_7"/>
  </joint>
  <link name="rotor_7">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="1.75e-05" ixy="0" ixz="0" iyy="1.75e-05" iyz="0" izz="3.5e-05"/>
    </inertial>
  </link>
  <gazebo>
    <plugin name="rotor_7_motor_model" filename="librotors_gazebo_motor_model.so">
      <jointName>rotor_7_joint</jointName>
      <linkName>rotor_7</linkName>
      <turningDirection>cw</turningDirection>
      <motorConstant>1.2e-05</motorConstant>
      <momentConstant>0.016</momentConstant>
      <maxRotVelocity>800</maxRotVelocity>
      <motorNumber>6</motorNumber>
    </plugin>
  </gazebo>

  <joint name="rotor_8_joint" type="continuous">
    <origin xyz="0.2121320343559642 0.2121320343559643 -0.05" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="base_link"/>
    <child link="rotor_8"/>
  </joint>
  <link name="rotor_8">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="1.75e-05" ixy="0" ixz="0" iyy="1.75e-05" iyz="0" izz="3.5e-05"/>
    </inertial>
  </link>
  <gazebo>
    <plugin name="rotor_8_motor_model" filename="librotors_gazebo_motor_model.so">
      <jointName>rotor_8_joint</jointName>
      <linkName>rotor_8</linkName>
      <turningDirection>ccw</turningDirection>
      <motorConstant>1.2e-05</motorConstant>
      <momentConstant>0.016</momentConstant>
      <maxRotVelocity>800</maxRotVelocity>
      <motorNumber>7</motorNumber>
    </plugin>
  </gazebo>
</robot>
