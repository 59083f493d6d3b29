<?xml version="1.0"?>
<!-- robots/gripper.urdf (the seed's planar gripper, P4) with another ball (bench/suite): radius
     0.06 m instead of 0.05, 0.15 kg instead of 0.10, a solid sphere (I = 2/5 m r^2 = 2.16e-4 kg m^2).
     Everything else is robots/gripper.urdf's: see its comment for the gripper's numbers. -->
<robot name="gripper_ball6">
  <material name="palm_grey"><color rgba="0.55 0.57 0.60 1"/></material>
  <material name="finger_blue"><color rgba="0.20 0.40 0.80 1"/></material>
  <material name="tip_orange"><color rgba="0.95 0.55 0.10 1"/></material>
  <material name="ball_red"><color rgba="0.85 0.20 0.20 1"/></material>

  <link name="world"/>

  <!-- gripper: planar base carrying the palm -->
  <link name="gripper_slider_x"/>
  <link name="gripper_slider_z"/>
  <link name="palm">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.30"/>
      <inertia ixx="8.0e-5" ixy="0" ixz="0" iyy="6.8e-4" iyz="0" izz="6.8e-4"/>
    </inertial>
    <visual>
      <geometry><box size="0.16 0.04 0.04"/></geometry>
      <material name="palm_grey"/>
    </visual>
  </link>
  <joint name="gripper_x" type="prismatic">
    <parent link="world"/><child link="gripper_slider_x"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.0" upper="2.0" effort="20" velocity="10"/>
  </joint>
  <joint name="gripper_z" type="prismatic">
    <parent link="gripper_slider_x"/><child link="gripper_slider_z"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.0" upper="1.0" effort="20" velocity="10"/>
  </joint>
  <joint name="gripper_pitch" type="revolute">
    <parent link="gripper_slider_z"/><child link="palm"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.57" upper="1.57" effort="2" velocity="20"/>
  </joint>

  <!-- fingers -->
  <link name="finger_left">
    <inertial>
      <origin xyz="0 0 -0.04"/>
      <mass value="0.05"/>
      <inertia ixx="2.67e-5" ixy="0" ixz="0" iyy="2.67e-5" iyz="0" izz="1.0e-7"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.04"/>
      <geometry><cylinder radius="0.006" length="0.08"/></geometry>
      <material name="finger_blue"/>
    </visual>
  </link>
  <link name="finger_right">
    <inertial>
      <origin xyz="0 0 -0.04"/>
      <mass value="0.05"/>
      <inertia ixx="2.67e-5" ixy="0" ixz="0" iyy="2.67e-5" iyz="0" izz="1.0e-7"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.04"/>
      <geometry><cylinder radius="0.006" length="0.08"/></geometry>
      <material name="finger_blue"/>
    </visual>
  </link>
  <link name="left_tip">
    <visual>
      <geometry><sphere radius="0.006"/></geometry>
      <material name="tip_orange"/>
    </visual>
  </link>
  <link name="right_tip">
    <visual>
      <geometry><sphere radius="0.006"/></geometry>
      <material name="tip_orange"/>
    </visual>
  </link>
  <joint name="finger_left" type="revolute">
    <parent link="palm"/><child link="finger_left"/>
    <origin xyz="-0.07 0 -0.02"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.6" upper="1.2" effort="1" velocity="20"/>
  </joint>
  <joint name="finger_right" type="revolute">
    <parent link="palm"/><child link="finger_right"/>
    <origin xyz="0.07 0 -0.02"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.6" upper="1.2" effort="1" velocity="20"/>
  </joint>
  <joint name="left_tip" type="fixed">
    <parent link="finger_left"/><child link="left_tip"/>
    <origin xyz="0 0 -0.08"/>
  </joint>
  <joint name="right_tip" type="fixed">
    <parent link="finger_right"/><child link="right_tip"/>
    <origin xyz="0 0 -0.08"/>
  </joint>

  <!-- ball: a free planar body -->
  <link name="ball_slider_x"/>
  <link name="ball_slider_z"/>
  <link name="ball">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.15"/>
      <inertia ixx="2.16e-4" ixy="0" ixz="0" iyy="2.16e-4" iyz="0" izz="2.16e-4"/>
    </inertial>
    <visual>
      <geometry><sphere radius="0.06"/></geometry>
      <material name="ball_red"/>
    </visual>
  </link>
  <joint name="ball_x" type="prismatic">
    <parent link="world"/><child link="ball_slider_x"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.0" upper="2.0" effort="0" velocity="10"/>
  </joint>
  <joint name="ball_z" type="prismatic">
    <parent link="ball_slider_x"/><child link="ball_slider_z"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.0" upper="2.0" effort="0" velocity="10"/>
  </joint>
  <joint name="ball_pitch" type="continuous">
    <parent link="ball_slider_z"/><child link="ball"/>
    <axis xyz="0 1 0"/>
    <limit effort="0" velocity="100"/>
  </joint>
</robot>
