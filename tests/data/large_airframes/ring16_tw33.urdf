<?xml version="1.0"?>
<!--
  ring16_tw33: 16-rotor ring, 0.9 m radius, thrust-to-weight 3.3.
  Written by tests/data/large_airframes/generate.py (issue 25's large airframes). 16 rotors,
  composite mass 16 kg, k_b = 1.6e-05 N s^2, momentConstant 0.016 m, maxRotVelocity 1422.4318964365218 rad/s
  (u_max = 32.373 N per rotor), J_p = 6e-05 kg m^2. Spins alternate cw/ccw around each ring.
-->
<robot name="ring16_tw33">
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="15.76"/>
      <inertia ixx="3.222320000000001" ixy="0" ixz="0" iyy="3.222320000000001" iyz="0" izz="6.364640000000002"/>
    </inertial>
  </link>

  <!-- rotor 1: P (cw) -->
  <joint name="rotor_1_joint" type="continuous">
    <origin xyz="0.9 0.0 0.0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="base_link"/>
    <child link="rotor_1"/>
  </joint>
  <link name="rotor_1">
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
      <motorConstant>1.6e-05</motorConstant>
      <momentConstant>0.016</momentConstant>
      <maxRotVelocity>1422.4318964365218</maxRotVelocity>
      <motorNumber>0</motorNumber>
    </plugin>
  </gazebo>

  <!-- rotor 2: N (ccw) -->
  <joint name="rotor_2_joint" type="continuous">
    <origin xyz="0.831491579260158 -0.3444150891285808 0.0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="base_link"/>
    <child link="rotor_2"/>
  </joint>
  <link name="rotor_2">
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
      <motorConstant>1.6e-05</motorConstant>
      <momentConstant>0.016</momentConstant>
      <maxRotVelocity>1422.4318964365218</maxRotVelocity>
      <motorNumber>1</motorNumber>
    </plugin>
  </gazebo>

  <!-- rotor 3: P (cw) -->
  <joint name="rotor_3_joint" type="continuous">
    <origin xyz="0.6363961030678928 -0.6363961030678927 0.0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="base_link"/>
    <child link="rotor_3"/>
  </joint>
  <link name="rotor_3">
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
      <motorConstant>1.6e-05</motorConstant>
      <momentConstant>0.016</momentConstant>
      <maxRotVelocity>1422.4318964365218</maxRotVelocity>
      <motorNumber>2</motorNumber>
    </plugin>
  </gazebo>

  <!-- rotor 4: N (ccw) -->
  <joint name="rotor_4_joint" type="continuous">
    <origin xyz="0.3444150891285809 -0.831491579260158 0.0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="base_link"/>
    <child link="rotor_4"/>
  </joint>
  <link name="rotor_4">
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
      <motorConstant>1.6e-05</motorConstant>
      <momentConstant>0.016</momentConstant>
      <maxRotVelocity>1422.4318964365218</maxRotVelocity>
      <motorNumber>3</motorNumber>
    </plugin>
  </gazebo>

  <!-- rotor 5: P (cw) -->
  <joint name="rotor_5_joint" type="continuous">
    <origin xyz="5.5109105961630896e-17 -0.9 0.0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="base_link"/>
    <child link="rotor_5"/>
  </joint>
  <link name="rotor_5">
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
      <motorConstant>1.6e-05</motorConstant>
      <momentConstant>0.016</momentConstant>
      <maxRotVelocity>1422.4318964365218</maxRotVelocity>
      <motorNumber>4</motorNumber>
    </plugin>
  </gazebo>

  <!-- rotor 6: N (ccw) -->
  <joint name="rotor_6_joint" type="continuous">
    <origin xyz="-0.34441508912858076 -0.831491579260158 0.0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="base_link"/>
    <child link="rotor_6"/>
  </joint>
  <link name="rotor_6">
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
      <motorConstant>1.6e-05</motorConstant>
      <momentConstant>0.016</momentConstant>
      <maxRotVelocity>1422.4318964365218</maxRotVelocity>
      <motorNumber>5</motorNumber>
    </plugin>
  </gazebo>

  <!-- rotor 7: P (cw) -->
  <joint name="rotor_7_joint" type="continuous">
    <origin xyz="-0.6363961030678927 -0.6363961030678928 0.0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="base_link"/>
    <child link="rotor_7"/>
  </joint>
  <link name="rotor_7">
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
      <turningDirection>cw</turningDirection>
      <motorConstant>1.6e-05</motorConstant>
      <momentConstant>0.016</momentConstant>
      <maxRotVelocity>1422.4318964365218</maxRotVelocity>
      <motorNumber>6</motorNumber>
    </plugin>
  </gazebo>

  <!-- rotor 8: N (ccw) -->
  <joint name="rotor_8_joint" type="continuous">
    <origin xyz="-0.831491579260158 -0.34441508912858093 0.0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="base_link"/>
    <child link="rotor_8"/>
  </joint>
  <link name="rotor_8">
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
      <turningDirection>ccw</turningDirection>
      <motorConstant>1.6e-05</motorConstant>
      <momentConstant>0.016</momentConstant>
      <maxRotVelocity>1422.4318964365218</maxRotVelocity>
      <motorNumber>7</motorNumber>
    </plugin>
  </gazebo>

  <!-- rotor 9: P (cw) -->
  <joint name="rotor_9_joint" type="continuous">
    <origin xyz="-0.9 -1.1021821192326179e-16 0.0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="base_link"/>
    <child link="rotor_9"/>
  </joint>
  <link name="rotor_9">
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
      <turningDirection>cw</turningDirection>
      <motorConstant>1.6e-05</motorConstant>
      <momentConstant>0.016</momentConstant>
      <maxRotVelocity>1422.4318964365218</maxRotVelocity>
      <motorNumber>8</motorNumber>
    </plugin>
  </gazebo>

  <!-- rotor 10: N (ccw) -->
  <joint name="rotor_10_joint" type="continuous">
    <origin xyz="-0.8314915792601582 0.3444150891285807 0.0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="base_link"/>
    <child link="rotor_10"/>
  </joint>
  <link name="rotor_10">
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
      <turningDirection>ccw</turningDirection>
      <motorConstant>1.6e-05</motorConstant>
      <momentConstant>0.016</momentConstant>
      <maxRotVelocity>1422.4318964365218</maxRotVelocity>
      <motorNumber>9</motorNumber>
    </plugin>
  </gazebo>

  <!-- rotor 11: P (cw) -->
  <joint name="rotor_11_joint" type="continuous">
    <origin xyz="-0.636396103067893 0.6363961030678927 0.0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="base_link"/>
    <child link="rotor_11"/>
  </joint>
  <link name="rotor_11">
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
      <turningDirection>cw</turningDirection>
      <motorConstant>1.6e-05</motorConstant>
      <momentConstant>0.016</momentConstant>
      <maxRotVelocity>1422.4318964365218</maxRotVelocity>
      <motorNumber>10</motorNumber>
    </plugin>
  </gazebo>

  <!-- rotor 12: N (ccw) -->
  <joint name="rotor_12_joint" type="continuous">
    <origin xyz="-0.34441508912858054 0.8314915792601582 0.0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="base_link"/>
    <child link="rotor_12"/>
  </joint>
  <link name="rotor_12">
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
      <turningDirection>ccw</turningDirection>
      <motorConstant>1.6e-05</motorConstant>
      <momentConstant>0.016</momentConstant>
      <maxRotVelocity>1422.4318964365218</maxRotVelocity>
      <motorNumber>11</motorNumber>
    </plugin>
  </gazebo>

  <!-- rotor 13: P (cw) -->
  <joint name="rotor_13_joint" type="continuous">
    <origin xyz="-1.6532731788489269e-16 0.9 0.0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="base_link"/>
    <child link="rotor_13"/>
  </joint>
  <link name="rotor_13">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.015"/>
      <inertia ixx="3e-05" ixy="0" ixz="0" iyy="3e-05" iyz="0" izz="6e-05"/>
    </inertial>
  </link>
  <gazebo>
    <plugin name="rotor_13_motor_model" filename="librotors_gazebo_motor_model.so">
      <jointName>rotor_13_joint</jointName>
      <linkName>rotor_13</linkName>
      <turningDirection>cw</turningDirection>
      <motorConstant>1.6e-05</motorConstant>
      <momentConstant>0.016</momentConstant>
      <maxRotVelocity>1422.4318964365218</maxRotVelocity>
      <motorNumber>12</motorNumber>
    </plugin>
  </gazebo>

  <!-- rotor 14: N (ccw) -->
  <joint name="rotor_14_joint" type="continuous">
    <origin xyz="0.344415089128581 0.8314915792601579 0.0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="base_link"/>
    <child link="rotor_14"/>
  </joint>
  <link name="rotor_14">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.015"/>
      <inertia ixx="3e-05" ixy="0" ixz="0" iyy="3e-05" iyz="0" izz="6e-05"/>
    </inertial>
  </link>
  <gazebo>
    <plugin name="rotor_14_motor_model" filename="librotors_gazebo_motor_model.so">
      <jointName>rotor_14_joint</jointName>
      <linkName>rotor_14</linkName>
      <turningDirection>ccw</turningDirection>
      <motorConstant>1.6e-05</motorConstant>
      <momentConstant>0.016</momentConstant>
      <maxRotVelocity>1422.4318964365218</maxRotVelocity>
      <motorNumber>13</motorNumber>
    </plugin>
  </gazebo>

  <!-- rotor 15: P (cw) -->
  <joint name="rotor_15_joint" type="continuous">
    <origin xyz="0.6363961030678926 0.636396103067893 0.0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="base_link"/>
    <child link="rotor_15"/>
  </joint>
  <link name="rotor_15">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.015"/>
      <inertia ixx="3e-05" ixy="0" ixz="0" iyy="3e-05" iyz="0" izz="6e-05"/>
    </inertial>
  </link>
  <gazebo>
    <plugin name="rotor_15_motor_model" filename="librotors_gazebo_motor_model.so">
      <jointName>rotor_15_joint</jointName>
      <linkName>rotor_15</linkName>
      <turningDirection>cw</turningDirection>
      <motorConstant>1.6e-05</motorConstant>
      <momentConstant>0.016</momentConstant>
      <maxRotVelocity>1422.4318964365218</maxRotVelocity>
      <motorNumber>14</motorNumber>
    </plugin>
  </gazebo>

  <!-- rotor 16: N (ccw) -->
  <joint name="rotor_16_joint" type="continuous">
    <origin xyz="0.8314915792601582 0.3444150891285806 0.0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <parent link="base_link"/>
    <child link="rotor_16"/>
  </joint>
  <link name="rotor_16">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.015"/>
      <inertia ixx="3e-05" ixy="0" ixz="0" iyy="3e-05" iyz="0" izz="6e-05"/>
    </inertial>
  </link>
  <gazebo>
    <plugin name="rotor_16_motor_model" filename="librotors_gazebo_motor_model.so">
      <jointName>rotor_16_joint</jointName>
      <linkName>rotor_16</linkName>
      <turningDirection>ccw</turningDirection>
      <motorConstant>1.6e-05</motorConstant>
      <momentConstant>0.016</momentConstant>
      <maxRotVelocity>1422.4318964365218</maxRotVelocity>
      <motorNumber>15</motorNumber>
    </plugin>
  </gazebo>
</robot>
