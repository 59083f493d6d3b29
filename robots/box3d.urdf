<?xml version="1.0"?>
<!-- A 2.0 kg box, 0.3 m (x) by 0.2 m (y) by 0.1 m (z), uniform density:
     Ixx = m (0.2^2 + 0.1^2) / 12 = 8.3333e-3, Iyy = m (0.3^2 + 0.1^2) / 12 = 1.66667e-2,
     Izz = m (0.3^2 + 0.2^2) / 12 = 2.16667e-2 kg m^2.
     A 3D floating base as the chain prismatic x, y, z, then yaw (z), pitch (y), roll (x)
     about the centre of mass, with massless dummy links (Z-Y-X Euler angles: singular only at
     pitch = ±90°, far from a box on the floor). -->
<robot name="box3d">
  <link name="world"/>
  <link name="base_x"/>
  <link name="base_y"/>
  <link name="base_z"/>
  <link name="base_yaw"/>
  <link name="base_pitch"/>
  <link name="box">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="8.33333333333e-3" ixy="0" ixz="0" iyy="1.66666666667e-2" iyz="0" izz="2.16666666667e-2"/>
    </inertial>
    <visual>
      <geometry><box size="0.3 0.2 0.1"/></geometry>
      <material name="box_blue"><color rgba="0.2 0.4 0.75 1"/></material>
    </visual>
  </link>
  <joint name="x" type="prismatic">
    <parent link="world"/><child link="base_x"/>
    <axis xyz="1 0 0"/>
    <limit lower="-10" upper="10" effort="40" velocity="100"/>
  </joint>
  <joint name="y" type="prismatic">
    <parent link="base_x"/><child link="base_y"/>
    <axis xyz="0 1 0"/>
    <limit lower="-10" upper="10" effort="40" velocity="100"/>
  </joint>
  <joint name="z" type="prismatic">
    <parent link="base_y"/><child link="base_z"/>
    <axis xyz="0 0 1"/>
    <limit lower="-10" upper="10" effort="0" velocity="100"/>
  </joint>
  <joint name="yaw" type="continuous">
    <parent link="base_z"/><child link="base_yaw"/>
    <axis xyz="0 0 1"/>
    <limit effort="10" velocity="100"/>
  </joint>
  <joint name="pitch" type="continuous">
    <parent link="base_yaw"/><child link="base_pitch"/>
    <axis xyz="0 1 0"/>
  </joint>
  <joint name="roll" type="continuous">
    <parent link="base_pitch"/><child link="box"/>
    <axis xyz="1 0 0"/>
  </joint>
</robot>
