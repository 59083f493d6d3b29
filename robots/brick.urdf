<?xml version="1.0"?>
<!-- P1 brick of shared/benchmarks/PROBLEMS.md: a 1.0 kg box, 0.2 m (x) by 0.1 m (z), uniform
     density, Iyy = m (w^2 + h^2) / 12 = 4.1667e-3 kg m^2. Planar floating base as the chain
     prismatic x -> prismatic z -> revolute y (pitch) with massless dummy links. -->
<robot name="brick">
  <link name="world"/>
  <link name="base_x"/>
  <link name="base_z"/>
  <link name="brick">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="8.3333e-4" ixy="0" ixz="0" iyy="4.16666666667e-3" iyz="0" izz="3.3333e-3"/>
    </inertial>
    <visual>
      <geometry><box size="0.2 0.1 0.1"/></geometry>
      <material name="brick_red"><color rgba="0.72 0.25 0.18 1"/></material>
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
    <parent link="base_z"/><child link="brick"/>
    <axis xyz="0 1 0"/>
  </joint>
</robot>
