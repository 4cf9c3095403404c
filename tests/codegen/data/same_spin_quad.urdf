<?xml version="1.0"?>
<!--
  same_spin_quad: a valid but uncontrollable airframe for the code-generation tests. A "+" quadrotor
  (arm 0.2 m, rotor 1 on +x, numbered clockwise seen from above) whose four rotors all spin 'cw':
  4 x 10 N of thrust lifts its 1.04 kg, but every yaw torque has the same sign, so the hover point
  is on the boundary of the attainable set (rank 3 in thrust/roll/pitch, no yaw authority).
  No rotor set is controllable: the compiler emits no RBD (R_S = 0) and the generated header has
  empty path-set, mesh and structure-term arrays.
-->
<robot name="same_spin_quad">
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.02"/>
    </inertial>
  </link>
  <joint name="rotor_1_joint" type="continuous">
    <origin xyz="0.2 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="base_link"/>
    <child link="rotor_1"/>
  </joint>
  <link name="rotor_1">
    <inertial>
      <mass value="0.01"/>
      <inertia ixx="1e-5" ixy="0" ixz="0" iyy="1e-5" iyz="0" izz="2e-5"/>
    </inertial>
  </link>
  <gazebo>
    <plugin name="rotor_1_motor_model" filename="librotors_gazebo_motor_model.so">
      <jointName>rotor_1_joint</jointName>
      <linkName>rotor_1</linkName>
      <turningDirection>cw</turningDirection>
      <motorConstant>1e-5</motorConstant>
      <momentConstant>0.016</momentConstant>
      <maxRotVelocity>1000</maxRotVelocity>
      <motorNumber>0</motorNumber>
    </plugin>
  </gazebo>
  <joint name="rotor_2_joint" type="continuous">
    <origin xyz="0 -0.2 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="base_link"/>
    <child link="rotor_2"/>
  </joint>
  <link name="rotor_2">
    <inertial>
      <mass value="0.01"/>
      <inertia ixx="1e-5" ixy="0" ixz="0" iyy="1e-5" iyz="0" izz="2e-5"/>
    </inertial>
  </link>
  <gazebo>
    <plugin name="rotor_2_motor_model" filename="librotors_gazebo_motor_model.so">
      <jointName>rotor_2_joint</jointName>
      <linkName>rotor_2</linkName>
      <turningDirection>cw</turningDirection>
      <motorConstant>1e-5</motorConstant>
      <momentConstant>0.016</momentConstant>
      <maxRotVelocity>1000</maxRotVelocity>
      <motorNumber>1</motorNumber>
    </plugin>
  </gazebo>
  <joint name="rotor_3_joint" type="continuous">
    <origin xyz="-0.2 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="base_link"/>
    <child link="rotor_3"/>
  </joint>
  <link name="rotor_3">
    <inertial>
      <mass value="0.01"/>
      <inertia ixx="1e-5" ixy="0" ixz="0" iyy="1e-5" iyz="0" izz="2e-5"/>
    </inertial>
  </link>
  <gazebo>
    <plugin name="rotor_3_motor_model" filename="librotors_gazebo_motor_model.so">
      <jointName>rotor_3_joint</jointName>
      <linkName>rotor_3</linkName>
      <turningDirection>cw</turningDirection>
      <motorConstant>1e-5</motorConstant>
      <momentConstant>0.016</momentConstant>
      <maxRotVelocity>1000</maxRotVelocity>
      <motorNumber>2</motorNumber>
    </plugin>
  </gazebo>
  <joint name="rotor_4_joint" type="continuous">
    <origin xyz="0 0.2 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="base_link"/>
    <child link="rotor_4"/>
  </joint>
  <link name="rotor_4">
    <inertial>
      <mass value="0.01"/>
      <inertia ixx="1e-5" ixy="0" ixz="0" iyy="1e-5" iyz="0" izz="2e-5"/>
    </inertial>
  </link>
  <gazebo>
    <plugin name="rotor_4_motor_model" filename="librotors_gazebo_motor_model.so">
      <jointName>rotor_4_joint</jointName>
      <linkName>rotor_4</linkName>
      <turningDirection>cw</turningDirection>
      <motorConstant>1e-5</motorConstant>
      <momentConstant>0.016</momentConstant>
      <maxRotVelocity>1000</maxRotVelocity>
      <motorNumber>3</motorNumber>
    </plugin>
  </gazebo>
</robot>
