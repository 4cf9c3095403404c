<?xml version="1.0"?>
<!--
  du2015_hexarotor: the hexacopter check case of Du, Quan, Yang, Cai, "Controllability analysis for
  multirotor helicopter rotor degradation and failure", J. Guidance, Control, and Dynamics 38(5), 2015
  (arXiv:1403.5986): PNPNPN hexarotor, mass m = 1.535 kg, arm d = 0.275 m, maximum lift K = 6.125 N
  per rotor, reactive-torque-to-lift ratio k_mu = 0.1 m (momentConstant). Their verdict: the
  hexarotor is controllable with all rotors and uncontrollable after any single rotor failure.
  k_b and maxRotVelocity are chosen so that u_max = k_b w^2 = 6.125e-6 * 1000^2 = 6.125 N exactly in
  double (thrust-to-weight 2.441).
  Composite inertia diag(0.0411, 0.0478, 0.0599) kg m^2 as quoted from the same paper's parameter
  table (not verified here; inertia does not enter the controllability test). J_p = 2e-5 kg m^2 and
  the 0.005 kg rotor links are our choice. Layout as the reference: rotor 1 on +x, numbered clockwise
  seen from above, 60 deg apart, spins P N P N P N (P = 'cw', clockwise seen from above).
-->
<robot name="du2015_hexarotor">
  <!-- body: composite mass minus the 6 rotor links; inertia about its CoM -->
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.505"/>
      <inertia ixx="0.039905625" ixy="0" ixz="0" iyy="0.046605625" iyz="0" izz="0.05751125"/>
    </inertial>
  </link>

  <!-- rotor 1: P (cw), arm angle 0 deg -->
  <joint name="rotor_1_joint" type="continuous">
    <origin xyz="0.275 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="base_link"/>
    <child link="rotor_1"/>
  </joint>
  <link name="rotor_1">
    <!-- propeller + motor bell: thin disc, inertia about the spin axis J_p -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.005"/>
      <inertia ixx="1e-05" ixy="0" ixz="0" iyy="1e-05" iyz="0" izz="2e-05"/>
    </inertial>
  </link>
  <gazebo>
    <plugin name="rotor_1_motor_model" filename="librotors_gazebo_motor_model.so">
      <jointName>rotor_1_joint</jointName>
      <linkName>rotor_1</linkName>
      <turningDirection>cw</turningDirection>
      <motorConstant>6.125e-6</motorConstant>
      <momentConstant>0.1</momentConstant>
      <maxRotVelocity>1000</maxRotVelocity>
      <motorNumber>0</motorNumber>
    </plugin>
  </gazebo>

  <!-- rotor 2: N (ccw), arm angle -60 deg -->
  <joint name="rotor_2_joint" type="continuous">
    <origin xyz="0.1375 -0.23815698604072064 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="base_link"/>
    <child link="rotor_2"/>
  </joint>
  <link name="rotor_2">
    <!-- propeller + motor bell: thin disc, inertia about the spin axis J_p -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.005"/>
      <inertia ixx="1e-05" ixy="0" ixz="0" iyy="1e-05" iyz="0" izz="2e-05"/>
    </inertial>
  </link>
  <gazebo>
    <plugin name="rotor_2_motor_model" filename="librotors_gazebo_motor_model.so">
      <jointName>rotor_2_joint</jointName>
      <linkName>rotor_2</linkName>
      <turningDirection>ccw</turningDirection>
      <motorConstant>6.125e-6</motorConstant>
      <momentConstant>0.1</momentConstant>
      <maxRotVelocity>1000</maxRotVelocity>
      <motorNumber>1</motorNumber>
    </plugin>
  </gazebo>

  <!-- rotor 3: P (cw), arm angle -120 deg -->
  <joint name="rotor_3_joint" type="continuous">
    <origin xyz="-0.1375 -0.23815698604072064 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="base_link"/>
    <child link="rotor_3"/>
  </joint>
  <link name="rotor_3">
    <!-- propeller + motor bell: thin disc, inertia about the spin axis J_p -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.005"/>
      <inertia ixx="1e-05" ixy="0" ixz="0" iyy="1e-05" iyz="0" izz="2e-05"/>
    </inertial>
  </link>
  <gazebo>
    <plugin name="rotor_3_motor_model" filename="librotors_gazebo_motor_model.so">
      <jointName>rotor_3_joint</jointName>
      <linkName>rotor_3</linkName>
      <turningDirection>cw</turningDirection>
      <motorConstant>6.125e-6</motorConstant>
      <momentConstant>0.1</momentConstant>
      <maxRotVelocity>1000</maxRotVelocity>
      <motorNumber>2</motorNumber>
    </plugin>
  </gazebo>

  <!-- rotor 4: N (ccw), arm angle -180 deg -->
  <joint name="rotor_4_joint" type="continuous">
    <origin xyz="-0.275 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="base_link"/>
    <child link="rotor_4"/>
  </joint>
  <link name="rotor_4">
    <!-- propeller + motor bell: thin disc, inertia about the spin axis J_p -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.005"/>
      <inertia ixx="1e-05" ixy="0" ixz="0" iyy="1e-05" iyz="0" izz="2e-05"/>
    </inertial>
  </link>
  <gazebo>
    <plugin name="rotor_4_motor_model" filename="librotors_gazebo_motor_model.so">
      <jointName>rotor_4_joint</jointName>
      <linkName>rotor_4</linkName>
      <turningDirection>ccw</turningDirection>
      <motorConstant>6.125e-6</motorConstant>
      <momentConstant>0.1</momentConstant>
      <maxRotVelocity>1000</maxRotVelocity>
      <motorNumber>3</motorNumber>
    </plugin>
  </gazebo>

  <!-- rotor 5: P (cw), arm angle -240 deg -->
  <joint name="rotor_5_joint" type="continuous">
    <origin xyz="-0.1375 0.23815698604072064 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="base_link"/>
    <child link="rotor_5"/>
  </joint>
  <link name="rotor_5">
    <!-- propeller + motor bell: thin disc, inertia about the spin axis J_p -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.005"/>
      <inertia ixx="1e-05" ixy="0" ixz="0" iyy="1e-05" iyz="0" izz="2e-05"/>
    </inertial>
  </link>
  <gazebo>
    <plugin name="rotor_5_motor_model" filename="librotors_gazebo_motor_model.so">
      <jointName>rotor_5_joint</jointName>
      <linkName>rotor_5</linkName>
      <turningDirection>cw</turningDirection>
      <motorConstant>6.125e-6</motorConstant>
      <momentConstant>0.1</momentConstant>
      <maxRotVelocity>1000</maxRotVelocity>
      <motorNumber>4</motorNumber>
    </plugin>
  </gazebo>

  <!-- rotor 6: N (ccw), arm angle -300 deg -->
  <joint name="rotor_6_joint" type="continuous">
    <origin xyz="0.1375 0.23815698604072064 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="base_link"/>
    <child link="rotor_6"/>
  </joint>
  <link name="rotor_6">
    <!-- propeller + motor bell: thin disc, inertia about the spin axis J_p -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.005"/>
      <inertia ixx="1e-05" ixy="0" ixz="0" iyy="1e-05" iyz="0" izz="2e-05"/>
    </inertial>
  </link>
  <gazebo>
    <plugin name="rotor_6_motor_model" filename="librotors_gazebo_motor_model.so">
      <jointName>rotor_6_joint</jointName>
      <linkName>rotor_6</linkName>
      <turningDirection>ccw</turningDirection>
      <motorConstant>6.125e-6</motorConstant>
      <momentConstant>0.1</momentConstant>
      <maxRotVelocity>1000</maxRotVelocity>
      <motorNumber>5</motorNumber>
    </plugin>
  </gazebo>
</robot>
