<?xml version="1.0"?>
<!-- Two links whose joints make each the other's parent, apart from the base: the chain up from the
     tip never reaches the base. Loading must refuse it, not walk for ever (issue 22). -->
<robot name="cyclic">
  <link name="base_link"/>
  <link name="a"/>
  <link name="b"/>
  <joint name="a_to_b" type="revolute">
    <parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <joint name="b_to_a" type="revolute">
    <parent link="b"/><child link="a"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>
