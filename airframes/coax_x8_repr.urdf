<?xml version="1.0"?>
<!--
  coax_x8_repr: the coaxial X8 octorotor of octoquad_x8.urdf with the same numbers and numbering
  (composite mass 3.0 kg, composite inertia diag(0.07, 0.07, 0.12) kg m^2, arm 0.3 m, k_b = 1.2e-5
  N s^2, momentConstant 0.016 m, maxRotVelocity 800 rad/s: u_max = 7.68 N, thrust-to-weight 2.088;
  J_p = 3.5e-5 kg m^2): rotors 1-4 upper (z = +0.05 m) on the arms at -45, -135, 135, 45 deg
  (front-right, rear-right, rear-left, front-left: clockwise seen from above), rotors 5-8 lower
  (z = -0.05 m) on the same arms in the same order, rotor k+4 under rotor k. Spins: upper P N P N,
  lower N P N P (P = 'cw'). Written the way a generator writes it: every rotor position is the
  Python repr of 0.3*cos(radians(a)) and 0.3*sin(radians(a)), as xacro prints
  ${arm*cos(radians(a))}: the same |coordinate| comes out as 0.21213203435596426 or
  0.21213203435596423, so the exactly symmetric geometry is rounded differently per rotor. In that
  geometry col1 + col7 = col4 + col6 = [2, 0, 0, 0] (opposite rotors of opposite spins): {1,4,6,7}
  has rank 3 and is no controllable quadrotor, and the four arms are equivalent. The verdicts must
  equal those of octoquad_x8.urdf, whose positions are exactly symmetric decimals
  (docs/verdict_rule.md).
-->
<robot name="coax_x8_repr">
  <!-- body: composite mass minus the 8 rotor links; inertia about its CoM -->
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="2.92"/>
      <inertia ixx="0.06606" ixy="0" ixz="0" iyy="0.06606" iyz="0" izz="0.11252"/>
    </inertial>
  </link>

  <!-- rotor 1: P (cw), upper, arm angle -45 deg -->
  <joint name="rotor_1_joint" type="continuous">
    <origin xyz="0.21213203435596426 -0.21213203435596423 0.05" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="base_link"/>
    <child link="rotor_1"/>
  </joint>
  <link name="rotor_1">
    <!-- propeller + motor bell: thin disc, inertia about the spin axis J_p -->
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
      <motorConstant>1.2e-5</motorConstant>
      <momentConstant>0.016</momentConstant>
      <maxRotVelocity>800</maxRotVelocity>
      <motorNumber>0</motorNumber>
    </plugin>
  </gazebo>

  <!-- rotor 2: N (ccw), upper, arm angle -135 deg -->
  <joint name="rotor_2_joint" type="continuous">
    <origin xyz="-0.21213203435596423 -0.21213203435596426 0.05" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="base_link"/>
    <child link="rotor_2"/>
  </joint>
  <link name="rotor_2">
    <!-- propeller + motor bell: thin disc, inertia about the spin axis J_p -->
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
      <turningDirection>ccw</turningDirection>
      <motorConstant>1.2e-5</motorConstant>
      <momentConstant>0.016</momentConstant>
      <maxRotVelocity>800</maxRotVelocity>
      <motorNumber>1</motorNumber>
    </plugin>
  </gazebo>

  <!-- rotor 3: P (cw), upper, arm angle 135 deg -->
  <joint name="rotor_3_joint" type="continuous">
    <origin xyz="-0.21213203435596423 0.21213203435596426 0.05" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="base_link"/>
    <child link="rotor_3"/>
  </joint>
  <link name="rotor_3">
    <!-- propeller + motor bell: thin disc, inertia about the spin axis J_p -->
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
      <motorConstant>1.2e-5</motorConstant>
      <momentConstant>0.016</momentConstant>
      <maxRotVelocity>800</maxRotVelocity>
      <motorNumber>2</motorNumber>
    </plugin>
  </gazebo>

  <!-- rotor 4: N (ccw), upper, arm angle 45 deg -->
  <joint name="rotor_4_joint" type="continuous">
    <origin xyz="0.21213203435596426 0.21213203435596423 0.05" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="base_link"/>
    <child link="rotor_4"/>
  </joint>
  <link name="rotor_4">
    <!-- propeller + motor bell: thin disc, inertia about the spin axis J_p -->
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
      <motorConstant>1.2e-5</motorConstant>
      <momentConstant>0.016</momentConstant>
      <maxRotVelocity>800</maxRotVelocity>
      <motorNumber>3</motorNumber>
    </plugin>
  </gazebo>

  <!-- rotor 5: N (ccw), lower, arm angle -45 deg -->
  <joint name="rotor_5_joint" type="continuous">
    <origin xyz="0.21213203435596426 -0.21213203435596423 -0.05" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="base_link"/>
    <child link="rotor_5"/>
  </joint>
  <link name="rotor_5">
    <!-- propeller + motor bell: thin disc, inertia about the spin axis J_p -->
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
      <motorConstant>1.2e-5</motorConstant>
      <momentConstant>0.016</momentConstant>
      <maxRotVelocity>800</maxRotVelocity>
      <motorNumber>4</motorNumber>
    </plugin>
  </gazebo>

  <!-- rotor 6: P (cw), lower, arm angle -135 deg -->
  <joint name="rotor_6_joint" type="continuous">
    <origin xyz="-0.21213203435596423 -0.21213203435596426 -0.05" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="base_link"/>
    <child link="rotor_6"/>
  </joint>
  <link name="rotor_6">
    <!-- propeller + motor bell: thin disc, inertia about the spin axis J_p -->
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
      <turningDirection>cw</turningDirection>
      <motorConstant>1.2e-5</motorConstant>
      <momentConstant>0.016</momentConstant>
      <maxRotVelocity>800</maxRotVelocity>
      <motorNumber>5</motorNumber>
    </plugin>
  </gazebo>

  <!-- rotor 7: N (ccw), lower, arm angle 135 deg -->
  <joint name="rotor_7_joint" type="continuous">
    <origin xyz="-0.21213203435596423 0.21213203435596426 -0.05" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="base_link"/>
    <child link="rotor_7"/>
  </joint>
  <link name="rotor_7">
    <!-- propeller + motor bell: thin disc, inertia about the spin axis J_p -->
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
      <turningDirection>ccw</turningDirection>
      <motorConstant>1.2e-5</motorConstant>
      <momentConstant>0.016</momentConstant>
      <maxRotVelocity>800</maxRotVelocity>
      <motorNumber>6</motorNumber>
    </plugin>
  </gazebo>

  <!-- rotor 8: P (cw), lower, arm angle 45 deg -->
  <joint name="rotor_8_joint" type="continuous">
    <origin xyz="0.21213203435596426 0.21213203435596423 -0.05" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="base_link"/>
    <child link="rotor_8"/>
  </joint>
  <link name="rotor_8">
    <!-- propeller + motor bell: thin disc, inertia about the spin axis J_p -->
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
      <turningDirection>cw</turningDirection>
      <motorConstant>1.2e-5</motorConstant>
      <momentConstant>0.016</momentConstant>
      <maxRotVelocity>800</maxRotVelocity>
      <motorNumber>7</motorNumber>
    </plugin>
  </gazebo>
</robot>
