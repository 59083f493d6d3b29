<?xml version="1.0"?>
<!-- link 'arm' moves on joint 'hinge' and has no inertial -->
<robot name="arm">
  <link name="base"/>
  <link name="arm">
    <visual><geometry><box size="1 0.1 0.1"/></geometry></visual>
  </link>
  <joint name="hinge" type="revolute">
    <parent link="base"/>
    <child link="arm"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="10" velocity="1"/>
  </joint>
</robot>
