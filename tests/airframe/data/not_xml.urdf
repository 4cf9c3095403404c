<?xml version="1.0"?>
<!-- Bad input: not well-formed XML (the <link> is closed by </joint>). -->
<robot name="broken">
  <link name="base_link">
    <inertial>
      <mass value="1"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.02"/>
    </inertial>
  </joint>
</robot>
