<?xml version="1.0"?>
<!-- robots/cart.urdf with <dynamics damping="0.5" friction="0.2"> on its rail: problems must say what to do with it -->
<robot name="cart">
  <link name="world"/>
  <link name="cart">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="3.3333e-3" ixy="0" ixz="0" iyy="3.3333e-3" iyz="0" izz="3.3333e-3"/>
    </inertial>
    <visual>
      <geometry><box size="0.1 0.1 0.1"/></geometry>
      <material name="cart_blue"><color rgba="0.2 0.4 0.8 1"/></material>
    </visual>
  </link>
  <joint name="x" type="prismatic">
    <parent link="world"/><child link="cart"/>
    <axis xyz="1 0 0"/>
    <dynamics damping="0.5" friction="0.2"/>
    <limit lower="-10" upper="10" effort="10" velocity="100"/>
  </joint>
</robot>
