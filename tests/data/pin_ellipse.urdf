<?xml version="1.0"?>
<!-- Test robot for tests/test_geometry.py, not a physical system. `disk` turns on the revolute
     joint `pin` and carries the surface under test (an ellipse in its x-z plane, or a plane);
     the two-link arm `shoulder` -> `elbow` is separate, and the tip of `forearm` is the contact
     point. The arm's base is 0.5 m from the pin and the arm reaches 0.27 m, so the tip always
     stays well outside an ellipse of semi-axes up to 0.12 m centred near the pin. Joint origins
     are rotated so that no surface or arm frame stays aligned with the world. -->
<robot name="pin_ellipse">
  <link name="world"/>
  <link name="disk">
    <inertial>
      <origin xyz="0.01 0 -0.02"/>
      <mass value="0.5"/>
      <inertia ixx="0.002" ixy="0" ixz="0.0001" iyy="0.003" iyz="0" izz="0.0015"/>
    </inertial>
  </link>
  <link name="upper">
    <inertial>
      <origin xyz="0.075 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0006" iyz="0" izz="0.0006"/>
    </inertial>
  </link>
  <link name="forearm">
    <inertial>
      <origin xyz="0.06 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0003" iyz="0" izz="0.0003"/>
    </inertial>
  </link>
  <joint name="pin" type="revolute">
    <parent link="world"/><child link="disk"/>
    <origin xyz="0.02 -0.01 0.03" rpy="0.3 -0.2 0.5"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.2" upper="3.2" effort="10" velocity="10"/>
  </joint>
  <joint name="shoulder" type="revolute">
    <parent link="world"/><child link="upper"/>
    <origin xyz="0.5 0.05 0.1" rpy="0.2 0.1 -0.4"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.2" upper="3.2" effort="10" velocity="10"/>
  </joint>
  <joint name="elbow" type="revolute">
    <parent link="upper"/><child link="forearm"/>
    <origin xyz="0.15 0 0" rpy="-0.3 0 0.2"/>
    <axis xyz="0.2 1 0.1"/>
    <limit lower="-3.2" upper="3.2" effort="10" velocity="10"/>
  </joint>
</robot>
