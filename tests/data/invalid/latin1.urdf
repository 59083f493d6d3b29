<?xml version="1.0"?>
<robot name="brücke">
  <link name="brick"/>
</robot>
