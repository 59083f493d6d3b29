<?xml version="1.0"?>
<!-- joint 'finger_2' mimics 'finger_3', which is not a joint of the file -->
<robot name="gripper">
  <link name="palm"/>
  <link name="finger_1">
    <inertial><mass value="0.1"/><inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/></inertial>
  </link>
  <link name="finger_2">
    <inertial><mass value="0.1"/><inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/></inertial>
  </link>
  <joint name="finger_1" type="prismatic">
    <parent link="palm"/>
    <child link="finger_1"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.05" effort="10" velocity="1"/>
  </joint>
  <joint name="finger_2" type="prismatic">
    <parent link="palm"/>
    <child link="finger_2"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="0.05" effort="10" velocity="1"/>
    <mimic joint="finger_3" multiplier="1" offset="0"/>
  </joint>
</robot>
