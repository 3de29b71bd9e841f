<?xml version="1.0"?>
<!-- urdfdom refuses a version other than 1.0 to 1.2 -->
<robot name="urdf_version_2" version="2.0">
  <link name="base"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
</robot>
