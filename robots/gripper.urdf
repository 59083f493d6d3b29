<?xml version="1.0"?>
<!-- P4 gripper (Posa, Cantu & Tedrake 2014, section 4.2, Fig. 4): a planar gripper with five
     actuated joints and three contact points (two fingertips and the palm), and a free ball
     resting on the ground. The seed gives no numbers; these are the project's, chosen so that
     a ball of 10 cm diameter can be cupped by the fingertips below its equator:
       ball: radius r = 0.05 m, 0.10 kg, a solid sphere (I = 2/5 m r^2 = 1.0e-4 kg m^2);
       palm: a 0.16 x 0.04 x 0.04 m box of 0.30 kg (Iyy = m (0.16^2 + 0.04^2) / 12 = 6.8e-4 kg m^2),
             its frame at the box centre, the palm contact point 0.02 m below it (underside centre);
       fingers: uniform rods of 0.08 m and 0.05 kg (Iyy = m L^2 / 12 = 2.67e-5 kg m^2), hinged on
             the palm's underside at x = -0.07 m (left) and +0.07 m (right), hanging straight down at
             zero angle; a positive angle closes either finger (the left axis is -y, the right +y);
       fingertips: massless links on fixed joints at the rods' ends, so contacts can name them.
     With the ball on the ground (centre z = r) and the palm's underside on its top (palm centre
     z = 0.12 m), both fingertips touch the ball 30 degrees below its equator at a finger angle of
     about 0.345 rad. Total mass 0.30 + 2 x 0.05 + 0.10 = 0.50 kg.
     The gripper rides on a planar base: world -> prismatic x -> prismatic z -> revolute pitch of
     the palm (3 actuated) + two finger joints (2 actuated) = 5 actuated joints. The ball is a
     separate chain world -> prismatic x -> prismatic z -> continuous pitch, unactuated (effort 0).
     Slider links are massless; every joint axis is +/- y or x/z. The ball's round shape is an
     ellipse surface with equal semi-axes carried by the ball link in the problem file (gripper
     points vs ball), and a sphere contact of radius r at its centre against the ground plane.
     Visuals are simple boxes, cylinders and spheres for the 3D scene; they play no part in the
     dynamics. -->
<robot name="gripper">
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
      <mass value="0.10"/>
      <inertia ixx="1.0e-4" ixy="0" ixz="0" iyy="1.0e-4" iyz="0" izz="1.0e-4"/>
    </inertial>
    <visual>
      <geometry><sphere radius="0.05"/></geometry>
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
