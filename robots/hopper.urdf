<?xml version="1.0"?>
<!-- A planar one-legged hopper on a boom (problems/hopper.yaml puts a spring in its knee;
     bench/suite/hopper_hop.yaml drives it without one): the body slides in x and z without
     turning (as Raibert's planar hopper on its boom, pitch held), a hip and a knee turn about +y;
     zero angles hang the leg straight down, a positive angle swings a link towards -x. Numbers
     are ours, round: body 3 kg; thigh and shank uniform rods of 0.3 m, 0.3 kg and 0.2 kg,
     I = m L^2 / 12; a point foot at the shank's end. -->
<robot name="hopper">
  <material name="body_grey"><color rgba="0.55 0.57 0.60 1"/></material>
  <material name="leg_blue"><color rgba="0.2 0.4 0.8 1"/></material>
  <link name="world"/>
  <link name="slider_x"/>
  <link name="body">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="3.0"/>
      <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.02"/>
    </inertial>
    <visual><geometry><box size="0.2 0.1 0.1"/></geometry><material name="body_grey"/></visual>
  </link>
  <link name="thigh">
    <inertial>
      <origin xyz="0 0 -0.15"/>
      <mass value="0.3"/>
      <inertia ixx="2.25e-3" ixy="0" ixz="0" iyy="2.25e-3" iyz="0" izz="1e-5"/>
    </inertial>
    <visual><origin xyz="0 0 -0.15"/><geometry><cylinder radius="0.015" length="0.3"/></geometry><material name="leg_blue"/></visual>
  </link>
  <link name="shank">
    <inertial>
      <origin xyz="0 0 -0.15"/>
      <mass value="0.2"/>
      <inertia ixx="1.5e-3" ixy="0" ixz="0" iyy="1.5e-3" iyz="0" izz="1e-5"/>
    </inertial>
    <visual><origin xyz="0 0 -0.15"/><geometry><cylinder radius="0.012" length="0.3"/></geometry><material name="leg_blue"/></visual>
  </link>
  <link name="foot">
    <visual><geometry><sphere radius="0.015"/></geometry><material name="leg_blue"/></visual>
  </link>
  <joint name="base_x" type="prismatic">
    <parent link="world"/><child link="slider_x"/>
    <axis xyz="1 0 0"/>
    <limit lower="-10" upper="10" effort="0" velocity="100"/>
  </joint>
  <joint name="base_z" type="prismatic">
    <parent link="slider_x"/><child link="body"/>
    <axis xyz="0 0 1"/>
    <limit lower="-10" upper="10" effort="0" velocity="100"/>
  </joint>
  <joint name="hip" type="revolute">
    <parent link="body"/><child link="thigh"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="40" velocity="30"/>
  </joint>
  <joint name="knee" type="revolute">
    <parent link="thigh"/><child link="shank"/>
    <origin xyz="0 0 -0.3"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="-0.1" effort="40" velocity="30"/>
  </joint>
  <joint name="foot_mount" type="fixed">
    <parent link="shank"/><child link="foot"/>
    <origin xyz="0 0 -0.3"/>
  </joint>
</robot>
