<?xml version="1.0"?>
<!-- Two bodies for 3D manipulation through contact. A pusher: a 0.2 kg ball of radius 0.02 m
     moved in x, y, z by three actuated prismatic joints (a Cartesian finger). A cube: 0.5 kg,
     0.1 m edge, uniform density (I = m a^2 / 6 = 8.3333e-4 kg m^2), free on a base chain x, y,
     z, yaw, pitch, roll about its centre (Z-Y-X Euler angles, singular only at pitch = ±90°).
     Both chains hang from the world. -->
<robot name="pusher_cube">
  <link name="world"/>
  <link name="pusher_x"/>
  <link name="pusher_y"/>
  <link name="pusher">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="3.2e-5" ixy="0" ixz="0" iyy="3.2e-5" iyz="0" izz="3.2e-5"/>
    </inertial>
    <visual>
      <geometry><sphere radius="0.02"/></geometry>
      <material name="pusher_grey"><color rgba="0.55 0.55 0.6 1"/></material>
    </visual>
  </link>
  <link name="cube_x"/>
  <link name="cube_y"/>
  <link name="cube_z"/>
  <link name="cube_yaw"/>
  <link name="cube_pitch"/>
  <link name="cube">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="8.33333333333e-4" ixy="0" ixz="0" iyy="8.33333333333e-4" iyz="0" izz="8.33333333333e-4"/>
    </inertial>
    <visual>
      <geometry><box size="0.1 0.1 0.1"/></geometry>
      <material name="cube_green"><color rgba="0.25 0.65 0.35 1"/></material>
    </visual>
  </link>
  <joint name="px" type="prismatic">
    <parent link="world"/><child link="pusher_x"/>
    <axis xyz="1 0 0"/>
    <limit lower="-10" upper="10" effort="10" velocity="100"/>
  </joint>
  <joint name="py" type="prismatic">
    <parent link="pusher_x"/><child link="pusher_y"/>
    <axis xyz="0 1 0"/>
    <limit lower="-10" upper="10" effort="10" velocity="100"/>
  </joint>
  <joint name="pz" type="prismatic">
    <parent link="pusher_y"/><child link="pusher"/>
    <axis xyz="0 0 1"/>
    <limit lower="-10" upper="10" effort="10" velocity="100"/>
  </joint>
  <joint name="cx" type="prismatic">
    <parent link="world"/><child link="cube_x"/>
    <axis xyz="1 0 0"/>
    <limit lower="-10" upper="10" effort="0" velocity="100"/>
  </joint>
  <joint name="cy" type="prismatic">
    <parent link="cube_x"/><child link="cube_y"/>
    <axis xyz="0 1 0"/>
    <limit lower="-10" upper="10" effort="0" velocity="100"/>
  </joint>
  <joint name="cz" type="prismatic">
    <parent link="cube_y"/><child link="cube_z"/>
    <axis xyz="0 0 1"/>
    <limit lower="-10" upper="10" effort="0" velocity="100"/>
  </joint>
  <joint name="cyaw" type="continuous">
    <parent link="cube_z"/><child link="cube_yaw"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="cpitch" type="continuous">
    <parent link="cube_yaw"/><child link="cube_pitch"/>
    <axis xyz="0 1 0"/>
  </joint>
  <joint name="croll" type="continuous">
    <parent link="cube_pitch"/><child link="cube"/>
    <axis xyz="1 0 0"/>
  </joint>
</robot>
