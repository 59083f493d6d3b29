<?xml version="1.0"?>
<!-- A planar two-link arm beside a box it can push (bench/suite). Numbers are ours, round:
     shoulder fixed at (x, z) = (-0.5, 0.3) m; two uniform links of 0.35 m and 0.5 kg along +x at
     zero angles, turning about +y (a positive angle points the link down), I = m L^2 / 12; the
     box 0.1 m x 0.1 m x 0.1 m, 0.5 kg, on a planar base (prismatic x -> prismatic z -> pitch). -->
<robot name="arm2_box">
  <material name="arm_blue"><color rgba="0.2 0.4 0.8 1"/></material>
  <material name="box_orange"><color rgba="0.95 0.55 0.1 1"/></material>
  <link name="world"/>
  <link name="shoulder_mount"/>
  <link name="upper">
    <inertial>
      <origin xyz="0.175 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="1e-4" ixy="0" ixz="0" iyy="5.104e-3" iyz="0" izz="5.104e-3"/>
    </inertial>
    <visual><origin xyz="0.175 0 0" rpy="0 1.5708 0"/><geometry><cylinder radius="0.015" length="0.35"/></geometry><material name="arm_blue"/></visual>
  </link>
  <link name="lower">
    <inertial>
      <origin xyz="0.175 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="1e-4" ixy="0" ixz="0" iyy="5.104e-3" iyz="0" izz="5.104e-3"/>
    </inertial>
    <visual><origin xyz="0.175 0 0" rpy="0 1.5708 0"/><geometry><cylinder radius="0.015" length="0.35"/></geometry><material name="arm_blue"/></visual>
  </link>
  <link name="tip">
    <visual><geometry><sphere radius="0.01"/></geometry><material name="arm_blue"/></visual>
  </link>
  <joint name="mount" type="fixed">
    <parent link="world"/><child link="shoulder_mount"/>
    <origin xyz="-0.5 0 0.3"/>
  </joint>
  <joint name="shoulder" type="revolute">
    <parent link="shoulder_mount"/><child link="upper"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.1416" upper="3.1416" effort="10" velocity="20"/>
  </joint>
  <joint name="elbow" type="revolute">
    <parent link="upper"/><child link="lower"/>
    <origin xyz="0.35 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.1416" upper="3.1416" effort="5" velocity="20"/>
  </joint>
  <joint name="tip_mount" type="fixed">
    <parent link="lower"/><child link="tip"/>
    <origin xyz="0.35 0 0"/>
  </joint>
  <link name="box_slider_x"/>
  <link name="box_slider_z"/>
  <link name="box">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="8.333e-4" ixy="0" ixz="0" iyy="8.333e-4" iyz="0" izz="8.333e-4"/>
    </inertial>
    <visual><geometry><box size="0.1 0.1 0.1"/></geometry><material name="box_orange"/></visual>
  </link>
  <joint name="box_x" type="prismatic">
    <parent link="world"/><child link="box_slider_x"/>
    <axis xyz="1 0 0"/>
    <limit lower="-10" upper="10" effort="0" velocity="100"/>
  </joint>
  <joint name="box_z" type="prismatic">
    <parent link="box_slider_x"/><child link="box_slider_z"/>
    <axis xyz="0 0 1"/>
    <limit lower="-10" upper="10" effort="0" velocity="100"/>
  </joint>
  <joint name="box_pitch" type="continuous">
    <parent link="box_slider_z"/><child link="box"/>
    <axis xyz="0 1 0"/>
  </joint>
</robot>
