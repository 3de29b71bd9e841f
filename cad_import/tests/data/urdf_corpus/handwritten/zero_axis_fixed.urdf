<?xml version="1.0"?>
<!-- a fixed joint's axis means nothing: ignored, as urdfdom does -->
<robot name="zero_axis_fixed">
  <link name="base"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <link name="arm"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <joint name="weld" type="fixed"><parent link="base"/><child link="arm"/><axis xyz="0 0 0"/></joint>
</robot>
