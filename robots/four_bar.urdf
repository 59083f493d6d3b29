<?xml version="1.0"?>
<!-- A planar four-bar linkage in the x-z plane, all pins about +y: ground pivots O2 = (0, 0, 0) and
     O4 = (0.4, 0, 0) (ground link d = 0.4 m), crank a = 0.1 m from O2, coupler b = 0.35 m from the
     crank's tip, rocker c = 0.3 m from O4; Grashof (s + l = 0.5 <= p + q = 0.65), a crank-rocker.
     URDF is a tree, so the loop is open here: the coupler's far end and the rocker's far end are held
     together by the problem file's loop_closure (tests/test_springs.py). Each link extends along its
     own +x; uniform rods of 0.2, 0.5 and 0.4 kg, I = m L^2 / 12 about the centre. Numbers are ours,
     round. -->
<robot name="four_bar">
  <link name="world"/>
  <link name="crank">
    <inertial>
      <origin xyz="0.05 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="1e-5" ixy="0" ixz="0" iyy="1.66667e-4" iyz="0" izz="1.66667e-4"/>
    </inertial>
    <visual>
      <origin xyz="0.05 0 0" rpy="0 1.5707963 0"/>
      <geometry><cylinder radius="0.008" length="0.1"/></geometry>
      <material name="crank_blue"><color rgba="0.2 0.4 0.8 1"/></material>
    </visual>
  </link>
  <link name="coupler">
    <inertial>
      <origin xyz="0.175 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="1e-5" ixy="0" ixz="0" iyy="5.10417e-3" iyz="0" izz="5.10417e-3"/>
    </inertial>
    <visual>
      <origin xyz="0.175 0 0" rpy="0 1.5707963 0"/>
      <geometry><cylinder radius="0.008" length="0.35"/></geometry>
      <material name="coupler_orange"><color rgba="0.95 0.55 0.1 1"/></material>
    </visual>
  </link>
  <link name="rocker">
    <inertial>
      <origin xyz="0.15 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="1e-5" ixy="0" ixz="0" iyy="3.0e-3" iyz="0" izz="3.0e-3"/>
    </inertial>
    <visual>
      <origin xyz="0.15 0 0" rpy="0 1.5707963 0"/>
      <geometry><cylinder radius="0.008" length="0.3"/></geometry>
      <material name="rocker_green"><color rgba="0.2 0.7 0.4 1"/></material>
    </visual>
  </link>
  <joint name="crank_joint" type="continuous">
    <parent link="world"/><child link="crank"/>
    <axis xyz="0 1 0"/>
  </joint>
  <joint name="coupler_joint" type="continuous">
    <parent link="crank"/><child link="coupler"/>
    <origin xyz="0.1 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>
  <joint name="rocker_joint" type="continuous">
    <parent link="world"/><child link="rocker"/>
    <origin xyz="0.4 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>
</robot>
