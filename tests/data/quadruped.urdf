<?xml version="1.0"?>
<!-- Test robot for tests/test_freeflyer.py, not a physical system: a 3D quadruped-like tree,
     meant to be loaded with Robot(urdf, floating_base=True) (a free flyer on `torso`). Four
     legs, each hip abduction (x) -> hip flexion (y) -> knee (y) with a fixed foot, and a head
     on a continuous joint about an unaligned axis (a continuous coordinate after the free
     flyer's seven). Joint origins are rotated and offset, every CoM is off its link origin and
     every inertia tensor is full, so no term of the dynamics vanishes by symmetry. -->
<robot name="quadruped">
  <link name="torso">
    <inertial>
      <origin xyz="0.01 -0.005 0.02" rpy="0.02 -0.01 0.03"/>
      <mass value="5.0"/>
      <inertia ixx="0.021" ixy="0.0012" ixz="-0.0008" iyy="0.072" iyz="0.0005" izz="0.081"/>
    </inertial>
  </link>
  <link name="head">
    <inertial>
      <origin xyz="0.04 0.01 0.02" rpy="0.1 0.2 -0.1"/>
      <mass value="0.5"/>
      <inertia ixx="0.0011" ixy="0.0001" ixz="0.0002" iyy="0.0013" iyz="-0.0001" izz="0.0012"/>
    </inertial>
  </link>
  <joint name="neck" type="continuous">
    <parent link="torso"/><child link="head"/>
    <origin xyz="0.28 0.0 0.06" rpy="0.0 -0.3 0.0"/>
    <axis xyz="0.2 0.1 1.0"/>
  </joint>
  <link name="fl_hip">
    <inertial>
      <origin xyz="0.01 0.02 0.0" rpy="0.1 0 0.05"/>
      <mass value="0.4"/>
      <inertia ixx="0.0004" ixy="0.00003" ixz="0.00002" iyy="0.0005" iyz="-0.00004" izz="0.00045"/>
    </inertial>
  </link>
  <link name="fl_thigh">
    <inertial>
      <origin xyz="0.005 0.01 -0.08" rpy="0.05 0.1 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.0021" ixy="0.0001" ixz="0.0002" iyy="0.0023" iyz="0.00015" izz="0.0004"/>
    </inertial>
  </link>
  <link name="fl_shank">
    <inertial>
      <origin xyz="-0.004 0.002 -0.09" rpy="-0.05 0 0.1"/>
      <mass value="0.25"/>
      <inertia ixx="0.0011" ixy="-0.00005" ixz="0.0001" iyy="0.0012" iyz="0.00008" izz="0.0001"/>
    </inertial>
  </link>
  <link name="fl_foot"/>
  <joint name="fl_hip_abd" type="revolute">
    <parent link="torso"/><child link="fl_hip"/>
    <origin xyz="0.22 0.09 0.01" rpy="0.05 -0.03 0.04"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" effort="10" velocity="20"/>
  </joint>
  <joint name="fl_hip_flex" type="revolute">
    <parent link="fl_hip"/><child link="fl_thigh"/>
    <origin xyz="0.0 0.06 0.0" rpy="0.02 0.0 -0.03"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="10" velocity="20"/>
  </joint>
  <joint name="fl_knee" type="revolute">
    <parent link="fl_thigh"/><child link="fl_shank"/>
    <origin xyz="0.0 0.0 -0.2" rpy="0.0 0.05 0.0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="10" velocity="20"/>
  </joint>
  <joint name="fl_foot_fixed" type="fixed">
    <parent link="fl_shank"/><child link="fl_foot"/>
    <origin xyz="0.0 0.0 -0.21"/>
  </joint>
  <link name="fr_hip">
    <inertial>
      <origin xyz="0.01 -0.02 0.0" rpy="0.1 0 0.05"/>
      <mass value="0.4"/>
      <inertia ixx="0.0004" ixy="0.00003" ixz="0.00002" iyy="0.0005" iyz="-0.00004" izz="0.00045"/>
    </inertial>
  </link>
  <link name="fr_thigh">
    <inertial>
      <origin xyz="0.005 -0.01 -0.08" rpy="0.05 0.1 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.0021" ixy="0.0001" ixz="0.0002" iyy="0.0023" iyz="0.00015" izz="0.0004"/>
    </inertial>
  </link>
  <link name="fr_shank">
    <inertial>
      <origin xyz="-0.004 0.002 -0.09" rpy="-0.05 0 0.1"/>
      <mass value="0.25"/>
      <inertia ixx="0.0011" ixy="-0.00005" ixz="0.0001" iyy="0.0012" iyz="0.00008" izz="0.0001"/>
    </inertial>
  </link>
  <link name="fr_foot"/>
  <joint name="fr_hip_abd" type="revolute">
    <parent link="torso"/><child link="fr_hip"/>
    <origin xyz="0.21 -0.1 0.0" rpy="-0.04 0.02 -0.05"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" effort="10" velocity="20"/>
  </joint>
  <joint name="fr_hip_flex" type="revolute">
    <parent link="fr_hip"/><child link="fr_thigh"/>
    <origin xyz="0.0 -0.06 0.0" rpy="0.02 0.0 -0.03"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="10" velocity="20"/>
  </joint>
  <joint name="fr_knee" type="revolute">
    <parent link="fr_thigh"/><child link="fr_shank"/>
    <origin xyz="0.0 0.0 -0.2" rpy="0.0 0.05 0.0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="10" velocity="20"/>
  </joint>
  <joint name="fr_foot_fixed" type="fixed">
    <parent link="fr_shank"/><child link="fr_foot"/>
    <origin xyz="0.0 0.0 -0.21"/>
  </joint>
  <link name="hl_hip">
    <inertial>
      <origin xyz="0.01 0.02 0.0" rpy="0.1 0 0.05"/>
      <mass value="0.4"/>
      <inertia ixx="0.0004" ixy="0.00003" ixz="0.00002" iyy="0.0005" iyz="-0.00004" izz="0.00045"/>
    </inertial>
  </link>
  <link name="hl_thigh">
    <inertial>
      <origin xyz="0.005 0.01 -0.08" rpy="0.05 0.1 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.0021" ixy="0.0001" ixz="0.0002" iyy="0.0023" iyz="0.00015" izz="0.0004"/>
    </inertial>
  </link>
  <link name="hl_shank">
    <inertial>
      <origin xyz="-0.004 0.002 -0.09" rpy="-0.05 0 0.1"/>
      <mass value="0.25"/>
      <inertia ixx="0.0011" ixy="-0.00005" ixz="0.0001" iyy="0.0012" iyz="0.00008" izz="0.0001"/>
    </inertial>
  </link>
  <link name="hl_foot"/>
  <joint name="hl_hip_abd" type="revolute">
    <parent link="torso"/><child link="hl_hip"/>
    <origin xyz="-0.2 0.1 -0.01" rpy="0.03 0.04 0.02"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" effort="10" velocity="20"/>
  </joint>
  <joint name="hl_hip_flex" type="revolute">
    <parent link="hl_hip"/><child link="hl_thigh"/>
    <origin xyz="0.0 0.06 0.0" rpy="0.02 0.0 -0.03"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="10" velocity="20"/>
  </joint>
  <joint name="hl_knee" type="revolute">
    <parent link="hl_thigh"/><child link="hl_shank"/>
    <origin xyz="0.0 0.0 -0.2" rpy="0.0 0.05 0.0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="10" velocity="20"/>
  </joint>
  <joint name="hl_foot_fixed" type="fixed">
    <parent link="hl_shank"/><child link="hl_foot"/>
    <origin xyz="0.0 0.0 -0.21"/>
  </joint>
  <link name="hr_hip">
    <inertial>
      <origin xyz="0.01 -0.02 0.0" rpy="0.1 0 0.05"/>
      <mass value="0.4"/>
      <inertia ixx="0.0004" ixy="0.00003" ixz="0.00002" iyy="0.0005" iyz="-0.00004" izz="0.00045"/>
    </inertial>
  </link>
  <link name="hr_thigh">
    <inertial>
      <origin xyz="0.005 -0.01 -0.08" rpy="0.05 0.1 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.0021" ixy="0.0001" ixz="0.0002" iyy="0.0023" iyz="0.00015" izz="0.0004"/>
    </inertial>
  </link>
  <link name="hr_shank">
    <inertial>
      <origin xyz="-0.004 0.002 -0.09" rpy="-0.05 0 0.1"/>
      <mass value="0.25"/>
      <inertia ixx="0.0011" ixy="-0.00005" ixz="0.0001" iyy="0.0012" iyz="0.00008" izz="0.0001"/>
    </inertial>
  </link>
  <link name="hr_foot"/>
  <joint name="hr_hip_abd" type="revolute">
    <parent link="torso"/><child link="hr_hip"/>
    <origin xyz="-0.23 -0.09 0.02" rpy="-0.02 -0.05 -0.03"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" effort="10" velocity="20"/>
  </joint>
  <joint name="hr_hip_flex" type="revolute">
    <parent link="hr_hip"/><child link="hr_thigh"/>
    <origin xyz="0.0 -0.06 0.0" rpy="0.02 0.0 -0.03"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="10" velocity="20"/>
  </joint>
  <joint name="hr_knee" type="revolute">
    <parent link="hr_thigh"/><child link="hr_shank"/>
    <origin xyz="0.0 0.0 -0.2" rpy="0.0 0.05 0.0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="10" velocity="20"/>
  </joint>
  <joint name="hr_foot_fixed" type="fixed">
    <parent link="hr_shank"/><child link="hr_foot"/>
    <origin xyz="0.0 0.0 -0.21"/>
  </joint>
</robot>
