<?xml version="1.0"?>
<!-- A free 2.0 kg box, 0.3 m (x) by 0.2 m (y) by 0.1 m (z), uniform density, its frame at the
     centre of mass: Ixx = m (0.2^2 + 0.1^2) / 12 = 8.3333e-3, Iyy = m (0.3^2 + 0.1^2) / 12 =
     1.66667e-2, Izz = m (0.3^2 + 0.2^2) / 12 = 2.16667e-2 kg m^2. One link and no joint: load it
     with `robot: {urdf: ..., floating_base: true}` and it moves on pinocchio's free flyer
     'root_joint' (position and unit quaternion of the box in the world). -->
<robot name="free_box">
  <link name="box">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="8.33333333333e-3" ixy="0" ixz="0" iyy="1.66666666667e-2" iyz="0" izz="2.16666666667e-2"/>
    </inertial>
    <visual>
      <geometry><box size="0.3 0.2 0.1"/></geometry>
      <material name="box_orange"><color rgba="0.9 0.55 0.2 1"/></material>
    </visual>
  </link>
</robot>
