<?xml version="1.0"?>
<!-- A 1 kg point mass moving in x, y and z (three prismatic joints), for friction-cone tests:
     M = I, and one contact point at its centre feels the floor's friction without any moment. -->
<robot name="puck3d">
  <link name="world"/>
  <link name="base_x"/>
  <link name="base_y"/>
  <link name="puck">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="1e-3" ixy="0" ixz="0" iyy="1e-3" iyz="0" izz="1e-3"/>
    </inertial>
    <visual><geometry><sphere radius="0.05"/></geometry></visual>
  </link>
  <joint name="x" type="prismatic">
    <parent link="world"/><child link="base_x"/>
    <axis xyz="1 0 0"/>
    <limit lower="-10" upper="10" effort="10" velocity="100"/>
  </joint>
  <joint name="y" type="prismatic">
    <parent link="base_x"/><child link="base_y"/>
    <axis xyz="0 1 0"/>
    <limit lower="-10" upper="10" effort="10" velocity="100"/>
  </joint>
  <joint name="z" type="prismatic">
    <parent link="base_y"/><child link="puck"/>
    <axis xyz="0 0 1"/>
    <limit lower="-10" upper="10" effort="0" velocity="100"/>
  </joint>
</robot>
