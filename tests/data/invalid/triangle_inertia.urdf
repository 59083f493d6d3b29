<?xml version="1.0"?>
<!-- a free box whose principal moments (1e-3, 1e-3, 1e-2 kg m^2) break the triangle inequality -->
<robot name="bad_box">
  <link name="box">
    <inertial>
      <mass value="1.0"/>
      <inertia ixx="1e-3" ixy="0" ixz="0" iyy="1e-3" iyz="0" izz="1e-2"/>
    </inertial>
  </link>
</robot>
