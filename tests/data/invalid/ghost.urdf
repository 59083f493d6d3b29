<?xml version="1.0"?>
<!-- an object with no <inertial>: on its floating joint it would be a moving body of mass 0 -->
<robot name="ghost">
  <link name="ghost">
    <visual><geometry><box size="0.1 0.1 0.1"/></geometry></visual>
  </link>
</robot>
