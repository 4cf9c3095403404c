
<robot name="hn">
  <link name="base_link"> </link>aeb <joint name="i"type="continuous"> <parent link="base_link"/> <child link="base_link"/>
</joint>n
</robot>