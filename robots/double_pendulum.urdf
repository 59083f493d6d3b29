<?xml version="1.0"?>
<!-- A fully actuated planar double pendulum: the acrobot of Spong (IEEE Control Systems 1995) and
     Tedrake's Underactuated Robotics (ch. 3) with a motor at both joints. Numbers are ours, chosen
     round: two uniform rods, 0.5 m and 1.0 kg each, CoM at mid-length, Iyy = m L^2 / 12 =
     2.0833e-2 kg m^2 about the CoM. Both joints turn about +y; zero angles: hanging straight down
     from the pivot at z = 0, so q = (pi, 0) is upright. Velocity limits 20 rad/s and effort limits
     10 N m (about the 9.81 N m that holds the straight pendulum horizontal against gravity). -->
<robot name="double_pendulum">
  <link name="world"/>
  <link name="upper">
    <inertial>
      <origin xyz="0 0 -0.25"/>
      <mass value="1.0"/>
      <inertia ixx="2.0833e-2" ixy="0" ixz="0" iyy="2.0833e-2" iyz="0" izz="1e-4"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.25"/>
      <geometry><cylinder radius="0.02" length="0.5"/></geometry>
      <material name="upper_blue"><color rgba="0.2 0.4 0.8 1"/></material>
    </visual>
  </link>
  <link name="lower">
    <inertial>
      <origin xyz="0 0 -0.25"/>
      <mass value="1.0"/>
      <inertia ixx="2.0833e-2" ixy="0" ixz="0" iyy="2.0833e-2" iyz="0" izz="1e-4"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.25"/>
      <geometry><cylinder radius="0.02" length="0.5"/></geometry>
      <material name="lower_orange"><color rgba="0.95 0.55 0.1 1"/></material>
    </visual>
  </link>
  <link name="tip">
    <visual>
      <geometry><sphere radius="0.03"/></geometry>
      <material name="tip_grey"><color rgba="0.6 0.6 0.65 1"/></material>
    </visual>
  </link>
  <joint name="shoulder" type="revolute">
    <parent link="world"/><child link="upper"/>
    <axis xyz="0 1 0"/>
    <limit lower="-6.2832" upper="6.2832" effort="10" velocity="20"/>
  </joint>
  <joint name="elbow" type="revolute">
    <parent link="upper"/><child link="lower"/>
    <origin xyz="0 0 -0.5"/>
    <axis xyz="0 1 0"/>
    <limit lower="-6.2832" upper="6.2832" effort="10" velocity="20"/>
  </joint>
  <joint name="tip_mount" type="fixed">
    <parent link="lower"/><child link="tip"/>
    <origin xyz="0 0 -0.5"/>
  </joint>
</robot>
