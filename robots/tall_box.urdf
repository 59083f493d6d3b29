<?xml version="1.0"?>
<!-- A tall box for the passive tipping tests: 1.0 kg, 0.1 m (x) by 0.4 m (z), uniform
     density, Iyy = m (w^2 + h^2) / 12 = 1.41667e-2 kg m^2. Planar floating base as the chain
     prismatic x -> prismatic z -> revolute y (pitch) with massless dummy links. -->
<robot name="tall_box">
  <link name="world"/>
  <link name="base_x"/>
  <link name="base_z"/>
  <link name="box">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="8.3333e-4" ixy="0" ixz="0" iyy="1.41666666667e-2" iyz="0" izz="3.3333e-3"/>
    </inertial>
    <visual>
      <geometry><box size="0.1 0.1 0.4"/></geometry>
      <material name="box_blue"><color rgba="0.2 0.4 0.75 1"/></material>
    </visual>
  </link>
  <joint name="x" type="prismatic">
    <parent link="world"/><child link="base_x"/>
    <axis xyz="1 0 0"/>
    <limit lower="-10" upper="10" effort="20" velocity="100"/>
  </joint>
  <joint name="z" type="prismatic">
    <parent link="base_x"/><child link="base_z"/>
    <axis xyz="0 0 1"/>
    <limit lower="-10" upper="10" effort="0" velocity="100"/>
  </joint>
  <joint name="theta" type="continuous">
    <parent link="base_z"/><child link="box"/>
    <axis xyz="0 1 0"/>
  </joint>
</robot>
