<?xml version="1.0"?>
<robot name="brick">
  <link name="brick">
    <inertial>
