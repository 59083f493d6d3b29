<?xml version="1.0"?>
<!-- A 2.0 kg cart on a horizontal rail (prismatic x): the one-degree-of-freedom test robot of the
     passive elements (tests/test_springs.py: a spring-mass oscillator, a damped one, a tendon).
     Numbers are ours, round: a 0.1 m cube of uniform density, I = m a^2 / 6 = 3.3333e-3 kg m^2
     about each axis (they play no part: the cart does not turn). The rail is horizontal, so
     gravity does no work on it. No contacts, no actuator needed. -->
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
    <limit lower="-10" upper="10" effort="10" velocity="100"/>
  </joint>
</robot>
