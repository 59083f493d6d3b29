<?xml version="1.0"?>
<!-- Two carts on parallel horizontal rails (prismatic x each, the second rail 0.5 m further in x
     and 0.1 m higher): 1.0 kg and 3.0 kg, 0.1 m cubes of uniform density (I = m a^2 / 6). The
     test robot of a linear spring between two moving bodies (tests/test_springs.py): the
     reduced mass is m1 m2 / (m1 + m2) = 0.75 kg. Numbers are ours, round. -->
<robot name="two_carts">
  <link name="world"/>
  <link name="cart_a">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="1.6667e-3" ixy="0" ixz="0" iyy="1.6667e-3" iyz="0" izz="1.6667e-3"/>
    </inertial>
    <visual>
      <geometry><box size="0.1 0.1 0.1"/></geometry>
      <material name="cart_a_blue"><color rgba="0.2 0.4 0.8 1"/></material>
    </visual>
  </link>
  <link name="cart_b">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="3.0"/>
      <inertia ixx="5.0e-3" ixy="0" ixz="0" iyy="5.0e-3" iyz="0" izz="5.0e-3"/>
    </inertial>
    <visual>
      <geometry><box size="0.1 0.1 0.1"/></geometry>
      <material name="cart_b_orange"><color rgba="0.95 0.55 0.1 1"/></material>
    </visual>
  </link>
  <joint name="xa" type="prismatic">
    <parent link="world"/><child link="cart_a"/>
    <axis xyz="1 0 0"/>
    <limit lower="-10" upper="10" effort="10" velocity="100"/>
  </joint>
  <joint name="xb" type="prismatic">
    <parent link="world"/><child link="cart_b"/>
    <origin xyz="0.5 0 0.1"/>
    <axis xyz="1 0 0"/>
    <limit lower="-10" upper="10" effort="10" velocity="100"/>
  </joint>
</robot>
