<?xml version="1.0"?>
<!-- Test robot for tests/test_symbolic.py, not a physical system. It covers every joint type
     cto supports: revolute about x, y, z and an unaligned axis, continuous about y and z (the
     tests also load a copy with `j_cont_z` about an unaligned axis), prismatic along x and an
     unaligned axis, and fixed joints: `mount` hangs the tree off the world at an offset,
     `tool_mount` merges `tool` into `l6` and `l7` then hangs off the merged link. The tree
     branches at `l2` (children `l3` and `l5`). Joint origins are rotated and offset, every CoM
     is off the link origin and every inertia tensor is full (off-diagonal terms and a rotated
     inertial frame). -->
<robot name="mixed_joints">
  <link name="world"/>
  <link name="base">
    <inertial>
      <origin xyz="0.01 0.02 -0.03" rpy="0.1 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.03" ixy="0.001" ixz="0.002" iyy="0.04" iyz="-0.003" izz="0.05"/>
    </inertial>
  </link>
  <link name="l1">
    <inertial>
      <origin xyz="0.03 -0.02 0.08" rpy="0.2 -0.1 0.3"/>
      <mass value="1.3"/>
      <inertia ixx="0.021" ixy="0.002" ixz="-0.003" iyy="0.032" iyz="0.001" izz="0.026"/>
    </inertial>
  </link>
  <link name="l2">
    <inertial>
      <origin xyz="-0.04 0.05 0.12" rpy="-0.3 0.2 0.1"/>
      <mass value="0.9"/>
      <inertia ixx="0.012" ixy="-0.0015" ixz="0.001" iyy="0.018" iyz="0.002" izz="0.015"/>
    </inertial>
  </link>
  <link name="l3">
    <inertial>
      <origin xyz="0.06 0.01 -0.02" rpy="0 0.4 -0.2"/>
      <mass value="0.7"/>
      <inertia ixx="0.008" ixy="0.0007" ixz="0.0009" iyy="0.011" iyz="-0.0012" izz="0.009"/>
    </inertial>
  </link>
  <link name="l4">
    <inertial>
      <origin xyz="0.02 -0.07 0.05" rpy="0.5 0 0.2"/>
      <mass value="0.5"/>
      <inertia ixx="0.005" ixy="-0.0004" ixz="0.0006" iyy="0.004" iyz="0.0005" izz="0.006"/>
    </inertial>
  </link>
  <link name="l8">
    <inertial>
      <origin xyz="-0.03 0.02 0.04" rpy="0.1 0.1 0.1"/>
      <mass value="0.4"/>
      <inertia ixx="0.003" ixy="0.0002" ixz="-0.0003" iyy="0.0035" iyz="0.0004" izz="0.0028"/>
    </inertial>
  </link>
  <link name="l5">
    <inertial>
      <origin xyz="0.1 0.03 -0.01" rpy="-0.2 0.3 0"/>
      <mass value="1.1"/>
      <inertia ixx="0.014" ixy="0.0011" ixz="0.0013" iyy="0.02" iyz="-0.0009" izz="0.017"/>
    </inertial>
  </link>
  <link name="l6">
    <inertial>
      <origin xyz="0.08 -0.01 0.02" rpy="0 0 0.4"/>
      <mass value="0.8"/>
      <inertia ixx="0.009" ixy="-0.0008" ixz="0.0005" iyy="0.012" iyz="0.0007" izz="0.01"/>
    </inertial>
  </link>
  <link name="tool">
    <inertial>
      <origin xyz="0.02 0.04 -0.05" rpy="0.3 -0.2 0.1"/>
      <mass value="0.3"/>
      <inertia ixx="0.002" ixy="0.0003" ixz="-0.0002" iyy="0.0025" iyz="0.0001" izz="0.0018"/>
    </inertial>
  </link>
  <link name="l7">
    <inertial>
      <origin xyz="0.05 0.02 0.03" rpy="-0.1 0.2 -0.3"/>
      <mass value="0.35"/>
      <inertia ixx="0.0024" ixy="-0.0002" ixz="0.0003" iyy="0.002" iyz="-0.0004" izz="0.0027"/>
    </inertial>
  </link>

  <joint name="mount" type="fixed">
    <parent link="world"/><child link="base"/>
    <origin xyz="0.1 -0.05 0.2" rpy="0.1 -0.2 0.3"/>
  </joint>
  <joint name="j_rx" type="revolute">
    <parent link="base"/><child link="l1"/>
    <origin xyz="0.05 0.02 0.1" rpy="0.3 0 -0.1"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="50" velocity="10"/>
  </joint>
  <joint name="j_unaligned" type="revolute">
    <parent link="l1"/><child link="l2"/>
    <origin xyz="0 0.1 0.25" rpy="-0.2 0.4 0.1"/>
    <axis xyz="0.3 0.8 -0.5"/>
    <limit lower="-3" upper="3" effort="40" velocity="10"/>
  </joint>
  <joint name="j_prism" type="prismatic">
    <parent link="l2"/><child link="l3"/>
    <origin xyz="0.15 0 0.05" rpy="0 0.5 0"/>
    <axis xyz="0.6 -0.2 0.77"/>
    <limit lower="-0.5" upper="0.5" effort="30" velocity="2"/>
  </joint>
  <joint name="j_cont" type="continuous">
    <parent link="l3"/><child link="l4"/>
    <origin xyz="0 0.05 0.2" rpy="0.2 0.1 -0.3"/>
    <axis xyz="0 1 0"/>
  </joint>
  <joint name="j_px" type="prismatic">
    <parent link="l4"/><child link="l8"/>
    <origin xyz="0.07 -0.03 0.1" rpy="-0.4 0.2 0.6"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.3" upper="0.3" effort="20" velocity="2"/>
  </joint>
  <joint name="j_ry" type="revolute">
    <parent link="l2"/><child link="l5"/>
    <origin xyz="-0.1 0.05 0.15" rpy="0.1 0.2 0.3"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="40" velocity="10"/>
  </joint>
  <joint name="j_rz" type="revolute">
    <parent link="l5"/><child link="l6"/>
    <origin xyz="0.2 0 0" rpy="0 0 0.7"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="30" velocity="10"/>
  </joint>
  <joint name="tool_mount" type="fixed">
    <parent link="l6"/><child link="tool"/>
    <origin xyz="0.05 0.03 -0.04" rpy="0.5 -0.3 0.2"/>
  </joint>
  <joint name="j_cont_z" type="continuous">
    <parent link="tool"/><child link="l7"/>
    <origin xyz="0.1 -0.02 0.03" rpy="-0.4 0 0.2"/>
    <axis xyz="0 0 1"/>
  </joint>
</robot>
