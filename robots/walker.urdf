<?xml version="1.0"?>
<!-- P3 walker of shared/benchmarks/PROBLEMS.md: a planar biped in the spirit of Spring Flamingo
     (Posa, Cantu & Tedrake 2014, section 4.3). Every number below is P3's:
       torso 12.0 kg, Iyy 0.10 kg m^2, CoM 0.10 m above the hip joint (torso frame = hip joint);
       thigh and shank 0.42 m, 0.50 kg, CoM at mid-length, Iyy 0.0075 kg m^2;
       foot 0.20 kg, Iyy 0.0005 kg m^2, CoM at the ankle joint, ankle 0.05 m above the sole;
       toe 0.10 m ahead of the ankle and heel 0.05 m behind it, both on the sole;
       joint limits hip [-1, 1], knee [-2, 0], ankle [-0.8, 0.8] rad, effort 50 N m.
     Total mass 12 + 2 (0.5 + 0.5 + 0.2) = 14.4 kg. Only Iyy acts in the x-z plane; Ixx and Izz
     are the project's plausible positive values (slender links: Ixx = Iyy, small Izz).
     Planar floating base as the chain prismatic x -> prismatic z -> revolute y (pitch) with
     massless dummy links; base joints have wide limits and effort 0 (unactuated).
     Every joint axis is +y: a negative knee angle swings the shank forward (+x). Zero angles are
     straight legs hanging vertically, feet flat; both legs hang from the same hip point.
     toe_* and heel_* are massless links on fixed joints, so contacts can name them. Visuals are
     simple boxes and cylinders for a 3D scene; they play no part in the dynamics. -->
<robot name="walker">
  <material name="torso_grey"><color rgba="0.55 0.57 0.60 1"/></material>
  <material name="left_blue"><color rgba="0.20 0.40 0.80 1"/></material>
  <material name="right_orange"><color rgba="0.90 0.50 0.15 1"/></material>

  <link name="world"/>
  <link name="slider_x"/>
  <link name="slider_z"/>
  <link name="torso">
    <inertial>
      <origin xyz="0 0 0.10"/>
      <mass value="12.0"/>
      <inertia ixx="0.10" ixy="0" ixz="0" iyy="0.10" iyz="0" izz="0.05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.10"/>
      <geometry><box size="0.12 0.20 0.24"/></geometry>
      <material name="torso_grey"/>
    </visual>
  </link>

  <joint name="base_x" type="prismatic">
    <parent link="world"/><child link="slider_x"/>
    <axis xyz="1 0 0"/>
    <limit lower="-100" upper="100" effort="0" velocity="100"/>
  </joint>
  <joint name="base_z" type="prismatic">
    <parent link="slider_x"/><child link="slider_z"/>
    <axis xyz="0 0 1"/>
    <limit lower="-100" upper="100" effort="0" velocity="100"/>
  </joint>
  <joint name="base_pitch" type="revolute">
    <parent link="slider_z"/><child link="torso"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.1416" upper="3.1416" effort="0" velocity="100"/>
  </joint>

  <!-- left leg -->
  <link name="thigh_left">
    <inertial>
      <origin xyz="0 0 -0.21"/>
      <mass value="0.50"/>
      <inertia ixx="0.0075" ixy="0" ixz="0" iyy="0.0075" iyz="0" izz="0.0001"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.21"/>
      <geometry><cylinder radius="0.02" length="0.42"/></geometry>
      <material name="left_blue"/>
    </visual>
  </link>
  <link name="shank_left">
    <inertial>
      <origin xyz="0 0 -0.21"/>
      <mass value="0.50"/>
      <inertia ixx="0.0075" ixy="0" ixz="0" iyy="0.0075" iyz="0" izz="0.0001"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.21"/>
      <geometry><cylinder radius="0.018" length="0.42"/></geometry>
      <material name="left_blue"/>
    </visual>
  </link>
  <link name="foot_left">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.20"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0005" iyz="0" izz="0.0005"/>
    </inertial>
    <visual>
      <origin xyz="0.025 0 -0.025"/>
      <geometry><box size="0.15 0.06 0.05"/></geometry>
      <material name="left_blue"/>
    </visual>
  </link>
  <link name="toe_left"/>
  <link name="heel_left"/>
  <joint name="hip_left" type="revolute">
    <parent link="torso"/><child link="thigh_left"/>
    <origin xyz="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.0" upper="1.0" effort="50" velocity="20"/>
  </joint>
  <joint name="knee_left" type="revolute">
    <parent link="thigh_left"/><child link="shank_left"/>
    <origin xyz="0 0 -0.42"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0" upper="0.0" effort="50" velocity="20"/>
  </joint>
  <joint name="ankle_left" type="revolute">
    <parent link="shank_left"/><child link="foot_left"/>
    <origin xyz="0 0 -0.42"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.8" upper="0.8" effort="50" velocity="20"/>
  </joint>
  <joint name="toe_left_fixed" type="fixed">
    <parent link="foot_left"/><child link="toe_left"/>
    <origin xyz="0.10 0 -0.05"/>
  </joint>
  <joint name="heel_left_fixed" type="fixed">
    <parent link="foot_left"/><child link="heel_left"/>
    <origin xyz="-0.05 0 -0.05"/>
  </joint>

  <!-- right leg: the same, from the same hip point -->
  <link name="thigh_right">
    <inertial>
      <origin xyz="0 0 -0.21"/>
      <mass value="0.50"/>
      <inertia ixx="0.0075" ixy="0" ixz="0" iyy="0.0075" iyz="0" izz="0.0001"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.21"/>
      <geometry><cylinder radius="0.02" length="0.42"/></geometry>
      <material name="right_orange"/>
    </visual>
  </link>
  <link name="shank_right">
    <inertial>
      <origin xyz="0 0 -0.21"/>
      <mass value="0.50"/>
      <inertia ixx="0.0075" ixy="0" ixz="0" iyy="0.0075" iyz="0" izz="0.0001"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.21"/>
      <geometry><cylinder radius="0.018" length="0.42"/></geometry>
      <material name="right_orange"/>
    </visual>
  </link>
  <link name="foot_right">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.20"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0005" iyz="0" izz="0.0005"/>
    </inertial>
    <visual>
      <origin xyz="0.025 0 -0.025"/>
      <geometry><box size="0.15 0.06 0.05"/></geometry>
      <material name="right_orange"/>
    </visual>
  </link>
  <link name="toe_right"/>
  <link name="heel_right"/>
  <joint name="hip_right" type="revolute">
    <parent link="torso"/><child link="thigh_right"/>
    <origin xyz="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.0" upper="1.0" effort="50" velocity="20"/>
  </joint>
  <joint name="knee_right" type="revolute">
    <parent link="thigh_right"/><child link="shank_right"/>
    <origin xyz="0 0 -0.42"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0" upper="0.0" effort="50" velocity="20"/>
  </joint>
  <joint name="ankle_right" type="revolute">
    <parent link="shank_right"/><child link="foot_right"/>
    <origin xyz="0 0 -0.42"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.8" upper="0.8" effort="50" velocity="20"/>
  </joint>
  <joint name="toe_right_fixed" type="fixed">
    <parent link="foot_right"/><child link="toe_right"/>
    <origin xyz="0.10 0 -0.05"/>
  </joint>
  <joint name="heel_right_fixed" type="fixed">
    <parent link="foot_right"/><child link="heel_right"/>
    <origin xyz="-0.05 0 -0.05"/>
  </joint>
</robot>
