<?xml version="1.0"?>
<robot name="broken">
  <link name="base"/>
  <joint name="hinge" type="revolute">
    <parent link="base"/>
    <child link="arm"/>
    <limit lower="-1" upper="1" effort="10" velocity="1"/>
  </joint>
</robot>
