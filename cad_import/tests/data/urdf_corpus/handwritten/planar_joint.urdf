<?xml version="1.0"?>
<!-- urdfdom reads a planar joint; Lagrange's core has none yet -->
<robot name="planar_joint">
  <link name="base"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <link name="arm"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <joint name="slide" type="planar"><parent link="base"/><child link="arm"/><axis xyz="0 0 1"/></joint>
</robot>
