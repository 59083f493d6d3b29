<?xml version="1.0"?>
<!-- Two vertical sliders side by side: follow_z (0.5 kg) mimics lead_z (1 kg), q_f = 2 q_l + 0.1 (tests/test_mimic.py) -->
<robot name="sliders">
  <link name="world"/>
  <link name="lead"><inertial><mass value="1.0"/><inertia ixx="1e-3" ixy="0" ixz="0" iyy="1e-3" iyz="0" izz="1e-3"/></inertial></link>
  <link name="follow"><inertial><mass value="0.5"/><inertia ixx="1e-3" ixy="0" ixz="0" iyy="1e-3" iyz="0" izz="1e-3"/></inertial></link>
  <joint name="lead_z" type="prismatic">
    <parent link="world"/><child link="lead"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="100" velocity="10"/>
  </joint>
  <joint name="follow_z" type="prismatic">
    <parent link="world"/><child link="follow"/><origin xyz="0.3 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="100" velocity="10"/>
    <mimic joint="lead_z" multiplier="2" offset="0.1"/>
  </joint>
</robot>
