<?xml version="1.0"?>
<robot name="malformed">
  <link name="base">
  </lnk>
  <link name="l1"/>
</robot>
