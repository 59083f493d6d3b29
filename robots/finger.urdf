<?xml version="1.0"?>
<!-- P2 finger of shared/benchmarks/PROBLEMS.md (seed section 4.1): a fully actuated two-link
     planar finger above a free ellipse on a pin joint. Sizes follow the spirit of Tassa & Todorov
     (RSS 2010), scaled to a 12 cm + 10 cm finger; links are uniform rods (Iyy = m L^2 / 12 about
     the CoM) and the ellipse a uniform elliptic disk, semi-axes 0.10 m x 0.06 m
     (Iyy = m (a^2 + b^2) / 4 = 6.8e-4 kg m^2 for 0.2 kg). Zero angles: finger hanging straight
     down from its base at z = 0.24 m (the tip would be inside the ellipse there). The ellipse's shape is a
     surface of the problem file (kind: ellipse, link: ellipse). -->
<robot name="finger">
  <link name="world"/>
  <link name="palm"/>
  <link name="proximal">
    <inertial>
      <origin xyz="0 0 -0.06"/>
      <mass value="0.10"/>
      <inertia ixx="1.2e-4" ixy="0" ixz="0" iyy="1.2e-4" iyz="0" izz="1e-6"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.06"/>
      <geometry><cylinder radius="0.008" length="0.12"/></geometry>
      <material name="finger_grey"><color rgba="0.6 0.6 0.65 1"/></material>
    </visual>
  </link>
  <link name="distal">
    <inertial>
      <origin xyz="0 0 -0.05"/>
      <mass value="0.05"/>
      <inertia ixx="4.1667e-5" ixy="0" ixz="0" iyy="4.1667e-5" iyz="0" izz="5e-7"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.05"/>
      <geometry><cylinder radius="0.007" length="0.10"/></geometry>
      <material name="finger_grey"><color rgba="0.6 0.6 0.65 1"/></material>
    </visual>
  </link>
  <link name="fingertip">
    <visual>
      <geometry><sphere radius="0.008"/></geometry>
      <material name="tip_orange"><color rgba="0.95 0.55 0.1 1"/></material>
    </visual>
  </link>
  <link name="ellipse">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.20"/>
      <inertia ixx="1.8e-4" ixy="0" ixz="0" iyy="6.8e-4" iyz="0" izz="5e-4"/>
    </inertial>
  </link>
  <joint name="mount" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="0 0 0.24"/>
  </joint>
  <joint name="proximal" type="revolute">
    <parent link="palm"/><child link="proximal"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.6" upper="1.6" effort="1.0" velocity="20"/>
  </joint>
  <joint name="distal" type="revolute">
    <parent link="proximal"/><child link="distal"/>
    <origin xyz="0 0 -0.12"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.2" upper="2.2" effort="1.0" velocity="20"/>
  </joint>
  <joint name="tip" type="fixed">
    <parent link="distal"/><child link="fingertip"/>
    <origin xyz="0 0 -0.10"/>
  </joint>
  <joint name="ellipse" type="continuous">
    <parent link="world"/><child link="ellipse"/>
    <axis xyz="0 1 0"/>
  </joint>
</robot>
