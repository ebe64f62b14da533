<robot name="slider">
  <link name="base"/>
  <link name="carriage"/>
  <joint name="rail" type="prismatic">
    <parent link="base"/><child link="carriage"/><axis xyz="1 0 0"/>
    <limit lower="0" upper="1" effort="100" velocity="1"/>
  </joint>
</robot>
