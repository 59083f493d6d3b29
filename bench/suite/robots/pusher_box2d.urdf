<?xml version="1.0"?>
<!-- A point finger on two actuated sliders (x, z) beside a box it can pivot (bench/suite).
     Numbers are ours, round: finger 0.1 kg (a 1 cm sphere); box 0.1 m x 0.1 m x 0.1 m, 0.5 kg,
     I = m (a^2 + a^2) / 12 = 8.333e-4 kg m^2, on a planar base (prismatic x -> prismatic z ->
     pitch about +y: a positive pitch turns its top towards +x). -->
<robot name="pusher_box2d">
  <material name="finger_grey"><color rgba="0.5 0.5 0.55 1"/></material>
  <material name="box_orange"><color rgba="0.95 0.55 0.1 1"/></material>
  <link name="world"/>
  <link name="finger_slider_x"/>
  <link name="finger">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="4e-6" ixy="0" ixz="0" iyy="4e-6" iyz="0" izz="4e-6"/>
    </inertial>
    <visual><geometry><sphere radius="0.01"/></geometry><material name="finger_grey"/></visual>
  </link>
  <joint name="finger_x" type="prismatic">
    <parent link="world"/><child link="finger_slider_x"/>
    <axis xyz="1 0 0"/>
    <limit lower="-10" upper="10" effort="10" velocity="100"/>
  </joint>
  <joint name="finger_z" type="prismatic">
    <parent link="finger_slider_x"/><child link="finger"/>
    <axis xyz="0 0 1"/>
    <limit lower="-10" upper="10" effort="10" velocity="100"/>
  </joint>
  <link name="box_slider_x"/>
  <link name="box_slider_z"/>
  <link name="box">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="8.333e-4" ixy="0" ixz="0" iyy="8.333e-4" iyz="0" izz="8.333e-4"/>
    </inertial>
    <visual><geometry><box size="0.1 0.1 0.1"/></geometry><material name="box_orange"/></visual>
  </link>
  <joint name="box_x" type="prismatic">
    <parent link="world"/><child link="box_slider_x"/>
    <axis xyz="1 0 0"/>
    <limit lower="-10" upper="10" effort="0" velocity="100"/>
  </joint>
  <joint name="box_z" type="prismatic">
    <parent link="box_slider_x"/><child link="box_slider_z"/>
    <axis xyz="0 0 1"/>
    <limit lower="-10" upper="10" effort="0" velocity="100"/>
  </joint>
  <joint name="box_pitch" type="continuous">
    <parent link="box_slider_z"/><child link="box"/>
    <axis xyz="0 1 0"/>
  </joint>
</robot>
