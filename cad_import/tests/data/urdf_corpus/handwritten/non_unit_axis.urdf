<?xml version="1.0"?>
<!-- an axis of length 2 is normalised -->
<robot name="non_unit_axis">
  <link name="base"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <link name="arm"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <joint name="elbow" type="continuous"><parent link="base"/><child link="arm"/><axis xyz="0 0 2"/></joint>
</robot>
